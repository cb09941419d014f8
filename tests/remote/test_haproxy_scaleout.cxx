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
    DecodedFramePtr last;
    std::string failure;
};

} // namespace

TEST(HaproxyScaleOut, TwoServersEightViewersAndOneServerDies) {
    if (smallStudyDir().empty())
        GTEST_SKIP() << "the small_study fixture (test-data/small-study) is missing";
    if (!std::filesystem::exists("/usr/sbin/haproxy"))
        GTEST_SKIP() << "haproxy is not installed (scripts/install-deps.sh installs it)";
    const std::string dir = scratchDir("haproxy");
    std::vector<std::unique_ptr<ServerProcess>> servers;
    for (const char* name : {"a", "b"}) {
        std::filesystem::create_directories(dir + "/" + name);
        servers.push_back(std::make_unique<ServerProcess>(
            smallStudyDir(), std::vector<std::string>{"--port", "0", "--token", "ward"},
            dir + "/" + name));
        ASSERT_TRUE(servers.back()->ok()) << servers.back()->log();
    }
    const std::uint16_t port = freePort();
    const std::string cfg = configFor(port, servers[0]->port(), servers[1]->port());
    ASSERT_FALSE(cfg.empty()) << "docs/haproxy.cfg not found";
    std::ofstream(dir + "/haproxy.cfg") << cfg;
    QProcess haproxy;
    haproxy.setProcessChannelMode(QProcess::MergedChannels);
    haproxy.start("/usr/sbin/haproxy", {"-db", "-f", QString::fromStdString(dir + "/haproxy.cfg")});
    ASSERT_TRUE(haproxy.waitForStarted(10000));
    ASSERT_TRUE(waitFor(
        [&] {
            QTcpSocket s;
            s.connectToHost("127.0.0.1", port);
            return s.waitForConnected(200);
        },
        10000))
        << haproxy.readAll().toStdString();

    std::vector<Viewer> viewers(kViewers);
    for (int i = 0; i < kViewers; ++i) {
        Viewer& v = viewers[i];
        v.name = "ward-viewer-" + std::to_string(i);
        v.camera = 10 + 7 * i;
        QObject::connect(v.session.get(), &ReconnectingSession::sessionStarted, v.session.get(),
                         [&v](RemoteSession* s) {
                             QObject::connect(s, &RemoteSession::frameShown, s,
                                              [&v](const DecodedFramePtr& f) { v.last = f; });
                         });
        QObject::connect(v.session.get(), &ReconnectingSession::ready, v.session.get(),
                         [&v](bool resumed) {
                             if (resumed)
                                 ++v.resumed;
                             else
                                 v.session->session()->step(v.camera); // each to its own place
                         });
        QObject::connect(v.session.get(), &ReconnectingSession::reconnecting, v.session.get(),
                         [&v] { ++v.drops; });
        QObject::connect(v.session.get(), &ReconnectingSession::failed, v.session.get(),
                         [&v](ViewerErrorKind, const QString& m) { v.failure = m.toStdString(); });
        ViewerSettings s;
        s.host = "127.0.0.1";
        s.port = port;
        s.token = "ward";
        s.clientName = v.name;
        s.sizeMode = protocol::FrameSizeMode::Half;
        v.session->connectTo(s);
    }
    const auto allAtTheirCamera = [&] {
        for (const Viewer& v : viewers)
            if (!v.last || v.last->info.cameraIndex != v.camera || !v.session->isReady() ||
                !v.session->session()->isIdle())
                return false;
        return true;
    };
    // All served.
    ASSERT_TRUE(waitFor(allAtTheirCamera, 120000)) << servers[0]->log() << servers[1]->log();
    // Both servers used, and on each every viewer's command channel found its rendering one.
    std::vector<std::string> onFirst;
    int connected = 0;
    for (const auto& server : servers) {
        const std::string log = server->log();
        const int here = count(log, " connected from ");
        EXPECT_GE(here, 1) << log;
        EXPECT_EQ(count(log, " command channel from "), here) << log;
        EXPECT_EQ(count(log, "unknown client id"), 0) << log;
        connected += here;
    }
    EXPECT_EQ(connected, kViewers);
    for (const Viewer& v : viewers)
        if (servers[0]->log().find("name '" + v.name + "'") != std::string::npos)
            onFirst.push_back(v.name);
    ASSERT_FALSE(onFirst.empty());
    ASSERT_LT(onFirst.size(), std::size_t(kViewers));

    // One server dies: its viewers reconnect through HAProxy to the other and resume there.
    servers[0]->signal(SIGKILL);
    ASSERT_EQ(servers[0]->waitExit(10000), -1);
    const auto resumedOnSecond = [&] {
        for (const Viewer& v : viewers) {
            const bool wasOnFirst =
                std::find(onFirst.begin(), onFirst.end(), v.name) != onFirst.end();
            if (wasOnFirst && v.resumed == 0)
                return false;
        }
        return allAtTheirCamera();
    };
    EXPECT_TRUE(waitFor(resumedOnSecond, 60000)) << servers[1]->log();
    const std::string second = servers[1]->log();
    for (const Viewer& v : viewers) {
        const bool wasOnFirst = std::find(onFirst.begin(), onFirst.end(), v.name) != onFirst.end();
        EXPECT_TRUE(v.failure.empty()) << v.name << ": " << v.failure;
        EXPECT_EQ(v.last ? v.last->info.cameraIndex : -1, v.camera) << v.name;
        if (wasOnFirst) {
            EXPECT_GE(v.drops, 1) << v.name;
            EXPECT_EQ(v.resumed, 1) << v.name;
        } else {
            EXPECT_EQ(v.drops, 0) << v.name << " was on the server that stayed";
        }
        EXPECT_NE(second.find("name '" + v.name + "'"), std::string::npos) << v.name;
    }
    EXPECT_EQ(count(second, " command channel from "), count(second, " connected from "));
    for (Viewer& v : viewers)
        v.session->stop();
    waitFor([] { return false; }, 300);
    haproxy.terminate();
    haproxy.waitForFinished(5000);
    EXPECT_EQ(servers[1]->terminate(), 0);
}

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
