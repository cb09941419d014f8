#include "wvc/findings/FindingsStore.h"

#include "FileLock.h"

#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

namespace wvc {

namespace {

/// The file's text; empty when it does not exist. Throws IoError when it cannot be read.
std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        struct stat st {};
        if (::stat(path.c_str(), &st) != 0 && errno == ENOENT)
            return {};
        throw IoError("cannot read " + path + ": " + std::strerror(errno));
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<Finding>::iterator byId(std::vector<Finding>& list, int id) {
    return std::find_if(list.begin(), list.end(), [id](const Finding& f) { return f.id == id; });
}

} // namespace

FindingsStore::FindingsStore(std::string studyDir) : dir_(std::move(studyDir)) {
    struct stat st {};
    if (::stat(dir_.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
        throw IoError("no study folder " + dir_);
    const std::string sep = !dir_.empty() && dir_.back() == '/' ? "" : "/";
    path_ = dir_ + sep + FindingsFile::kFileName;
    lockPath_ = path_ + ".lock";
    reload();
}

const Finding* FindingsStore::find(int id) const {
    for (const Finding& f : doc_.findings)
        if (f.id == id)
            return &f;
    return nullptr;
}

void FindingsStore::readLocked() {
    const std::string text = readText(path_);
    if (text == lastText_ && !lastText_.empty())
        return;
    doc_ = text.empty() ? FindingsDocument{} : FindingsFile::parse(text, path_);
    lastText_ = text;
}

bool FindingsStore::reload() {
    // No lock to read: every write replaces the file by a rename, so a reader sees the list
    // before or after a change, and a study in a folder one may not write still opens.
    const FindingsDocument before = doc_;
    readLocked();
    return !(doc_ == before);
}

void FindingsStore::write() {
    const std::string text = FindingsFile::format(doc_);
    writeFileAtomically(path_, text);
    lastText_ = text;
}

bool FindingsStore::applyTo(FindingsDocument& doc, Operation& op) const {
    switch (op.kind) {
    case Operation::Kind::Add:
        if (op.after.id == 0)
            op.after.id = doc.nextId;
        if (byId(doc.findings, op.after.id) != doc.findings.end())
            return false;
        doc.nextId = std::max(doc.nextId, op.after.id + 1);
        doc.findings.push_back(op.after);
        return true;
    case Operation::Kind::Remove: {
        const auto it = byId(doc.findings, op.before.id);
        if (it == doc.findings.end())
            return false;
        op.before = *it;
        doc.findings.erase(it);
        return true;
    }
    case Operation::Kind::Replace: {
        const auto it = byId(doc.findings, op.after.id);
        if (it == doc.findings.end())
            return false;
        op.before = *it;
        *it = op.after;
        return true;
    }
    }
    return false;
}

bool FindingsStore::apply(Operation& op) {
    FileLock lock(lockPath_);
    readLocked(); // another program may have changed it since
    FindingsDocument next = doc_;
    if (!applyTo(next, op))
        return false;
    const FindingsDocument kept = doc_;
    doc_ = next;
    try {
        write();
    } catch (...) {
        doc_ = kept;
        throw;
    }
    return true;
}

int FindingsStore::add(Finding finding) {
    if (finding.created.empty())
        finding.created = utcNow();
    finding.id = 0;
    Operation op;
    op.kind = Operation::Kind::Add;
    op.after = std::move(finding);
    apply(op);
    undo_.push_back(op);
    redo_.clear();
    return op.after.id;
}

void FindingsStore::remove(int id) {
    Operation op;
    op.kind = Operation::Kind::Remove;
    op.before.id = id;
    if (!apply(op))
        throw InputError("there is no finding " + std::to_string(id) + " in " + path_);
    undo_.push_back(op);
    redo_.clear();
}

void FindingsStore::update(const Finding& finding) {
    Operation op;
    op.kind = Operation::Kind::Replace;
    op.after = finding;
    if (!apply(op))
        throw InputError("there is no finding " + std::to_string(finding.id) + " in " + path_);
    undo_.push_back(op);
    redo_.clear();
}

std::string FindingsStore::Operation::text() const {
    switch (kind) {
    case Kind::Add:
        return "add finding " + std::to_string(after.id);
    case Kind::Remove:
        return "remove finding " + std::to_string(before.id);
    case Kind::Replace:
        return "edit finding " + std::to_string(after.id);
    }
    return {};
}

FindingsStore::Operation FindingsStore::Operation::inverse() const {
    Operation back;
    switch (kind) {
    case Kind::Add:
        back.kind = Kind::Remove;
        back.before = after;
        break;
    case Kind::Remove:
        back.kind = Kind::Add;
        back.after = before;
        break;
    case Kind::Replace:
        back.kind = Kind::Replace;
        back.before = after;
        back.after = before;
        break;
    }
    return back;
}

std::string FindingsStore::undoText() const {
    return undo_.empty() ? std::string() : undo_.back().text();
}

std::string FindingsStore::redoText() const {
    return redo_.empty() ? std::string() : redo_.back().text();
}

bool FindingsStore::undo() {
    if (undo_.empty())
        return false;
    Operation done = undo_.back();
    undo_.pop_back();
    Operation back = done.inverse();
    if (!apply(back))
        return false;
    redo_.push_back(done);
    return true;
}

bool FindingsStore::redo() {
    if (redo_.empty())
        return false;
    Operation again = redo_.back();
    redo_.pop_back();
    if (!apply(again))
        return false;
    undo_.push_back(again);
    return true;
}

} // namespace wvc
