#pragma once
/// @file ReportOptions.h
/// @brief The command line of wvc-report.

#include <string>
#include <vector>

namespace wvc {

/// @brief Parsed `wvc-report STUDY -o OUT [--pdf] [--dicom]` (neither flag: both);
/// parse() throws InputError with one sentence.
struct ReportOptions {
    std::string studyDir, outDir;
    bool pdf = false;
    bool dicom = false;
    bool help = false; ///< -h/--help: parse() printed the usage

    static ReportOptions parse(const std::vector<std::string>& args);
    static const char* usage();
};

} // namespace wvc
