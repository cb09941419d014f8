/// @file main.cxx
/// @brief `wvc-client`: the handheld viewer. `--headless ADDR:PORT ...` runs the scripted
/// client; the GUI mode (handheld widgets) is added by its own issue in runGui().

#include "HandheldApp.h"
#include "HeadlessClient.h"
#include "HeadlessOptions.h"

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"

#include <QCoreApplication>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

namespace {

bool wantsHeadless(const std::vector<std::string>& args) {
    return std::any_of(args.begin(), args.end(), [](const std::string& a) {
        return a == "--headless" || a.rfind("--headless=", 0) == 0;
    });
}

int runHeadless(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const wvc::HeadlessOptions options =
        wvc::parseHeadlessOptions(std::vector<std::string>(argv + 1, argv + argc));
    if (options.help) // the usage was printed
        return 0;
    wvc::HeadlessClient client(options);
    client.start();
    return app.exec();
}

int runGui(int argc, char** argv) {
    return wvc::runHandheldApp(argc, argv);
}

} // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    // Both modes answer --help before a display is needed: the headless usage, and with
    // --help-all the GUI mode's options and Qt's own.
    wvc::cli::Wording help;
    help.usage = wvc::headlessUsage();
    help.usageAll = wvc::handheldUsageAll(argc > 0 ? argv[0] : "wvc-client");
    if (wvc::cli::printHelp(args, help))
        return 0;
    try {
        return wantsHeadless(args) ? runHeadless(argc, argv) : runGui(argc, argv);
    } catch (const wvc::Error& e) {
        std::cerr << "wvc-client: " << e.what() << "\n";
        return e.exitCode();
    } catch (const std::exception& e) {
        std::cerr << "wvc-client: internal error: " << e.what() << "\n";
        return 70;
    }
}
