/// @file CommandLine.cxx
/// @brief CLI11 errors mapped to the programs' own one-sentence messages.

#include "wvc/cli/CommandLine.h"

#include "wvc/core/Error.h"

#include <algorithm>
#include <iostream>

namespace wvc::cli {

namespace {

bool isHelp(const std::string& a) {
    return a == "-h" || a == "--help";
}

/// The option named in a CLI11 "needs a value" message ("--port: 1 required ..."), else "".
std::string optionOf(const std::string& message) {
    const auto colon = message.find(':');
    const std::string head = message.substr(0, colon);
    return !head.empty() && head[0] == '-' ? head : std::string();
}

/// How the user typed `option` (CLI11 names it by its long name): "-o" for "--output".
std::string asTyped(const CLI::App& app, const std::string& option,
                    const std::vector<std::string>& args) {
    const CLI::Option* o = nullptr;
    try {
        o = app.get_option(option);
    } catch (const CLI::Error&) {
        return option;
    }
    for (auto a = args.rbegin(); a != args.rend(); ++a)
        if (o->check_name(a->substr(0, a->find('='))))
            return *a;
    return option;
}

/// The first unexpected argument of an ExtrasError, given what was parsed.
std::string firstExtra(const CLI::App& app) {
    const std::vector<std::string> extras = app.remaining();
    return extras.empty() ? std::string() : extras.front();
}

[[noreturn]] void fail(const std::string& sentence, const Wording& wording) {
    throw InputError(sentence + wording.suffix);
}

} // namespace

std::string format(const std::string& pattern, const std::string& value) {
    const auto at = pattern.find("%s");
    if (at == std::string::npos)
        return pattern;
    return pattern.substr(0, at) + value + pattern.substr(at + 2);
}

void configure(CLI::App& app) {
    app.set_help_flag();
    app.allow_extras(false);
    app.positionals_at_end(false);
}

bool parse(CLI::App& app, std::vector<std::string> args, const Wording& wording) {
    if (std::any_of(args.begin(), args.end(), isHelp)) {
        std::cout << wording.usage << "\n";
        return false;
    }
    const std::vector<std::string> typed = args;
    std::reverse(args.begin(), args.end()); // CLI11 takes the arguments last first
    try {
        app.parse(args);
    } catch (const CLI::ExtrasError&) {
        const std::string extra = firstExtra(app);
        if (!extra.empty() && extra[0] == '-' && extra != "-")
            fail(format(wording.unknownOption, extra), wording);
        fail(format(wording.extraArgument, extra), wording);
    } catch (const CLI::ArgumentMismatch& e) {
        const std::string option = optionOf(e.what());
        fail(option.empty() ? std::string(e.what())
                            : format(wording.missingValue, asTyped(app, option, typed)),
             wording);
    } catch (const CLI::ParseError& e) {
        fail(e.what(), wording);
    }
    return true;
}

bool parse(CLI::App& app, int argc, char** argv, const Wording& wording) {
    std::vector<std::string> args;
    for (int i = 1; i < argc; ++i)
        args.emplace_back(argv[i]);
    return parse(app, std::move(args), wording);
}

} // namespace wvc::cli
