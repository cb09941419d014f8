#pragma once
/// @file ReadingController.h
/// @brief The workstation's side of a study's reading: opens and saves it with the study,
/// marks what the endoscopic view shows, paints the overview's unseen wall and turns the
/// camera to missed regions.

#include "wvc/core/NavigationState.h"
#include "wvc/reading/StudyReading.h"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

class QTimer;
class vtkRenderer;

namespace wvc {

class EndoscopicScene;
class OverviewScene;
class SceneViewWidget;

/// @brief Owns the open study's StudyReading. The reading is kept in the study folder: it
/// is saved every few seconds while it changes and when the study is closed, and restored
/// when the study is opened again. Frames rendered for handheld viewers and exports mark the
/// same reading (SnapshotExporter::setReading); a one-second poll reports their marks too.
class ReadingController : public QObject {
    Q_OBJECT
public:
    explicit ReadingController(QObject* parent = nullptr);
    ~ReadingController() override;

    /// Saves and closes the previous reading, then opens the reading of `study` kept in
    /// `folder` (`study` must outlive it, or close() must come first).
    void open(const Study& study, const QString& folder);
    /// Saves and closes the reading (nothing when none is open).
    void close();
    StudyReading* reading() const { return reading_.get(); }

    /// Marks what `view` just rendered with `renderer` for `state`.
    void markEndoscopic(SceneViewWidget* view, vtkRenderer* renderer, const NavigationState& state);
    /// Paints the unseen wall on the overview (at most twice a second); true when it did.
    bool paintOverview(OverviewScene& overview);
    /// The state that shows `region`, marked looked at: the view StudyReading::aimed plans
    /// for it, turned from `from` with `scene`.
    NavigationState lookAt(const MissedRegion& region, const NavigationState& from,
                           const EndoscopicScene& scene);
    /// The next missed region (largest, not looked at yet), or nothing.
    std::optional<MissedRegion> nextMissedRegion();

    /// "Seen 42.1 % of the wall (forward 40.0 %, backward 12.3 %)", or "" without a reading.
    QString coverageText() const;
    /// Saves now; an empty string or why it failed.
    QString save();

public slots:
    /// Clears the reading and starts a new one (saved at once).
    void reset();

signals:
    /// The marks changed (by this window, a viewer or an export), at most once a second.
    void readingChanged();
    /// A reading was opened: `note` says whether it was restored or new.
    void opened(const QString& note);
    /// Saving failed (the study folder is read-only, the disk full...).
    void saveFailed(const QString& message);

private:
    void poll();

    std::unique_ptr<StudyReading> reading_;
    QTimer* poll_;
    std::uint64_t reported_ = 0;
    QString lastError_; ///< of the autosave, reported once
};

} // namespace wvc
