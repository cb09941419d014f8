#pragma once
/// @file BenchRegistry.h
/// @brief Subcommands of `wvc-bench`: each bench/*.cxx registers one with WVC_BENCH.

#include <functional>
#include <string>
#include <vector>

namespace wvc::bench {

/// @brief One `wvc-bench NAME ...` subcommand.
struct BenchCommand {
    std::string name;
    std::string summary;                           ///< one line for `wvc-bench --help`
    std::function<int(int argc, char** argv)> run; ///< argv[0] is the subcommand name
};

/// All registered subcommands.
std::vector<BenchCommand>& benchCommands();

/// @brief Registers a subcommand at static-initialisation time.
struct BenchRegistration {
    BenchRegistration(std::string name, std::string summary, std::function<int(int, char**)> run) {
        benchCommands().push_back({std::move(name), std::move(summary), std::move(run)});
    }
};

} // namespace wvc::bench

#define WVC_BENCH_CAT2(a, b) a##b
#define WVC_BENCH_CAT(a, b) WVC_BENCH_CAT2(a, b)
/// WVC_BENCH("name", "summary", functionTakingArgcArgv)
#define WVC_BENCH(name, summary, fn)                                                               \
    static ::wvc::bench::BenchRegistration WVC_BENCH_CAT(wvcBenchReg_, __LINE__)(name, summary, fn)
