// WorkstationWindow, third part: the reading (coverage in the status bar, the missed-region
// panel, Reading > Next missed region and Reset reading).
#include "wvc/workstation/WorkstationWindow.h"

#include "wvc/workstation/MissedRegionPanel.h"
#include "wvc/workstation/NavigationController.h"
#include "wvc/workstation/ReadingController.h"
#include "wvc/workstation/SceneViewWidget.h"
#include "wvc/workstation/StudyViews.h"

#include <QAction>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QStatusBar>
#include <QToolBar>

namespace wvc {

void WorkstationWindow::buildReading() {
    missed_ = new MissedRegionPanel(this);
    addDockWidget(Qt::RightDockWidgetArea, missed_);
    missed_->hide();
    if (auto* bar = findChild<QToolBar*>("navigationToolBar")) {
        bar->addSeparator();
        bar->addAction(missed_->nextAction());
    }
    coverage_ = new QLabel(this);
    coverage_->setObjectName("coverageLabel");
    coverage_->setToolTip(tr("Share of the colon wall the frames shown so far have seen, within "
                             "60 mm and 80 degrees of face-on (docs/READING.md)"));
    statusBar()->addPermanentWidget(coverage_);
    connect(reading_, &ReadingController::readingChanged, this,
            &WorkstationWindow::updateReadingViews);
    connect(reading_, &ReadingController::saveFailed, this,
            [this](const QString& message) { statusBar()->showMessage(message, 8000); });
    connect(missed_, &MissedRegionPanel::nextRequested, this, [this] { showNextMissedRegion(); });
    connect(missed_, &MissedRegionPanel::regionChosen, this, &WorkstationWindow::lookAtRegion);
    connect(missed_, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible)
            missed_->refresh();
    });
}

void WorkstationWindow::buildReadingMenu(QMenu* menu) {
    menu->addAction(missed_->nextAction());
    QAction* panel = missed_->toggleViewAction();
    panel->setText(tr("&Missed regions panel"));
    panel->setShortcut(QKeySequence(tr("Ctrl+Shift+M")));
    menu->addAction(panel);
    menu->addSeparator();
    menu->addAction(tr("&Reset reading..."), this, &WorkstationWindow::confirmResetReading);
}

QString WorkstationWindow::coverageText() const {
    return reading_->coverageText();
}

void WorkstationWindow::updateReadingViews() {
    coverage_->setText(reading_->coverageText());
    if (missed_->isVisible())
        missed_->refresh(navigation_->isPlaying());
    if (views_ && reading_->paintOverview(views_->overview()))
        overview_->renderNow();
}

bool WorkstationWindow::showNextMissedRegion() {
    if (!views_)
        return false;
    const std::optional<MissedRegion> region = reading_->nextMissedRegion();
    if (!region) {
        statusBar()->showMessage(tr("No missed region of 5 mm or more left to show"), 6000);
        return false;
    }
    lookAtRegion(*region);
    return true;
}

void WorkstationWindow::lookAtRegion(const MissedRegion& region) {
    if (!views_)
        return;
    navigation_->setPlaying(false);
    navigation_->setState(reading_->lookAt(region, navigation_->state(), views_->endoscopic()));
    statusBar()->showMessage(tr("Missed region of %1 mm², %2 x %3 mm, seen from camera %4")
                                 .arg(region.areaMm2, 0, 'f', 0)
                                 .arg(region.minDiameterMm, 0, 'f', 1)
                                 .arg(region.maxDiameterMm, 0, 'f', 1)
                                 .arg(navigation_->state().cameraIndex),
                             8000);
    updateReadingViews();
}

void WorkstationWindow::confirmResetReading() {
    if (!reading_->reading())
        return;
    const auto answer = QMessageBox::question(
        this, tr("Reset reading"),
        tr("Forget what has been seen of this study's colon wall (%1) and start the reading "
           "again?")
            .arg(reading_->coverageText()));
    if (answer == QMessageBox::Yes)
        reading_->reset();
}

} // namespace wvc
