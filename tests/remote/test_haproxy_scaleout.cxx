// Scale-out behind a real HAProxy (Debian haproxy, TCP mode) with the configuration of
// docs/haproxy.cfg: two wvc-server processes, eight viewers (the handheld's reconnecting
// session) through one HAProxy port. All are served, both servers are used, each viewer's
// two channels meet on one server (else its command channel would be refused), and killing
// one server makes its viewers reconnect through HAProxy to the other and resume.
#include "ServerProcess.h"

#include "wvc/client/ReconnectingSession.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTcpServer>
#include <QTcpSocket>

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>

using namespace wvc;
using namespace wvc::test;

namespace {

constexpr int kViewers = 8;

bool waitFor(const std::function<bool()>& done, int timeoutMs) {
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    return done();
}

std::uint16_t freePort() {
    QTcpServer probe;
    probe.listen(QHostAddress::LocalHost, 0);
    return probe.serverPort();
}

int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

/// docs/haproxy.cfg with its frontend on 127.0.0.1:`port` and its two servers replaced.
std::string configFor(std::uint16_t port, std::uint16_t a, std::uint16_t b) {
    QFile file(QString(std::getenv("WVC_SOURCE_DIR")) + "/docs/haproxy.cfg");
    if (!file.open(QIODevice::ReadOnly))
        return {};
    QString cfg = QString::fromUtf8(file.readAll());
    cfg.replace(QRegularExpression("bind \\S+"), QString("bind 127.0.0.1:%1").arg(port));
    cfg.replace(QRegularExpression("server wvc1 \\S+"), QString("server wvc1 127.0.0.1:%1").arg(a));
    cfg.replace(QRegularExpression("server wvc2 \\S+"), QString("server wvc2 127.0.0.1:%1").arg(b));
    return cfg.toStdString();
}

/// @brief One viewer through HAProxy, at a camera of its own.
struct Viewer {
    std::unique_ptr<ReconnectingSession> session = std::make_unique<ReconnectingSession>();
    std::string name;
    int camera = 0;
    int drops = 0;
    int resumed = 0;
    bool onFirst = false; ///< its first session was on the first server
    DecodedFramePtr last;
    std::string failure;
};

} // namespace

/// @brief Two servers (with --max-connections-per-address 0, as docs/DEPLOYMENT.md says:
/// behind HAProxy every connection comes from one address) and HAProxy in front of them.
class HaproxyScaleOut : public ::testing::Test {
protected:
    void SetUp() override {
        if (smallStudyDir().empty())
            GTEST_SKIP() << "the small_study fixture (test-data/small-study) is missing";
        if (!std::filesystem::exists("/usr/sbin/haproxy"))
            GTEST_SKIP() << "haproxy is not installed (scripts/install-deps.sh installs it)";
        const std::string dir = scratchDir("haproxy");
        for (const char* name : {"a", "b"}) {
            std::filesystem::create_directories(dir + "/" + name);
            servers_.push_back(std::make_unique<ServerProcess>(
                smallStudyDir(),
                std::vector<std::string>{"--port", "0", "--token", "ward",
                                         "--max-connections-per-address", "0"},
                dir + "/" + name));
            ASSERT_TRUE(servers_.back()->ok()) << servers_.back()->log();
        }
        port_ = freePort();
        const std::string cfg = configFor(port_, servers_[0]->port(), servers_[1]->port());
        ASSERT_FALSE(cfg.empty()) << "docs/haproxy.cfg not found";
        std::ofstream(dir + "/haproxy.cfg") << cfg;
        haproxy_.setProcessChannelMode(QProcess::MergedChannels);
        haproxy_.start("/usr/sbin/haproxy",
                       {"-db", "-f", QString::fromStdString(dir + "/haproxy.cfg")});
        ASSERT_TRUE(haproxy_.waitForStarted(10000));
        ASSERT_TRUE(waitFor(
            [this] {
                QTcpSocket s;
                s.connectToHost("127.0.0.1", port_);
                return s.waitForConnected(200);
            },
            10000))
            << haproxy_.readAll().toStdString();
    }
    void TearDown() override {
        for (Viewer& v : viewers_)
            v.session->stop();
        waitFor([] { return false; }, 300);
        haproxy_.terminate();
        haproxy_.waitForFinished(5000);
    }
    void connectViewers() {
        viewers_ = std::vector<Viewer>(kViewers);
        for (int i = 0; i < kViewers; ++i) {
            Viewer& v = viewers_[i];
            v.name = "ward-viewer-" + std::to_string(i);
            v.camera = 10 + 7 * i;
            wire(v);
            ViewerSettings s;
            s.host = "127.0.0.1";
            s.port = port_;
            s.token = "ward";
            s.clientName = v.name;
            s.sizeMode = protocol::FrameSizeMode::Half;
            v.session->connectTo(s);
        }
    }
    static void wire(Viewer& v) {
        ReconnectingSession* rs = v.session.get();
        QObject::connect(rs, &ReconnectingSession::sessionStarted, rs, [&v](RemoteSession* s) {
            QObject::connect(s, &RemoteSession::frameShown, s,
                             [&v](const DecodedFramePtr& f) { v.last = f; });
        });
        QObject::connect(rs, &ReconnectingSession::ready, rs, [&v](bool resumed) {
            if (resumed)
                ++v.resumed;
            else
                v.session->session()->step(v.camera); // each to its own place
        });
        QObject::connect(rs, &ReconnectingSession::reconnecting, rs, [&v] { ++v.drops; });
        QObject::connect(rs, &ReconnectingSession::failed, rs,
                         [&v](ViewerErrorKind, const QString& m) { v.failure = m.toStdString(); });
    }
    /// Every viewer is connected, idle, and shows its own camera.
    bool allAtTheirCamera() const {
        for (const Viewer& v : viewers_)
            if (!v.last || v.last->info.cameraIndex != v.camera || !v.session->isReady() ||
                !v.session->session()->isIdle())
                return false;
        return true;
    }
    /// Both servers used; on each every command channel found its rendering channel.
    void expectBothServersUsed() {
        int connected = 0;
        for (const auto& server : servers_) {
            const std::string log = server->log();
            const int here = count(log, " connected from ");
            EXPECT_GE(here, 1) << log;
            EXPECT_EQ(count(log, " command channel from "), here) << log;
            EXPECT_EQ(count(log, "unknown client id"), 0) << log;
            connected += here;
        }
        EXPECT_EQ(connected, kViewers);
        int onFirst = 0;
        for (Viewer& v : viewers_) {
            v.onFirst = servers_[0]->log().find("name '" + v.name + "'") != std::string::npos;
            onFirst += v.onFirst ? 1 : 0;
        }
        EXPECT_GT(onFirst, 0);
        EXPECT_LT(onFirst, kViewers);
    }
    std::vector<std::unique_ptr<ServerProcess>> servers_;
    std::uint16_t port_ = 0;
    QProcess haproxy_;
    std::vector<Viewer> viewers_;
};

TEST_F(HaproxyScaleOut, TwoServersEightViewersAndOneServerDies) {
    connectViewers();
    ASSERT_TRUE(waitFor([this] { return allAtTheirCamera(); }, 120000))
        << servers_[0]->log() << servers_[1]->log();
    expectBothServersUsed();
    // One server dies: its viewers reconnect through HAProxy to the other and resume there.
    servers_[0]->signal(SIGKILL);
    ASSERT_EQ(servers_[0]->waitExit(10000), -1);
    const auto resumedOnSecond = [this] {
        for (const Viewer& v : viewers_)
            if (v.onFirst && v.resumed == 0)
                return false;
        return allAtTheirCamera();
    };
    EXPECT_TRUE(waitFor(resumedOnSecond, 60000)) << servers_[1]->log();
    const std::string second = servers_[1]->log();
    for (const Viewer& v : viewers_) {
        EXPECT_TRUE(v.failure.empty()) << v.name << ": " << v.failure;
        EXPECT_EQ(v.last ? v.last->info.cameraIndex : -1, v.camera) << v.name;
        EXPECT_EQ(v.drops > 0, v.onFirst) << v.name; // only the dead server's viewers dropped
        EXPECT_EQ(v.resumed, v.onFirst ? 1 : 0) << v.name;
        EXPECT_NE(second.find("name '" + v.name + "'"), std::string::npos) << v.name;
    }
    EXPECT_EQ(count(second, " command channel from "), count(second, " connected from "));
    EXPECT_EQ(servers_[1]->terminate(), 0);
}

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
