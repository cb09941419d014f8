/// @file test_headless_client.cxx
/// @brief The scripted `wvc-client --headless` against a real StreamServer: stats file,
/// saved frames, refusal exit code.

#include "../remote/ServerTestSupport.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>

#include <gtest/gtest.h>

#include <cstdlib>
#include <unistd.h>

namespace wvc {
namespace {

QString clientProgram() {
    const char* bin = std::getenv("WVC_BIN_DIR");
    return bin ? QString(bin) + "/wvc-client" : QString();
}

QString scratch(const QString& name) {
    const char* base = std::getenv("WVC_TEST_TMP");
    const QString dir =
        QString(base ? base : "/tmp") + "/client-" + name + "-" + QString::number(::getpid());
    QDir(dir).removeRecursively();
    QDir().mkpath(dir);
    return dir;
}

/// Runs wvc-client while serving the event loop (the fixture's server runs on its own
/// thread, so a plain blocking wait would do too). Returns the exit code, -1 on timeout.
int runClient(const QStringList& args, QString* errors = nullptr, int timeoutMs = 60000) {
    QProcess p;
    p.start(clientProgram(), args);
    if (!p.waitForStarted(5000))
        return -2;
    QElapsedTimer t;
    t.start();
    while (p.state() != QProcess::NotRunning && t.elapsed() < timeoutMs) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        p.waitForFinished(20);
    }
    if (p.state() != QProcess::NotRunning) {
        p.kill();
        p.waitForFinished(2000);
        return -1;
    }
    if (errors)
        *errors = QString::fromLocal8Bit(p.readAllStandardError());
    return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -3;
}

class HeadlessClient : public ::testing::Test {
protected:
    void SetUp() override {
        if (!QFile::exists(clientProgram()))
            GTEST_SKIP() << "wvc-client not built in WVC_BIN_DIR";
    }
};

TEST_F(HeadlessClient, PlaysSavesFramesAndWritesStats) {
    test::ServerFixture server;
    const QString dir = scratch("play");
    const QString address = "127.0.0.1:" + QString::number(server.port());
    QString errors;
    const int rc =
        runClient({"--headless", address, "--token", QString::fromStdString(server.token()),
                   "--play", "7", "--series", "3", "--codec", "png", "--size", "half",
                   "--save-frames", dir + "/frames", "--stats", dir + "/stats.json"},
                  &errors);
    ASSERT_EQ(rc, 0) << errors.toStdString();
    QFile file(dir + "/stats.json");
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QJsonObject stats = QJsonDocument::fromJson(file.readAll()).object();
    for (const char* key : {"frames_received", "frame_indices", "bytes_image", "bytes_vector",
                            "elapsed_s", "fps", "mean_wait_s"})
        EXPECT_TRUE(stats.contains(key)) << key;
    EXPECT_EQ(stats["frames_received"].toInt(), 8); // refresh + 7 play frames
    const QJsonArray indices = stats["frame_indices"].toArray();
    ASSERT_EQ(indices.size(), 8);
    for (int i = 1; i < indices.size(); ++i)
        EXPECT_EQ(indices[i].toInt(), indices[i - 1].toInt() + 1);
    EXPECT_GT(stats["bytes_image"].toDouble(), 0.0);
    EXPECT_GT(stats["mean_wait_s"].toDouble(), 0.0);
    const QStringList pngs = QDir(dir + "/frames").entryList({"frame-*.png"}, QDir::Files);
    ASSERT_EQ(pngs.size(), 8);
    const QImage first(dir + "/frames/" + pngs.front());
    EXPECT_EQ(first.width(), 240);
    EXPECT_EQ(first.height(), 288);
    EXPECT_TRUE(QDir(dir + "/frames").entryList({"*.tmp*"}, QDir::Files).isEmpty());
}

TEST_F(HeadlessClient, PauseAfterKThenPlayContinues) {
    test::ServerFixture server;
    const QString dir = scratch("pause");
    const QString address = "127.0.0.1:" + QString::number(server.port());
    QString errors;
    const int rc = runClient(
        {"--headless", address, "--token", QString::fromStdString(server.token()), "--play", "8",
         "--series", "5", "--pause-after", "2", "--codec", "raw", "--stats", dir + "/stats.json"},
        &errors);
    ASSERT_EQ(rc, 0) << errors.toStdString();
    QFile file(dir + "/stats.json");
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QJsonArray cams =
        QJsonDocument::fromJson(file.readAll()).object()["camera_indices"].toArray();
    // refresh, the play frames shown before the pause, the pause still (same camera as the
    // frame on screen), then consecutive cameras again.
    ASSERT_GE(cams.size(), 4);
    int stills = 0;
    for (int i = 1; i < cams.size(); ++i) {
        const int d = cams[i].toInt() - cams[i - 1].toInt();
        EXPECT_TRUE(d == 1 || d == 0) << "camera jump at " << i;
        stills += d == 0;
    }
    EXPECT_EQ(stills, 1) << "exactly one repeated camera: the pause still";
}

TEST_F(HeadlessClient, WrongTokenExitsNonZeroWithOneLine) {
    test::ServerFixture server;
    QString errors;
    const int rc = runClient(
        {"--headless", "127.0.0.1:" + QString::number(server.port()), "--token", "wrong"}, &errors);
    EXPECT_NE(rc, 0);
    EXPECT_GT(rc, 0);
    EXPECT_TRUE(errors.contains("refused")) << errors.toStdString();
    EXPECT_EQ(errors.trimmed().count('\n'), 0) << errors.toStdString();
}

TEST_F(HeadlessClient, ServerErrorsMakeTheScriptFailAfterWritingStats) {
    ServerLimits limits = test::ServerFixture::testLimits();
    limits.maxPendingFrames = 2; // a series of 5 is refused with TooManyPendingFrames
    test::ServerFixture server(60, limits);
    const QString dir = scratch("server-error");
    QString errors;
    const int rc = runClient({"--headless", "127.0.0.1:" + QString::number(server.port()),
                              "--token", QString::fromStdString(server.token()), "--play", "5",
                              "--series", "5", "--stats", dir + "/stats.json"},
                             &errors);
    EXPECT_GT(rc, 0) << errors.toStdString();
    EXPECT_TRUE(errors.contains("the server reported 1 error(s); the first: server error"))
        << errors.toStdString();
    EXPECT_TRUE(errors.contains("frames pending")) << errors.toStdString();
    QFile file(dir + "/stats.json");
    ASSERT_TRUE(file.open(QIODevice::ReadOnly)) << "the stats are written all the same";
    EXPECT_EQ(QJsonDocument::fromJson(file.readAll()).object()["frames_received"].toInt(), 1);
}

TEST_F(HeadlessClient, BadOptionsExitWithInputError) {
    QString errors;
    EXPECT_EQ(runClient({"--headless", "nowhere", "--token", "t"}, &errors), 2);
    EXPECT_EQ(runClient({"--headless", "127.0.0.1:1", "--token", "t", "--codec", "gif"}, &errors),
              2);
}

} // namespace
} // namespace wvc
