#pragma once
/// @file WorkstationWindow.h
/// @brief The radiologist's main window: endoscopic view large, the four slices and the
/// overview beside it, all linked to one navigation state; open, export, serve.

#include "wvc/rendering/SliceViews.h"
#include "wvc/rendering/TransferFunctionPreset.h"
#include "wvc/rendering/WallSmoothing.h"
#include "wvc/study/Study.h"
#include "wvc/workstation/DicomSeriesChooser.h"

#include <QMainWindow>

#include <memory>

class QAction;
class QActionGroup;
class QLabel;
class QMenu;
class QSlider;
class QDoubleSpinBox;
class QDockWidget;

namespace wvc {

class MissedRegionPanel;
class NavigationController;
class ReadingTools;
class PreparationProgress;
class ReadingController;
class RecentStudiesMenu;
class SceneViewWidget;
class SliceImageWidget;
class StudyOpener;
class StudyViews;
class SnapshotExporter;
class ServePanel;
class CorrectionsController;
class CorrectionsPanel;
struct MissedRegion;
struct NavigationState;

/// @brief Main window of wvc-workstation.
class WorkstationWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit WorkstationWindow(QWidget* parent = nullptr);
    ~WorkstationWindow() override;

    /// Opens a study folder, a DICOM folder or a volume file (prepared in the background). A
    /// DICOM folder with several CT series asks which one (DicomSeriesChooser).
    void openPath(const QString& path);
    /// Replaces the series dialog (tests); an empty picker restores it.
    void setSeriesPicker(DicomSeriesChooser::Picker picker) { seriesPicker_ = std::move(picker); }
    /// The open study's views (nullptr before one is open).
    StudyViews* views() const { return views_.get(); }
    NavigationController* navigation() const { return navigation_; }
    SnapshotExporter* exporter() const { return exporter_; }
    ServePanel* servePanel() const { return serve_; }
    /// The radiologist's corrections of the open study (regions, waypoints, undo).
    CorrectionsController* corrections() const { return corrections_; }
    CorrectionsPanel* correctionsPanel() const { return correctionsPanel_; }
    /// The dock of Study information and corrections (File > Study information).
    QDockWidget* studyInfoDock() const { return studyInfoDock_; }
    /// Findings, ruler, 2D/3D correlation and the report (the Findings menu and panel).
    ReadingTools* reading() const { return readingTools_; }
    /// Renders every view again for the current state (after the marks or the slices changed).
    void rerender() { refresh(navigationState()); }
    SceneViewWidget* endoscopicWidget() const { return endoscopic_; }
    SceneViewWidget* overviewWidget() const { return overview_; }
    SliceImageWidget* sliceWidget(SliceKind kind) const { return slices_[int(kind)]; }
    QString studyFolder() const { return studyFolder_; }
    /// The open study's reading (coverage, missed regions), saved in its study folder.
    ReadingController* readingController() const { return reading_; }
    MissedRegionPanel* missedRegionPanel() const { return missed_; }
    /// The status bar's coverage: "Seen 42.1 % of the wall (forward ..., backward ...)".
    QString coverageText() const;
    /// Reading > Next missed region (N): turns the camera to the largest missed region not
    /// shown yet; false when none is left.
    bool showNextMissedRegion();
    /// File > Study information: the open study's grid, centerline and what preparation
    /// decided (study.json "notes": regions kept, lungs dropped, cleansing, gaps bridged).
    QString studyInfoText() const;
    /// The endoscopic view's look (View > Endoscopic look), persisted in QSettings.
    TransferFunctionPreset transferFunctionPreset() const { return look_; }
    /// Changes the look of the endoscopic view on screen, in exports and for viewers, live.
    void setTransferFunctionPreset(TransferFunctionPreset preset);
    /// The endoscopic view's wall smoothing (View > Endoscopic look), persisted in QSettings.
    WallSmoothingPreset wallSmoothing() const { return smoothing_; }
    /// Filters the rendered wall again with `preset`, on screen, in exports and for viewers.
    void setWallSmoothing(WallSmoothingPreset preset);

signals:
    void studyOpened(const QString& folder);
    void viewsUpdated();

protected:
    void closeEvent(QCloseEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void buildViews();
    void buildWelcome();
    void buildMenus();
    void buildFileMenu(QMenu* file);
    void buildNavigateMenu(QMenu* nav);
    void buildToolBar();
    void showStudy(std::shared_ptr<const Study> study, const QString& folder);
    void buildCorrections();
    /// A corrected study replaces the open one, at the camera nearest the old position.
    void showCorrectedStudy(std::shared_ptr<const Study> study, double seconds);
    /// Refills the Study information dock from the open study.
    void showStudyInfo();
    void refresh(const NavigationState& state);

    void onSliceClicked(SliceKind kind, QPointF pixel);
    void onOverviewClicked(QPoint pos);
    void chooseAndOpen(bool folder);
    void setPreset(WindowLevelPreset preset);
    void buildLookMenu(QMenu* view);
    void restoreTransferFunctionPreset(); ///< from QSettings, ColonWall by default
    void buildSmoothingMenu(QMenu* looks);
    void restoreWallSmoothing(); ///< from QSettings, Standard by default
    void buildReading();
    void buildReadingMenu(QMenu* menu);
    void lookAtRegion(const MissedRegion& region);
    void updateReadingViews();
    void confirmResetReading();
    void showShortcuts();
    void fail(const QString& message);
    const NavigationState& navigationState() const;

    NavigationController* navigation_;
    StudyOpener* opener_;
    SnapshotExporter* exporter_;
    ServePanel* serve_ = nullptr;
    CorrectionsController* corrections_ = nullptr;
    CorrectionsPanel* correctionsPanel_ = nullptr;
    QDockWidget* studyInfoDock_ = nullptr;
    ReadingTools* readingTools_ = nullptr;
    std::unique_ptr<StudyViews> views_;
    SceneViewWidget* endoscopic_ = nullptr;
    SceneViewWidget* overview_ = nullptr;
    SliceImageWidget* slices_[4] = {};
    QSlider* slider_ = nullptr;
    QDoubleSpinBox* speed_ = nullptr;
    QLabel* position_ = nullptr;
    RecentStudiesMenu* recentMenu_ = nullptr;
    PreparationProgress* progress_;
    ReadingController* reading_;
    MissedRegionPanel* missed_ = nullptr;
    QLabel* coverage_ = nullptr; ///< the status bar's coverage
    QString studyFolder_;
    WindowLevelPreset preset_ = WindowLevelPreset::Colon;
    TransferFunctionPreset look_ = TransferFunctionPreset::ColonWall;
    QActionGroup* lookActions_ = nullptr;
    WallSmoothingPreset smoothing_ = WallSmoothingPreset::Standard;
    QActionGroup* smoothingActions_ = nullptr;
    QAction* playAction_ = nullptr;
    QWidget* welcome_ = nullptr; ///< the "no study open" panel over the endoscopic view
    QString openingPath_;        ///< what the progress dialog is preparing
    DicomSeriesChooser::Picker seriesPicker_; ///< empty: the dialog
};

} // namespace wvc
