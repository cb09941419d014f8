#include "wvc/workstation/FindingsController.h"

#include "wvc/core/Error.h"
#include "wvc/rendering/FindingMarks.h"

#include <QDir>
#include <QFileInfo>
#include <QFileSystemWatcher>

namespace wvc {

namespace {
const std::vector<Finding> kNone;
}

FindingsController::FindingsController(QObject* parent)
    : QObject(parent), watcher_(new QFileSystemWatcher(this)) {
    connect(watcher_, &QFileSystemWatcher::fileChanged, this, &FindingsController::onFileChanged);
    connect(watcher_, &QFileSystemWatcher::directoryChanged, this,
            &FindingsController::onFileChanged);
}

FindingsController::~FindingsController() = default;

void FindingsController::open(const QString& studyDir) {
    store_.reset();
    error_.clear();
    selected_ = 0;
    focus_.reset();
    ruler_.reset();
    dir_ = studyDir;
    if (!watcher_->files().isEmpty())
        watcher_->removePaths(watcher_->files());
    if (!watcher_->directories().isEmpty())
        watcher_->removePaths(watcher_->directories());
    if (!studyDir.isEmpty()) {
        try {
            store_ = std::make_unique<FindingsStore>(studyDir.toStdString());
        } catch (const Error& e) {
            error_ = QString::fromStdString(e.what());
        }
        watch();
    }
    emit changed();
}

void FindingsController::watch() {
    // The file is replaced by a rename on every write: watch the folder for its arrival and
    // the file for changes, and re-add the file each time.
    const QString file = QDir(dir_).filePath(FindingsFile::kFileName);
    if (!watcher_->directories().contains(dir_))
        watcher_->addPath(dir_);
    if (QFileInfo::exists(file) && !watcher_->files().contains(file))
        watcher_->addPath(file);
}

void FindingsController::onFileChanged() {
    watch();
    if (!store_)
        return;
    try {
        if (store_->reload()) {
            if (!store_->find(selected_))
                selected_ = 0;
            emit changedOnDisk();
            emit changed();
        }
    } catch (const Error& e) {
        error_ = QString::fromStdString(e.what());
    }
}

const std::vector<Finding>& FindingsController::findings() const {
    return store_ ? store_->findings() : kNone;
}

const Finding* FindingsController::find(int id) const {
    return store_ ? store_->find(id) : nullptr;
}

int FindingsController::add(const Finding& f) {
    if (!store_)
        return 0;
    const int id = store_->add(f);
    selected_ = id;
    emit changed();
    return id;
}

void FindingsController::update(const Finding& f) {
    if (!store_)
        return;
    store_->update(f);
    emit changed();
}

void FindingsController::remove(int id) {
    if (!store_ || !store_->find(id))
        return;
    store_->remove(id);
    if (selected_ == id)
        selected_ = 0;
    emit changed();
}

bool FindingsController::undo() {
    const bool done = store_ && store_->undo();
    if (done)
        emit changed();
    return done;
}

bool FindingsController::redo() {
    const bool done = store_ && store_->redo();
    if (done)
        emit changed();
    return done;
}

QString FindingsController::undoText() const {
    return store_ ? QString::fromStdString(store_->undoText()) : QString();
}

QString FindingsController::redoText() const {
    return store_ ? QString::fromStdString(store_->redoText()) : QString();
}

void FindingsController::select(int id) {
    selected_ = find(id) ? id : 0;
    emit changed();
}

void FindingsController::setFocus(std::optional<glm::dvec3> point) {
    focus_ = point;
    emit changed();
}

void FindingsController::addRulerPoint(const glm::dvec3& point) {
    if (!ruler_ || ruler_->complete)
        ruler_ = SceneRuler{point, point, false};
    else {
        ruler_->bMm = point;
        ruler_->complete = true;
    }
    emit changed();
}

void FindingsController::clearRuler() {
    ruler_.reset();
    emit changed();
}

double FindingsController::rulerLengthMm() const {
    return ruler_ && ruler_->complete ? ruler_->lengthMm() : 0.0;
}

SceneMarks FindingsController::marks() const {
    SceneMarks m = FindingMarks::of(findings(), selected_);
    if (ruler_)
        m.rulers.push_back(*ruler_);
    m.focusMm = focus_;
    return m;
}

} // namespace wvc
