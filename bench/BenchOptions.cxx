/// @file BenchOptions.cxx
/// @brief The subcommands' options parsed with wvc_cli, worded as each subcommand words them.

#include "BenchOptions.h"

#include "PaperBenchLink.h"

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"

#include <algorithm>
#include <cstdlib>

namespace wvc::bench {

namespace {

const char* const kComposeUsage = "usage: wvc-bench compose --study DIR [--frames N]";
const char* const kDistanceUsage = "usage: wvc-bench distance [--size full|medium] [--threads N]";
const char* const kEndoscopicUsage = "usage: wvc-bench endoscopic --study DIR [--frames N] "
                                     "[--cpu-frames M] [--save DIR] [--wvc-only]";
const char* const kPaperUsage = "usage: wvc-bench paper --study STUDY_DIR -o OUT_DIR "
                                "[--profile paper|80211b|80211n|pda] [--quick] [--frames N]";
const char* const kLoadUsage =
    "usage: wvc-bench load --study STUDY_DIR --clients N --seconds S [--profile P]\n"
    "                      [--pipelined] [-o RESULTS.json]\n"
    "N viewer sessions (JPEG, half frames, series of 5), each from its own address\n"
    "127.0.0.(10+i), play against the real wvc-server for S seconds after a warm-up;\n"
    "--profile (paper, 80211b, 80211n, pda) puts each behind its own simulated link.\n"
    "--pipelined asks for the next series when the first frame of the current one\n"
    "arrives, instead of once it has been shown (the paper's client).";
const char* const kPrepareUsage =
    "usage: wvc-bench prepare [--size full|medium|small] [--threads N] [--no-vtk]";

const char* const kPacsUsage =
    "usage: wvc-bench pacs [--size full|medium|small] [--runs N] [--nagle]";

/// A subcommand whose every mistake is its usage line.
cli::Wording usageOnly(const char* usage) {
    cli::Wording w;
    w.usage = usage;
    w.unknownOption = w.missingValue = w.extraArgument = usage;
    return w;
}

/// A count from 1 to 10000 (compose, endoscopic).
int countArg(const std::string& option, const std::string& v) {
    const int n = std::atoi(v.c_str());
    if (n < 1 || n > 10000)
        throw InputError(option + " wants a count from 1 to 10000, not '" + v + "'");
    return n;
}

int positiveArg(const std::string& option, const std::string& value) {
    try {
        const int v = std::stoi(value);
        if (v > 0)
            return v;
    } catch (const std::exception&) {
    }
    throw InputError(option + " needs a positive integer, got '" + value + "'");
}

void applyQuick(PaperOptions& o, bool framesGiven) {
    if (!framesGiven)
        o.frames = 10;
    o.samples = 1;
    o.liveFrames = 2;
    o.dragRepeats = 1;
    o.renderRepeats = 1;
}

} // namespace

const char* codecBenchUsage() {
    return "usage: wvc-bench codecs [--frames DIR] [--json] [--repeat N] [--synthetic N]\n"
           "                        [--quality Q] [--subsampling 444|422|420] [--level L]";
}

CodecBenchOptions parseCodecBenchOptions(const std::vector<std::string>& args) {
    CodecBenchOptions o;
    std::string repeat, synthetic, quality, level, subsampling;
    CLI::App app("wvc-bench codecs");
    cli::configure(app);
    app.add_option("--frames", o.framesDir);
    app.add_flag("--json", o.json);
    app.add_option("--repeat", repeat);
    app.add_option("--synthetic", synthetic);
    app.add_option("--quality", quality);
    app.add_option("--level", level);
    app.add_option("--subsampling", subsampling);
    cli::Wording w;
    w.usage = codecBenchUsage();
    w.unknownOption = w.extraArgument = "unknown option %s";
    w.missingValue = "option %s needs a value";
    if (!cli::parse(app, args, w)) {
        o.help = true;
        return o;
    }
    if (app.count("--repeat"))
        o.repeat = std::max(1, std::stoi(repeat));
    if (app.count("--synthetic"))
        o.syntheticCount = std::max(1, std::stoi(synthetic));
    if (app.count("--quality"))
        o.params.jpegQuality = std::stoi(quality);
    if (app.count("--level"))
        o.params.zlibLevel = std::stoi(level);
    if (app.count("--subsampling")) {
        const auto s = parseSubsampling(subsampling);
        if (!s)
            throw InputError("unknown subsampling");
        o.params.subsampling = *s;
    }
    return o;
}

ComposeBenchOptions parseComposeBenchOptions(const std::vector<std::string>& args) {
    ComposeBenchOptions o;
    std::string frames;
    CLI::App app("wvc-bench compose");
    cli::configure(app);
    app.add_option("--study", o.studyDir);
    app.add_option("--frames", frames);
    cli::Wording w;
    w.usage = kComposeUsage;
    w.unknownOption = w.extraArgument = "unknown option '%s'";
    w.missingValue = w.unknownLast = "option %s needs a value";
    if (!cli::parse(app, args, w)) {
        o.help = true;
        return o;
    }
    if (app.count("--frames"))
        o.frames = countArg("--frames", frames);
    if (o.studyDir.empty())
        throw InputError(kComposeUsage);
    return o;
}

DistanceBenchOptions parseDistanceBenchOptions(const std::vector<std::string>& args) {
    DistanceBenchOptions o;
    std::string size, threads;
    CLI::App app("wvc-bench distance");
    cli::configure(app);
    app.add_option("--size", size);
    app.add_option("--threads", threads);
    if (!cli::parse(app, args, usageOnly(kDistanceUsage))) {
        o.help = true;
        return o;
    }
    if (app.count("--size"))
        o.full = size != "medium";
    if (app.count("--threads"))
        o.threads = std::max(0, std::atoi(threads.c_str()));
    return o;
}

EndoscopicBenchOptions parseEndoscopicBenchOptions(const std::vector<std::string>& args) {
    EndoscopicBenchOptions o;
    std::string frames, cpuFrames;
    CLI::App app("wvc-bench endoscopic");
    cli::configure(app);
    app.add_option("--study", o.studyDir);
    app.add_option("--frames", frames);
    app.add_option("--cpu-frames", cpuFrames);
    app.add_option("--save", o.saveDir);
    app.add_flag("--wvc-only", o.wvcOnly);
    cli::Wording w;
    w.usage = kEndoscopicUsage;
    w.unknownOption = w.extraArgument = std::string("unknown option '%s'; ") + kEndoscopicUsage;
    w.missingValue = "option %s needs a value";
    if (!cli::parse(app, args, w)) {
        o.help = true;
        return o;
    }
    if (app.count("--frames"))
        o.frames = countArg("--frames", frames);
    if (app.count("--cpu-frames"))
        o.cpuFrames = countArg("--cpu-frames", cpuFrames);
    if (o.studyDir.empty())
        throw InputError(kEndoscopicUsage);
    return o;
}

PaperOptions parsePaperOptions(const std::vector<std::string>& args) {
    PaperOptions o;
    std::string frames;
    CLI::App app("wvc-bench paper");
    cli::configure(app);
    app.add_option("--study", o.studyDir);
    app.add_option("-o,--out", o.outDir);
    app.add_option("--profile", o.profileName);
    app.add_flag("--quick", o.quick);
    app.add_option("--frames", frames);
    cli::Wording w;
    w.usage = kPaperUsage;
    w.unknownOption = w.extraArgument = std::string("unknown option '%s'\n") + kPaperUsage;
    w.missingValue = std::string("%s needs a value\n") + kPaperUsage;
    if (!cli::parse(app, args, w)) {
        o.help = true;
        return o;
    }
    const bool framesGiven = app.count("--frames") > 0;
    if (framesGiven)
        o.frames = positiveArg("--frames", frames);
    if (o.studyDir.empty() || o.outDir.empty())
        throw InputError(std::string("--study and -o are required\n") + kPaperUsage);
    if (!linkProfile(o.profileName))
        throw InputError("unknown --profile '" + o.profileName + "' (paper, 80211b, 80211n, pda)");
    if (o.quick)
        applyQuick(o, framesGiven);
    return o;
}

const char* loadBenchUsage() {
    return kLoadUsage;
}

LoadBenchOptions parseLoadBenchOptions(const std::vector<std::string>& args) {
    LoadBenchOptions o;
    std::string clients, seconds;
    CLI::App app("wvc-bench load");
    cli::configure(app);
    app.add_option("--study", o.studyDir);
    app.add_option("--clients", clients);
    app.add_option("--seconds", seconds);
    app.add_option("--profile", o.profile);
    app.add_flag("--pipelined", o.pipelined);
    app.add_option("-o,--output", o.output);
    cli::Wording w;
    w.usage = kLoadUsage;
    w.unknownOption = "unknown option '%s' (see --help)";
    w.extraArgument = "unexpected argument '%s' (see --help)";
    if (!cli::parse(app, args, w)) {
        o.help = true;
        return o;
    }
    if (o.studyDir.empty() || clients.empty() || seconds.empty())
        throw InputError("--study, --clients and --seconds are required (see --help)");
    o.clients = positiveArg("--clients", clients);
    if (o.clients > 200)
        throw InputError("--clients is at most 200 (127.0.0.10 to 127.0.0.209), not " + clients);
    char* end = nullptr;
    o.seconds = std::strtod(seconds.c_str(), &end);
    if (*end != '\0' || !(o.seconds > 0))
        throw InputError("--seconds needs a positive number, got '" + seconds + "'");
    if (!o.profile.empty() && !linkProfile(o.profile))
        throw InputError("unknown --profile '" + o.profile + "' (paper, 80211b, 80211n, pda)");
    return o;
}

PrepareBenchOptions parsePrepareBenchOptions(const std::vector<std::string>& args) {
    PrepareBenchOptions o;
    std::string size, threads;
    CLI::App app("wvc-bench prepare");
    cli::configure(app);
    app.add_option("--size", size);
    app.add_option("--threads", threads);
    app.add_flag("!--no-vtk", o.compareVtk);
    if (!cli::parse(app, args, usageOnly(kPrepareUsage))) {
        o.help = true;
        return o;
    }
    if (app.count("--size"))
        o.size = parsePhantomSize(size);
    if (app.count("--threads"))
        o.threads = std::max(0, std::atoi(threads.c_str()));
    return o;
}

PacsBenchOptions parsePacsBenchOptions(const std::vector<std::string>& args) {
    PacsBenchOptions o;
    std::string size, runs;
    CLI::App app("wvc-bench pacs");
    cli::configure(app);
    app.add_option("--size", size);
    app.add_option("--runs", runs);
    app.add_flag("--nagle", o.nagle);
    if (!cli::parse(app, args, usageOnly(kPacsUsage))) {
        o.help = true;
        return o;
    }
    if (app.count("--size"))
        o.size = parsePhantomSize(size);
    if (app.count("--runs")) {
        char* end = nullptr;
        const long n = std::strtol(runs.c_str(), &end, 10);
        if (runs.empty() || *end != '\0' || n < 1 || n > 20)
            throw InputError(kPacsUsage);
        o.runs = int(n);
    }
    return o;
}

} // namespace wvc::bench
