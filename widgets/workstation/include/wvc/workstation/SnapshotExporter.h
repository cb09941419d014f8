#pragma once
/// @file SnapshotExporter.h
/// @brief Snapshot export: any view or the composed handheld frame to PNG, and a fly-through
/// range to a numbered PNG sequence. Files are written atomically and never overwritten
/// without asking.

#include "wvc/core/FrameLayout.h"
#include "wvc/rendering/TransferFunctionPreset.h"
#include "wvc/rendering/WallSmoothing.h"

#include <QObject>
#include <QString>

#include <memory>

class QImage;

namespace wvc {

class FrameSource;
class StudyFrameSource;
class StudyReading;
class WorkstationWindow;

/// @brief Writes PNGs of the workstation's views. The interactive slots ask for names with
/// dialogs; the save* functions are the same work without dialogs (tests, scripts).
class SnapshotExporter : public QObject {
    Q_OBJECT
public:
    /// What a snapshot shows: one of the six views, or the composed frame (-1).
    static constexpr int kComposed = -1;
    explicit SnapshotExporter(WorkstationWindow* window);
    ~SnapshotExporter() override;

    /// The view's current image (endoscopic/overview as on screen; slices as rendered).
    QImage grabView(ViewType view) const;
    /// The composed frame for the current state, overlays drawn in when `overlay`.
    QImage composedFrame(FrameSize size, ViewType mainView, bool overlay);
    /// Writes `image` as PNG atomically. Refuses to replace an existing file unless
    /// `overwrite`. Returns an empty string or the reason it failed.
    static QString savePng(const QImage& image, const QString& path, bool overwrite);
    /// Camera positions [first, last) of `what` (a ViewType or kComposed) into
    /// `dir/frame_%05d.png`; `progress` gets (done, total) and returns false to stop.
    QString saveSequence(const QString& dir, int first, int last, int what, bool overwrite,
                         const std::function<bool(int, int)>& progress = {});
    /// The composed-frame renderer shared with the server (created on first use).
    FrameSource* frameSource();
    void resetFrameSource();
    /// The endoscopic look of the composed frames (and so of the viewers' frames).
    void setTransferFunctionPreset(TransferFunctionPreset preset);
    /// The wall smoothing of the composed frames (and so of the viewers' frames).
    void setWallSmoothing(WallSmoothingPreset preset);
    /// The reading the composed frames (exports, handheld viewers) count towards; nullptr:
    /// none. Not owned.
    void setReading(StudyReading* reading);

public slots:
    void exportViewSnapshot();
    void exportComposedFrame();
    void exportSequence();

private:
    QImage grabFor(int what);
    /// The outcome of an interactive export: a warning box, or `done` in the status bar.
    void reportSaved(const QString& error, const QString& done);

    WorkstationWindow* window_;
    std::unique_ptr<StudyFrameSource> frameSource_;
    TransferFunctionPreset look_ = TransferFunctionPreset::ColonWall;
    WallSmoothingPreset smoothing_ = WallSmoothingPreset::Standard;
    StudyReading* reading_ = nullptr;
};

} // namespace wvc
