/// The workstation as a user drives it: open the study, play, click, export, serve a
/// headless handheld client, read (coverage, missed regions, next missed region, the reading
/// kept across reopening), and a screenshot against a baseline. It works on its own copy of
/// the small study, so the reading it keeps there starts empty every run.

#include "wvc/codecs/ImageQuality.h"
#include "wvc/rendering/ColonTransferFunction.h"
#include "wvc/rendering/EndoscopicScene.h"
#include "wvc/rendering/TransferFunctionPreset.h"
#include "wvc/study/StudyFolder.h"
#include "wvc/widgets/QtImageConversion.h"
#include "wvc/workstation/MissedRegionPanel.h"
#include "wvc/workstation/NavigationController.h"
#include "wvc/workstation/ReadingController.h"
#include "wvc/workstation/SceneViewWidget.h"
#include "wvc/workstation/ServePanel.h"
#include "wvc/workstation/SliceImageWidget.h"
#include "wvc/workstation/SnapshotExporter.h"
#include "wvc/workstation/StudyViews.h"
#include "wvc/workstation/WorkstationWindow.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

using namespace wvc;

namespace {
QString gStudyDir;

double distanceMm(const double* a, const std::array<double, 3>& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
}
} // namespace

/// @brief Looks at the preparation progress dialog when it shows.
class ProgressWatcher : public QObject {
public:
    bool shown = false;
    bool enterSafe = true; ///< no button of the dialog is the default for Enter
    QString label;

protected:
    bool eventFilter(QObject* object, QEvent* event) override {
        auto* dialog = qobject_cast<QProgressDialog*>(object);
        if (dialog && event->type() == QEvent::Show &&
            dialog->objectName() == "preparationProgress") {
            shown = true;
            label = dialog->labelText();
            for (QPushButton* b : dialog->findChildren<QPushButton*>())
                enterSafe = enterSafe && !b->isDefault() && !b->autoDefault();
        }
        return false;
    }
};

/// @brief One window for the whole sequence of user steps, in order.
class WorkstationTest : public QObject {
    Q_OBJECT
    WorkstationWindow* window_ = nullptr;
    QTemporaryDir scratch_;

private slots:
    void initTestCase() {
        QVERIFY2(StudyFolder::exists(gStudyDir.toStdString()),
                 qPrintable("no study at " + gStudyDir));
        // A copy: the reading the workstation keeps in the study folder is this run's alone.
        const QString copy = scratch_.filePath("small-study");
        QVERIFY(QDir().mkpath(copy));
        for (const QString& name : QDir(gStudyDir).entryList(QDir::Files))
            if (!name.startsWith("reading."))
                QVERIFY(QFile::copy(gStudyDir + "/" + name, copy + "/" + name));
        gStudyDir = copy;
        QSettings().setValue("serve/port", 0);         // any free port: tests may run in parallel
        QSettings().setValue("serve/codec", "viewer"); // what an earlier run left is not used
        QSettings().setValue("serve/frameSize", "viewer");
        QSettings().setValue("transferFunction", "colon-wall");
        window_ = new WorkstationWindow;
        window_->resize(1280, 860);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_));
    }

    void preparesADicomFolderWithProgressPerStage() {
        // A new user's first step: a DICOM series (the phantom written by wvc-phantom).
        const QString dicom = scratch_.filePath("scan-dicom");
        QProcess phantom;
        phantom.start(qEnvironmentVariable("WVC_BIN_DIR") + "/wvc-phantom",
                      {"--dicom", dicom, "--size", "small", "--seed", "4"});
        QVERIFY(phantom.waitForFinished(60000));
        QCOMPARE(phantom.exitCode(), 0);
        QVERIFY(window_->findChild<QWidget*>("welcome")->isVisible());
        ProgressWatcher watcher;
        qApp->installEventFilter(&watcher);
        QSignalSpy opened(window_, &WorkstationWindow::studyOpened);
        window_->openPath(dicom);
        QVERIFY(opened.wait(60000));
        qApp->removeEventFilter(&watcher);
        QCOMPARE(opened.at(0).at(0).toString(), dicom + ".wvc-study");
        QVERIFY(QFileInfo(dicom + ".wvc-study").isDir());
        QVERIFY2(watcher.shown, "the progress dialog showed");
        QVERIFY2(watcher.label.contains("Stage ") && watcher.label.contains(" of 5: "),
                 qPrintable(watcher.label));
        QVERIFY2(watcher.enterSafe, "Enter must not press the progress dialog's Cancel");
        QVERIFY(!window_->findChild<QWidget*>("welcome")->isVisible());
        QCOMPARE(window_->views()->study().info.dims[2], 90);
        QVERIFY(window_->navigation()->cameraCount() > 100);
    }

    void asksWhichSeriesWhenAFolderHoldsSeveral() {
        const QString data = qEnvironmentVariable("WVC_SHARED_DATA");
        if (!QFileInfo(data + "/abdomen-ct/dicom").isDir())
            QSKIP("shared data missing: abdomen-ct/dicom");
        // One series: no question.
        int asked = 0;
        window_->setSeriesPicker([&asked](const QStringList&, int) { return ++asked, 0; });
        QSignalSpy opened(window_, &WorkstationWindow::studyOpened);
        window_->openPath(scratch_.filePath("scan-dicom"));
        QVERIFY(opened.wait(60000));
        QCOMPARE(asked, 0);
        // The real abdomen (20 slices) and the tilted head CT (28) in one folder.
        const QString two = scratch_.filePath("two-series");
        QVERIFY(QDir().mkpath(two));
        for (const char* folder : {"abdomen-ct/dicom", "dicom-edge/ge-tilt-ct"}) {
            const QDir from(data + "/" + folder);
            for (const QString& name : from.entryList(QDir::Files))
                QVERIFY(QFile::link(from.filePath(name),
                                    two + "/" + QFileInfo(folder).fileName() + "-" + name));
        }
        QStringList labels;
        int preselected = -1;
        window_->setSeriesPicker([&](const QStringList& l, int d) {
            labels = l;
            preselected = d;
            return -1; // cancel
        });
        window_->openPath(two);
        QCOMPARE(labels.size(), 2);
        QVERIFY2(labels.value(preselected).contains("28 files"), qPrintable(labels.join(" | ")));
        QVERIFY2(window_->statusBar()->currentMessage().contains("cancelled"),
                 qPrintable(window_->statusBar()->currentMessage()));
        window_->setSeriesPicker([](const QStringList& l, int) {
            for (int i = 0; i < l.size(); ++i)
                if (l[i].contains("CT Body 3.0"))
                    return i;
            return -1;
        });
        opened.clear();
        window_->openPath(two);
        QVERIFY(opened.wait(60000));
        QVERIFY2(opened.at(0).at(0).toString().contains(".series-"),
                 qPrintable(opened.at(0).at(0).toString()));
        QCOMPARE(window_->views()->study().info.dims[2], 20);
        window_->setSeriesPicker({});
    }

    void opensTheStudyFolder() {
        QSignalSpy opened(window_, &WorkstationWindow::studyOpened);
        window_->openPath(gStudyDir);
        QVERIFY(opened.wait(60000));
        QVERIFY(window_->views());
        QCOMPARE(window_->navigation()->cameraCount(), window_->views()->study().info.cameraCount);
        QCOMPARE(window_->navigation()->state().cameraIndex, 0);
        // File > Study information names the grid, the centerline and preparation's notes.
        const StudyInfo& info = window_->views()->study().info;
        const QString text = window_->studyInfoText();
        QVERIFY2(text.contains(QString("%1 camera positions").arg(info.cameraCount)),
                 qPrintable(text));
        QVERIFY2(text.contains(QString("%1 x %2 x %3 voxels")
                                   .arg(info.dims[0])
                                   .arg(info.dims[1])
                                   .arg(info.dims[2])),
                 qPrintable(text));
        QVERIFY(!info.notes.empty());
        for (const std::string& note : info.notes)
            QVERIFY2(text.contains(QString::fromStdString(note)), note.c_str());
    }

    void playingTenFramesMovesEveryViewInStep() {
        auto* nav = window_->navigation();
        const Study& study = window_->views()->study();
        int updates = 0, lastIndex = 0;
        QImage lastAxial = window_->sliceWidget(SliceKind::Axial)->image();
        QStringList problems;
        auto check = [&] {
            const int i = nav->state().cameraIndex;
            ++updates;
            if (i != lastIndex + 1)
                problems << QString("index %1 after %2").arg(i).arg(lastIndex);
            lastIndex = i;
            double eye[3];
            window_->views()->endoscopic().renderer()->GetActiveCamera()->GetPosition(eye);
            if (distanceMm(eye, study.path[i].xyzMm) > 1e-6)
                problems << QString("endoscopic camera not at position %1").arg(i);
            const glm::dvec2 marker = window_->views()->overview().project(
                window_->views()->overview().cameraPositionMm(), 100, 100);
            const auto& p = study.path[i].xyzMm;
            const glm::dvec2 expected =
                window_->views()->overview().project(glm::dvec3(p[0], p[1], p[2]), 100, 100);
            if (std::hypot(marker.x - expected.x, marker.y - expected.y) > 1e-6)
                problems << QString("overview marker not at position %1").arg(i);
        };
        auto conn = connect(window_, &WorkstationWindow::viewsUpdated, this, check);
        nav->setSpeed(20.0);
        nav->setPlaying(true);
        QTRY_VERIFY_WITH_TIMEOUT(nav->state().cameraIndex >= 10, 120000);
        nav->setPlaying(false);
        disconnect(conn);
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join("; ")));
        QVERIFY(updates >= 10);
        QVERIFY(window_->sliceWidget(SliceKind::Axial)->image() != lastAxial ||
                study.path[0].xyzMm[2] == study.path[lastIndex].xyzMm[2]);
    }

    void coverageRisesWhilePlaying() {
        ReadingController* reading = window_->readingController();
        QVERIFY(reading->reading());
        auto* nav = window_->navigation();
        const double before = reading->reading()->coverage().seen;
        QVERIFY(before > 0.0); // what the views showed so far
        const int from = nav->state().cameraIndex;
        nav->setSpeed(20.0);
        nav->setPlaying(true);
        QTRY_VERIFY_WITH_TIMEOUT(nav->state().cameraIndex >= from + 15, 120000);
        nav->setPlaying(false);
        const Coverage after = reading->reading()->coverage();
        QVERIFY2(after.seen > before, qPrintable(QString("%1 -> %2").arg(before).arg(after.seen)));
        QVERIFY(after.forward > 0.0);
        QCOMPARE(after.backward, 0.0); // nothing looked back yet
        auto* label = window_->findChild<QLabel*>("coverageLabel");
        QVERIFY(label && label->isVisible());
        QCOMPARE(label->text(), window_->coverageText());
        QVERIFY2(label->text().startsWith(QString("Seen %1 %").arg(100.0 * after.seen, 0, 'f', 1)),
                 qPrintable(label->text()));
    }

    void missedRegionListFillsLargestFirst() {
        MissedRegionPanel* panel = window_->missedRegionPanel();
        QVERIFY(!panel->isVisible());
        panel->toggleViewAction()->trigger(); // Reading > Missed regions panel
        QTRY_VERIFY(panel->isVisible());
        panel->refresh();
        const std::vector<MissedRegion>& regions = panel->regions();
        QVERIFY(!regions.empty());
        for (std::size_t i = 0; i < regions.size(); ++i) {
            QVERIFY(regions[i].minDiameterMm >= 5.0);
            QVERIFY(regions[i].maxDiameterMm >= regions[i].minDiameterMm);
            QVERIFY(regions[i].cameraIndex >= 0);
            if (i > 0)
                QVERIFY(regions[i - 1].areaMm2 >= regions[i].areaMm2);
        }
        auto* table = panel->findChild<QTableWidget*>("missedRegionTable");
        QCOMPARE(table->rowCount(), std::min<int>(200, static_cast<int>(regions.size())));
        QCOMPARE(table->item(0, 0)->text(), QString::number(regions[0].areaMm2, 'f', 0));
        QCOMPARE(table->item(0, 3)->text(), QString::number(regions[0].cameraIndex));
    }

    void nextMissedRegionTurnsTheCameraToIt() {
        StudyReading* reading = window_->readingController()->reading();
        const std::vector<MissedRegion> regions = window_->missedRegionPanel()->regions();
        QVERIFY(!regions.empty());
        const MissedRegion& target = regions.front(); // the largest, not shown yet
        QVERIFY(target.reviewedFraction < 0.5);
        const double seenBefore = reading->seenFraction(target);
        // The view planned for it: the stop that shows the most of it, facing that part.
        const MissedRegion planned = reading->aimed(target);
        QVERIFY(planned.cameraIndex >= 0);
        auto* next = window_->findChild<QAction*>("nextMissedRegion");
        QVERIFY(next && next->isEnabled());
        QCOMPARE(next->shortcut(), QKeySequence(Qt::Key_N));
        next->trigger();
        const NavigationState s = window_->navigation()->state();
        QCOMPARE(s.cameraIndex, planned.cameraIndex);
        // The endoscopic camera looks at the planned aim (unless the pitch limit held it).
        vtkCamera* cam = window_->views()->endoscopic().renderer()->GetActiveCamera();
        double pos[3], dop[3];
        cam->GetPosition(pos);
        cam->GetDirectionOfProjection(dop);
        const glm::dvec3 toCentre =
            glm::normalize(planned.aimMm - glm::dvec3(pos[0], pos[1], pos[2]));
        const double angle = glm::degrees(std::acos(std::clamp(
            glm::dot(toCentre, glm::normalize(glm::dvec3(dop[0], dop[1], dop[2]))), -1.0, 1.0)));
        if (std::abs(s.pitchDeg) < kMaxPitchDeg)
            QVERIFY2(angle < 1.0, qPrintable(QString("%1 degrees off the aim").arg(angle)));
        // Showing it marked what the view reached of it, and it is not offered again.
        QVERIFY(reading->seenFraction(target) > seenBefore);
        QVERIFY(window_->statusBar()->currentMessage().startsWith("Missed region of"));
        window_->missedRegionPanel()->refresh();
        for (const MissedRegion& r : window_->missedRegionPanel()->regions())
            QVERIFY(glm::distance(r.centerMm, target.centerMm) > 1e-6 || r.reviewedFraction >= 0.5);
        window_->navigation()->resetView();
    }

    void clickingTheOverviewJumpsToTheNearestPosition() {
        auto* overview = window_->overviewWidget();
        const auto points =
            window_->views()->overview().projectCenterline(overview->width(), overview->height());
        const int target = static_cast<int>(points.size() * 2 / 3);
        const QPoint click(std::lround(points[target].x), std::lround(points[target].y));
        QTest::mouseClick(overview, Qt::LeftButton, {}, click);
        const int jumped = window_->navigation()->state().cameraIndex;
        QVERIFY(jumped != 10);
        const double d = std::hypot(points[jumped].x - click.x(), points[jumped].y - click.y());
        QVERIFY2(d <= 1.0,
                 qPrintable(QString("jumped to %1, %2 px from the click").arg(jumped).arg(d)));
    }

    void clickingASliceTurnsTheCameraToThePoint() {
        // 2D -> 3D: a click on a slice moves the camera to the nearest centerline position and
        // turns it to face the clicked point.
        window_->navigation()->jumpTo(60);
        auto* axial = window_->sliceWidget(SliceKind::Axial);
        const SlicePlane plane = window_->views()->lastPlane(SliceKind::Axial);
        const auto& p = window_->views()->study().path[60].xyzMm;
        const glm::dvec2 px = plane.toPixel(glm::dvec3(p[0], p[1], p[2])) + glm::dvec2(6.0, 3.0);
        const QPointF widgetPos = axial->toWidgetPos(QPointF(px.x, px.y));
        window_->navigation()->jumpTo(10);
        QTest::mouseClick(axial, Qt::LeftButton, {}, widgetPos.toPoint());
        const QPointF clicked = axial->toImagePixel(widgetPos.toPoint());
        const glm::dvec3 target =
            window_->views()->lastPlane(SliceKind::Axial).toWorld({clicked.x(), clicked.y()});
        const NavigationState& s = window_->navigation()->state();
        QCOMPARE(s.cameraIndex, window_->views()->nearestCamera(target));
        const CameraPose pose = window_->views()->endoscopic().pose(s);
        const double facing =
            glm::dot(glm::normalize(pose.focal - pose.eye), glm::normalize(target - pose.eye));
        QVERIFY2(facing > 0.995 || std::abs(s.pitchDeg) >= kMaxPitchDeg - 1e-3,
                 qPrintable(QString("view %1 off the point").arg(facing)));
    }

    void exportsSnapshotAndSequenceAtomically() {
        const QString dir = scratch_.filePath("export");
        QDir().mkpath(dir);
        auto* exporter = window_->exporter();
        const QImage composed =
            exporter->composedFrame(FrameSize::Full, ViewType::Endoscopic, true);
        QCOMPARE(composed.size(), QSize(480, 576));
        QCOMPARE(SnapshotExporter::savePng(composed, dir + "/composed.png", false), QString());
        QCOMPARE(QImage(dir + "/composed.png").size(), QSize(480, 576));
        QVERIFY(!SnapshotExporter::savePng(composed, dir + "/composed.png", false).isEmpty());
        const QString seq = dir + "/seq";
        QCOMPARE(exporter->saveSequence(seq, 20, 25, int(ViewType::Endoscopic), false), QString());
        const QStringList files = QDir(seq).entryList(QDir::Files, QDir::Name);
        QCOMPARE(files, QStringList({"frame_00020.png", "frame_00021.png", "frame_00022.png",
                                     "frame_00023.png", "frame_00024.png"}));
        QVERIFY(QImage(seq + "/frame_00020.png") != QImage(seq + "/frame_00024.png"));
        const QDateTime before = QFileInfo(seq + "/frame_00020.png").lastModified();
        QVERIFY(!exporter->saveSequence(seq, 20, 25, int(ViewType::Endoscopic), false).isEmpty());
        QCOMPARE(QFileInfo(seq + "/frame_00020.png").lastModified(), before);
    }

    void wallSmoothingChangesLiveAndPersists() {
        QCOMPARE(window_->wallSmoothing(), WallSmoothingPreset::Standard); // the default
        window_->navigation()->jumpTo(30);
        window_->endoscopicWidget()->renderNow();
        const QImage standard = window_->endoscopicWidget()->grabFramebuffer();
        const QImage composedStandard =
            window_->exporter()->composedFrame(FrameSize::Half, ViewType::Endoscopic, false);
        auto* off = window_->findChild<QAction*>("smoothing-off");
        QVERIFY(off);
        off->trigger();
        QCOMPARE(window_->wallSmoothing(), WallSmoothingPreset::Off);
        QCOMPARE(QSettings().value("wallSmoothing").toString(), QString("off"));
        QVERIFY(off->isChecked());
        QVERIFY2(window_->endoscopicWidget()->grabFramebuffer() != standard,
                 "the raw CT renders another wall");
        QVERIFY2(window_->exporter()->composedFrame(FrameSize::Half, ViewType::Endoscopic, false) !=
                     composedStandard,
                 "and so do the composed frames viewers get");
        {
            WorkstationWindow restarted; // a new start restores the choice
            QCOMPARE(restarted.wallSmoothing(), WallSmoothingPreset::Off);
        }
        window_->setWallSmoothing(WallSmoothingPreset::Standard);
        QCOMPARE(window_->endoscopicWidget()->grabFramebuffer(), standard);
        QCOMPARE(window_->exporter()->composedFrame(FrameSize::Half, ViewType::Endoscopic, false),
                 composedStandard);
    }

    void endoscopicLookChangesLiveAndPersists() {
        window_->navigation()->jumpTo(30);
        window_->endoscopicWidget()->renderNow();
        const QImage colonWall = window_->endoscopicWidget()->grabFramebuffer();
        const QImage composedWall =
            window_->exporter()->composedFrame(FrameSize::Half, ViewType::Endoscopic, false);
        auto* translucent = window_->findChild<QAction*>("look-translucent");
        QVERIFY(translucent);
        translucent->trigger();
        QCOMPARE(window_->transferFunctionPreset(), TransferFunctionPreset::Translucent);
        QCOMPARE(QSettings().value("transferFunction").toString(), QString("translucent"));
        QVERIFY(translucent->isChecked());
        const QImage seeThrough = window_->endoscopicWidget()->grabFramebuffer();
        QVERIFY2(wvc::psnr(toRgbImage(colonWall), toRgbImage(seeThrough)) < 30.0,
                 "the translucent look changes the endoscopic view");
        const QImage composedThrough =
            window_->exporter()->composedFrame(FrameSize::Half, ViewType::Endoscopic, false);
        QVERIFY2(composedThrough != composedWall, "and the composed frame viewers get");
        {
            WorkstationWindow restarted; // a new start restores the look
            QCOMPARE(restarted.transferFunctionPreset(), TransferFunctionPreset::Translucent);
        }
        for (int i = 0; i < kTransferFunctionPresetCount; ++i) {
            const auto preset = static_cast<TransferFunctionPreset>(i);
            QVERIFY(parseTransferFunctionPreset(transferFunctionPresetName(preset)) == preset);
            window_->setTransferFunctionPreset(preset);
            vtkPiecewiseFunction* opacity =
                window_->views()->endoscopic().volume()->GetProperty()->GetScalarOpacity();
            for (double hu = -1024.0; hu <= ColonTransferFunction::kTransparentBelowHu; hu += 8.0)
                QVERIFY2(opacity->GetValue(hu) == 0.0,
                         qPrintable(QString("%1 is not transparent at %2 HU")
                                        .arg(transferFunctionPresetName(preset))
                                        .arg(hu)));
            QVERIFY(opacity->GetValue(-300.0) > 0.0);
        }
        QVERIFY(!parseTransferFunctionPreset("bone"));
        window_->setTransferFunctionPreset(TransferFunctionPreset::ColonWall);
        // The default look is exactly the one the baselines were made with.
        QCOMPARE(window_->endoscopicWidget()->grabFramebuffer(), colonWall);
        QCOMPARE(window_->exporter()->composedFrame(FrameSize::Half, ViewType::Endoscopic, false),
                 composedWall);
    }

    void servesAHeadlessClientWhileStayingInteractive() {
        auto* panel = window_->servePanel();
        auto* codec = panel->findChild<QComboBox*>("serveCodec");
        auto* size = panel->findChild<QComboBox*>("serveFrameSize");
        QVERIFY(codec && size);
        codec->setCurrentIndex(codec->findData("png"));
        size->setCurrentIndex(size->findData("half"));
        // Looking along the path again (clicking a slice turned the camera to a point): the
        // window's own frames then count towards the forward pass.
        window_->navigation()->resetView();
        const auto framesBefore = window_->readingController()->reading()->frames();
        QCOMPARE(panel->startServing(), QString());
        QCOMPARE(QSettings().value("serve/codec").toString(), QString("png"));
        QCOMPARE(QSettings().value("serve/frameSize").toString(), QString("half"));
        const QStringList words = panel->readyLine().split(' ');
        QCOMPARE(words.size(), 5); // listening on ADDR:PORT token T
        const QString stats = scratch_.filePath("client.json");
        QProcess client;
        client.setProcessChannelMode(QProcess::ForwardedChannels);
        client.start(qEnvironmentVariable("WVC_BIN_DIR") + "/wvc-client",
                     {"--headless", words[2], "--token", words[4], "--play", "20", "--size", "full",
                      "--codec", "jpeg", "--display-ms", "100", "--name", "tester", "--stats",
                      stats});
        QVERIFY(client.waitForStarted(10000));
        int steps = 0;
        auto* table = panel->findChild<QTableWidget*>("viewerTable");
        QVERIFY(table);
        QStringList row; // the table as last seen with frames flowing
        QString tip;
        double bestRate = 0.0;
        while (client.state() != QProcess::NotRunning && steps < 600) {
            window_->navigation()->step(1); // the workstation keeps flying while it serves
            QTest::qWait(200);
            ++steps;
            panel->refreshViewers();
            if (table->rowCount() != 1 || !table->item(0, 3))
                continue;
            const double rate = table->item(0, 3)->text().toDouble();
            if (rate > bestRate) {
                bestRate = rate;
                row.clear();
                for (int col = 0; col < table->columnCount(); ++col)
                    row << table->item(0, col)->text();
                tip = table->item(0, 0)->toolTip();
            }
        }
        QVERIFY2(bestRate > 0.0, "the viewer table showed a frame rate");
        QCOMPARE(row.size(), 6);
        QCOMPARE(row[0], QString("#1 tester"));
        QCOMPARE(row[1], QString("png")); // the panel's codec, not the jpeg the client asked
        QCOMPARE(row[2], QString("240x288"));
        QVERIFY(row[4].toInt() > 0);
        QVERIFY(row[5].toDouble() > 0.0);
        QVERIFY2(tip.contains(" at 127.0.0.1:") && tip.contains("half frames"), qPrintable(tip));
        QCOMPARE(client.state(), QProcess::NotRunning);
        QCOMPARE(client.exitStatus(), QProcess::NormalExit);
        QCOMPARE(client.exitCode(), 0);
        QVERIFY(steps >= 2);
        QFile f(stats);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
        QVERIFY(o.value("frames_received").toInt() >= 20);
        // The viewer's frames count towards the study's reading, beside the window's own.
        const auto frames = window_->readingController()->reading()->frames();
        QVERIFY2(frames[0] >= framesBefore[0] + steps + 20,
                 qPrintable(QString("%1 -> %2 forward frames, %3 steps")
                                .arg(framesBefore[0])
                                .arg(frames[0])
                                .arg(steps)));
        panel->stopServing();
        QVERIFY(!panel->isServing());
    }

    void theReadingIsKeptAcrossReopeningAndCanBeReset() {
        const Coverage before = window_->readingController()->reading()->coverage();
        const auto framesBefore = window_->readingController()->reading()->frames();
        QSignalSpy opened(window_, &WorkstationWindow::studyOpened);
        window_->openPath(gStudyDir); // closing the study saves its reading
        QVERIFY(opened.wait(60000));
        QVERIFY(QFileInfo::exists(gStudyDir + "/reading.json"));
        QVERIFY(QFileInfo::exists(gStudyDir + "/reading.marks"));
        StudyReading* reopened = window_->readingController()->reading();
        QVERIFY2(QString::fromStdString(reopened->note()).startsWith("reading restored"),
                 reopened->note().c_str());
        // The reopened view may have seen a little more (its first frame), never less.
        QVERIFY(reopened->coverage().seen >= before.seen - 1e-9);
        QVERIFY(reopened->coverage().seen < before.seen + 0.02);
        QVERIFY(std::abs(reopened->coverage().backward - before.backward) < 1e-9);
        QVERIFY(reopened->frames()[0] >= framesBefore[0]);
        window_->readingController()->reset();
        QCOMPARE(reopened->coverage().seen, 0.0);
        QFile json(gStudyDir + "/reading.json");
        QVERIFY(json.open(QIODevice::ReadOnly));
        QCOMPARE(QJsonDocument::fromJson(json.readAll()).object().value("seen").toDouble(), 0.0);
        window_->navigation()->jumpTo(5);
        QVERIFY(reopened->coverage().seen > 0.0); // the new reading counts from here
    }

    void reopeningAStudyReplacesWhatRendersIt() {
        // The composed-frame renderer of the first study must not outlive it.
        QVERIFY(
            !window_->exporter()->composedFrame(FrameSize::Half, ViewType::Axial, false).isNull());
        QSignalSpy opened(window_, &WorkstationWindow::studyOpened);
        window_->openPath(gStudyDir);
        QVERIFY(opened.wait(60000));
        const QImage frame =
            window_->exporter()->composedFrame(FrameSize::Half, ViewType::Axial, false);
        QCOMPARE(frame.size(), QSize(240, 288));
        QCOMPARE(window_->navigation()->state().cameraIndex, 0);
    }

    void screenshotMatchesTheBaseline() {
        window_->missedRegionPanel()->hide();
        QTest::qWait(600); // the overview repaints the unseen wall at most twice a second
        window_->navigation()->jumpTo(30);
        QTest::qWait(200);
        // The status message names the study's path, which differs between checkouts: mask it.
        window_->statusBar()->showMessage("status");
        const QImage shot = window_->grab().toImage();
        const QString baseline =
            qEnvironmentVariable("WVC_SOURCE_DIR") + "/tests/workstation/baselines/workstation.png";
        if (qEnvironmentVariableIsSet("WVC_UPDATE_BASELINES") || !QFileInfo::exists(baseline)) {
            QVERIFY(shot.save(baseline));
            QSKIP("baseline written; rerun to compare");
        }
        const QImage expected(baseline);
        QCOMPARE(shot.size(), expected.size());
        // Threshold: the same Mesa/Qt build renders the window bit-identically; 30 dB
        // absorbs font hinting and llvmpipe rounding differences across machines while a
        // missing or misplaced view (tens of dB down) still fails.
        const double psnr = wvc::psnr(toRgbImage(expected), toRgbImage(shot));
        QVERIFY2(psnr >= 30.0, qPrintable(QString("screenshot PSNR %1 dB").arg(psnr)));
    }

    void navigationStepsAndPlayPassOverNonStops() {
        // Cameras 2..5 are a bridge across a collapsed segment; 8 and 9 cut through the wall.
        NavigationController nav;
        QSignalSpy passed(&nav, &NavigationController::passedOver);
        nav.reset(
            CenterlineStops({true, true, false, false, false, false, true, true, false, false}));
        nav.step(1);
        QCOMPARE(nav.state().cameraIndex, 1);
        nav.step(1);
        QCOMPARE(nav.state().cameraIndex, 6); // the next segment, not the wall
        QCOMPARE(passed.count(), 1);
        QCOMPARE(passed.takeFirst().at(0).toInt(), 4);
        nav.step(10);
        QCOMPARE(nav.state().cameraIndex, 7); // the last stop
        nav.step(-2);
        QCOMPARE(nav.state().cameraIndex, 1);
        nav.jumpTo(3); // the slider still reaches every camera
        QCOMPARE(nav.state().cameraIndex, 3);
        nav.jumpTo(0);
        std::vector<int> shown;
        connect(&nav, &NavigationController::stateChanged, this,
                [&shown](const NavigationState& st) { shown.push_back(st.cameraIndex); });
        nav.setSpeed(60.0);
        nav.setPlaying(true);
        QTRY_VERIFY_WITH_TIMEOUT(!nav.isPlaying(), 5000);
        QCOMPARE(shown, (std::vector<int>{1, 6, 7}));
    }

    void cleanupTestCase() { delete window_; }
};

int main(int argc, char** argv) {
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication app(argc, argv);
    QApplication::setOrganizationName("wvc-test");
    QApplication::setApplicationName("test_workstation");
    QStringList args = app.arguments();
    if (args.size() > 1 && !args[1].startsWith('-'))
        gStudyDir = args.takeAt(1);
    WorkstationTest test;
    return QTest::qExec(&test, args);
}

#include "test_workstation.moc"
