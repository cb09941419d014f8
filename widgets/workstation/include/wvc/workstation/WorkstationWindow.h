#pragma once
/// @file WorkstationWindow.h
/// @brief The radiologist's main window: endoscopic view large, the four slices and the
/// overview beside it, all linked to one navigation state; open, export, serve.

#include "wvc/rendering/SliceViews.h"
#include "wvc/rendering/TransferFunctionPreset.h"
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

namespace wvc {

class MissedRegionPanel;
class NavigationController;
class PreparationProgress;
class ReadingController;
class RecentStudiesMenu;
class SceneViewWidget;
class SliceImageWidget;
class StudyOpener;
class StudyViews;
class SnapshotExporter;
class ServePanel;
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
    void refresh(const NavigationState& state);

    void onSliceClicked(SliceKind kind, QPointF pixel);
    void onOverviewClicked(QPoint pos);
    void chooseAndOpen(bool folder);
    void setPreset(WindowLevelPreset preset);
    void buildLookMenu(QMenu* view);
    void restoreTransferFunctionPreset(); ///< from QSettings, ColonWall by default
    void buildReading();
    void buildReadingMenu(QMenu* menu);
    void lookAtRegion(const MissedRegion& region);
    void updateReadingViews();
    void confirmResetReading();
    void showShortcuts();
    void fail(const QString& message);

    NavigationController* navigation_;
    StudyOpener* opener_;
    SnapshotExporter* exporter_;
    ServePanel* serve_ = nullptr;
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
    QAction* playAction_ = nullptr;
    QWidget* welcome_ = nullptr; ///< the "no study open" panel over the endoscopic view
    QString openingPath_;        ///< what the progress dialog is preparing
    DicomSeriesChooser::Picker seriesPicker_; ///< empty: the dialog
};

} // namespace wvc
