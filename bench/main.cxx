/// @file main.cxx
/// @brief `wvc-bench SUBCOMMAND ...`: benchmarks that print ratios measured side by side.

#include "BenchRegistry.h"

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"

#include <algorithm>
#include <iostream>

namespace wvc::bench {
std::vector<BenchCommand>& benchCommands() {
    static std::vector<BenchCommand> commands;
    return commands;
}
} // namespace wvc::bench

namespace {
int usage(std::ostream& out) {
    out << "usage: wvc-bench SUBCOMMAND [options]\n\nsubcommands:\n";
    auto commands = wvc::bench::benchCommands();
    std::sort(commands.begin(), commands.end(),
              [](const auto& a, const auto& b) { return a.name < b.name; });
    for (const auto& c : commands)
        out << "  " << c.name << "  " << c.summary << "\n";
    return 2;
}
} // namespace

int main(int argc, char** argv) {
    if (argc < 2 || wvc::cli::isHelp(argv[1])) // a subcommand answers its own --help
        return argc < 2 ? usage(std::cerr) : (usage(std::cout), 0);
    for (const auto& c : wvc::bench::benchCommands()) {
        if (c.name != argv[1])
            continue;
        try {
            return c.run(argc - 1, argv + 1);
        } catch (const wvc::Error& e) {
            std::cerr << "wvc-bench " << c.name << ": " << e.what() << "\n";
            return e.exitCode();
        } catch (const std::exception& e) {
            std::cerr << "wvc-bench " << c.name << ": internal error: " << e.what() << "\n";
            return 70;
        }
    }
    std::cerr << "wvc-bench: unknown subcommand '" << argv[1] << "'\n";
    return usage(std::cerr);
}
