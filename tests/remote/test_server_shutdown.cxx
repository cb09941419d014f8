// Server faults with the real programs: a graceful stop on SIGTERM or SIGINT (a goodbye to
// every viewer, exit 0 within 2 s), and a server killed with SIGKILL under a headless client
// (one line from the client, a non-zero exit).
#include "ServerProcess.h"
#include "ServerTestSupport.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QProcess>
#include <QProcessEnvironment>
#include <QThread>

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <filesystem>

using namespace wvc;
using namespace wvc::protocol;
using namespace wvc::test;

namespace {

/// Starts the server, connects three viewers that keep it rendering, sends `signal` and
/// checks the goodbye, the exit code and the time it took.
void stopsGracefullyOn(int signal, const std::string& name) {
    if (smallStudyDir().empty())
        GTEST_SKIP() << "the small_study fixture (test-data/small-study) is missing";
    ServerProcess server(smallStudyDir(), {"--port", "0"}, scratchDir(name));
    ASSERT_TRUE(server.ok()) << server.log();
    std::vector<std::unique_ptr<TestClient>> viewers;
    for (int i = 0; i < 3; ++i) {
        viewers.push_back(std::make_unique<TestClient>());
        viewers.back()->connect(server.port(), server.token(), 3, FrameSizeMode::Half);
        for (int k = 0; k < 4; ++k)
            viewers.back()->send(play(64)); // busy rendering when the signal comes
    }
    ASSERT_TRUE(viewers[0]->rendering.next(30000).has_value()); // frames are flowing
    QElapsedTimer t;
    t.start();
    server.signal(signal);
    const int code = server.waitExit(10000);
    const qint64 tookMs = t.elapsed();
    ::testing::Test::RecordProperty("exit_ms", std::to_string(tookMs));
    EXPECT_EQ(code, 0) << server.log();
    EXPECT_LE(tookMs, 2000) << server.log();
    for (auto& v : viewers) { // each viewer was told, and then the server closed
        std::optional<Message> last;
        EXPECT_TRUE(v->rendering.waitClosed(5000, &last));
        ASSERT_TRUE(last && std::holds_alternative<Refusal>(*last));
        EXPECT_EQ(std::get<Refusal>(*last).reason, RefusalReason::ShuttingDown);
    }
    EXPECT_NE(server.log().find("stopped"), std::string::npos) << server.log();
}

} // namespace

TEST(ServerShutdown, SigtermSaysGoodbyeAndExitsZeroWithinTwoSeconds) {
    stopsGracefullyOn(SIGTERM, "sigterm");
}

TEST(ServerShutdown, SigintSaysGoodbyeAndExitsZeroWithinTwoSeconds) {
    stopsGracefullyOn(SIGINT, "sigint");
}

TEST(ServerShutdown, HeadlessClientReportsAKilledServerInOneLine) {
    if (smallStudyDir().empty())
        GTEST_SKIP() << "the small_study fixture (test-data/small-study) is missing";
    const std::filesystem::path client =
        std::filesystem::path(std::getenv("WVC_BIN_DIR")) / "wvc-client";
    if (!std::filesystem::exists(client))
        GTEST_SKIP() << "wvc-client not built";
    ServerProcess server(smallStudyDir(), {"--port", "0"}, scratchDir("kill9"));
    ASSERT_TRUE(server.ok()) << server.log();
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    p.setProcessEnvironment(env);
    const QString address =
        QString::fromStdString(server.address()) + ":" + QString::number(server.port());
    p.start(QString::fromStdString(client.string()),
            {"--headless", address, "--token", QString::fromStdString(server.token()), "--play",
             "100000", "--size", "half"});
    ASSERT_TRUE(p.waitForStarted(10000));
    QThread::msleep(3000); // connected and playing
    ASSERT_EQ(p.state(), QProcess::Running) << p.readAllStandardError().toStdString();
    server.signal(SIGKILL);
    ASSERT_TRUE(p.waitForFinished(15000)) << "the client did not notice";
    EXPECT_EQ(p.exitStatus(), QProcess::NormalExit);
    EXPECT_NE(p.exitCode(), 0);
    const std::string err = p.readAllStandardError().toStdString();
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(err.rfind("wvc-client: ", 0), 0u) << err;
    EXPECT_NE(err.find(address.toStdString()), std::string::npos) << err;
}
