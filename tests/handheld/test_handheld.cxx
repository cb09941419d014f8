/// The handheld window as a user drives it, against a real wvc-server on 127.0.0.1 serving
/// its own copy of the small study (so the reading the server keeps there starts empty).

#include "wvc/client/ReconnectingSession.h"
#include "wvc/client/RemoteSession.h"
#include "wvc/codecs/ImageQuality.h"
#include "wvc/widgets/ControlPanel.h"
#include "wvc/widgets/FrameView.h"
#include "wvc/widgets/HandheldWindow.h"
#include "wvc/widgets/QtImageConversion.h"

#include <QApplication>
#include <QDir>
#include <QLabel>
#include <QProcess>
#include <QSignalSpy>
#include <QTcpServer>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include <cmath>

using namespace wvc;

namespace {
QString gStudyDir;

} // namespace

/// @brief A server process and one VGA window for the sequence of user steps.
class HandheldTest : public QObject {
    Q_OBJECT
    QProcess server_;
    QTemporaryDir scratch_;
    ViewerSettings settings_;
    HandheldWindow* window_ = nullptr;
    std::vector<DecodedFramePtr> shown_;

    DecodedFramePtr waitForFrame(const std::function<bool(const DecodedFrame&)>& match,
                                 int timeoutMs = 60000) {
        QElapsedTimer t;
        t.start();
        size_t seen = shown_.size();
        while (t.elapsed() < timeoutMs) {
            for (; seen < shown_.size(); ++seen)
                if (match(*shown_[seen]))
                    return shown_[seen];
            QTest::qWait(20);
        }
        return nullptr;
    }

    void waitIdle() { QTRY_VERIFY_WITH_TIMEOUT(window_->session()->isIdle(), 120000); }

    QPoint widgetPoint(const QPointF& framePixel) const {
        const QRectF r = window_->frameView()->frameRect();
        const double s = r.width() / window_->frameView()->frame().width();
        return QPoint(std::lround(r.x() + framePixel.x() * s),
                      std::lround(r.y() + framePixel.y() * s));
    }

private slots:
    /// Starts wvc-server on the study copy at `port` (0: any) and reads its ready line.
    void startServer(QProcess& p, const QString& port = "0") {
        p.setProcessChannelMode(QProcess::SeparateChannels);
        p.start(qEnvironmentVariable("WVC_BIN_DIR") + "/wvc-server",
                {gStudyDir, "--port", port, "--token", "handheld-test"});
        QVERIFY(p.waitForStarted(10000));
        QTRY_VERIFY_WITH_TIMEOUT(p.canReadLine() || p.state() != QProcess::Running, 60000);
        const QStringList words = QString::fromUtf8(p.readLine()).trimmed().split(' ');
        QCOMPARE(words.value(0), QString("listening"));
        const QString addr = words.value(2);
        settings_.host = addr.section(':', 0, 0).toStdString();
        settings_.port = static_cast<std::uint16_t>(addr.section(':', 1).toInt());
    }

    QString statusLine() const {
        return window_->controlPanel()->findChild<QLabel*>("status")->text();
    }

    void initTestCase() {
        const QString copy = scratch_.filePath("small-study");
        QVERIFY(QDir().mkpath(copy));
        for (const QString& name : QDir(gStudyDir).entryList(QDir::Files))
            if (!name.startsWith("reading."))
                QVERIFY(QFile::copy(gStudyDir + "/" + name, copy + "/" + name));
        gStudyDir = copy;
        startServer(server_);
        settings_.token = "handheld-test";
        settings_.sizeMode = protocol::FrameSizeMode::Full;
        window_ = new HandheldWindow(HandheldWindow::Screen::Vga);
        connect(window_, &HandheldWindow::frameDisplayed, this,
                [this](DecodedFramePtr f) { shown_.push_back(f); });
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_));
        window_->connectTo(settings_);
        QVERIFY(waitForFrame([](const DecodedFrame&) { return true; }));
        waitIdle();
    }

    void tappingASmallViewMakesItTheMainView() {
        const FrameLayout layout = window_->frameView()->layout();
        const OverlayClip tile = layout.tile(ViewType::Axial);
        QTest::mouseClick(
            window_->frameView(), Qt::LeftButton, {},
            widgetPoint(QPointF(tile.x + tile.width / 2.0, tile.y + tile.height / 2.0)));
        QVERIFY(
            waitForFrame([](const DecodedFrame& f) { return f.info.mainView == ViewType::Axial; }));
        waitIdle();
        QCOMPARE(window_->frameView()->layout().mainView(), ViewType::Axial);
        const OverlayClip endo = window_->frameView()->layout().tile(ViewType::Endoscopic);
        QTest::mouseClick(
            window_->frameView(), Qt::LeftButton, {},
            widgetPoint(QPointF(endo.x + endo.width / 2.0, endo.y + endo.height / 2.0)));
        QVERIFY(waitForFrame(
            [](const DecodedFrame& f) { return f.info.mainView == ViewType::Endoscopic; }));
        waitIdle();
    }

    void playShowsFramesInOrderAndPauseResumesFromTheShownFrame() {
        const size_t first = shown_.size();
        const int start = window_->currentFrame()->info.cameraIndex;
        auto* play = window_->controlPanel()->findChild<QToolButton*>("play");
        QTest::mouseClick(play, Qt::LeftButton);
        QVERIFY(waitForFrame(
            [start](const DecodedFrame& f) { return f.info.cameraIndex >= start + 7; }, 120000));
        QTest::mouseClick(play, Qt::LeftButton); // pause mid-series
        waitIdle();
        for (size_t i = first + 1; i < shown_.size(); ++i)
            QVERIFY(shown_[i]->info.cameraIndex == shown_[i - 1]->info.cameraIndex + 1 ||
                    shown_[i]->info.cameraIndex == shown_[i - 1]->info.cameraIndex);
        const int paused = window_->currentFrame()->info.cameraIndex;
        const size_t before = shown_.size();
        QTest::mouseClick(play, Qt::LeftButton);
        QVERIFY(waitForFrame([](const DecodedFrame&) { return true; }));
        QCOMPARE(shown_[before]->info.cameraIndex, paused + 1); // rollback: continues from there
        QTest::mouseClick(play, Qt::LeftButton);
        waitIdle();
    }

    void aDragShowsTheIntermediateFrames() {
        const QPointF a(100, 300), b(300, 120); // frame pixels of a full frame
        const size_t before = shown_.size();
        QTest::mousePress(window_->frameView(), Qt::LeftButton, {}, widgetPoint(a));
        QTest::mouseMove(window_->frameView(), widgetPoint(b));
        QTest::mouseRelease(window_->frameView(), Qt::LeftButton, {}, widgetPoint(b));
        waitIdle();
        // The pen positions the window sent, in full-frame pixels:
        const QPointF pa = window_->frameView()->toFramePixel(widgetPoint(a));
        const QPointF pb = window_->frameView()->toFramePixel(widgetPoint(b));
        const double d = std::max(std::abs(std::lround(pb.x()) - std::lround(pa.x())),
                                  std::abs(std::lround(pb.y()) - std::lround(pa.y())));
        const int expected = std::max(1, static_cast<int>(std::floor(std::log2(d))));
        int dragFrames = 0;
        for (size_t i = before; i < shown_.size(); ++i)
            dragFrames += (shown_[i]->info.flags & protocol::kFrameHasPen) ? 1 : 0;
        QCOMPARE(dragFrames, expected);
    }

    void overlayPixelsLandWhereTheVectorsSay() {
        const DecodedFramePtr frame = window_->currentFrame();
        QVERIFY(frame && !frame->overlays.markers.empty());
        const QImage shot = window_->frameView()->grab().toImage();
        int checked = 0;
        for (const OverlayMarker& m : frame->overlays.markers) {
            if (m.shape != OverlayMarker::Shape::Cross)
                continue;
            // The arm of the cross, half-way out: in its 3x3 neighbourhood some screen
            // pixel must have moved well towards the marker colour from the image under it.
            const QPoint p = widgetPoint(QPointF(m.x + m.size * 0.5, m.y));
            const int fx = static_cast<int>(m.x + m.size * 0.5), fy = static_cast<int>(m.y);
            const std::uint8_t* under = frame->image.row(fy) + fx * 3;
            auto dist = [&m](int r, int g, int b) {
                return std::abs(r - m.color.r) + std::abs(g - m.color.g) + std::abs(b - m.color.b);
            };
            const int background = dist(under[0], under[1], under[2]);
            int best = 1 << 20;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const QColor c =
                        shot.pixelColor((p + QPoint(dx, dy)) * shot.devicePixelRatio());
                    best = std::min(best, dist(c.red(), c.green(), c.blue()));
                }
            QVERIFY2(best + 60 < background, qPrintable(QString("marker at %1,%2: %3 vs image %4")
                                                            .arg(m.x)
                                                            .arg(m.y)
                                                            .arg(best)
                                                            .arg(background)));
            ++checked;
        }
        QVERIFY(checked >= 1);
    }

    void screenshotsMatchTheBaselines() {
        for (auto screen : {HandheldWindow::Screen::Vga, HandheldWindow::Screen::Qvga}) {
            HandheldWindow w(screen);
            const bool vga = screen == HandheldWindow::Screen::Vga;
            ViewerSettings s = settings_;
            s.sizeMode = vga ? protocol::FrameSizeMode::Full : protocol::FrameSizeMode::Half;
            QSignalSpy shown(&w, &HandheldWindow::frameDisplayed);
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            w.connectTo(s);
            QVERIFY(shown.wait(60000));
            QTRY_VERIFY_WITH_TIMEOUT(w.session()->isIdle(), 60000);
            // The status line's figures (fps, bytes, wait) vary run to run: mask them.
            w.controlPanel()->setStatus("status");
            const QImage shot = w.grab().toImage();
            const QString name = vga ? "handheld_vga.png" : "handheld_qvga.png";
            const QString baseline =
                qEnvironmentVariable("WVC_SOURCE_DIR") + "/tests/handheld/baselines/" + name;
            if (qEnvironmentVariableIsSet("WVC_UPDATE_BASELINES") || !QFileInfo::exists(baseline)) {
                QVERIFY(shot.save(baseline));
                continue;
            }
            const QImage expected(baseline);
            QCOMPARE(shot.size(), expected.size());
            // Same threshold and reason as the workstation's: 30 dB absorbs font and JPEG
            // rounding differences, a missing view or overlay does not pass.
            const double psnr = wvc::psnr(toRgbImage(expected), toRgbImage(shot));
            QVERIFY2(psnr >= 30.0, qPrintable(QString("%1 PSNR %2 dB").arg(name).arg(psnr)));
        }
    }

    void aWrongTokenShowsAClearMessage() {
        HandheldWindow w;
        ViewerSettings s = settings_;
        s.token = "wrong";
        QSignalSpy failed(&w, &HandheldWindow::connectionFailed);
        w.connectTo(s);
        QVERIFY(failed.wait(30000));
        QVERIFY2(w.message().contains("refused"), qPrintable(w.message()));
    }

    void reconnectsAfterADropAndResumesWhereItWas() {
        // A server on a fixed port, so that the window can find it again after the drop.
        QTcpServer probe;
        QVERIFY(probe.listen(QHostAddress::LocalHost, 0));
        const QString port = QString::number(probe.serverPort());
        probe.close();
        const ViewerSettings main = settings_;
        QProcess first;
        startServer(first, port);
        HandheldWindow w;
        ViewerSettings s = settings_;
        std::vector<DecodedFramePtr> frames;
        connect(&w, &HandheldWindow::frameDisplayed, this,
                [&frames](DecodedFramePtr f) { frames.push_back(f); });
        w.connectTo(s);
        QTRY_VERIFY_WITH_TIMEOUT(!frames.empty() && w.session()->isIdle(), 60000);
        // The viewer's own settings and where it is: all of it must come back.
        w.session()->setMainView(ViewType::Axial);
        w.session()->setSeriesLength(3);
        w.session()->setFrameSize(protocol::FrameSizeMode::Half);
        w.session()->setDirection(-1);
        w.session()->step(7);
        w.session()->flip();
        QTRY_VERIFY_WITH_TIMEOUT(frames.back()->info.flipped && w.session()->isIdle(), 60000);
        QCOMPARE(frames.back()->info.cameraIndex, 7);
        first.kill(); // SIGKILL: the server goes away under the viewer
        first.waitForFinished(10000);
        QTRY_VERIFY_WITH_TIMEOUT(w.message().contains("Reconnecting in"), 30000);
        // It keeps trying, waiting longer each time (backoff).
        QTRY_VERIFY_WITH_TIMEOUT(w.message().contains("(try 3)"), 30000);
        const size_t before = frames.size();
        QProcess second;
        startServer(second, port);
        QTRY_VERIFY_WITH_TIMEOUT(frames.size() > before && w.session()->isIdle(), 60000);
        const protocol::Frame& info = frames.back()->info;
        QCOMPARE(info.cameraIndex, 7); // resumed at the frame it was on
        QVERIFY(info.flipped);
        QCOMPARE(info.direction, std::int8_t(-1));
        QCOMPARE(info.mainView, ViewType::Axial);
        QCOMPARE(info.size, FrameSize::Half);
        QCOMPARE(w.session()->lastDone().seriesLength, std::uint16_t(3));
        QCOMPARE(w.controlPanel()->seriesLength(), 3);
        QVERIFY(!w.controlPanel()->isForward());
        QVERIFY(w.message().isEmpty());
        QCOMPARE(w.connection()->reconnects(), 1);
        second.terminate();
        second.waitForFinished(10000);
        settings_ = main;
    }

    void theStatusLineShowsCoverageRisingWhilePlaying() {
        QVERIFY(window_->session()->readingAvailable());
        // Far along the colon, where no frame has looked yet.
        window_->session()->step(window_->session()->welcome().cameraCount / 2);
        waitIdle();
        QTRY_VERIFY_WITH_TIMEOUT(window_->session()->readingStatus().has_value(), 30000);
        const float before = window_->session()->readingStatus()->seen;
        QVERIFY(before > 0.0f);
        QVERIFY2(statusLine().contains(QString("seen %1 %").arg(100.0 * before, 0, 'f', 1)),
                 qPrintable(statusLine()));
        const int start = window_->currentFrame()->info.cameraIndex;
        auto* play = window_->controlPanel()->findChild<QToolButton*>("play");
        QTest::mouseClick(play, Qt::LeftButton);
        QVERIFY(waitForFrame(
            [start](const DecodedFrame& f) { return f.info.cameraIndex >= start + 10; }, 120000));
        QTest::mouseClick(play, Qt::LeftButton);
        waitIdle();
        const float after = window_->session()->readingStatus()->seen;
        QVERIFY2(after > before, qPrintable(QString("%1 -> %2").arg(before).arg(after)));
        QVERIFY(window_->session()->readingStatus()->forward > 0.0f);
        QVERIFY2(statusLine().contains(QString("seen %1 %").arg(100.0 * after, 0, 'f', 1)),
                 qPrintable(statusLine()));
    }

    void theMissedButtonTurnsToTheNextMissedRegion() {
        auto* missed = window_->controlPanel()->findChild<QToolButton*>("nextMissed");
        QVERIFY(missed && missed->isEnabled());
        const float before = window_->session()->readingStatus()->seen;
        const size_t shownBefore = shown_.size();
        QTest::mouseClick(missed, Qt::LeftButton);
        waitIdle();
        QCOMPARE(window_->session()->lastDone().kind, protocol::CommandKind::NextMissed);
        QCOMPARE(window_->session()->lastDone().status, protocol::CommandStatus::Ok);
        QVERIFY(shown_.size() > shownBefore); // one still of the region
        const DecodedFrame& f = *shown_.back();
        QVERIFY(f.info.flags & protocol::kFrameStill);
        QCOMPARE(f.info.cameraIndex, window_->session()->lastDone().cameraIndex);
        // The region was shown: its frame saw wall no earlier frame had.
        QTRY_VERIFY_WITH_TIMEOUT(window_->session()->readingStatus()->seen > before, 10000);
    }

    void coverageIsKeptWhenTheServerStartsAgain() {
        const float seen = window_->session()->readingStatus()->seen;
        server_.terminate(); // SIGTERM: the server saves the reading and stops
        QVERIFY(server_.waitForFinished(30000));
        QCOMPARE(server_.exitCode(), 0);
        QVERIFY(QFileInfo::exists(gStudyDir + "/reading.json"));
        QVERIFY(QFileInfo::exists(gStudyDir + "/reading.marks"));
        startServer(server_);
        RemoteSession session;
        std::vector<protocol::ReadingStatus> statuses;
        connect(&session, &RemoteSession::readingChanged, this,
                [&statuses](const protocol::ReadingStatus& r) { statuses.push_back(r); });
        connect(&session, &RemoteSession::ready, &session, [&session] { session.refresh(); });
        session.start(settings_);
        QTRY_VERIFY_WITH_TIMEOUT(!statuses.empty(), 60000);
        // Its first frame (camera 0, looked at before) adds nothing or a little, never less.
        QVERIFY2(
            statuses.front().seen >= seen - 1e-6f && statuses.front().seen < seen + 0.02f,
            qPrintable(
                QString("%1 before, %2 after the restart").arg(seen).arg(statuses.front().seen)));
        session.goodbye();
    }

    void cleanupTestCase() {
        delete window_;
        server_.terminate();
        server_.waitForFinished(10000);
    }
};

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName("wvc-test");
    QStringList args = app.arguments();
    if (args.size() > 1 && !args[1].startsWith('-'))
        gStudyDir = args.takeAt(1);
    HandheldTest test;
    return QTest::qExec(&test, args);
}

#include "test_handheld.moc"
