#pragma once
/// @file CommandLine.h
/// @brief Parsing a program's options with CLI11, the project's way: one sentence per
/// mistake as a wvc::InputError, --help printing the program's usage text.

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace wvc::cli {

/// @brief How a program words its command-line mistakes (kept from its own parser).
struct Wording {
    /// The usage text --help prints (the program's own lines, not CLI11's generated help).
    std::string usage;
    /// Message for an option the program does not know; "%s" is replaced by the option.
    std::string unknownOption = "unknown option '%s'";
    /// Message for an option that needs a value and has none; "%s" is the option.
    std::string missingValue = "%s needs a value";
    /// Message for an extra positional argument; "%s" is the argument.
    std::string extraArgument = "unexpected argument '%s'";
    /// Appended to every message (e.g. "; usage: ..."), empty by default.
    std::string suffix;
};

/// Sets `app` up the project's way: --help and every mistake are left to parse() (no CLI11
/// help flag, no CLI11 exit codes); options and positionals may come in any order.
void configure(CLI::App& app);

/// Parses `args` (without the program name) with `app`. Returns false after printing
/// `wording.usage` to stdout when -h/--help is given; throws wvc::InputError with one
/// sentence, worded as `wording` says, for any mistake.
bool parse(CLI::App& app, std::vector<std::string> args, const Wording& wording);
/// The same for main's argc/argv.
bool parse(CLI::App& app, int argc, char** argv, const Wording& wording);

/// Replaces the first "%s" of `pattern` with `value`.
std::string format(const std::string& pattern, const std::string& value);

} // namespace wvc::cli
