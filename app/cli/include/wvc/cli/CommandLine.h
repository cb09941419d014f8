#pragma once
/// @file CommandLine.h
/// @brief Parsing a program's options with CLI11, the project's way: one sentence per
/// mistake as a wvc::InputError, --help printing the program's usage text.

#include <CLI/CLI.hpp>

#include <map>
#include <string>
#include <vector>

namespace wvc::cli {

/// @brief How a program words its command-line mistakes (kept from its own parser).
struct Wording {
    /// The usage text --help prints (the program's own lines, not CLI11's generated help).
    std::string usage;
    /// What --help-all prints (the Qt programs: their options and Qt's own); empty: --help-all
    /// is an option like any other.
    std::string usageAll;
    /// Message for an option the program does not know; "%s" is replaced by the option.
    std::string unknownOption = "unknown option '%s'";
    /// Message for an option that needs a value and has none; "%s" is the option as typed.
    std::string missingValue = "%s needs a value";
    /// Messages for particular options that need a value and have none, by any of the
    /// option's names ("--output"); "%s" is the option as typed. Others get missingValue.
    std::map<std::string, std::string> missingValueOf;
    /// Message for an extra positional argument; "%s" is the argument.
    std::string extraArgument = "unexpected argument '%s'";
    /// Message for an unknown option or extra argument that is the last argument (for
    /// parsers that read it as an option lacking its value); "%s" is it. Empty: as above.
    std::string unknownLast;
    /// Name an unknown option without its dashes and "=value" ("bogus" for --bogus=3), as
    /// Qt's QCommandLineParser did.
    bool bareUnknownOption = false;
    /// Appended to every message (e.g. "; usage: ..."), empty by default.
    std::string suffix;
};

/// Sets `app` up the project's way: --help and every mistake are left to parse() (no CLI11
/// help flag, no CLI11 exit codes); options and positionals may come in any order; an
/// option given twice keeps its last value. Call it before adding options.
void configure(CLI::App& app);

/// Whether `arg` asks for help (-h or --help).
bool isHelp(const std::string& arg);

/// Prints `wording.usage` (or `wording.usageAll` for --help-all, where the program has one)
/// to stdout, ended by a newline, when one of `args` asks for it; returns whether it did.
/// For programs that must answer --help before they can parse (Qt's own options).
bool printHelp(const std::vector<std::string>& args, const Wording& wording);

/// Parses `args` (without the program name) with `app`. Returns false after printHelp()
/// printed the usage; throws wvc::InputError with one sentence, worded as `wording` says,
/// for any mistake.
bool parse(CLI::App& app, std::vector<std::string> args, const Wording& wording);
/// The same for main's argc/argv.
bool parse(CLI::App& app, int argc, char** argv, const Wording& wording);

/// Replaces the first "%s" of `pattern` with `value`.
std::string format(const std::string& pattern, const std::string& value);

/// The lines Qt's QCommandLineParser printed under --help-all for QApplication's own options
/// (-platform, -qwindowgeometry, ...), which the Qt programs still accept and still list.
const char* qtOptionsHelp();

} // namespace wvc::cli
