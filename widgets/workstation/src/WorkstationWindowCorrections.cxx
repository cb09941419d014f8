// WorkstationWindow, third part: Study information and the radiologist's corrections.
#include "wvc/workstation/WorkstationWindow.h"

#include "wvc/workstation/CorrectionsController.h"
#include "wvc/workstation/CorrectionsPanel.h"
#include "wvc/workstation/NavigationController.h"
#include "wvc/workstation/StudyViews.h"

#include <QDockWidget>
#include <QStatusBar>

#include <cmath>

namespace wvc {

void WorkstationWindow::buildCorrections() {
    corrections_ = new CorrectionsController(this);
    correctionsPanel_ = new CorrectionsPanel(corrections_);
    studyInfoDock_ = new QDockWidget(tr("Study information and corrections"), this);
    studyInfoDock_->setObjectName("studyInfoDock");
    studyInfoDock_->setWidget(correctionsPanel_);
    addDockWidget(Qt::RightDockWidgetArea, studyInfoDock_);
    studyInfoDock_->hide();
    connect(correctionsPanel_, &CorrectionsPanel::goTo, this, [this](const glm::dvec3& mm) {
        if (views_)
            navigation_->jumpTo(views_->nearestCamera(mm));
    });
    connect(corrections_, &CorrectionsController::corrected, this,
            &WorkstationWindow::showCorrectedStudy);
    connect(corrections_, &CorrectionsController::failed, this, [this](const QString& message) {
        correctionsPanel_->showStatus(tr("Not applied: %1").arg(message));
        statusBar()->showMessage(tr("Correction not applied: %1").arg(message));
    });
    connect(corrections_, &CorrectionsController::historyChanged, this, [this] {
        if (corrections_->busy())
            correctionsPanel_->showStatus(tr("Recomputing the centerline..."));
    });
}

void WorkstationWindow::showCorrectedStudy(std::shared_ptr<const Study> study, double seconds) {
    glm::dvec3 was(0.0);
    const bool had = views_ && !views_->study().path.empty();
    if (had) {
        const int index =
            std::clamp(navigation_->state().cameraIndex, 0, int(views_->study().path.size()) - 1);
        const auto& p = views_->study().path[size_t(index)].xyzMm;
        was = {p[0], p[1], p[2]};
    }
    showStudy(std::move(study), studyFolder_);
    if (had)
        navigation_->jumpTo(views_->nearestCamera(was));
    const StudyInfo& info = views_->study().info;
    const QString text = tr("Recomputed in %1 s: %2 mm of centerline, %3 of the lumen in reach")
                             .arg(seconds, 0, 'f', 2)
                             .arg(info.centerlineLengthMm, 0, 'f', 0)
                             .arg(QString::number(100.0 * info.pathLumenCoverage, 'f', 1) + "%");
    correctionsPanel_->showStatus(text);
    statusBar()->showMessage(text);
}

void WorkstationWindow::showStudyInfo() {
    correctionsPanel_->showStudy(studyInfoText());
}

} // namespace wvc
