/// Findings on a handheld, end to end: a finding added by the real wvc-findings to a copy of
/// the small study, the real wvc-server serving it, the real handheld window: the finding
/// arrives as overlay vectors on the frame (not burnt in), and "Bookmark this view" (key B)
/// reaches the study's findings.json within 1 s, after which frames draw it too.

#include "wvc/client/RemoteSession.h"
#include "wvc/findings/FindingsStore.h"
#include "wvc/rendering/SceneMarks.h"
#include "wvc/widgets/HandheldBookmarks.h"
#include "wvc/widgets/HandheldWindow.h"

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace wvc;

namespace {
QString gStudyDir; ///< the small phantom study (fixture small_study); copied, never changed

int findingCircles(const DecodedFrame& f) {
    int n = 0;
    for (const OverlayMarker& m : f.overlays.markers)
        n += m.shape == OverlayMarker::Shape::Circle &&
             (m.color == SceneMarkColors::kFinding || m.color == SceneMarkColors::kSelected);
    return n;
}

/// The centerline point at row `row` of centerline.csv (x_mm,y_mm,z_mm), as "X,Y,Z".
QString centerlinePoint(const QString& study, int row) {
    QFile f(study + "/centerline.csv");
    f.open(QIODevice::ReadOnly);
    QStringList lines = QString::fromUtf8(f.readAll()).split('\n');
    const QStringList cells = lines.value(row + 1).split(',');
    return cells.mid(3, 3).join(',');
}
} // namespace

/// @brief One server process on a study copy and one VGA window.
class HandheldFindingsTest : public QObject {
    Q_OBJECT
    QTemporaryDir scratch_;
    QString study_;
    QProcess server_;
    HandheldWindow* window_ = nullptr;
    std::vector<DecodedFramePtr> shown_;

    DecodedFramePtr waitForFrame(const std::function<bool(const DecodedFrame&)>& match) {
        QElapsedTimer t;
        t.start();
        std::size_t seen = 0;
        while (t.elapsed() < 60000) {
            for (; seen < shown_.size(); ++seen)
                if (match(*shown_[seen]))
                    return shown_[seen];
            QTest::qWait(20);
        }
        return nullptr;
    }

private slots:
    void initTestCase() {
        study_ = scratch_.filePath("study");
        QVERIFY(QProcess::execute("cp", {"-r", gStudyDir, study_}) == 0);
        QFile::remove(study_ + "/findings.json");
        QProcess add;
        add.start(qEnvironmentVariable("WVC_BIN_DIR") + "/wvc-findings",
                  {study_, "add", "--point", centerlinePoint(study_, 40), "--size", "8"});
        QVERIFY(add.waitForFinished(20000));
        QCOMPARE(add.exitCode(), 0);
        QCOMPARE(QString::fromUtf8(add.readAllStandardOutput()).trimmed(), QString("1"));

        server_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        server_.start(qEnvironmentVariable("WVC_BIN_DIR") + "/wvc-server",
                      {study_, "--port", "0", "--token", "findings-test"});
        QVERIFY(server_.waitForStarted(10000));
        QTRY_VERIFY_WITH_TIMEOUT(server_.canReadLine() || server_.state() != QProcess::Running,
                                 60000);
        const QStringList words = QString::fromUtf8(server_.readLine()).trimmed().split(' ');
        QCOMPARE(words.value(0), QString("listening"));
        ViewerSettings s;
        s.host = words.value(2).section(':', 0, 0).toStdString();
        s.port = static_cast<std::uint16_t>(words.value(2).section(':', 1).toInt());
        s.token = "findings-test";
        window_ = new HandheldWindow(HandheldWindow::Screen::Vga);
        connect(window_, &HandheldWindow::frameDisplayed, this,
                [this](DecodedFramePtr f) { shown_.push_back(f); });
        window_->show();
        window_->activateWindow(); // its shortcuts (B) work in the active window
        QVERIFY(QTest::qWaitForWindowActive(window_));
        window_->connectTo(s);
        QVERIFY(waitForFrame([](const DecodedFrame&) { return true; }));
        QTRY_VERIFY_WITH_TIMEOUT(window_->session()->isIdle(), 120000);
    }

    void theFindingIsDrawnOnTheFrameAsVectors() {
        // The overview shows every finding; the endoscopic view only one in sight.
        const DecodedFramePtr f = shown_.back();
        QVERIFY2(findingCircles(*f) >= 1, "no finding marker among the frame's vectors");
    }

    void aBookmarkReachesTheStudysFindingsWithinOneSecond() {
        QAction* bookmark = window_->bookmarks()->action();
        QCOMPARE(bookmark->shortcut(), QKeySequence(Qt::Key_B));
        QTest::qWait(200);
        QElapsedTimer clock;
        clock.start();
        QTest::keyClick(window_, Qt::Key_B);
        FindingsStore store(study_.toStdString());
        while (store.findings().size() < 2 && clock.elapsed() < 5000) {
            QTest::qWait(5);
            store.reload();
        }
        const qint64 ms = clock.elapsed();
        qInfo("the handheld's bookmark was in findings.json after %lld ms", ms);
        QCOMPARE(int(store.findings().size()), 2);
        QVERIFY2(ms <= 1000, qPrintable(QString("%1 ms").arg(ms)));
        const Finding& b = store.findings().back();
        QCOMPARE(b.type, FindingType::Bookmark);
        QVERIFY(QString::fromStdString(b.source).startsWith("handheld"));
        QVERIFY(b.camera.has_value());
        // The next frame draws the bookmark too.
        window_->session()->refresh();
        QVERIFY(waitForFrame([](const DecodedFrame& f) { return findingCircles(f) >= 2; }));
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
    HandheldFindingsTest test;
    return QTest::qExec(&test, args);
}

#include "test_handheld_findings.moc"
