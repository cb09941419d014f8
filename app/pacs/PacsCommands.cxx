#include "PacsCommands.h"

#include "FindListing.h"

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"
#include "wvc/pacs/PacsClient.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace wvc::pacs::app {

namespace {

namespace fs = std::filesystem;

const char* const kUsage =
    "usage: wvc-pacs echo  --pacs AET@HOST:PORT [--aet WVC] [--timeout S]\n"
    "       wvc-pacs find  --pacs AET@HOST:PORT [--patient-id ID] [--name PATTERN]\n"
    "                      [--date FROM-TO] [--modality CT] [--json] [--aet WVC] [--timeout S]\n"
    "       wvc-pacs get   --pacs AET@HOST:PORT --series UID -o DIR [--move-port P]\n"
    "                      [--aet WVC] [--timeout S]\n"
    "       wvc-pacs store --pacs AET@HOST:PORT FILES... [--aet WVC] [--timeout S]\n"
    "--aet is wvc's own AE title (default WVC); --timeout S the seconds to wait for the PACS\n"
    "(default 30). get uses C-GET, or C-MOVE to wvc's storage SCP on port P with --move-port.";

/// @brief The options every verb takes.
struct Common {
    std::string pacs, aet = "WVC", timeout = "30";
};

void addCommon(CLI::App& app, Common& c) {
    wvc::cli::configure(app);
    app.add_option("--pacs", c.pacs);
    app.add_option("--aet", c.aet);
    app.add_option("--timeout", c.timeout);
}

/// Parses; false after --help printed the usage.
bool parse(CLI::App& app, const std::vector<std::string>& args, const std::string& verb) {
    wvc::cli::Wording w;
    w.usage = kUsage;
    w.unknownOption = "unknown option '%s' for " + verb;
    w.extraArgument = "unexpected argument '%s' for " + verb;
    w.suffix = " (wvc-pacs --help)";
    return wvc::cli::parse(app, args, w);
}

int parseNumber(const std::string& text, const std::string& option, int low, int high) {
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || v < low || v > high)
        throw InputError(option + " wants a number from " + std::to_string(low) + " to " +
                         std::to_string(high) + ", not '" + text + "'");
    return int(v);
}

PacsClient clientFor(const Common& c) {
    if (c.pacs.empty())
        throw InputError("--pacs AET@HOST:PORT is needed (wvc-pacs --help)");
    PacsClientOptions o;
    o.callingAeTitle = c.aet;
    o.timeoutS = parseNumber(c.timeout, "--timeout", 1, 3600);
    return PacsClient(parsePacsNode(c.pacs), o);
}

/// "YYYYMMDD", "YYYYMMDD-YYYYMMDD", "-YYYYMMDD" or "YYYYMMDD-".
void checkDateRange(const std::string& range) {
    auto isDate = [](const std::string& d) {
        return d.size() == 8 && d.find_first_not_of("0123456789") == std::string::npos;
    };
    const auto dash = range.find('-');
    const bool ok = dash == std::string::npos
                        ? isDate(range)
                        : range.find('-', dash + 1) == std::string::npos &&
                              (dash == 0 || isDate(range.substr(0, dash))) &&
                              (dash + 1 == range.size() || isDate(range.substr(dash + 1))) &&
                              range.size() > 1;
    if (!ok)
        throw InputError("--date wants YYYYMMDD or FROM-TO (YYYYMMDD-YYYYMMDD, either side may be "
                         "left out), not '" +
                         range + "'");
}

int echo(const std::vector<std::string>& args) {
    Common c;
    CLI::App app("wvc-pacs echo");
    addCommon(app, c);
    if (!parse(app, args, "echo"))
        return 0;
    PacsClient client = clientFor(c);
    const double s = client.echo();
    std::printf("%s answered the C-ECHO of %s in %.3f s\n", client.pacs().text().c_str(),
                c.aet.c_str(), s);
    return 0;
}

int find(const std::vector<std::string>& args) {
    Common c;
    FindQuery q;
    bool json = false;
    CLI::App app("wvc-pacs find");
    addCommon(app, c);
    app.add_option("--patient-id", q.patientId);
    app.add_option("--name", q.patientName);
    app.add_option("--date", q.dateRange);
    app.add_option("--modality", q.modality);
    app.add_flag("--json", json);
    if (!parse(app, args, "find"))
        return 0;
    if (!q.dateRange.empty())
        checkDateRange(q.dateRange);
    PacsClient client = clientFor(c);
    const std::vector<StudyRecord> studies = client.findStudies(q);
    std::cout << (json ? listingJson(studies) : listingText(studies)) << std::flush;
    return 0;
}

int get(const std::vector<std::string>& args) {
    Common c;
    std::string series, out, movePort;
    CLI::App app("wvc-pacs get");
    addCommon(app, c);
    app.add_option("--series", series);
    app.add_option("-o,--output", out);
    app.add_option("--move-port", movePort);
    if (!parse(app, args, "get"))
        return 0;
    if (series.empty() || out.empty())
        throw InputError(std::string(series.empty() ? "--series UID" : "-o DIR") +
                         " is needed (wvc-pacs --help)");
    checkUid(series, "--series");
    PacsClient client = clientFor(c);
    RetrieveOptions options;
    if (!movePort.empty())
        options.movePort = parseNumber(movePort, "--move-port", 1, 65535);
    const RetrieveReport r = retrieveSeriesInto(client, series, out, options);
    std::printf("retrieved %d of %d images of series %s from %s into %s (%s as %s, %.2f s)\n",
                r.received, r.expected, series.c_str(), client.pacs().text().c_str(), out.c_str(),
                options.movePort ? "C-MOVE" : "C-GET", c.aet.c_str(), r.seconds);
    return 0;
}

/// The files named, folders expanded into the regular files below them (sorted).
std::vector<std::string> filesOf(const std::vector<std::string>& names) {
    std::vector<std::string> files;
    for (const std::string& name : names) {
        std::error_code ec;
        if (fs::is_directory(name, ec)) {
            std::vector<std::string> inside;
            for (const auto& e : fs::recursive_directory_iterator(name, ec))
                if (e.is_regular_file(ec))
                    inside.push_back(e.path().string());
            std::sort(inside.begin(), inside.end());
            files.insert(files.end(), inside.begin(), inside.end());
        } else if (fs::is_regular_file(name, ec)) {
            files.push_back(name);
        } else {
            throw InputError("no such file: " + name);
        }
    }
    if (files.empty())
        throw InputError("no files to store (wvc-pacs --help)");
    return files;
}

int store(const std::vector<std::string>& args) {
    Common c;
    std::vector<std::string> names;
    CLI::App app("wvc-pacs store");
    addCommon(app, c);
    app.add_option("files", names);
    if (!parse(app, args, "store"))
        return 0;
    PacsClient client = clientFor(c);
    const std::vector<std::string> files = filesOf(names);
    const StoreReport r = client.store(files);
    std::printf("stored %d of %zu files on %s as %s (%d with a warning, %.2f s)\n", r.sent,
                files.size(), client.pacs().text().c_str(), c.aet.c_str(), r.warned, r.seconds);
    return 0;
}

} // namespace

const char* usage() {
    return kUsage;
}

int runVerb(const std::string& verb, const std::vector<std::string>& args) {
    if (verb == "echo")
        return echo(args);
    if (verb == "find")
        return find(args);
    if (verb == "get")
        return get(args);
    if (verb == "store")
        return store(args);
    throw InputError("unknown verb '" + verb + "': echo, find, get or store (wvc-pacs --help)");
}

} // namespace wvc::pacs::app
