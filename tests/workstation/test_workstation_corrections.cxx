/// The radiologist's correction round trip in the real window under Xvfb: a phantom with a
/// stomach (dropped by preparation) is opened; the Study information dock lists it; clicking
/// it in a slice in "include" mode takes it into the lumen; a waypoint clicked in a slice
/// is passed by the path; Undo steps back; corrections.json and the study folder follow.

#include "wvc/corrections/Corrections.h"
#include "wvc/study/StudyFolder.h"
#include "wvc/study/StudyRegions.h"
#include "wvc/workstation/CorrectionsController.h"
#include "wvc/workstation/CorrectionsPanel.h"
#include "wvc/workstation/NavigationController.h"
#include "wvc/workstation/SliceImageWidget.h"
#include "wvc/workstation/StudyViews.h"
#include "wvc/workstation/WorkstationWindow.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QEventLoop>
#include <QFileInfo>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QTreeWidget>
#include <QVTKOpenGLNativeWidget.h>

#include <cmath>

using namespace wvc;

namespace {

const StudyRegion* stomachOf(const Study& study) {
    for (const StudyRegion& r : study.info.regions)
        if (r.kind == "stomach")
            return &r;
    return nullptr;
}

double nearestCameraMm(const Study& study, const std::array<double, 3>& p) {
    double best = 1e300;
    for (const auto& c : study.path)
        best = std::min(best, std::hypot(c.xyzMm[0] - p[0], c.xyzMm[1] - p[1], c.xyzMm[2] - p[2]));
    return best;
}

/// A pixel of a slice on screen that shows region `id`, as a reader would pick it: the
/// slice (axial, coronal, sagittal) and the pixel nearest the region's centre; false when
/// no slice shows it.
bool pixelShowing(WorkstationWindow& w, int id, const glm::dvec3& centre, SliceKind& kind,
                  QPointF& pixel) {
    double bestD = 1e300;
    for (SliceKind k : {SliceKind::Axial, SliceKind::Coronal, SliceKind::Sagittal}) {
        const int side = w.sliceWidget(k)->image().width();
        for (int y = 0; y < side; y += 2)
            for (int x = 0; x < side; x += 2) {
                const glm::dvec3 p = w.views()->lastPlane(k).toWorld(glm::dvec2(x, y));
                if (w.corrections()->regionNear(p) != id)
                    continue;
                const double d = std::hypot(p.x - centre.x, p.y - centre.y, p.z - centre.z);
                if (d < bestD)
                    bestD = d, kind = k, pixel = QPointF(x, y);
            }
    }
    return bestD < 1e300;
}

} // namespace

/// @brief One window, the steps in order.
class WorkstationCorrectionsTest : public QObject {
    Q_OBJECT
    WorkstationWindow* window_ = nullptr;
    QTemporaryDir scratch_;
    QString study_;

    CorrectionsController* controller() const { return window_->corrections(); }

    /// Waits for the re-run after an edit; true when it produced a study.
    bool waitForRerun() {
        bool done = false;
        QEventLoop loop;
        const auto c = connect(controller(), &CorrectionsController::corrected, &loop,
                               [&](std::shared_ptr<const Study>, double) {
                                   done = true;
                                   loop.quit();
                               });
        QTimer::singleShot(120000, &loop, &QEventLoop::quit);
        loop.exec();
        disconnect(c);
        return done;
    }

private slots:
    void initTestCase() {
        QSettings().setValue("serve/port", 0);
        const QString bin = qEnvironmentVariable("WVC_BIN_DIR");
        const QString ct = scratch_.filePath("stomach.nii.gz");
        study_ = scratch_.filePath("stomach-study");
        QProcess run;
        run.start(bin + "/wvc-phantom", {"-o", ct, "--size", "medium", "--seed", "3", "--stomach"});
        QVERIFY(run.waitForFinished(120000));
        QCOMPARE(run.exitCode(), 0);
        run.start(bin + "/wvc-prepare", {ct, "-o", study_});
        QVERIFY(run.waitForFinished(240000));
        QVERIFY2(run.exitCode() == 0, run.readAllStandardError().constData());
        window_ = new WorkstationWindow;
        window_->resize(1280, 860);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_));
        QSignalSpy opened(window_, &WorkstationWindow::studyOpened);
        window_->openPath(study_);
        QVERIFY(opened.count() > 0 || opened.wait(60000));
    }

    void studyInformationListsTheDroppedStomach() {
        QAction* info = nullptr;
        for (QAction* a : window_->findChildren<QAction*>())
            if (a->text().contains("Study &information"))
                info = a;
        QVERIFY(info);
        info->trigger();
        QVERIFY(window_->studyInfoDock()->isVisible());
        QTreeWidget* list = window_->correctionsPanel()->list();
        QTreeWidgetItem* stomachItem = nullptr;
        for (int n = 0; n < list->topLevelItem(0)->childCount(); ++n)
            if (list->topLevelItem(0)->child(n)->text(0).contains("stomach: dropped"))
                stomachItem = list->topLevelItem(0)->child(n);
        QVERIFY2(stomachItem, "the stomach is listed as dropped");
        // Clicking it goes there: the camera nearest the stomach.
        const Study& study = window_->views()->study();
        const StudyRegion* stomach = stomachOf(study);
        QVERIFY(stomach);
        window_->navigation()->jumpTo(0);
        list->itemClicked(stomachItem, 0);
        const glm::dvec3 centre(stomach->centreMm[0], stomach->centreMm[1], stomach->centreMm[2]);
        QCOMPARE(window_->navigation()->state().cameraIndex,
                 window_->views()->nearestCamera(centre));
    }

    void includeTheStomachByClickingItInASlice() {
        const Study& before = window_->views()->study();
        const StudyRegion stomach = *stomachOf(before);
        const long long lumenBefore = before.info.lumenVoxels;
        auto* mode = window_->correctionsPanel()->findChild<QComboBox*>("correctionMode");
        mode->setCurrentIndex(int(CorrectionsController::Mode::Include));
        QCOMPARE(controller()->mode(), CorrectionsController::Mode::Include);
        // Go to the stomach from the list (the camera nearest it), then click it where a
        // slice shows it.
        const glm::dvec3 centre(stomach.centreMm[0], stomach.centreMm[1], stomach.centreMm[2]);
        window_->navigation()->jumpTo(window_->views()->nearestCamera(centre));
        QApplication::processEvents();
        SliceKind kind = SliceKind::Axial;
        QPointF pixel;
        QVERIFY2(pixelShowing(*window_, stomach.id, centre, kind, pixel),
                 "a slice through the camera nearest the stomach shows it");
        emit window_->sliceWidget(kind)->clicked(pixel);
        QVERIFY(waitForRerun());
        const Study& after = window_->views()->study();
        QVERIFY(StudyRegions::find(after.info, stomach.id)->kept);
        QVERIFY(after.info.lumenVoxels > lumenBefore);
        const Corrections saved =
            CorrectionsFile::read(CorrectionsFile::pathIn(study_.toStdString()));
        QCOMPARE(saved.include, std::vector<int>{stomach.id});
        QVERIFY(QFileInfo::exists(study_ + "/lumen_prepared.vti"));
        const Study onDisk = StudyFolder::read(study_.toStdString());
        QCOMPARE(onDisk.info.lumenVoxels, after.info.lumenVoxels);
        QVERIFY(window_->correctionsPanel()
                    ->findChild<QPushButton*>("undoCorrection")
                    ->text()
                    .contains("include region"));
    }

    void aWaypointClickedInASliceIsPassed() {
        const Study& before = window_->views()->study();
        const StudyRegion stomach = *stomachOf(before);
        const glm::dvec3 centre(stomach.centreMm[0], stomach.centreMm[1], stomach.centreMm[2]);
        window_->correctionsPanel()
            ->findChild<QComboBox*>("correctionMode")
            ->setCurrentIndex(int(CorrectionsController::Mode::Waypoint));
        window_->navigation()->jumpTo(window_->views()->nearestCamera(centre));
        QApplication::processEvents();
        SliceKind kind = SliceKind::Axial;
        QPointF pixel;
        QVERIFY(pixelShowing(*window_, stomach.id, centre, kind, pixel));
        emit window_->sliceWidget(kind)->clicked(pixel);
        QVERIFY(waitForRerun());
        QCOMPARE(controller()->history().current().waypointsMm.size(), size_t(1));
        const std::array<double, 3> waypoint = controller()->history().current().waypointsMm[0];
        QVERIFY2(nearestCameraMm(window_->views()->study(), waypoint) < 10.0,
                 "the path passes the waypoint clicked in the stomach");
        const auto& notes = window_->views()->study().info.notes;
        QVERIFY(std::any_of(notes.begin(), notes.end(), [](const std::string& n) {
            return n.find("passes through 1 waypoint") != std::string::npos;
        }));
    }

    void undoStepsBackToThePreparedStudy() {
        // While corrections are in force the folder keeps the prepared lumen.
        QVERIFY(StudyFolder::read(study_.toStdString()).preparedLumen);
        auto* undo = window_->correctionsPanel()->findChild<QPushButton*>("undoCorrection");
        QVERIFY(undo->isEnabled());
        undo->click();
        QVERIFY(waitForRerun());
        QVERIFY(controller()->history().current().waypointsMm.empty());
        undo->click();
        QVERIFY(waitForRerun());
        QVERIFY(controller()->history().current().empty());
        QVERIFY(!undo->isEnabled());
        const Study& study = window_->views()->study();
        QVERIFY(!StudyRegions::find(study.info, stomachOf(study)->id)->kept);
        QVERIFY(!QFileInfo::exists(study_ + "/lumen_prepared.vti"));
        QVERIFY(CorrectionsFile::read(CorrectionsFile::pathIn(study_.toStdString())).empty());
    }

    void cleanupTestCase() { delete window_; }
};

int main(int argc, char** argv) {
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication app(argc, argv);
    QApplication::setOrganizationName("wvc-test");
    QApplication::setApplicationName("test_workstation_corrections");
    WorkstationCorrectionsTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_workstation_corrections.moc"
