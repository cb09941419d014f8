/// @file PacsBench.cxx
/// @brief `wvc-bench pacs [--size full|medium|small] [--runs N] [--nagle]`: retrieving one
/// phantom series from a real local Orthanc with `wvc-pacs get` (C-GET, and C-MOVE to wvc's
/// storage SCP) against downloading the same series from Orthanc's REST archive endpoint
/// with curl, alternated in one run; prints the medians and the ratio.

#include "BenchOptions.h"
#include "BenchRegistry.h"

#include "wvc/core/Error.h"
#include "wvc/pacs/LocalOrthanc.h"
#include "wvc/phantom/Phantom.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// Wall seconds of a program run to its end; throws when it fails.
double timedRun(const std::vector<std::string>& argv) {
    std::vector<char*> args;
    for (const std::string& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    const auto start = Clock::now();
    pid_t pid = -1;
    const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0)
        throw wvc::IoError("cannot run " + argv[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    const double s = std::chrono::duration<double>(Clock::now() - start).count();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw wvc::IoError(argv[0] + " failed (status " + std::to_string(status) + ")");
    return s;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

std::uintmax_t bytesUnder(const fs::path& p) {
    std::uintmax_t total = 0;
    std::error_code ec;
    if (fs::is_regular_file(p, ec))
        return fs::file_size(p, ec);
    for (const auto& e : fs::recursive_directory_iterator(p, ec))
        if (e.is_regular_file(ec))
            total += e.file_size(ec);
    return total;
}

std::string wvcPacs() {
    char self[4096] = {};
    const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
    return n > 0 ? (fs::path(std::string(self, std::size_t(n))).parent_path() / "wvc-pacs").string()
                 : "wvc-pacs";
}

/// @brief The medians of one method.
struct Timing {
    std::vector<double> seconds;
    std::uintmax_t bytes = 0;
};

void print(const char* name, const Timing& t, double baseline) {
    const double m = median(t.seconds);
    std::printf("  %-38s %7.2f s  (runs:", name, m);
    for (double s : t.seconds)
        std::printf(" %.2f", s);
    std::printf(")  %6.1f MB  %5.2fx REST\n", double(t.bytes) / 1e6, m / baseline);
}

int runPacsBench(int argc, char** argv) {
    const wvc::bench::PacsBenchOptions args =
        wvc::bench::parsePacsBenchOptions(std::vector<std::string>(argv + 1, argv + argc));
    if (args.help) // the usage was printed
        return 0;
    const fs::path dir =
        fs::temp_directory_path() / ("wvc-bench-pacs-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    wvc::Phantom phantom = wvc::generatePhantom({args.size, 1});
    wvc::writePhantomDicom(phantom, (dir / "series").string());
    const wvc::PhantomTruth t = phantom.truth;
    phantom = {};
    wvc::pacs::LocalOrthancOptions options;
    options.tcpNoDelay = !args.nagle;
    options.parentFolder = dir.string();
    wvc::pacs::LocalOrthanc orthanc(options);
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(dir / "series"))
        files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    const std::string id = orthanc.seriesOfInstance(orthanc.upload(files).front());
    const std::string uid = orthanc.seriesUid(id);
    std::printf("series %s: %d slices of %dx%d (%zu files, %.1f MB) in Orthanc %s (%s)\n",
                uid.c_str(), t.dims[2], t.dims[0], t.dims[1], files.size(),
                double(bytesUnder(dir / "series")) / 1e6, orthanc.node().text().c_str(),
                args.nagle ? "as Debian ships it: Nagle's algorithm on"
                           : "TCP_NODELAY=1, as Orthanc's own builds");
    Timing get, move, rest, raw;
    std::vector<std::string> rawArgs{"curl", "-sf"}; // every instance's file, one connection
    for (const std::string& instance : orthanc.instancesOf(id)) {
        rawArgs.push_back("http://127.0.0.1:" + std::to_string(orthanc.httpPort()) + "/instances/" +
                          instance + "/file");
        rawArgs.push_back("-o");
        rawArgs.push_back(instance + ".dcm");
    }
    const std::string node = orthanc.node().text();
    const std::string url =
        "http://127.0.0.1:" + std::to_string(orthanc.httpPort()) + "/series/" + id + "/archive";
    for (int r = 0; r < args.runs; ++r) {
        const fs::path g = dir / ("get" + std::to_string(r)),
                       m = dir / ("move" + std::to_string(r)),
                       z = dir / ("rest" + std::to_string(r) + ".zip");
        get.seconds.push_back(
            timedRun({wvcPacs(), "get", "--pacs", node, "--series", uid, "-o", g.string()}));
        rest.seconds.push_back(timedRun({"curl", "-sf", "-o", z.string(), url}));
        const fs::path f = dir / ("files" + std::to_string(r));
        fs::create_directories(f);
        std::vector<std::string> inFolder = rawArgs;
        for (std::size_t k = 3; k < inFolder.size(); k += 3)
            inFolder[k + 1] = (f / inFolder[k + 1]).string();
        raw.seconds.push_back(timedRun(inFolder));
        move.seconds.push_back(
            timedRun({wvcPacs(), "get", "--pacs", node, "--series", uid, "-o", m.string(),
                      "--move-port", std::to_string(orthanc.wvcMovePort())}));
        get.bytes = bytesUnder(g);
        move.bytes = bytesUnder(m);
        rest.bytes = bytesUnder(z);
        raw.bytes = bytesUnder(f);
        std::error_code ec;
        fs::remove_all(f, ec);
        fs::remove_all(g, ec);
        fs::remove_all(m, ec);
        fs::remove(z, ec);
    }
    const double baseline = median(rest.seconds);
    std::printf("retrieving the series, median of %d alternated runs:\n", args.runs);
    print("REST /series/{id}/archive (curl)", rest, baseline);
    print("REST /instances/{id}/file each (curl)", raw, baseline);
    print("wvc-pacs get (C-GET)", get, baseline);
    print("wvc-pacs get --move-port (C-MOVE)", move, baseline);
    const double ratio = median(get.seconds) / baseline;
    std::printf("wvc-pacs get takes %.2fx the REST download: %s (target: within 1.5x)\n", ratio,
                ratio <= 1.5 ? "met" : "NOT met");
    orthanc.stop();
    std::error_code ec;
    fs::remove_all(dir, ec);
    return 0;
}

} // namespace

WVC_BENCH("pacs", "a series from a local Orthanc: wvc-pacs get (C-GET, C-MOVE) vs its REST archive",
          runPacsBench);
