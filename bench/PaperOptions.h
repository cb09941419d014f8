#pragma once
/// @file PaperOptions.h
/// @brief The command line of `wvc-bench paper` (parsed in BenchOptions.cxx), apart from the
/// other subcommands' so that the paper's experiments need nothing else.

#include <string>
#include <vector>

namespace wvc::bench {

/// @brief Options of one `wvc-bench paper` run.
struct PaperOptions {
    std::string studyDir;
    std::string outDir;
    std::string profileName = "paper";
    bool quick = false;
    int frames = 150;    ///< frames per fly-through run (the paper: 1000)
    int samples = 8;     ///< cached positions along the centerline
    int liveFrames = 10; ///< frames per live-rendering run
    int dragRepeats = 5; ///< repetitions of the ten pen events
    int renderRepeats = 8;
    bool help = false;
};
/// Parses the arguments after `paper` (see BenchOptions.h).
PaperOptions parsePaperOptions(const std::vector<std::string>& args);

} // namespace wvc::bench
