#include "StudyFolderStaging.h"

#include "StudyFileChecks.h"

#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace wvc {

namespace {

std::string parentOf(const std::string& dir) {
    std::string d = dir;
    while (d.size() > 1 && d.back() == '/')
        d.pop_back();
    const auto slash = d.find_last_of('/');
    if (slash == std::string::npos)
        return "";
    return slash == 0 ? "/" : d.substr(0, slash);
}

/// Leftovers of an interrupted write: "<name>.tmp-<pid>-<n>" beside a study file.
void removeStaleTemporaries(const std::string& dir, const std::vector<std::string>& names) {
    DIR* d = ::opendir(dir.c_str());
    if (!d)
        return;
    std::vector<std::string> stale;
    while (const dirent* e = ::readdir(d)) {
        const std::string file = e->d_name;
        for (const std::string& name : names)
            if (file.rfind(name + ".tmp-", 0) == 0)
                stale.push_back(file);
    }
    ::closedir(d);
    for (const std::string& file : stale)
        ::unlink((dir + "/" + file).c_str());
}

} // namespace

StudyFolderStaging::StudyFolderStaging(std::string dir, const std::vector<std::string>& names)
    : dir_(std::move(dir)) {
    makeFolders();
    try {
        probeWritable();
    } catch (...) {
        for (auto it = createdFolders_.rbegin(); it != createdFolders_.rend(); ++it)
            ::rmdir(it->c_str());
        throw;
    }
    removeStaleTemporaries(dir_, names);
}

StudyFolderStaging::~StudyFolderStaging() {
    if (committed_)
        return;
    for (const auto& [name, tmp] : staged_)
        ::unlink(tmp.c_str());
    for (auto it = createdFolders_.rbegin(); it != createdFolders_.rend(); ++it)
        ::rmdir(it->c_str()); // only empty ones go
}

void StudyFolderStaging::makeFolders() {
    std::vector<std::string> missing;
    for (std::string d = dir_; !d.empty(); d = parentOf(d)) {
        struct stat st {};
        if (::stat(d.c_str(), &st) == 0) {
            if (!S_ISDIR(st.st_mode))
                throw IoError("cannot write the study: " + d + " exists and is not a folder");
            break;
        }
        missing.push_back(d);
        if (d == "/")
            break;
    }
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
        if (::mkdir(it->c_str(), 0755) != 0 && errno != EEXIST) {
            const std::string why = std::strerror(errno);
            for (auto c = createdFolders_.rbegin(); c != createdFolders_.rend(); ++c)
                ::rmdir(c->c_str());
            createdFolders_.clear();
            throw IoError("cannot create the study folder " + *it + ": " + why);
        }
        createdFolders_.push_back(*it);
    }
}

void StudyFolderStaging::probeWritable() const {
    const std::string probe = temporaryPathBeside(pathOf(".write-probe"));
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0)
        throw IoError("cannot write the study into " + dir_ + ": " + std::strerror(errno));
    ::close(fd);
    ::unlink(probe.c_str());
}

std::string StudyFolderStaging::pathOf(const std::string& name) const {
    return dir_.empty() || dir_.back() == '/' ? dir_ + name : dir_ + "/" + name;
}

std::string StudyFolderStaging::stage(const std::string& name) {
    const std::string tmp = temporaryPathBeside(pathOf(name));
    staged_.emplace_back(name, tmp);
    return tmp;
}

void StudyFolderStaging::rethrowNaming(const std::string& name, const std::string& tmp,
                                       const std::string& message) const {
    std::string text = message;
    for (auto at = text.find(tmp); at != std::string::npos; at = text.find(tmp))
        text.replace(at, tmp.size(), pathOf(name));
    throw IoError(text);
}

nlohmann::json StudyFolderStaging::manifest() const {
    nlohmann::json files = nlohmann::json::object();
    for (const auto& [name, tmp] : staged_)
        files[name] = StudyFileChecks::describe(tmp);
    return files;
}

void StudyFolderStaging::commit(const std::string& studyJson) {
    // study.json is complete on the disk before anything is renamed, so that the renames,
    // which need no space, are all that is left.
    const std::string jsonTmp = stage("study.json");
    writeFileAtomically(jsonTmp, studyJson);
    // A study.json only ever sits beside a complete set of files.
    const std::string jsonPath = pathOf("study.json");
    if (::unlink(jsonPath.c_str()) != 0 && errno != ENOENT)
        throw IoError("cannot replace " + jsonPath + ": " + std::strerror(errno));
    for (auto it = staged_.begin(); it != staged_.end();) { // study.json is the last
        commitAtomically(it->second, pathOf(it->first));    // removes the temporary on failure
        it = staged_.erase(it);
    }
    committed_ = true;
}

} // namespace wvc
