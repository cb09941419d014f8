#pragma once
/// @file PacsCommands.h
/// @brief The verbs of wvc-pacs: each parses its own options (wvc_cli) and runs.

#include <string>
#include <vector>

namespace wvc::pacs::app {

/// The usage text of wvc-pacs.
const char* usage();

/// Runs `verb` ("echo", "find", "get", "store") with its arguments (without the verb).
/// Returns the exit code; throws wvc::Error for every failure.
int runVerb(const std::string& verb, const std::vector<std::string>& args);

} // namespace wvc::pacs::app
