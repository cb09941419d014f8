#pragma once
/// @file PrepareOptions.h
/// @brief The command line of wvc-prepare.

#include <string>
#include <vector>

namespace wvc {

/// @brief Parsed `wvc-prepare` arguments; parse() throws InputError with one sentence.
struct PrepareOptions {
    std::string input, studyDir;
    bool force = false;
    double stepMm = 1.0;
    std::string series; ///< DICOM SeriesNumber or SeriesInstanceUID; empty: most slices
    bool help = false;  ///< -h/--help: parse() printed the usage

    static PrepareOptions parse(const std::vector<std::string>& args);
    static const char* usage();
};

} // namespace wvc
