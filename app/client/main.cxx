/// @file main.cxx
/// @brief `wvc-client`: the handheld viewer. `--headless ADDR:PORT ...` runs the scripted
/// client; the GUI mode (handheld widgets) is added by its own issue in runGui().

#include "HandheldApp.h"
#include "HeadlessClient.h"
#include "HeadlessOptions.h"

#include "wvc/core/Error.h"

#include <QCoreApplication>

#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace {

bool wantsHeadless(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (!std::strcmp(argv[i], "--headless"))
            return true;
    return false;
}

int runHeadless(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const std::vector<std::string> args(argv + 1, argv + argc);
    wvc::HeadlessClient client(wvc::parseHeadlessOptions(args));
    client.start();
    return app.exec();
}

int runGui(int argc, char** argv) {
    return wvc::runHandheldApp(argc, argv);
}

} // namespace

int main(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
            std::cout << wvc::headlessUsage();
            return 0;
        }
    try {
        return wantsHeadless(argc, argv) ? runHeadless(argc, argv) : runGui(argc, argv);
    } catch (const wvc::Error& e) {
        std::cerr << "wvc-client: " << e.what() << "\n";
        return e.exitCode();
    } catch (const std::exception& e) {
        std::cerr << "wvc-client: internal error: " << e.what() << "\n";
        return 70;
    }
}
