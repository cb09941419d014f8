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
    std::string series;          ///< DICOM SeriesNumber or SeriesInstanceUID; empty: most slices
    std::string corrections;     ///< --corrections FILE (corrections.json); empty: none
    std::string aeTitle = "WVC"; ///< wvc's AE title for a dicom:// input
    int timeoutS = 30;           ///< seconds to wait for the PACS of a dicom:// input
    bool help = false;           ///< -h/--help: parse() printed the usage

    static PrepareOptions parse(const std::vector<std::string>& args);
    static const char* usage();
};

} // namespace wvc
