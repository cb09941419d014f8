/// @file FindingsOptions.cxx
/// @brief wvc-findings' options: the study folder and the verb first, then the verb's
/// options, each parsed with wvc_cli.

#include "FindingsOptions.h"

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"
#include "wvc/findings/Finding.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace wvc {

namespace {

cli::Wording wording() {
    cli::Wording w;
    w.usage = FindingsOptions::usage();
    w.suffix = std::string("; ") + FindingsOptions::usage();
    w.missingValueOf = {{"--point", "--point needs X,Y,Z in millimetres"},
                        {"--size", "--size needs a size in millimetres"},
                        {"--type", "--type needs polyp, mass, diverticulum or other"},
                        {"--note", "--note needs a text"}};
    return w;
}

double parseNumber(const std::string& text, const std::string& what) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(v))
        throw InputError(what + ", not '" + text + "'");
    return v;
}

std::array<double, 3> parsePoint(const std::string& text) {
    std::array<double, 3> p{};
    std::size_t at = 0;
    for (int a = 0; a < 3; ++a) {
        const std::size_t comma = text.find(',', at);
        if ((a < 2) != (comma != std::string::npos))
            throw InputError("--point wants three numbers X,Y,Z in millimetres, not '" + text +
                             "'");
        p[a] = parseNumber(text.substr(at, comma - at),
                           "--point wants three numbers X,Y,Z in millimetres");
        at = comma + 1;
    }
    return p;
}

void parseAdd(FindingsOptions& o, const std::vector<std::string>& rest, const cli::Wording& w) {
    std::string point, size, type;
    CLI::App app("wvc-findings add");
    cli::configure(app);
    app.add_option("--point", point);
    app.add_option("--size", size);
    app.add_option("--type", type);
    app.add_option("--note", o.note);
    if (!cli::parse(app, rest, w)) {
        o.help = true;
        return;
    }
    if (point.empty())
        throw InputError("add needs --point X,Y,Z" + w.suffix);
    o.point = parsePoint(point);
    if (app.count("--size")) {
        o.sizeMm = parseNumber(size, "--size wants a size in millimetres from 0 to 1000");
        if (o.sizeMm < 0.0 || o.sizeMm > 1000.0)
            throw InputError("--size wants a size in millimetres from 0 to 1000, not '" + size +
                             "'");
    }
    if (app.count("--type")) {
        const auto parsed = parseFindingType(type);
        if (!parsed || *parsed == FindingType::Bookmark)
            throw InputError("--type wants polyp, mass, diverticulum or other, not '" + type + "'");
        o.type = type;
    }
}

} // namespace

const char* FindingsOptions::usage() {
    return "usage: wvc-findings STUDY list [--json] | wvc-findings STUDY add --point X,Y,Z "
           "[--size MM] [--type polyp] [--note TEXT] | wvc-findings STUDY remove ID";
}

FindingsOptions FindingsOptions::parse(const std::vector<std::string>& args) {
    FindingsOptions o;
    const cli::Wording w = wording();
    if (cli::printHelp(args, w)) {
        o.help = true;
        return o;
    }
    if (args.size() < 2)
        throw InputError(std::string(args.empty() ? "no study folder" : "no command") + w.suffix);
    o.studyDir = args[0];
    const std::string verb = args[1];
    const std::vector<std::string> rest(args.begin() + 2, args.end());
    if (verb == "list") {
        o.verb = Verb::List;
        CLI::App app("wvc-findings list");
        cli::configure(app);
        app.add_flag("--json", o.json);
        o.help = !cli::parse(app, rest, w);
    } else if (verb == "add") {
        o.verb = Verb::Add;
        parseAdd(o, rest, w);
    } else if (verb == "remove") {
        o.verb = Verb::Remove;
        std::vector<std::string> ids;
        CLI::App app("wvc-findings remove");
        cli::configure(app);
        app.add_option("id", ids);
        if (!cli::parse(app, rest, w)) {
            o.help = true;
            return o;
        }
        if (ids.size() != 1)
            throw InputError("remove needs one finding id" + w.suffix);
        const double id = parseNumber(ids[0], "remove wants a finding id (a whole number)");
        if (id < 1 || id != std::floor(id) || id > 1e9)
            throw InputError("remove wants a finding id (a whole number), not '" + ids[0] + "'");
        o.id = static_cast<int>(id);
    } else {
        throw InputError("unknown command '" + verb + "' (list, add or remove)" + w.suffix);
    }
    return o;
}

} // namespace wvc
