/// The reading loop on the workstation as a radiologist drives it, on the medium phantom with
/// its known polyps: a click on a polyp's tip in the endoscopic view (2D/3D correlation), the
/// slices centred on it, a ruler across the true diameter on a slice, "Mark finding", the
/// marker in every view, undo/redo in findings.json, a finding added by wvc-findings showing
/// up, a handheld's bookmark over a real server and client within 1 s, the report export.

#include "wvc/client/RemoteSession.h"
#include "wvc/rendering/EndoscopicCamera.h"
#include "wvc/rendering/SceneMarks.h"
#include "wvc/study/StudyFolder.h"
#include "wvc/workstation/FindingsController.h"
#include "wvc/workstation/FindingsPanel.h"
#include "wvc/workstation/NavigationController.h"
#include "wvc/workstation/ReadingTools.h"
#include "wvc/workstation/SceneViewWidget.h"
#include "wvc/workstation/ServePanel.h"
#include "wvc/workstation/SliceImageWidget.h"
#include "wvc/workstation/StudyViews.h"
#include "wvc/workstation/ViewOverlayWidget.h"
#include "wvc/workstation/WorkstationWindow.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenu>
#include <QMenuBar>
#include <QMouseEvent>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <QWheelEvent>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

using namespace wvc;

namespace {
QString gStudyDir; ///< the medium phantom study (fixture medium_study)

struct Polyp {
    glm::dvec3 centre;
    double radius;
    QString segment;
};

/// The medium phantom's polyps from its truth JSON (beside the study's folder).
std::vector<Polyp> truthPolyps() {
    QFile f(QFileInfo(gStudyDir).dir().filePath("medium/ct.truth.json"));
    f.open(QIODevice::ReadOnly);
    std::vector<Polyp> out;
    for (const QJsonValue& v : QJsonDocument::fromJson(f.readAll()).object()["polyps"].toArray()) {
        const QJsonArray c = v.toObject()["center_mm"].toArray();
        out.push_back({{c[0].toDouble(), c[1].toDouble(), c[2].toDouble()},
                       0.5 * v.toObject()["diameter_mm"].toDouble(),
                       v.toObject()["segment"].toString()});
    }
    return out;
}

int countCircles(const OverlayList& overlays, OverlayColor color) {
    int n = 0;
    for (const OverlayMarker& m : overlays.markers)
        n += m.shape == OverlayMarker::Shape::Circle && m.color == color;
    return n;
}
} // namespace

/// @brief One window through the whole reading, in order.
class FindingsWorkstationTest : public QObject {
    Q_OBJECT
    WorkstationWindow* window_ = nullptr;
    QTemporaryDir scratch_;
    QString study_;
    Polyp polyp_;
    int viewpoint_ = -1;

    ReadingTools* reading() const { return window_->reading(); }
    FindingsController* findings() const { return reading()->findings(); }

    /// The transverse polyp (10 mm) and a centerline camera 8 to 20 positions before or
    /// after it, the view aimed at its centre.
    void aimAtPolyp() {
        for (const Polyp& p : truthPolyps())
            if (p.segment == "transverse")
                polyp_ = p;
        const Study& s = window_->views()->study();
        int nearest = window_->views()->nearestCamera(polyp_.centre);
        viewpoint_ = nearest - 12;
        const EndoscopicCamera camera(s.path);
        window_->navigation()->setState(camera.aimAt(NavigationState{}, viewpoint_, polyp_.centre));
    }

private slots:
    void initTestCase() {
        QVERIFY2(StudyFolder::exists(gStudyDir.toStdString()), qPrintable(gStudyDir));
        QSettings().setValue("serve/port", 0);
        QSettings().setValue("serve/codec", "viewer");
        QSettings().setValue("serve/frameSize", "viewer");
        QSettings().setValue("windowLevel", "colon");
        study_ = scratch_.filePath("study");
        QVERIFY(QProcess::execute("cp", {"-r", gStudyDir, study_}) == 0);
        QFile::remove(study_ + "/findings.json");
        window_ = new WorkstationWindow;
        window_->resize(1400, 900);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_));
        QSignalSpy opened(window_, &WorkstationWindow::studyOpened);
        window_->openPath(study_);
        QVERIFY(opened.count() > 0 || opened.wait(60000));
        QVERIFY(findings()->isOpen());
    }

    void clickOnThePolypTipFindsItsSurfaceAndCentresTheSlices() {
        aimAtPolyp();
        QApplication::processEvents();
        SceneViewWidget* endo = window_->endoscopicWidget();
        const QPoint centre(endo->width() / 2, endo->height() / 2); // where the tip projects
        QTest::mouseClick(endo, Qt::LeftButton, {}, centre);
        QTRY_VERIFY(findings()->focus().has_value());
        QTest::qWait(100); // the views redraw right after the click
        const glm::dvec3 hit = *findings()->focus();
        const double fromSurface = std::abs(glm::distance(hit, polyp_.centre) - polyp_.radius);
        qInfo("clicked the %.0f mm polyp's tip: %.2f mm from its surface", 2 * polyp_.radius,
              fromSurface);
        QVERIFY2(fromSurface <= 1.5, qPrintable(QString::number(fromSurface)));
        for (SliceKind kind : {SliceKind::Axial, SliceKind::Coronal, SliceKind::Sagittal}) {
            const SlicePlane& plane = window_->views()->lastPlane(kind);
            const glm::dvec2 at = plane.toPixel(hit);
            QVERIFY(std::abs(at.x - plane.width / 2.0) < 1.0);
            QVERIFY(std::abs(at.y - plane.height / 2.0) < 1.0);
            QVERIFY(std::abs(glm::dot(hit - plane.origin, plane.normal())) < 1e-6);
            // The crosshair: a horizontal and a vertical line through the point, in green.
            int through = 0;
            for (const OverlayPolyline& l : window_->sliceWidget(kind)->marks().polylines)
                if (l.color == SceneMarkColors::kCrosshair && l.points.size() == 2 &&
                    (std::abs(l.points[0][0] - at.x) < 1.0 ||
                     std::abs(l.points[0][1] - at.y) < 1.0))
                    ++through;
            QVERIFY2(through >= 4, qPrintable(QString("%1 crosshair strokes").arg(through)));
        }
        // The overview marks the point (a green cross where it projects).
        const auto& overview = window_->views()->overview();
        const glm::dvec2 o = overview.project(hit, window_->overviewWidget()->width(),
                                              window_->overviewWidget()->height());
        bool marked = false;
        for (const OverlayMarker& m : reading()->overviewOverlay()->overlays().markers)
            marked |= m.shape == OverlayMarker::Shape::Cross &&
                      m.color == SceneMarkColors::kCrosshair &&
                      std::hypot(m.x - o.x, m.y - o.y) < 1.0;
        QVERIFY(marked);
        // The axial slice reads R to L, anterior at the top (radiological convention).
        QCOMPARE(window_->sliceWidget(SliceKind::Axial)->orientationLetters(), QString("RLAP"));
    }

    void rulerOnTheWallInTheEndoscopicViewReadsTheDistanceIn3D() {
        // Two clicks on the polyp in the endoscopic view, 0.6 of its radius left and right of
        // its centre: the truth is where those pixels' rays meet the polyp's sphere.
        aimAtPolyp();
        QApplication::processEvents();
        SceneViewWidget* endo = window_->endoscopicWidget();
        const CameraPose pose = window_->views()->endoscopic().pose(window_->navigation()->state());
        const glm::dvec3 dir = glm::normalize(pose.focal - pose.eye);
        const glm::dvec3 right = glm::normalize(glm::cross(dir, pose.up));
        const glm::dvec3 up = glm::cross(right, dir);
        const double w = endo->width(), h = endo->height();
        const double tanHalf = std::tan(glm::radians(pose.viewAngleDeg) / 2.0);
        const double depth = glm::dot(polyp_.centre - pose.eye, dir);
        const double pxPerMm = 0.5 * h / (depth * tanHalf);
        reading()->setTool(ReadingTools::Tool::Ruler);
        std::vector<glm::dvec3> truth;
        for (double side : {-0.6, 0.6}) {
            const QPoint at(int(std::lround(w / 2 + side * polyp_.radius * pxPerMm)), int(h / 2));
            QTest::mouseClick(endo, Qt::LeftButton, {}, at);
            const glm::dvec3 ray =
                glm::normalize(dir + right * ((at.x() + 0.5 - w / 2) / (h / 2) * tanHalf) -
                               up * ((at.y() + 0.5 - h / 2) / (h / 2) * tanHalf));
            const glm::dvec3 oc = polyp_.centre - pose.eye;
            const double b = glm::dot(ray, oc);
            const double disc = b * b - (glm::dot(oc, oc) - polyp_.radius * polyp_.radius);
            QVERIFY(disc > 0.0);
            truth.push_back(pose.eye + (b - std::sqrt(disc)) * ray);
        }
        const double expected = glm::distance(truth[0], truth[1]);
        const double length = findings()->rulerLengthMm();
        qInfo("ruler on the wall in the endoscopic view: %.2f mm, the surface points are %.2f mm "
              "apart",
              length, expected);
        QVERIFY2(std::abs(length - expected) <= 1.0,
                 qPrintable(QString("%1 vs %2").arg(length).arg(expected)));
        reading()->setTool(ReadingTools::Tool::Navigate);
    }

    void rulerAcrossTheTrueDiameterReadsItWithinOneMillimetre() {
        findings()->setFocus(polyp_.centre); // slices through the polyp's centre
        reading()->setTool(ReadingTools::Tool::Ruler);
        SliceImageWidget* axial = window_->sliceWidget(SliceKind::Axial);
        const SlicePlane& plane = window_->views()->lastPlane(SliceKind::Axial);
        for (double side : {-1.0, 1.0}) {
            const glm::dvec2 px = plane.toPixel(polyp_.centre + side * polyp_.radius * plane.xAxis);
            QTest::mouseClick(axial, Qt::LeftButton, {},
                              axial->toWidgetPos(QPointF(px.x, px.y)).toPoint());
        }
        const double length = findings()->rulerLengthMm();
        qInfo("ruler across the %.1f mm diameter reads %.2f mm", 2 * polyp_.radius, length);
        QVERIFY2(std::abs(length - 2 * polyp_.radius) <= 1.0, qPrintable(QString::number(length)));
        reading()->setTool(ReadingTools::Tool::Navigate);
    }

    void markFindingTakesTheRulerAndShowsInEveryView() {
        const auto ruler = findings()->ruler();
        QVERIFY(ruler && ruler->complete);
        auto* mark = window_->findChild<QAction*>("markFinding");
        QVERIFY(mark);
        QCOMPARE(mark->shortcut(), QKeySequence(Qt::Key_M));
        mark->trigger();
        QCOMPARE(int(findings()->findings().size()), 1);
        const Finding f = findings()->findings().front();
        QCOMPARE(f.type, FindingType::Polyp);
        QCOMPARE(QString(colonSegmentName(f.segment)), polyp_.segment);
        QVERIFY(std::abs(f.sizeMm - 2 * polyp_.radius) <= 1.0);
        QVERIFY(f.camera.has_value());
        QCOMPARE(f.camera->state.cameraIndex, viewpoint_);
        // On disk at once.
        QCOMPARE(int(FindingsStore(study_.toStdString()).findings().size()), 1);
        // Drawn in every view: the endoscopic and overview layers, the slices through it.
        QTest::qWait(50); // the views redraw right after the list
        QVERIFY(
            countCircles(reading()->endoscopicOverlay()->overlays(), SceneMarkColors::kSelected) +
                countCircles(reading()->endoscopicOverlay()->overlays(),
                             SceneMarkColors::kFinding) ==
            1);
        QCOMPARE(countCircles(reading()->overviewOverlay()->overlays(), SceneMarkColors::kSelected),
                 1);
        auto* table = reading()->panel()->table();
        QCOMPARE(table->rowCount(), 1);
        QCOMPARE(table->item(0, 4)->text(), QString("C3")); // 10 mm
        QVERIFY(reading()->panel()->categoryText().startsWith("C-RADS C3"));
    }

    void undoAndRedoReachTheFile() {
        QVERIFY(findings()->undo());
        QCOMPARE(int(findings()->findings().size()), 0);
        QCOMPARE(int(FindingsStore(study_.toStdString()).findings().size()), 0);
        QVERIFY(findings()->redo());
        QCOMPARE(int(FindingsStore(study_.toStdString()).findings().size()), 1);
    }

    void aFindingAddedByWvcFindingsShowsUp() {
        const Polyp other = truthPolyps().front();
        QProcess cli;
        cli.start(qEnvironmentVariable("WVC_BIN_DIR") + "/wvc-findings",
                  {study_, "add", "--point",
                   QString("%1,%2,%3").arg(other.centre.x).arg(other.centre.y).arg(other.centre.z),
                   "--size", "6", "--note", "from a script"});
        QVERIFY(cli.waitForFinished(20000));
        QCOMPARE(cli.exitCode(), 0);
        QTRY_COMPARE_WITH_TIMEOUT(int(findings()->findings().size()), 2, 5000);
        QCOMPARE(reading()->panel()->table()->rowCount(), 2);
    }

    void aHandheldBookmarkReachesTheListWithinOneSecond() {
        ServePanel* serve = window_->servePanel();
        QCOMPARE(serve->startServing(), QString());
        const QStringList words = serve->readyLine().split(' '); // listening on A:P token T
        QCOMPARE(words.size(), 5);
        RemoteSession viewer;
        ViewerSettings s;
        s.host = words[2].section(':', 0, 0).toStdString();
        s.port = static_cast<std::uint16_t>(words[2].section(':', 1).toInt());
        s.token = words[4].toStdString();
        s.codec = CodecId::Png;
        s.clientName = "test handheld";
        std::vector<wvc::protocol::Frame> frames;
        QObject::connect(&viewer, &RemoteSession::frameArrived,
                         [&frames](const protocol::Frame& f) { frames.push_back(f); });
        QSignalSpy shown(&viewer, &RemoteSession::frameShown);
        QObject::connect(&viewer, &RemoteSession::ready, &viewer, [&viewer] { viewer.refresh(); });
        viewer.start(s);
        QTRY_VERIFY_WITH_TIMEOUT(shown.count() > 0, 30000);
        // The handheld's frame carries the findings as overlay vectors every client draws.
        const DecodedFramePtr onScreen = qvariant_cast<DecodedFramePtr>(shown.last().at(0));
        QVERIFY(onScreen && countCircles(onScreen->overlays, SceneMarkColors::kFinding) +
                                    countCircles(onScreen->overlays, SceneMarkColors::kSelected) >=
                                1);
        // Measured from the tap, with the frames the connection asked for already shown (the
        // workstation renders them on its own thread, so a tap during one waits for it).
        QTRY_VERIFY_WITH_TIMEOUT(viewer.isIdle(), 30000);
        QTest::qWait(200);
        QElapsedTimer clock;
        clock.start();
        QVERIFY(viewer.bookmark("look again"));
        QSignalSpy changed(findings(), &FindingsController::changed);
        while (findings()->findings().size() < 3 && clock.elapsed() < 5000)
            QTest::qWait(5);
        const qint64 ms = clock.elapsed();
        qInfo("bookmark from the handheld reached the list in %lld ms", ms);
        QVERIFY(ms <= 1000);
        const Finding& b = findings()->findings().back();
        QCOMPARE(b.type, FindingType::Bookmark);
        QCOMPARE(QString::fromStdString(b.note), QString("look again"));
        QVERIFY(QString::fromStdString(b.source).startsWith("handheld"));
        viewer.goodbye();
        serve->stopServing();
    }

    void exportsTheReport() {
        // File > Export report (and the Findings menu): one action, Ctrl+R.
        auto* action = window_->findChild<QAction*>("exportReport");
        QVERIFY(action);
        QCOMPARE(action->shortcut(), QKeySequence(QString("Ctrl+R")));
        QMenu* file = window_->menuBar()->actions().value(0)->menu();
        QVERIFY(file && file->title() == "&File" && file->actions().contains(action));
        const QString out = scratch_.filePath("report");
        QCOMPARE(reading()->exportReportTo(out), QString());
        QVERIFY(QFileInfo(out + "/report.pdf").size() > 1000);
        QCOMPARE(QDir(out + "/dicom").entryList({"*.dcm"}).size(), 12); // 3 findings x 4
        // A picture of the workstation with its findings (docs/images, by hand).
        reading()->goTo(1);
        QApplication::processEvents();
        const QString shot = scratch_.filePath("workstation-findings.png");
        QVERIFY(window_->grab().save(shot));
        if (qEnvironmentVariableIsSet("WVC_SCREENSHOT_DIR"))
            window_->grab().save(qEnvironmentVariable("WVC_SCREENSHOT_DIR") +
                                 "/workstation-findings.png");
    }

    void slicePresetsDragAndWheel() {
        // Window/level presets (View menu keys 1 lung, 2 abdomen, 3 bone), drag to adjust.
        QAction* bone = nullptr;
        for (QAction* a : window_->findChildren<QAction*>())
            if (a->shortcut() == QKeySequence("3"))
                bone = a;
        QVERIFY(bone);
        bone->trigger();
        QCOMPARE(window_->views()->slices().windowLevel().window, 2000.0);
        QCOMPARE(window_->views()->slices().windowLevel().level, 500.0);
        SliceImageWidget* axial = window_->sliceWidget(SliceKind::Axial);
        const QImage before = axial->image();
        const QPoint from(axial->width() / 2, axial->height() / 2);
        const auto send = [axial](QEvent::Type type, QPoint at, Qt::MouseButtons buttons) {
            QMouseEvent e(type, at, axial->mapToGlobal(at), Qt::LeftButton, buttons, {});
            QApplication::sendEvent(axial, &e);
        };
        send(QEvent::MouseButtonPress, from, Qt::LeftButton);
        for (int dx = 5; dx <= 50; dx += 5)
            send(QEvent::MouseMove, from + QPoint(dx, 0), Qt::LeftButton);
        send(QEvent::MouseButtonRelease, from + QPoint(50, 0), Qt::NoButton);
        QCOMPARE(window_->views()->slices().windowLevel().window, 2000.0 + 4.0 * 50);
        QVERIFY(axial->image() != before);
        // The wheel scrolls the slice along its normal, one voxel per step.
        const SlicePlane plane = window_->views()->lastPlane(SliceKind::Axial);
        const auto& sp = window_->views()->study().info.spacingMm;
        const double voxel = std::min({sp[0], sp[1], sp[2]});
        QWheelEvent wheel(QPointF(from), QPointF(axial->mapToGlobal(from)), QPoint(),
                          QPoint(0, 240), Qt::NoButton, {}, Qt::NoScrollPhase, false);
        QApplication::sendEvent(axial, &wheel);
        const SlicePlane scrolled = window_->views()->lastPlane(SliceKind::Axial);
        QVERIFY(std::abs(glm::dot(scrolled.origin - plane.origin, plane.normal()) - 2 * voxel) <
                1e-6);
        // The patient orientation letters (left, right, top, bottom of each image).
        QCOMPARE(window_->sliceWidget(SliceKind::Coronal)->orientationLetters(), QString("RLSI"));
        QCOMPARE(window_->sliceWidget(SliceKind::Sagittal)->orientationLetters(), QString("APSI"));
        window_->views()->setSliceOffset(SliceKind::Axial, 0.0);
    }

    void markFindingFromASlicesContextMenu() {
        const int before = int(findings()->findings().size());
        const Polyp target = truthPolyps().back();
        findings()->setFocus(target.centre);
        QApplication::processEvents();
        SliceImageWidget* coronal = window_->sliceWidget(SliceKind::Coronal);
        const glm::dvec2 px =
            window_->views()->lastPlane(SliceKind::Coronal).toPixel(target.centre);
        const QPoint at = coronal->toWidgetPos(QPointF(px.x, px.y)).toPoint();
        QString chosen;
        QTimer::singleShot(200, [&chosen] { // the menu is modal: pick its first entry
            if (auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget())) {
                chosen = menu->actions().value(0)->text();
                menu->actions().value(0)->trigger();
                menu->close();
            }
        });
        emit coronal->customContextMenuRequested(at);
        QCOMPARE(chosen, QString("Mark finding here"));
        QCOMPARE(int(findings()->findings().size()), before + 1);
        const Finding& f = findings()->findings().back();
        const glm::dvec3 p(f.positionMm[0], f.positionMm[1], f.positionMm[2]);
        QVERIFY2(glm::distance(p, target.centre) < 1.5,
                 qPrintable(QString::number(glm::distance(p, target.centre))));
        QCOMPARE(QString(colonSegmentName(f.segment)), target.segment);
    }

    void cleanupTestCase() { delete window_; }
};

int main(int argc, char** argv) {
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication app(argc, argv);
    QApplication::setOrganizationName("wvc-test");
    QApplication::setApplicationName("workstation-findings-test");
    if (argc > 1)
        gStudyDir = QString::fromLocal8Bit(argv[1]);
    FindingsWorkstationTest test;
    char* qtArgs[] = {argv[0]};
    return QTest::qExec(&test, 1, qtArgs);
}

#include "test_workstation_findings.moc"
