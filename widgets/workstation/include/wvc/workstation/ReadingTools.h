#pragma once
/// @file ReadingTools.h
/// @brief The reading loop on the workstation: 2D/3D correlation (a click on the wall
/// centres the slices on it; a click on a slice turns the camera to it), findings marked in
/// any view, the ruler, the marks drawn in every view, slice window/level and scrolling,
/// handheld bookmarks into the list, and the report export.

#include "wvc/rendering/SliceViews.h"
#include "wvc/server/ViewerBookmark.h"

#include <QObject>
#include <QPoint>
#include <QPointF>

#include <optional>

class QAction;
class QMenu;

namespace wvc {

class FindingsController;
class FindingsPanel;
class ViewOverlayWidget;
class WorkstationWindow;

/// @brief Wires the reading tools into a WorkstationWindow (its views, menus and docks).
class ReadingTools : public QObject {
    Q_OBJECT
public:
    enum class Tool { Navigate, Ruler };

    explicit ReadingTools(WorkstationWindow* window);

    FindingsController* findings() const { return findings_; }
    FindingsPanel* panel() const { return panel_; }
    ViewOverlayWidget* endoscopicOverlay() const { return endoscopicOverlay_; }
    ViewOverlayWidget* overviewOverlay() const { return overviewOverlay_; }
    /// The Findings menu: mark finding (M), ruler (L), centre slices, undo/redo, report.
    void buildMenu(QMenu* menu);
    /// File > Export report and Findings > Export report (Ctrl+R): one action in both menus.
    QAction* reportAction();
    Tool tool() const { return tool_; }
    void setTool(Tool tool);

    /// A click on the endoscopic view at widget pixel `pos`: the wall point under it (from the
    /// mapper's depth) becomes the focus (slices centre on it) or, with the ruler, a ruler
    /// point. Returns the point, or nothing where no wall is under the cursor.
    std::optional<glm::dvec3> clickEndoscopic(QPoint pos);
    /// A click on a slice at image pixel `pixel`: with the ruler a ruler point; otherwise the
    /// camera moves to the nearest centerline position and turns to face the point.
    void clickSlice(SliceKind kind, QPointF pixel);
    /// "Mark finding": a new finding at the focus (else the wall at the view's centre) with
    /// the camera, its segment estimated, the ruler's length as its size. Returns its id.
    int markFinding();
    /// Goes to finding `id`: its camera (or a view of it) and the slices centred on it.
    void goTo(int id);
    /// Adds a handheld's bookmark to the list (ServePanel::viewerBookmarked).
    void addBookmark(const ViewerBookmark& bookmark);
    /// Writes OUT/report.pdf and OUT/dicom/ for the open study; empty or the reason it failed.
    QString exportReportTo(const QString& dir, bool pdf = true, bool dicom = true);

private:
    void onStudyOpened(const QString& folder);
    void onMarksChanged();
    void updateOverlays();
    void updateSliceDecorations();
    void adjustWindowLevel(int dx, int dy);
    void scrollSlice(SliceKind kind, int steps);
    void exportReport();
    void showContextMenu(QWidget* view, QPoint pos);

    WorkstationWindow* window_;
    FindingsController* findings_;
    FindingsPanel* panel_;
    ViewOverlayWidget* endoscopicOverlay_;
    ViewOverlayWidget* overviewOverlay_;
    QAction* rulerAction_ = nullptr;
    QAction* reportAction_ = nullptr;
    Tool tool_ = Tool::Navigate;
    bool rerenderPending_ = false;
    QString studyDir_;
};

} // namespace wvc
