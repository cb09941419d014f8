#pragma once
/// @file BenchOptions.h
/// @brief The command lines of the `wvc-bench` subcommands (paper's in PaperOptions.h), each parsed
/// from the arguments after the subcommand's name with wvc_cli. A parse function throws InputError
/// with one sentence (std::invalid_argument for a codecs count that is no number), or prints the
/// usage and sets `help` for -h/--help.

#include "PaperOptions.h"

#include "wvc/codecs/CodecId.h"
#include "wvc/phantom/Phantom.h"

#include <string>
#include <vector>

namespace wvc::bench {

/// @brief `wvc-bench codecs`.
struct CodecBenchOptions {
    std::string framesDir;
    bool json = false;
    int repeat = 3;
    int syntheticCount = 4;
    CodecParams params;
    bool help = false;
};
/// The usage of `wvc-bench codecs` (two lines).
const char* codecBenchUsage();
CodecBenchOptions parseCodecBenchOptions(const std::vector<std::string>& args);

/// @brief `wvc-bench compose`.
struct ComposeBenchOptions {
    std::string studyDir;
    int frames = 20;
    bool help = false;
};
ComposeBenchOptions parseComposeBenchOptions(const std::vector<std::string>& args);

/// @brief `wvc-bench distance`.
struct DistanceBenchOptions {
    bool full = true; ///< --size full (anything but "medium")
    int threads = 0;  ///< 0: all
    bool help = false;
};
DistanceBenchOptions parseDistanceBenchOptions(const std::vector<std::string>& args);

/// @brief `wvc-bench endoscopic`.
struct EndoscopicBenchOptions {
    std::string studyDir;
    int frames = 20;
    int cpuFrames = 5;    ///< the CPU mapper renders only this many of the frames
    std::string saveDir;  ///< --save DIR: each configuration's first frame as PNG
    bool wvcOnly = false; ///< --wvc-only: without VTK's mappers
    bool help = false;
};
EndoscopicBenchOptions parseEndoscopicBenchOptions(const std::vector<std::string>& args);

/// @brief `wvc-bench load`.
struct LoadBenchOptions {
    std::string studyDir;
    int clients = 1;     ///< 1..200
    double seconds = 10; ///< the measured window, after the warm-up
    std::string profile; ///< empty: straight to the server over loopback
    bool pipelined = false;
    std::string output; ///< -o FILE.json
    double warmupS = 3;
    bool help = false;
};
/// The usage of `wvc-bench load`.
const char* loadBenchUsage();
LoadBenchOptions parseLoadBenchOptions(const std::vector<std::string>& args);

/// @brief `wvc-bench prepare`.
struct PrepareBenchOptions {
    PhantomSize size = PhantomSize::Full;
    int threads = 0;
    bool compareVtk = true;
    bool help = false;
};
PrepareBenchOptions parsePrepareBenchOptions(const std::vector<std::string>& args);

/// @brief `wvc-bench pacs`.
struct PacsBenchOptions {
    PhantomSize size = PhantomSize::Full;
    int runs = 3;       ///< alternated runs of each method (1 to 20)
    bool nagle = false; ///< --nagle: Orthanc as Debian ships it (Nagle's algorithm on)
    bool help = false;
};
PacsBenchOptions parsePacsBenchOptions(const std::vector<std::string>& args);

} // namespace wvc::bench
