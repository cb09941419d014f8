/// @file CorrectionsController.cxx
/// @brief History edits, clicks by mode, background re-run and save.

#include "wvc/workstation/CorrectionsController.h"

#include "wvc/core/Error.h"
#include "wvc/corrections/CorrectionsApplier.h"
#include "wvc/study/StudyFolder.h"
#include "wvc/study/StudyRegions.h"

#include <QFileInfo>
#include <QtConcurrent>

#include <chrono>
#include <cmath>

namespace wvc {

CorrectionsController::CorrectionsController(QObject* parent) : QObject(parent) {
    connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &CorrectionsController::finish);
}

CorrectionsController::~CorrectionsController() {
    watcher_.waitForFinished();
    warming_.waitForFinished();
}

void CorrectionsController::setStudy(std::shared_ptr<const Study> study, const QString& folder) {
    watcher_.waitForFinished();
    pending_ = false;
    study_ = std::move(study);
    folder_ = folder;
    Corrections start;
    const std::string path = CorrectionsFile::pathIn(folder.toStdString());
    if (QFileInfo::exists(QString::fromStdString(path))) {
        try {
            start = CorrectionsFile::read(path);
        } catch (const Error& e) {
            emit failed(tr("The corrections of this study cannot be read: %1").arg(e.what()));
        }
    }
    history_ = CorrectionHistory(start);
    emit historyChanged();
    cache_ = std::make_shared<CorrectionsCache>();
    warmStarted_ = false;
    if (mode_ != Mode::Navigate)
        warmCache();
}

void CorrectionsController::warmCache() {
    // Once per study, when the reader first picks a correction tool (not when the study
    // opens: most readings correct nothing). The first re-run waits for it (the cache takes
    // turns); a warm-up that fails leaves the cache empty, and that re-run computes everything.
    if (warmStarted_ || !study_ || !study_->lumen || !study_->ct)
        return;
    warmStarted_ = true;
    warming_ = QtConcurrent::run([cache = cache_, base = study_, c = history_.current()] {
        try {
            CorrectionsApplier::warm(*base, c, *cache, CorrectionsApplier::Options{});
        } catch (const std::exception&) {
        }
    });
}

void CorrectionsController::setMode(Mode mode) {
    if (mode == mode_)
        return;
    mode_ = mode;
    if (mode != Mode::Navigate)
        warmCache();
    emit modeChanged(mode);
}

int CorrectionsController::regionNear(const glm::dvec3& worldMm) const {
    if (!study_ || !study_->regions)
        return 0;
    const StudyInfo& info = study_->info;
    int centre[3];
    for (int a = 0; a < 3; ++a)
        centre[a] =
            int(std::lround((worldMm[a] - info.originMm[size_t(a)]) / info.spacingMm[size_t(a)]));
    // The click lands on a slice pixel or the region's surface: the nearest labelled voxel.
    int best = 0, bestD = 1 << 30;
    for (int dk = -2; dk <= 2; ++dk)
        for (int dj = -2; dj <= 2; ++dj)
            for (int di = -2; di <= 2; ++di) {
                const int id =
                    StudyRegions::idAt(*study_, {centre[0] + di, centre[1] + dj, centre[2] + dk});
                const int d = di * di + dj * dj + dk * dk;
                if (id && d < bestD)
                    best = id, bestD = d;
            }
    return best;
}

bool CorrectionsController::clickAt(const glm::dvec3& worldMm) {
    switch (mode_) {
    case Mode::Navigate:
        return false;
    case Mode::Waypoint:
        addWaypoint(worldMm);
        return true;
    case Mode::Include:
    case Mode::Exclude: {
        const int id = regionNear(worldMm);
        if (!id)
            return false;
        mode_ == Mode::Include ? include(id) : exclude(id);
        return true;
    }
    }
    return false;
}

void CorrectionsController::include(int regionId) {
    if (history_.include(regionId))
        edited();
}

void CorrectionsController::exclude(int regionId) {
    if (history_.exclude(regionId))
        edited();
}

void CorrectionsController::addWaypoint(const glm::dvec3& worldMm) {
    history_.addWaypoint({worldMm.x, worldMm.y, worldMm.z});
    edited();
}

void CorrectionsController::undo() {
    if (history_.undo())
        edited();
}

void CorrectionsController::edited() {
    emit historyChanged();
    if (watcher_.isRunning()) {
        pending_ = true; // applied when the running one ends
        return;
    }
    startRerun();
}

void CorrectionsController::startRerun() {
    if (!study_)
        return;
    pending_ = false;
    warmStarted_ = true; // a re-run fills the cache itself
    watcher_.setFuture(QtConcurrent::run([this, base = study_, c = history_.current(), f = folder_,
                                          cache = cache_] { return rerun(base, c, f, cache); }));
}

CorrectionsController::Outcome
CorrectionsController::rerun(std::shared_ptr<const Study> base, Corrections corrections,
                             QString folder, std::shared_ptr<CorrectionsCache> cache) {
    Outcome out;
    try {
        auto next = std::make_shared<Study>(*base); // volumes shared; the applier replaces them
        const auto start = std::chrono::steady_clock::now();
        CorrectionsApplier::apply(*next, corrections, CorrectionsApplier::Options{}, {},
                                  cache.get());
        out.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!folder.isEmpty()) {
            const std::string dir = folder.toStdString();
            StudyFolder::writeCorrected(dir, *next);
            CorrectionsFile::write(CorrectionsFile::pathIn(dir), corrections);
        }
        out.study = std::move(next);
    } catch (const Error& e) {
        out.error = QString::fromUtf8(e.what());
    } catch (const std::exception& e) {
        out.error = tr("internal error: %1").arg(e.what());
    }
    return out;
}

void CorrectionsController::finish() {
    const Outcome out = watcher_.result();
    if (!out.error.isEmpty()) {
        // The edit cannot be applied (nothing left for a centerline, ...): it is taken back.
        if (!pending_ && history_.undo())
            emit historyChanged();
        emit failed(out.error);
    } else if (out.study) {
        study_ = out.study;
        emit corrected(out.study, out.seconds);
    }
    if (pending_)
        startRerun();
}

} // namespace wvc
