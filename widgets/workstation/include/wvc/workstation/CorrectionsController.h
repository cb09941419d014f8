#pragma once
/// @file CorrectionsController.h
/// @brief The radiologist's corrections in the workstation: the edit history, what a click
/// in a slice or the overview does, and the re-run of the stages after segmentation in the
/// background, saved to the study folder.

#include "wvc/corrections/CorrectionHistory.h"
#include "wvc/corrections/CorrectionsCache.h"
#include "wvc/study/Study.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <glm/vec3.hpp>

#include <memory>

namespace wvc {

/// @brief Owns the CorrectionHistory of the open study. Each edit re-applies the whole
/// corrections to a copy of the study on a worker thread (CorrectionsApplier), writes the
/// changed files and corrections.json (StudyFolder::writeCorrected, atomically), then
/// emits corrected() on the UI thread. Edits made meanwhile are applied after it. When the
/// reader first picks a correction tool, a CorrectionsCache is warmed for the study in the
/// background, so that every re-run (the first too) transforms distances only around its edit
/// and routes only what changed.
class CorrectionsController : public QObject {
    Q_OBJECT
public:
    /// @brief What a click in a slice or the overview does.
    enum class Mode { Navigate, Include, Exclude, Waypoint };

    explicit CorrectionsController(QObject* parent = nullptr);
    ~CorrectionsController() override;

    /// A study was opened from `folder`: its corrections.json (if any) is the history's start.
    void setStudy(std::shared_ptr<const Study> study, const QString& folder);
    std::shared_ptr<const Study> study() const { return study_; }
    const CorrectionHistory& history() const { return history_; }

    Mode mode() const { return mode_; }
    void setMode(Mode mode);
    /// A click at a world point (mm): in Include/Exclude mode the region there (or within
    /// two voxels) is included/excluded, in Waypoint mode a waypoint is added. False (the
    /// click is the navigation's) in Navigate mode or when no region is there.
    bool clickAt(const glm::dvec3& worldMm);

    void include(int regionId);
    void exclude(int regionId);
    void addWaypoint(const glm::dvec3& worldMm);
    void undo();
    bool busy() const { return watcher_.isRunning() || pending_; }
    /// The region id at a world point, or within two voxels of it; 0 when none.
    int regionNear(const glm::dvec3& worldMm) const;

signals:
    /// The corrected study is ready and saved; `seconds` of re-run (without saving).
    void corrected(std::shared_ptr<const wvc::Study> study, double seconds);
    void failed(const QString& message);
    void historyChanged();
    void modeChanged(wvc::CorrectionsController::Mode mode);

private:
    /// @brief A re-run's result.
    struct Outcome {
        std::shared_ptr<const Study> study;
        double seconds = 0;
        QString error;
    };
    void edited();
    void startRerun();
    void warmCache();
    void finish();
    Outcome rerun(std::shared_ptr<const Study> base, Corrections corrections, QString folder,
                  std::shared_ptr<CorrectionsCache> cache);

    std::shared_ptr<const Study> study_;
    QString folder_;
    CorrectionHistory history_;
    Mode mode_ = Mode::Navigate;
    bool pending_ = false;
    QFutureWatcher<Outcome> watcher_;
    std::shared_ptr<CorrectionsCache> cache_; ///< of the open study
    QFuture<void> warming_;                   ///< the cache's warm-up
    bool warmStarted_ = false;
};

} // namespace wvc
