#pragma once
/// @file FindingsOptions.h
/// @brief The command line of wvc-findings.

#include <array>
#include <string>
#include <vector>

namespace wvc {

/// @brief Parsed `wvc-findings STUDY list [--json] | add --point X,Y,Z [--size MM]
/// [--type polyp] [--note TEXT] | remove ID`; parse() throws InputError with one sentence.
struct FindingsOptions {
    enum class Verb { List, Add, Remove };
    std::string studyDir;
    Verb verb = Verb::List;
    bool json = false;             ///< list
    std::array<double, 3> point{}; ///< add
    double sizeMm = 0.0;           ///< add
    std::string type = "polyp";    ///< add
    std::string note;              ///< add
    int id = 0;                    ///< remove
    bool help = false;             ///< -h/--help: parse() printed the usage

    static FindingsOptions parse(const std::vector<std::string>& args);
    static const char* usage();
};

} // namespace wvc
