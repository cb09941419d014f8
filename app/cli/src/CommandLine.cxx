/// @file CommandLine.cxx
/// @brief CLI11 errors mapped to the programs' own one-sentence messages.

#include "wvc/cli/CommandLine.h"

#include "wvc/core/Error.h"

#include <algorithm>
#include <iostream>

namespace wvc::cli {

namespace {

/// The option named in a CLI11 "needs a value" message ("--port: 1 required ..."), else "".
std::string optionOf(const std::string& message) {
    const auto colon = message.find(':');
    const std::string head = message.substr(0, colon);
    return !head.empty() && head[0] == '-' ? head : std::string();
}

/// How the user typed `option` (CLI11 names it by its long name): "-o" for "--output".
std::string asTyped(const CLI::Option& o, const std::string& option,
                    const std::vector<std::string>& args) {
    for (auto a = args.rbegin(); a != args.rend(); ++a)
        if (o.check_name(a->substr(0, a->find('='))))
            return *a;
    return option;
}

/// The "needs a value" sentence for the option CLI11 names `option`.
std::string missingValueSentence(const CLI::App& app, const std::string& option,
                                 const std::vector<std::string>& args, const Wording& wording) {
    const CLI::Option* o = nullptr;
    try {
        o = app.get_option(option);
    } catch (const CLI::Error&) {
        return format(wording.missingValue, option);
    }
    const std::string typed = asTyped(*o, option, args);
    for (const auto& [name, pattern] : wording.missingValueOf)
        if (o->check_name(name))
            return format(pattern, typed);
    return format(wording.missingValue, typed);
}

/// "bogus" for "--bogus=3" or "-bogus".
std::string bareName(const std::string& option) {
    const std::string name = option.substr(0, option.find('='));
    return name.substr(std::min(name.find_first_not_of('-'), name.size()));
}

/// The sentence for the first unexpected argument (CLI11's remaining ones, in order).
std::string extraSentence(const std::vector<std::string>& extras,
                          const std::vector<std::string>& args, const Wording& wording) {
    const std::string extra = extras.empty() ? std::string() : extras.front();
    const bool isOption = !extra.empty() && extra[0] == '-' && extra != "-";
    if (!wording.unknownLast.empty() && extras.size() == 1 && !args.empty() && args.back() == extra)
        return format(wording.unknownLast, extra);
    if (!isOption)
        return format(wording.extraArgument, extra);
    return format(wording.unknownOption, wording.bareUnknownOption ? bareName(extra) : extra);
}

[[noreturn]] void fail(const std::string& sentence, const Wording& wording) {
    throw InputError(sentence + wording.suffix);
}

void printLine(const std::string& text) {
    std::cout << text;
    if (text.empty() || text.back() != '\n')
        std::cout << "\n";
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
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

bool isHelp(const std::string& arg) {
    return arg == "-h" || arg == "--help";
}

bool printHelp(const std::vector<std::string>& args, const Wording& wording) {
    if (!wording.usageAll.empty() &&
        std::find(args.begin(), args.end(), "--help-all") != args.end()) {
        printLine(wording.usageAll);
        return true;
    }
    if (std::any_of(args.begin(), args.end(), isHelp)) {
        printLine(wording.usage);
        return true;
    }
    return false;
}

bool parse(CLI::App& app, std::vector<std::string> args, const Wording& wording) {
    if (printHelp(args, wording))
        return false;
    const std::vector<std::string> typed = args;
    std::reverse(args.begin(), args.end()); // CLI11 takes the arguments last first
    try {
        app.parse(args);
    } catch (const CLI::ExtrasError&) {
        fail(extraSentence(app.remaining(), typed, wording), wording);
    } catch (const CLI::ArgumentMismatch& e) {
        const std::string option = optionOf(e.what());
        fail(option.empty() ? std::string(e.what())
                            : missingValueSentence(app, option, typed, wording),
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

const char* qtOptionsHelp() {
    return "  --qmljsdebugger <value>              Activates the QML/JS debugger with a\n"
           "                                       specified port. The value must be of\n"
           "                                       format port:1234[,block]. \"block\" makes\n"
           "                                       the application wait for a connection.\n"
           "  --platform <platformName[:options]>  QPA plugin. See QGuiApplication\n"
           "                                       documentation for available options for\n"
           "                                       each plugin.\n"
           "  --platformpluginpath <path>          Path to the platform plugins.\n"
           "  --platformtheme <theme>              Platform theme.\n"
           "  --plugin <plugin>                    Additional plugins to load, can be\n"
           "                                       specified multiple times.\n"
           "  --qwindowgeometry <geometry>         Window geometry for the main window,\n"
           "                                       using the X11-syntax, like 100x100+50+50.\n"
           "  --qwindowicon <icon>                 Default window icon.\n"
           "  --qwindowtitle <title>               Title of the first window.\n"
           "  --reverse                            Sets the application's layout direction\n"
           "                                       to Qt::RightToLeft (debugging helper).\n"
           "  --session <session>                  Restores the application from an earlier\n"
           "                                       session.";
}

} // namespace wvc::cli
