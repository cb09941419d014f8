#pragma once
/// @file PrepareTestSupport.h
/// @brief Test helpers: scratch folders and running programs with a time limit.

#include <string>
#include <vector>

namespace wvc::test {

/// @brief Outcome of a program run.
struct ProcessResult {
    int exitCode = -1;     ///< exit status, or 128 + signal when killed by a signal
    bool timedOut = false; ///< killed because it ran past the limit
    std::string out, err;  ///< captured stdout and stderr
};

/// Runs `argv` (argv[0] a path) with stdout/stderr captured; kills it after `timeoutS`.
ProcessResult runProcess(const std::vector<std::string>& argv, double timeoutS);

/// A fresh empty folder under $WVC_TEST_TMP (or /tmp) named after `tag`.
std::string makeScratchDir(const std::string& tag);
/// Value of an environment variable, or "" when unset.
std::string envOr(const char* name, const std::string& fallback = "");
/// Whole file as a string ("" when missing).
std::string readText(const std::string& path);
/// Copies one file; false on failure.
bool copyFile(const std::string& from, const std::string& to);
/// Names in a folder (no . and ..), sorted.
std::vector<std::string> listDir(const std::string& dir);
bool isDirectory(const std::string& path);
/// Lines of a text, without the line ends; a missing last newline still counts.
std::vector<std::string> splitLines(const std::string& text);

} // namespace wvc::test
