/// @file WebBench.cxx
/// @brief `wvc-bench web --study DIR [--frames N] [--rounds R] [--codec C]`: the browser
/// viewer (headless Chromium, bench/WebBenchBrowser.mjs) against the Qt headless client
/// (wvc-client --headless), one after the other, in turns, against one wvc-server with a
/// web port: the same server, study, codec, frame size and play length. Prints each
/// round, the medians and the two acceptance figures of issue 16 (each the median over the
/// rounds of the figure of a round's two runs): browser fps / Qt fps (>= 0.9) and the
/// difference of the median command-to-frame waits (<= +10 ms). With `--cores split` (the
/// default) the server runs on the first half of the machine's cores and each client on the
/// rest (taskset): a handheld is a device of its own, so neither client's decoding and
/// painting is taken from the server's renderer, as it would be with `--cores shared`.

#include "BenchRegistry.h"

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"

#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <unistd.h>

namespace wvc::bench {
namespace {

constexpr const char* kUsage =
    "usage: wvc-bench web --study DIR [--frames N] [--rounds R] [--codec jpeg|png]\n"
    "                     [--cores split|shared] [--web-node DIR] [--json FILE]\n"
    "The browser viewer (headless Chromium) and the Qt headless client in turns, R rounds\n"
    "each (default 3), each playing N frames (default 60) from one wvc-server --web-port:\n"
    "frames per second and the median wait from a play command to its first frame shown.\n"
    "--cores split (default): the server on the first half of the cores, the client on the\n"
    "rest, as a handheld is a device of its own; shared: all of them for both.\n"
    "--web-node: the folder holding node_modules/puppeteer-core (scripts/web-test-deps.sh).";

/// @brief `wvc-bench web` options.
struct WebBenchOptions {
    std::string studyDir;
    int frames = 60;
    int rounds = 3;
    std::string codec = "jpeg";
    std::string cores = "split";
    std::string webNode = WVC_WEB_NODE_DEFAULT;
    std::string json;
    bool help = false;
};

WebBenchOptions parseOptions(int argc, char** argv) {
    WebBenchOptions o;
    CLI::App app("wvc-bench web");
    cli::configure(app);
    app.add_option("--study", o.studyDir);
    app.add_option("--frames", o.frames)->check(CLI::Range(5, 10000));
    app.add_option("--rounds", o.rounds)->check(CLI::Range(1, 50));
    app.add_option("--codec", o.codec);
    app.add_option("--cores", o.cores);
    app.add_option("--web-node", o.webNode);
    app.add_option("--json", o.json);
    cli::Wording w;
    w.usage = kUsage;
    w.unknownOption = w.extraArgument = "unknown option '%s'";
    w.missingValue = w.unknownLast = "option %s needs a value";
    if (!cli::parse(app, std::vector<std::string>(argv + 1, argv + argc), w)) {
        o.help = true;
        return o;
    }
    if (o.codec != "jpeg" && o.codec != "png")
        throw InputError("--codec needs jpeg or png (what the browser decodes), not '" + o.codec +
                         "'");
    if (o.cores != "split" && o.cores != "shared")
        throw InputError("--cores needs split or shared, not '" + o.cores + "'");
    if (o.studyDir.empty())
        throw InputError(kUsage);
    return o;
}

/// @brief Which cores the server and the clients run on (taskset's lists; empty: all).
struct CoreSplit {
    QString server;
    QString client;
};

CoreSplit coreSplit(const WebBenchOptions& o) {
    const long cores = ::sysconf(_SC_NPROCESSORS_ONLN);
    if (o.cores != "split" || cores < 2)
        return {};
    const long half = cores / 2;
    const auto range = [](long first, long last) {
        return first == last ? QString::number(first) : QString("%1-%2").arg(first).arg(last);
    };
    return {range(0, half - 1), range(half, cores - 1)};
}

/// `program args` on the cores `cpus` (taskset -c; as it is when `cpus` is empty).
void startOn(QProcess& p, const QString& cpus, const QString& program, const QStringList& args) {
    if (cpus.isEmpty())
        p.start(program, args);
    else
        p.start("taskset", QStringList{"-c", cpus, program} + args);
}

std::string ownFolder() {
    return std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
}

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

/// @brief wvc-server with a web port: both of its lines parsed.
class WebBenchServer {
public:
    WebBenchServer(const WebBenchOptions& o, const std::string& scratch, const QString& cpus) {
        process_.setStandardErrorFile(QString::fromStdString(scratch + "/server-stderr.txt"));
        startOn(process_, cpus, QString::fromStdString(ownFolder() + "/wvc-server"),
                {QString::fromStdString(o.studyDir), "--port", "0", "--web-port", "0"});
        const QRegularExpressionMatch ready =
            QRegularExpression("^listening on (\\S+):(\\d+) token (\\S+)$").match(nextLine());
        const QString web = nextLine();
        if (!ready.hasMatch() || !web.startsWith("web viewer at "))
            throw IoError("wvc-server did not start: " + readFile(scratch + "/server-stderr.txt"));
        port = static_cast<std::uint16_t>(ready.captured(2).toUInt());
        token = ready.captured(3).toStdString();
        url = web.mid(int(std::string("web viewer at ").size())).toStdString();
    }
    ~WebBenchServer() {
        process_.terminate();
        if (!process_.waitForFinished(10000))
            process_.kill();
        process_.waitForFinished(5000);
    }
    std::uint16_t port = 0;
    std::string token;
    std::string url;

private:
    QString nextLine() {
        for (int waited = 0; !process_.canReadLine() && waited < 240; ++waited)
            if (!process_.waitForReadyRead(500) && process_.state() != QProcess::Running)
                break;
        return QString::fromUtf8(process_.readLine()).trimmed();
    }
    QProcess process_;
};

/// @brief What one client's run measured.
struct ClientRun {
    double fps = 0;
    double medianWaitMs = 0;
    std::size_t framesShown = 0;
    bool inOrder = true;
};

double median(std::vector<double> v) {
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

bool increasingByOne(const nlohmann::json& indices) {
    for (std::size_t i = 1; i < indices.size(); ++i)
        if (indices[i].get<long>() != indices[i - 1].get<long>() + 1)
            return false;
    return true;
}

void runProcess(const QString& cpus, const QString& program, const QStringList& args,
                const QProcessEnvironment& env, const std::string& what) {
    QProcess p;
    p.setProcessEnvironment(env);
    p.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    p.setStandardOutputFile(QProcess::nullDevice());
    startOn(p, cpus, program, args);
    if (!p.waitForStarted(10000) || !p.waitForFinished(600000) || p.exitCode() != 0)
        throw IoError(what + " failed (exit " + std::to_string(p.exitCode()) + ")");
}

ClientRun runQt(const WebBenchOptions& o, const WebBenchServer& s, const std::string& scratch,
                const QString& cpus) {
    const std::string stats = scratch + "/qt-stats.json";
    runProcess(cpus, QString::fromStdString(ownFolder() + "/wvc-client"),
               {"--headless", QString::fromStdString("127.0.0.1:" + std::to_string(s.port)),
                "--token", QString::fromStdString(s.token), "--play", QString::number(o.frames),
                "--codec", QString::fromStdString(o.codec), "--stats",
                QString::fromStdString(stats)},
               QProcessEnvironment::systemEnvironment(), "wvc-client --headless");
    const nlohmann::json j = nlohmann::json::parse(readFile(stats));
    ClientRun run;
    run.fps = j.at("fps").get<double>();
    std::vector<double> waits;
    for (const auto& w : j.at("series_wait_s"))
        waits.push_back(w.get<double>() * 1000.0);
    run.medianWaitMs = median(waits);
    run.framesShown = j.at("frame_indices").size();
    run.inOrder = increasingByOne(j.at("frame_indices"));
    return run;
}

ClientRun runBrowser(const WebBenchOptions& o, const WebBenchServer& s, const std::string& scratch,
                     const QString& cpus) {
    const std::string out = scratch + "/browser-stats.json";
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("WVC_WEB_NODE", QString::fromStdString(o.webNode));
    const std::string url = s.url + "&codec=" + o.codec;
    runProcess(cpus, "node",
               {WVC_WEB_BENCH_SCRIPT, QString::fromStdString(url), QString::number(o.frames),
                QString::fromStdString(out)},
               env, "the browser (node WebBenchBrowser.mjs)");
    const nlohmann::json j = nlohmann::json::parse(readFile(out));
    ClientRun run;
    run.fps = j.at("fps").get<double>();
    run.medianWaitMs = median(j.at("seriesWaitMs").get<std::vector<double>>());
    run.framesShown = j.at("frameIndices").size();
    run.inOrder = increasingByOne(j.at("frameIndices"));
    return run;
}

void printRound(int round, const char* who, const ClientRun& r) {
    std::printf("round %d %-8s %7.2f fps  median wait %7.1f ms  %zu frames%s\n", round, who, r.fps,
                r.medianWaitMs, r.framesShown, r.inOrder ? "" : "  OUT OF ORDER");
}

/// The two runs of a round are next to each other in time, so their ratio and difference
/// see the same machine load; the medians over rounds are the figures (and the medians of
/// each client's own figures beside them).
nlohmann::json summarize(const WebBenchOptions& o, const std::vector<ClientRun>& qt,
                         const std::vector<ClientRun>& web) {
    std::vector<double> qtFps, webFps, qtWait, webWait, ratios, differences;
    bool inOrder = true;
    for (std::size_t i = 0; i < qt.size() && i < web.size(); ++i) {
        qtFps.push_back(qt[i].fps);
        webFps.push_back(web[i].fps);
        qtWait.push_back(qt[i].medianWaitMs);
        webWait.push_back(web[i].medianWaitMs);
        ratios.push_back(qt[i].fps > 0 ? web[i].fps / qt[i].fps : 0.0);
        differences.push_back(web[i].medianWaitMs - qt[i].medianWaitMs);
        inOrder = inOrder && qt[i].inOrder && web[i].inOrder;
    }
    nlohmann::json j;
    j["frames"] = o.frames;
    j["rounds"] = o.rounds;
    j["codec"] = o.codec;
    j["cores"] = o.cores;
    j["qt_fps"] = median(qtFps);
    j["browser_fps"] = median(webFps);
    j["qt_median_wait_ms"] = median(qtWait);
    j["browser_median_wait_ms"] = median(webWait);
    j["fps_ratio"] = median(ratios);
    j["fps_ratio_per_round"] = ratios;
    j["wait_difference_ms"] = median(differences);
    j["wait_difference_ms_per_round"] = differences;
    j["frames_in_order"] = inOrder;
    return j;
}

int runWebBench(int argc, char** argv) {
    const WebBenchOptions o = parseOptions(argc, argv);
    if (o.help)
        return 0;
    const std::string scratch =
        (std::filesystem::temp_directory_path() / ("wvc-bench-web-" + std::to_string(::getpid())))
            .string();
    std::filesystem::create_directories(scratch);
    std::vector<ClientRun> qt, web;
    {
        const CoreSplit split = coreSplit(o);
        WebBenchServer server(o, scratch, split.server);
        std::printf(
            "wvc-server %s, %d frames per run, codec %s, cores: %s\n", server.url.c_str(), o.frames,
            o.codec.c_str(),
            split.server.isEmpty()
                ? "shared"
                : ("server " + split.server + ", client " + split.client).toStdString().c_str());
        for (int round = 1; round <= o.rounds; ++round) {
            const bool browserFirst = round % 2 == 0; // in turns: neither always runs first
            for (int turn = 0; turn < 2; ++turn) {
                if ((turn == 0) == browserFirst) {
                    web.push_back(runBrowser(o, server, scratch, split.client));
                    printRound(round, "browser", web.back());
                } else {
                    qt.push_back(runQt(o, server, scratch, split.client));
                    printRound(round, "Qt", qt.back());
                }
            }
        }
    }
    std::filesystem::remove_all(scratch);
    const nlohmann::json j = summarize(o, qt, web);
    std::printf("medians of %d rounds: Qt %.2f fps, browser %.2f fps; Qt wait %.1f ms, "
                "browser wait %.1f ms\n",
                o.rounds, j["qt_fps"].get<double>(), j["browser_fps"].get<double>(),
                j["qt_median_wait_ms"].get<double>(), j["browser_median_wait_ms"].get<double>());
    std::printf("browser fps / Qt fps, median of the rounds' ratios: %.3f (target >= 0.9)\n",
                j["fps_ratio"].get<double>());
    std::printf("browser - Qt median command-to-frame wait, median of the rounds: %+.1f ms "
                "(target <= +10 ms)\n",
                j["wait_difference_ms"].get<double>());
    if (!o.json.empty())
        std::ofstream(o.json) << j.dump(2) << "\n";
    return j["frames_in_order"].get<bool>() ? 0 : 1;
}

} // namespace

WVC_BENCH("web", "the browser viewer (headless Chromium) vs the Qt headless client: fps, latency",
          runWebBench);

} // namespace wvc::bench
