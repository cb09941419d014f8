#include "wvc/workstation/WorkstationWindow.h"

#include "wvc/workstation/CorrectionsController.h"

#include "wvc/workstation/MissedRegionPanel.h"
#include "wvc/workstation/NavigationController.h"
#include "wvc/workstation/PacsDialog.h"
#include "wvc/workstation/PacsSendDialog.h"
#include "wvc/workstation/PreparationProgress.h"
#include "wvc/workstation/ReadingController.h"
#include "wvc/workstation/ReadingTools.h"
#include "wvc/workstation/RecentStudiesMenu.h"
#include "wvc/workstation/SceneViewWidget.h"
#include "wvc/workstation/ServePanel.h"
#include "wvc/workstation/SliceImageWidget.h"
#include "wvc/workstation/SnapshotExporter.h"
#include "wvc/workstation/StudyOpener.h"
#include "wvc/workstation/StudyViews.h"

#include "wvc/study/StudyFolder.h"

#include <QAction>
#include <QCloseEvent>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSlider>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>

#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <glm/vec2.hpp>

#include <cmath>

namespace wvc {

namespace {
constexpr int kSliceSide = 320;
} // namespace

WorkstationWindow::WorkstationWindow(QWidget* parent)
    : QMainWindow(parent), navigation_(new NavigationController(this)),
      opener_(new StudyOpener(this)), exporter_(new SnapshotExporter(this)),
      progress_(new PreparationProgress(this)), reading_(new ReadingController(this)) {
    setWindowTitle(tr("wvc workstation"));
    buildViews();
    buildToolBar();
    serve_ = new ServePanel(this);
    addDockWidget(Qt::RightDockWidgetArea, serve_);
    serve_->hide();
    buildCorrections();
    readingTools_ = new ReadingTools(this); // before the menus: File > Export report is its action
    buildReading();
    buildMenus();
    statusBar()->addPermanentWidget(position_ = new QLabel(this));
    statusBar()->showMessage(tr("Open a scan or a study folder (File menu)"));
    QSettings settings;
    const QString wl = settings.value("windowLevel", "colon").toString();
    preset_ = wl == "abdomen" ? WindowLevelPreset::Abdomen
              : wl == "bone"  ? WindowLevelPreset::Bone
                              : WindowLevelPreset::Colon;
    restoreTransferFunctionPreset();
    restoreWallSmoothing();
    connect(navigation_, &NavigationController::stateChanged, this, &WorkstationWindow::refresh);
    connect(navigation_, &NavigationController::passedOver, this, [this](int cameras) {
        statusBar()->showMessage(
            tr("Jumped %1 positions outside the lumen (a collapsed segment)").arg(cameras), 4000);
    });
    connect(opener_, &StudyOpener::progress, this,
            [this](const QString& stage, int index, double fraction) {
                progress_->update(openingPath_, stage, index, fraction);
            });
    connect(progress_, &PreparationProgress::cancelled, opener_, &StudyOpener::cancel);
    connect(opener_, &StudyOpener::opened, this, &WorkstationWindow::showStudy);
    connect(opener_, &StudyOpener::failed, this, &WorkstationWindow::fail);
    connect(opener_, &StudyOpener::cancelled, this, [this] {
        progress_->close();
        statusBar()->showMessage(tr("Preparation cancelled"));
    });
    resize(1280, 860);
}

WorkstationWindow::~WorkstationWindow() {
    // Children (the serve panel, the exporter) outlive views_; they must not render it.
    serve_->stopServing();
    exporter_->resetFrameSource();
    reading_->close(); // saved while its study is still open
}

void WorkstationWindow::buildViews() {
    endoscopic_ = new SceneViewWidget(tr("Endoscopic"));
    overview_ = new SceneViewWidget(tr("Overview"));
    const char* titles[4] = {"Axial", "Coronal", "Sagittal", "Cross-section"};
    auto* side = new QWidget;
    auto* grid = new QGridLayout(side);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setSpacing(2);
    for (int i = 0; i < 4; ++i) {
        slices_[i] = new SliceImageWidget(tr(titles[i]));
        grid->addWidget(slices_[i], i / 2, i % 2);
        const auto kind = static_cast<SliceKind>(i);
        connect(slices_[i], &SliceImageWidget::clicked, this,
                [this, kind](QPointF p) { onSliceClicked(kind, p); });
    }
    grid->addWidget(overview_, 2, 0, 1, 2);
    buildWelcome();
    auto* splitter = new QSplitter(Qt::Horizontal);
    splitter->addWidget(endoscopic_);
    splitter->addWidget(side);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);
    setCentralWidget(splitter);
    connect(endoscopic_, &SceneViewWidget::dragged, this, [this](float dx, float dy, bool zoom) {
        const int s = std::max(1, std::min(endoscopic_->width(), endoscopic_->height()));
        zoom ? navigation_->zoom(dy, s, false) : navigation_->rotate(dx, dy, s, false);
    });
    connect(endoscopic_, &SceneViewWidget::wheelZoomed, this,
            [this](int steps) { navigation_->zoom(-steps * 40.0f, 480, false); });
    connect(overview_, &SceneViewWidget::dragged, this, [this](float dx, float dy, bool zoom) {
        const int s = std::max(1, std::min(overview_->width(), overview_->height()));
        zoom ? navigation_->zoom(dy, s, true) : navigation_->rotate(dx, dy, s, true);
    });
    connect(overview_, &SceneViewWidget::wheelZoomed, this,
            [this](int steps) { navigation_->zoom(-steps * 40.0f, 480, true); });
    connect(overview_, &SceneViewWidget::clicked, this, &WorkstationWindow::onOverviewClicked);
}

void WorkstationWindow::buildToolBar() {
    QToolBar* bar = addToolBar(tr("Navigation"));
    bar->setObjectName("navigationToolBar");
    slider_ = new QSlider(Qt::Horizontal);
    slider_->setObjectName("centerlineSlider");
    slider_->setToolTip(tr("Position along the centerline (rectum to cecum)"));
    slider_->setMinimumWidth(320);
    speed_ = new QDoubleSpinBox;
    speed_->setObjectName("speed");
    speed_->setRange(0.5, 60.0);
    speed_->setValue(5.0);
    speed_->setSuffix(tr(" fps"));
    speed_->setToolTip(tr("Fly-through speed"));
    connect(slider_, &QSlider::valueChanged, navigation_, &NavigationController::jumpTo);
    connect(speed_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), navigation_,
            &NavigationController::setSpeed);
    QStyle* style = this->style();
    playAction_ = bar->addAction(style->standardIcon(QStyle::SP_MediaPlay), tr("Play"), navigation_,
                                 &NavigationController::togglePlaying);
    playAction_->setObjectName("playButton");
    playAction_->setToolTip(tr("Fly along the centerline (Space)"));
    bar->addAction(style->standardIcon(QStyle::SP_MediaSeekBackward), tr("Step back"), navigation_,
                   [this] { navigation_->step(-1); })
        ->setToolTip(tr("One position back (Left)"));
    bar->addAction(style->standardIcon(QStyle::SP_MediaSeekForward), tr("Step ahead"), navigation_,
                   [this] { navigation_->step(1); })
        ->setToolTip(tr("One position ahead (Right)"));
    bar->addAction(tr("Flip"), navigation_, &NavigationController::flip)
        ->setToolTip(tr("Look the other way: turn the view 180 degrees (F)"));
    connect(navigation_, &NavigationController::playingChanged, this, [this, style](bool on) {
        playAction_->setIcon(
            style->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
        playAction_->setText(on ? tr("Pause") : tr("Play"));
    });
    bar->addSeparator();
    bar->addWidget(new QLabel(tr(" Speed ")));
    bar->addWidget(speed_);
    bar->addSeparator();
    bar->addWidget(slider_);
}

void WorkstationWindow::buildMenus() {
    buildFileMenu(menuBar()->addMenu(tr("&File")));
    buildNavigateMenu(menuBar()->addMenu(tr("&Navigate")));

    buildReadingMenu(menuBar()->addMenu(tr("&Reading")));

    QMenu* view = menuBar()->addMenu(tr("&View"));
    const char* const wl[3][2] = {{"Window/level: &lung, 2D colon reading (W1500 L-600)", "1"},
                                  {"Window/level: &abdomen (W400 L40)", "2"},
                                  {"Window/level: &bone (W2000 L500)", "3"}};
    const WindowLevelPreset presets[3] = {WindowLevelPreset::Colon, WindowLevelPreset::Abdomen,
                                          WindowLevelPreset::Bone};
    for (int i = 0; i < 3; ++i)
        view->addAction(
            tr(wl[i][0]), this, [this, p = presets[i]] { setPreset(p); }, QKeySequence(wl[i][1]));
    buildLookMenu(view);
    view->addSeparator();
    view->addAction(serve_->toggleViewAction());
    serve_->toggleViewAction()->setShortcut(QKeySequence(tr("Ctrl+Shift+S")));

    readingTools_->buildMenu(menuBar()->addMenu(tr("F&indings")));

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Keyboard shortcuts"), this, &WorkstationWindow::showShortcuts,
                    QKeySequence::HelpContents);
}

void WorkstationWindow::buildFileMenu(QMenu* file) {
    file->addAction(
        tr("Open &scan file..."), this, [this] { chooseAndOpen(false); }, QKeySequence::Open);
    file->addAction(
        tr("Open &folder (DICOM or study)..."), this, [this] { chooseAndOpen(true); },
        QKeySequence(tr("Ctrl+Shift+O")));
    file->addAction(
        tr("Open from &PACS..."), this,
        [this] { PacsDialog::openFor(this, [this](const QString& f) { openPath(f); }); },
        QKeySequence(tr("Ctrl+Shift+P")));
    recentMenu_ = new RecentStudiesMenu(tr("&Recent studies"), file);
    file->addMenu(recentMenu_);
    connect(recentMenu_, &RecentStudiesMenu::chosen, this, &WorkstationWindow::openPath);
    file->addSeparator();
    file->addAction(
        tr("Export &view snapshot..."), exporter_, [this] { exporter_->exportViewSnapshot(); },
        QKeySequence(tr("Ctrl+E")));
    file->addAction(
        tr("Export &composed frame..."), exporter_, [this] { exporter_->exportComposedFrame(); },
        QKeySequence(tr("Ctrl+Shift+E")));
    file->addAction(
        tr("Export fly-through &sequence..."), exporter_, [this] { exporter_->exportSequence(); },
        QKeySequence(tr("Ctrl+Alt+E")));
    file->addAction(tr("Send DICOM files to P&ACS..."), this,
                    [this] { PacsSendDialog::chooseAndSend(this); });
    file->addAction(readingTools_->reportAction());
    file->addAction(
        tr("Study &information..."), this,
        [this] {
            studyInfoDock_->show();
            studyInfoDock_->raise();
        },
        QKeySequence(tr("Ctrl+I")));
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);
}

void WorkstationWindow::buildNavigateMenu(QMenu* nav) {
    auto* play = nav->addAction(tr("&Play / pause"), navigation_,
                                &NavigationController::togglePlaying, QKeySequence(Qt::Key_Space));
    nav->addAction(tr("&Direction forward / backward"), navigation_,
                   &NavigationController::toggleDirection, QKeySequence(Qt::Key_D));
    nav->addAction(tr("&Flip view 180 degrees"), navigation_, &NavigationController::flip,
                   QKeySequence(Qt::Key_F));
    nav->addAction(
        tr("Step &ahead"), navigation_, [this] { navigation_->step(1); },
        QKeySequence(Qt::Key_Right));
    nav->addAction(
        tr("Step &back"), navigation_, [this] { navigation_->step(-1); },
        QKeySequence(Qt::Key_Left));
    nav->addAction(
        tr("Step 10 ahead"), navigation_, [this] { navigation_->step(10); },
        QKeySequence(Qt::Key_PageDown));
    nav->addAction(
        tr("Step 10 back"), navigation_, [this] { navigation_->step(-10); },
        QKeySequence(Qt::Key_PageUp));
    nav->addAction(
        tr("Faster"), this, [this] { speed_->setValue(speed_->value() * 1.5); },
        QKeySequence(Qt::Key_Plus));
    nav->addAction(
        tr("Slower"), this, [this] { speed_->setValue(speed_->value() / 1.5); },
        QKeySequence(Qt::Key_Minus));
    nav->addAction(tr("&Reset look-around and zoom"), navigation_, &NavigationController::resetView,
                   QKeySequence(Qt::Key_R));
    connect(navigation_, &NavigationController::playingChanged, play,
            [play](bool on) { play->setText(on ? tr("&Pause") : tr("&Play")); });
}

void WorkstationWindow::openPath(const QString& path) {
    if (opener_->isBusy()) {
        statusBar()->showMessage(tr("Still preparing the previous study"));
        return;
    }
    navigation_->setPlaying(false);
    QString series;
    if (QFileInfo(path).isDir() && !StudyFolder::exists(QDir::cleanPath(path).toStdString())) {
        const std::optional<QString> chosen = DicomSeriesChooser::choose(
            path, seriesPicker_ ? seriesPicker_ : DicomSeriesChooser::dialogPicker(this));
        if (!chosen) {
            statusBar()->showMessage(tr("Opening %1 cancelled").arg(path));
            return;
        }
        series = *chosen;
    }
    openingPath_ = path;
    statusBar()->showMessage(tr("Opening %1 ...").arg(path));
    opener_->open(path, series);
}

void WorkstationWindow::chooseAndOpen(bool folder) {
    QSettings settings;
    const QString start = settings.value("lastOpenDir").toString();
    const QString path =
        folder ? QFileDialog::getExistingDirectory(this, tr("Open a DICOM or study folder"), start)
               : QFileDialog::getOpenFileName(
                     this, tr("Open a CT scan"), start,
                     tr("CT volumes (*.nii *.nii.gz *.mha *.mhd *.nrrd *.nhdr *.vti);;All (*)"));
    if (path.isEmpty())
        return;
    settings.setValue("lastOpenDir", QFileInfo(path).absolutePath());
    openPath(path);
}

void WorkstationWindow::showStudy(std::shared_ptr<const Study> study, const QString& folder) {
    progress_->setText(tr("Opening %1...").arg(QFileInfo(folder).fileName()));
    // The composed-frame renderer, the server and the reading borrow the old study: let go
    // of them first (the reading is saved).
    serve_->stopServing();
    exporter_->resetFrameSource();
    exporter_->setReading(nullptr);
    missed_->setReading(nullptr);
    reading_->close();
    endoscopic_->setRenderer(nullptr);
    overview_->setRenderer(nullptr);
    welcome_->hide();
    views_ = std::make_unique<StudyViews>(std::move(study));
    views_->slices().setPreset(preset_);
    applyTransferFunctionPreset(*views_->endoscopic().volume()->GetProperty(), look_);
    views_->endoscopic().setWallSmoothing(smoothing_);
    studyFolder_ = folder;
    reading_->open(views_->study(), folder);
    exporter_->setReading(reading_->reading());
    missed_->setReading(reading_->reading());
    endoscopic_->setRenderer(views_->endoscopic().renderer());
    overview_->setRenderer(views_->overview().renderer());
    const int count = views_->study().info.cameraCount;
    slider_->blockSignals(true);
    slider_->setRange(0, std::max(0, count - 1));
    slider_->blockSignals(false);
    recentMenu_->remember(folder);
    setWindowTitle(tr("wvc workstation - %1").arg(QFileInfo(folder).fileName()));
    statusBar()->showMessage(tr("Study %1: %2 camera positions, %3 mm of centerline; %4")
                                 .arg(folder)
                                 .arg(count)
                                 .arg(views_->study().info.centerlineLengthMm, 0, 'f', 0)
                                 .arg(QString::fromStdString(reading_->reading()->note())));
    navigation_->reset(centerlineStops(views_->study()));
    views_->overview().setCorrectionOverlaysVisible(true);
    if (corrections_->study() != views_->sharedStudy())
        corrections_->setStudy(views_->sharedStudy(), folder);
    showStudyInfo();
    progress_->close();
    emit studyOpened(folder);
}

void WorkstationWindow::refresh(const NavigationState& state) {
    if (!views_)
        return;
    views_->apply(state);
    reading_->paintOverview(views_->overview());
    for (int i = 0; i < 4; ++i) {
        QPointF marker;
        const QImage img =
            views_->renderSlice(static_cast<SliceKind>(i), state, kSliceSide, marker);
        slices_[i]->showSlice(img, marker);
    }
    endoscopic_->renderNow();
    reading_->markEndoscopic(endoscopic_, views_->endoscopic().renderer(), state);
    overview_->renderNow();
    coverage_->setText(reading_->coverageText());
    slider_->blockSignals(true);
    slider_->setValue(state.cameraIndex);
    slider_->blockSignals(false);
    const auto& p = views_->study().path[state.cameraIndex];
    position_->setText(tr("camera %1 / %2   %3   radius %4 mm")
                           .arg(state.cameraIndex)
                           .arg(views_->study().path.size())
                           .arg(state.direction > 0 ? tr("forward") : tr("backward"))
                           .arg(p.radiusMm, 0, 'f', 1));
    emit viewsUpdated();
}

void WorkstationWindow::onSliceClicked(SliceKind kind, QPointF pixel) {
    if (!views_)
        return;
    const glm::dvec3 world = views_->lastPlane(kind).toWorld(glm::dvec2(pixel.x(), pixel.y()));
    if (corrections_->clickAt(world))
        return;
    readingTools_->clickSlice(kind, pixel); // the nearest position, turned to face the point
}

void WorkstationWindow::onOverviewClicked(QPoint pos) {
    if (!views_)
        return;
    glm::dvec3 picked;
    if (corrections_->mode() != CorrectionsController::Mode::Navigate &&
        views_->overview().pick(pos.x(), pos.y(), overview_->width(), overview_->height(),
                                picked)) {
        corrections_->clickAt(picked);
        return;
    }
    const auto points =
        views_->overview().projectCenterline(overview_->width(), overview_->height());
    int best = -1;
    double bestD = 1e300;
    for (size_t i = 0; i < points.size(); ++i) {
        const double d = std::hypot(points[i].x - pos.x(), points[i].y - pos.y());
        if (d < bestD) {
            bestD = d;
            best = static_cast<int>(i);
        }
    }
    if (best >= 0 && bestD < 40.0)
        navigation_->jumpTo(best);
}

void WorkstationWindow::setPreset(WindowLevelPreset preset) {
    preset_ = preset;
    const char* names[3] = {"abdomen", "colon", "bone"};
    QSettings().setValue("windowLevel", names[static_cast<int>(preset)]);
    if (views_) {
        views_->slices().setPreset(preset);
        refresh(navigation_->state());
    }
}

void WorkstationWindow::showShortcuts() {
    QString text = "<table>";
    for (QAction* menu : menuBar()->actions())
        for (QAction* a : menu->menu() ? menu->menu()->actions() : QList<QAction*>{})
            if (!a->shortcut().isEmpty())
                text += QString("<tr><td><b>%1</b></td><td>%2</td></tr>")
                            .arg(a->shortcut().toString(QKeySequence::NativeText).toHtmlEscaped(),
                                 a->text().remove('&').toHtmlEscaped());
    text += "<tr><td><b>drag</b></td><td>look around (endoscopic) / orbit (overview)</td></tr>"
            "<tr><td><b>right drag, wheel</b></td><td>zoom</td></tr>"
            "<tr><td><b>click</b></td><td>the endoscopic view: centre the slices on the wall "
            "point (or a ruler point); a slice: look at the point from the nearest centerline "
            "position; the overview: jump to the nearest position</td></tr>"
            "<tr><td><b>drag, wheel on a slice</b></td><td>window/level, scroll</td></tr>"
            "<tr><td><b>right click</b></td><td>Mark finding here, ruler</td></tr></table>";
    QMessageBox::information(this, tr("Keyboard shortcuts"), text);
}

QString WorkstationWindow::studyInfoText() const {
    if (!views_)
        return tr("No study open.");
    const StudyInfo& info = views_->study().info;
    QString text = tr("%1\n%2 x %3 x %4 voxels of %5 x %6 x %7 mm\n%8 camera positions, %9 mm "
                      "of centerline, %10 segment(s)")
                       .arg(studyFolder_)
                       .arg(info.dims[0])
                       .arg(info.dims[1])
                       .arg(info.dims[2])
                       .arg(info.spacingMm[0], 0, 'g', 3)
                       .arg(info.spacingMm[1], 0, 'g', 3)
                       .arg(info.spacingMm[2], 0, 'g', 3)
                       .arg(info.cameraCount)
                       .arg(info.centerlineLengthMm, 0, 'f', 0)
                       .arg(info.segments);
    const int skipped = centerlineStops(views_->study()).skippedCount();
    if (skipped > 0)
        text += tr("\n%1 positions outside the lumen are jumped over when playing").arg(skipped);
    if (!info.source.empty())
        text += tr("\nPrepared from %1").arg(QString::fromStdString(info.source));
    for (const std::string& note : info.notes)
        text += "\n- " + QString::fromStdString(note);
    return text;
}

const NavigationState& WorkstationWindow::navigationState() const {
    return navigation_->state();
}

void WorkstationWindow::fail(const QString& message) {
    progress_->close();
    statusBar()->showMessage(message);
    auto* box = new QMessageBox(QMessageBox::Warning, tr("wvc"), message, QMessageBox::Ok, this);
    box->setObjectName("errorMessage");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

void WorkstationWindow::closeEvent(QCloseEvent* event) {
    navigation_->setPlaying(false);
    if (serve_)
        serve_->stopServing();
    const QString error = reading_->save();
    if (!error.isEmpty())
        statusBar()->showMessage(error);
    event->accept();
}

} // namespace wvc
