/// @file PrepareOptions.cxx
/// @brief wvc-prepare's options parsed with wvc_cli, checked with its own sentences.

#include "PrepareOptions.h"

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"

#include <cstdlib>

namespace wvc {

namespace {

double parseStep(const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !(v >= 0.1 && v <= 20.0))
        throw InputError("--step-mm wants a number of millimetres from 0.1 to 20, not '" + text +
                         "'");
    return v;
}

cli::Wording wording() {
    cli::Wording w;
    w.usage = PrepareOptions::usage();
    w.suffix = std::string("; ") + PrepareOptions::usage();
    w.missingValueOf = {{"--output", "-o needs a study folder"},
                        {"--series", "--series needs a series number or UID"}};
    return w;
}

} // namespace

const char* PrepareOptions::usage() {
    return "usage: wvc-prepare INPUT -o STUDY_DIR [--force] [--step-mm S] [--series "
           "NUMBER|UID|DESC]";
}

PrepareOptions PrepareOptions::parse(const std::vector<std::string>& args) {
    PrepareOptions o;
    std::vector<std::string> inputs;
    std::string step;
    CLI::App app("wvc-prepare");
    cli::configure(app);
    app.add_flag("--force", o.force);
    app.add_option("-o,--output", o.studyDir);
    app.add_option("--step-mm", step);
    app.add_option("--series", o.series);
    app.add_option("input", inputs);
    const cli::Wording w = wording();
    if (!cli::parse(app, args, w)) {
        o.help = true;
        return o;
    }
    if (app.count("--series") && o.series.empty())
        throw InputError(w.missingValueOf.at("--series") + w.suffix);
    if (inputs.size() > 1)
        throw InputError("more than one input ('" + inputs[0] + "', '" + inputs[1] + "')" +
                         w.suffix);
    if (app.count("--step-mm"))
        o.stepMm = parseStep(step);
    if (!inputs.empty())
        o.input = inputs[0];
    if (o.input.empty() || o.studyDir.empty())
        throw InputError(std::string(o.input.empty() ? "no input" : "no -o STUDY_DIR") + w.suffix);
    return o;
}

} // namespace wvc
