/// @file LoadBench.cxx
/// @brief `wvc-bench load --study DIR --clients N --seconds S [--profile P] [--pipelined]
/// [-o FILE.json]`: N real viewer sessions against the real wvc-server (its own process),
/// optionally each through its own simulated link; reports the aggregate frame rate, the
/// per-client minimum and maximum (fairness), the command-to-first-frame latency (p50, p99)
/// and the server's resident memory over time.

#include "BenchOptions.h"
#include "BenchRegistry.h"
#include "LoadBenchClients.h"
#include "LoadBenchServer.h"
#include "PaperBenchLink.h"

#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTimer>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <unistd.h>

namespace wvc::bench {
namespace {

double nowS() {
    static QElapsedTimer clock = [] {
        QElapsedTimer t;
        t.start();
        return t;
    }();
    return clock.nsecsElapsed() / 1e9;
}

/// Runs the event loop until `until` (seconds of nowS()) or `stop()`; calls `tick` about
/// every `tickS`. It sleeps while nothing happens (a 20 ms timer wakes it to look at the
/// clock): a spinning loop would take a core from the server it measures.
void pump(double until, const std::function<bool()>& stop = {},
          const std::function<void()>& tick = {}, double tickS = 0.5) {
    QTimer wake;
    wake.start(20);
    double nextTick = nowS();
    while (nowS() < until && !(stop && stop())) {
        QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents);
        if (tick && nowS() >= nextTick) {
            tick();
            nextTick += tickS;
        }
    }
}

double percentile(std::vector<double> v, double p) {
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t rank = static_cast<std::size_t>(std::ceil(p * v.size()));
    return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}

/// @brief Everything one run measured.
struct LoadRun {
    std::vector<LoadClientResult> clients;
    RssSeries rss;
    double windowS = 0;
    int serverExit = -1;
};

LoadRun measure(const LoadBenchOptions& o, const std::string& scratch) {
    LoadRun run;
    LoadBenchServer server(o.studyDir, scratch);
    std::unique_ptr<LinkRelay> relay;
    if (!o.profile.empty())
        relay = std::make_unique<LinkRelay>(*linkProfile(o.profile), "127.0.0.1", server.port());
    ViewerSettings base;
    base.host = "127.0.0.1";
    base.port = relay ? relay->port() : server.port();
    base.token = server.token();
    base.codec = CodecId::Jpeg;
    base.sizeMode = protocol::FrameSizeMode::Half;
    base.pipelined = o.pipelined;
    if (relay) // a profile that models the device as well (pda)
        base.deviceFrameMs = static_cast<int>(relay->profile().deviceFrameS * 1000 + 0.5);
    LoadClients clients(o.clients, base);
    pump(nowS() + 120, [&] { return clients.allPlaying() || clients.anyFailed(); });
    if (!clients.allPlaying() && !clients.anyFailed())
        throw IoError("not every client got a frame within 120 s");
    pump(nowS() + o.warmupS, [&] { return clients.anyFailed(); });
    const double start = nowS();
    clients.startWindow();
    pump(start + o.seconds, {}, [&] {
        run.rss.samples.push_back({nowS() - start, server.rssMiB()});
    });
    clients.endWindow();
    run.windowS = nowS() - start;
    run.clients = clients.results();
    clients.stop();
    pump(nowS() + 0.5);
    run.serverExit = server.stop();
    return run;
}

nlohmann::json report(const LoadBenchOptions& o, const LoadRun& run) {
    double total = 0, low = 1e300, high = 0;
    std::vector<double> waits;
    int failures = 0, serverErrors = 0;
    nlohmann::json perClient = nlohmann::json::array();
    for (const LoadClientResult& c : run.clients) {
        total += c.frames;
        low = std::min(low, c.fps);
        high = std::max(high, c.fps);
        waits.insert(waits.end(), c.waitS.begin(), c.waitS.end());
        failures += c.failure.empty() ? 0 : 1;
        serverErrors += c.serverErrors;
        perClient.push_back({{"address", c.address},
                             {"frames", c.frames},
                             {"fps", c.fps},
                             {"series", c.waitS.size()},
                             {"server_errors", c.serverErrors},
                             {"failure", c.failure}});
    }
    nlohmann::json rss = nlohmann::json::array();
    for (const auto& [t, mib] : run.rss.samples)
        rss.push_back({t, mib});
    return {{"clients", o.clients},
            {"seconds", run.windowS},
            {"profile", o.profile.empty() ? "loopback" : o.profile},
            {"pipelined", o.pipelined},
            {"aggregate_fps", run.windowS > 0 ? total / run.windowS : 0.0},
            {"client_fps_min", low},
            {"client_fps_max", high},
            {"fairness", high > 0 ? low / high : 0.0},
            {"first_frame_s_p50", percentile(waits, 0.50)},
            {"first_frame_s_p99", percentile(waits, 0.99)},
            {"series", waits.size()},
            {"rss_mib_start", run.rss.at(0.0)},
            {"rss_mib_half", run.rss.at(0.5)},
            {"rss_mib_end", run.rss.at(1.0)},
            {"rss_growth_last_half", run.rss.lastHalfGrowth()},
            {"rss_mib", rss},
            {"client_failures", failures},
            {"server_error_reports", serverErrors},
            {"server_exit_code", run.serverExit},
            {"per_client", perClient}};
}

void print(const nlohmann::json& j) {
    char line[256];
    std::cout << "wvc-bench load: " << j["clients"] << " clients, " << j["seconds"].get<double>()
              << " s measured, link " << j["profile"].get<std::string>()
              << ", jpeg half frames, series of 5, "
              << (j["pipelined"].get<bool>() ? "pipelined" : "the paper's client") << "\n";
    std::snprintf(line, sizeof line, "aggregate              %.1f fps\n",
                  j["aggregate_fps"].get<double>());
    std::cout << line;
    std::snprintf(line, sizeof line,
                  "per client             min %.2f, max %.2f fps (fairness %.2f)\n",
                  j["client_fps_min"].get<double>(), j["client_fps_max"].get<double>(),
                  j["fairness"].get<double>());
    std::cout << line;
    std::snprintf(line, sizeof line, "command to first frame p50 %.3f s, p99 %.3f s (%zu series)\n",
                  j["first_frame_s_p50"].get<double>(), j["first_frame_s_p99"].get<double>(),
                  j["series"].get<std::size_t>());
    std::cout << line;
    std::snprintf(
        line, sizeof line,
        "server RSS             %.1f MiB at the start, %.1f at half time, %.1f at the end "
        "(growth over the last half %.1f %%)\n",
        j["rss_mib_start"].get<double>(), j["rss_mib_half"].get<double>(),
        j["rss_mib_end"].get<double>(), 100 * j["rss_growth_last_half"].get<double>());
    std::cout << line;
    std::cout << "errors                 " << j["client_failures"] << " client failure(s), "
              << j["server_error_reports"] << " server error report(s); server exit code "
              << j["server_exit_code"] << "\n";
}

int runLoad(int argc, char** argv) {
    const LoadBenchOptions options =
        parseLoadBenchOptions(std::vector<std::string>(argv + 1, argv + argc));
    if (options.help)
        return 0;

    int qargc = 1;
    char* qargv[] = {argv[0], nullptr};
    QCoreApplication app(qargc, qargv);
    const std::string scratch =
        (std::filesystem::temp_directory_path() / ("wvc-bench-load-" + std::to_string(::getpid())))
            .string();
    LoadRun run = measure(options, scratch);
    std::filesystem::remove_all(scratch);
    const nlohmann::json j = report(options, run);
    print(j);
    for (const LoadClientResult& c : run.clients)
        if (!c.failure.empty())
            std::cerr << "wvc-bench load: client " << c.address << ": " << c.failure << "\n";
    if (!options.output.empty())
        writeFileAtomically(options.output, j.dump(2) + "\n");
    const bool clean =
        j["client_failures"] == 0 && j["server_error_reports"] == 0 && j["server_exit_code"] == 0;
    return clean ? 0 : 1;
}

} // namespace
} // namespace wvc::bench

WVC_BENCH("load", "N real viewers against the real server: fps, fairness, latency, RSS",
          wvc::bench::runLoad);
