// End to end with both real programs: wvc-server (real rendering of the small phantom study,
// ctest fixture small_study) and the scripted client `wvc-client --headless`.
#include "ServerProcess.h"

#include <QCoreApplication>
#include <QProcess>
#include <QProcessEnvironment>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

using namespace wvc::test;

namespace {

/// @brief One finished wvc-client run.
struct ClientRun {
    int exitCode = -1;
    std::string output;
    nlohmann::json stats;
};

QProcess* startClient(const std::vector<std::string>& args) {
    auto* p = new QProcess;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    p->setProcessEnvironment(env);
    p->setProcessChannelMode(QProcess::MergedChannels);
    QStringList list;
    for (const std::string& a : args)
        list << QString::fromStdString(a);
    const std::filesystem::path bin = std::getenv("WVC_BIN_DIR");
    p->start(QString::fromStdString((bin / "wvc-client").string()), list);
    return p;
}

ClientRun finish(QProcess* p, const std::string& statsPath) {
    ClientRun run;
    if (p->waitForFinished(120000) && p->exitStatus() == QProcess::NormalExit)
        run.exitCode = p->exitCode();
    run.output = p->readAll().toStdString();
    delete p;
    std::ifstream in(statsPath);
    if (in)
        run.stats = nlohmann::json::parse(in, nullptr, false);
    return run;
}

} // namespace

class ServerClientEndToEnd : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        if (!smallStudyDir().empty())
            server_ = std::make_unique<ServerProcess>(
                smallStudyDir(), std::vector<std::string>{"--port", "0"}, scratchDir("client"));
    }
    static void TearDownTestSuite() {
        if (server_) {
            EXPECT_EQ(server_->terminate(), 0);
        }
        server_.reset();
    }
    void SetUp() override {
        if (smallStudyDir().empty())
            GTEST_SKIP() << "the small_study fixture (test-data/small-study) is missing";
        ASSERT_TRUE(server_ && server_->ok()) << (server_ ? server_->log() : "");
    }
    /// Runs wvc-client --headless against the server with `args` and --stats.
    static ClientRun client(const std::vector<std::string>& args, const std::string& name) {
        return finish(startClient(clientArgs(args, name)), statsPath(name));
    }
    static std::vector<std::string> clientArgs(std::vector<std::string> args,
                                               const std::string& name) {
        std::vector<std::string> all = {
            "--headless", "127.0.0.1:" + std::to_string(server_->port()),
            "--token",    server_->token(),
            "--stats",    statsPath(name)};
        all.insert(all.end(), args.begin(), args.end());
        return all;
    }
    static std::string statsPath(const std::string& name) {
        static const std::string dir = scratchDir("client-stats");
        return dir + "/" + name + ".json";
    }
    static std::unique_ptr<ServerProcess> server_;
};

std::unique_ptr<ServerProcess> ServerClientEndToEnd::server_;

TEST_F(ServerClientEndToEnd, SeriesArriveInOrder) {
    const ClientRun run =
        client({"--play", "10", "--series", "5", "--codec", "jpeg", "--size", "half"}, "play");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    ASSERT_TRUE(run.stats.is_object()) << run.output;
    EXPECT_EQ(run.stats["frames_received"].get<int>(), 11); // the first refresh + 10
    const auto indices = run.stats["frame_indices"].get<std::vector<int>>();
    ASSERT_EQ(indices.size(), 11u);
    for (std::size_t i = 1; i < indices.size(); ++i)
        EXPECT_EQ(indices[i], indices[i - 1] + 1);
    EXPECT_GT(run.stats["bytes_image"].get<long long>(), 0);
    EXPECT_GT(run.stats["bytes_vector"].get<long long>(), 0);
}

TEST_F(ServerClientEndToEnd, PauseThenPlayContinuesAtTheNextCamera) {
    const ClientRun run =
        client({"--play", "10", "--series", "5", "--pause-after", "3", "--codec", "jpeg"}, "pause");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const auto cams = run.stats["camera_indices"].get<std::vector<int>>();
    // refresh (0), three played (1..3), the pause still at 3, then 4 onwards.
    ASSERT_GE(cams.size(), 6u) << run.output;
    EXPECT_EQ(cams[3], 3);
    EXPECT_EQ(cams[4], 3);
    for (std::size_t i = 5; i < cams.size(); ++i)
        EXPECT_EQ(cams[i], cams[i - 1] + 1);
}

TEST_F(ServerClientEndToEnd, FigureSevenDragGivesTwentyOneFrames) {
    const ClientRun run =
        client({"--drag", "85,415;110,280;247,130;383,115", "--codec", "raw"}, "drag");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(run.stats["frames_received"].get<int>(), 1 + 21);
}

TEST_F(ServerClientEndToEnd, TwoClientsWithDifferentCodecsAtOnce) {
    QProcess* a = startClient(clientArgs({"--play", "5", "--codec", "png", "--size", "half"}, "a"));
    QProcess* b = startClient(clientArgs({"--play", "5", "--codec", "ccc", "--size", "half"}, "b"));
    const ClientRun ra = finish(a, statsPath("a"));
    const ClientRun rb = finish(b, statsPath("b"));
    ASSERT_EQ(ra.exitCode, 0) << ra.output;
    ASSERT_EQ(rb.exitCode, 0) << rb.output;
    EXPECT_EQ(ra.stats["frames_received"].get<int>(), 6);
    EXPECT_EQ(rb.stats["frames_received"].get<int>(), 6);
}

TEST_F(ServerClientEndToEnd, WrongTokenIsRefused) {
    std::vector<std::string> args = {"--headless", "127.0.0.1:" + std::to_string(server_->port()),
                                     "--token",    "wrong",
                                     "--play",     "1"};
    const ClientRun run = finish(startClient(args), "");
    EXPECT_NE(run.exitCode, 0);
    EXPECT_NE(run.output.find("refused"), std::string::npos) << run.output;
    EXPECT_NE(server_->log().find("wrong access token"), std::string::npos);
}

TEST(ServerViewerDefaults, CommandLineDefaultsReplaceWhatTheViewerAsked) {
    if (smallStudyDir().empty())
        GTEST_SKIP() << "the small_study fixture (test-data/small-study) is missing";
    ServerProcess server(smallStudyDir(),
                         {"--port", "0", "--viewer-codec", "png", "--viewer-size", "half"},
                         scratchDir("viewer-defaults"));
    ASSERT_TRUE(server.ok()) << server.log();
    const std::string stats = scratchDir("viewer-defaults-stats") + "/run.json";
    const ClientRun run =
        finish(startClient({"--headless", "127.0.0.1:" + std::to_string(server.port()), "--token",
                            server.token(), "--stats", stats, "--play", "3", "--codec", "jpeg",
                            "--size", "full"}),
               stats);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(run.stats["codec_frames"], nlohmann::json({{"png", 4}})) << run.stats.dump();
    EXPECT_EQ(run.stats["half_frames"].get<int>(), 4);
    EXPECT_EQ(run.stats["full_frames"].get<int>(), 0);
    EXPECT_EQ(server.terminate(), 0);
}

TEST(ServerViewerDefaults, UnknownCodecOrSizeIsRefusedWithOneLine) {
    const std::filesystem::path bin = std::getenv("WVC_BIN_DIR");
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"--viewer-codec", "webp"},
          std::vector<std::string>{"--viewer-size", "huge"}}) {
        QProcess p;
        p.setProcessChannelMode(QProcess::MergedChannels);
        QStringList list{"/nonexistent-study"};
        for (const std::string& a : args)
            list << QString::fromStdString(a);
        p.start(QString::fromStdString((bin / "wvc-server").string()), list);
        ASSERT_TRUE(p.waitForFinished(30000));
        const std::string out = p.readAll().toStdString();
        EXPECT_EQ(p.exitStatus(), QProcess::NormalExit);
        EXPECT_NE(p.exitCode(), 0) << out;
        EXPECT_NE(out.find(args[0] + " needs"), std::string::npos) << out;
        EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
    }
}

TEST(ServerStart, WithoutADisplayItFailsAtStartWithOneLine) {
    if (smallStudyDir().empty())
        GTEST_SKIP() << "the small_study fixture (test-data/small-study) is missing";
    const std::filesystem::path bin = std::getenv("WVC_BIN_DIR");
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");
    p.setProcessEnvironment(env);
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(QString::fromStdString((bin / "wvc-server").string()),
            {QString::fromStdString(smallStudyDir()), "--port", "0"});
    ASSERT_TRUE(p.waitForFinished(60000)) << "a server that cannot render must not wait";
    const std::string out = p.readAll().toStdString();
    EXPECT_EQ(p.exitStatus(), QProcess::NormalExit) << out;
    EXPECT_NE(p.exitCode(), 0) << out;
    EXPECT_NE(out.find("no X display"), std::string::npos) << out;
    EXPECT_EQ(out.find("listening on"), std::string::npos) << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
}
