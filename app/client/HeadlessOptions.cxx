/// @file HeadlessOptions.cxx
#include "HeadlessOptions.h"

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"

#include <climits>
#include <map>
#include <sstream>

namespace wvc {
namespace {

int parseInt(const std::string& option, const std::string& text, int lo, int hi) {
    try {
        size_t used = 0;
        const long v = std::stol(text, &used);
        if (used == text.size() && v >= lo && v <= hi)
            return static_cast<int>(v);
    } catch (const std::exception&) {
    }
    throw InputError(option + " wants a whole number in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], not '" + text + "'");
}

void parseAddress(const std::string& text, ViewerSettings& s) {
    const auto colon = text.rfind(':');
    if (colon == std::string::npos || colon == 0)
        throw InputError("--headless wants ADDR:PORT, not '" + text + "'");
    s.host = text.substr(0, colon);
    if (s.host.size() > 2 && s.host.front() == '[' && s.host.back() == ']')
        s.host = s.host.substr(1, s.host.size() - 2); // [::1]:port
    s.port = static_cast<std::uint16_t>(parseInt("port", text.substr(colon + 1), 1, 65535));
}

std::vector<protocol::PenPosition> parseDrag(const std::string& text) {
    std::vector<protocol::PenPosition> pen;
    std::stringstream points(text);
    std::string point;
    while (std::getline(points, point, ';')) {
        const auto comma = point.find(',');
        if (comma == std::string::npos)
            throw InputError("--drag wants x1,y1;x2,y2;..., not '" + text + "'");
        pen.push_back(
            {static_cast<std::int16_t>(parseInt("--drag", point.substr(0, comma), -4096, 4096)),
             static_cast<std::int16_t>(parseInt("--drag", point.substr(comma + 1), -4096, 4096))});
    }
    if (pen.size() < 2 || pen.size() > protocol::kMaxPenPositions)
        throw InputError("--drag wants 2 to " + std::to_string(protocol::kMaxPenPositions) +
                         " positions");
    return pen;
}

/// The options that take a value, in the order they are checked.
const char* const kValueOptions[] = {"--headless",
                                     "--token",
                                     "--play",
                                     "--series",
                                     "--codec",
                                     "--quality",
                                     "--size",
                                     "--main-view",
                                     "--drag",
                                     "--save-frames",
                                     "--save-plain-frames",
                                     "--save-payloads",
                                     "--stats",
                                     "--display-ms",
                                     "--timeout",
                                     "--tls-ca",
                                     "--tls-pin",
                                     "--name",
                                     "--pause-after"};

/// Checks and applies the value `v` of option `name` (one of kValueOptions).
void applyValueOption(const std::string& name, const std::string& v, HeadlessOptions& o) {
    ViewerSettings& s = o.settings;
    if (name == "--headless")
        parseAddress(v, s);
    else if (name == "--token")
        s.token = v;
    else if (name == "--play")
        o.playFrames = parseInt(name, v, 0, INT_MAX);
    else if (name == "--pause-after")
        o.pauseAfter = parseInt(name, v, 0, INT_MAX);
    else if (name == "--series")
        s.seriesLength = parseInt(name, v, 1, protocol::kMaxSeriesLength);
    else if (name == "--codec") {
        const auto c = parseCodecId(v);
        if (!c)
            throw InputError("unknown codec '" + v +
                             "' (raw zlib png jpeg fs fs-png ccc ccc-zlib)");
        s.codec = *c;
    } else if (name == "--quality")
        s.quality = parseInt(name, v, 1, 100);
    else if (name == "--size") {
        const auto m = protocol::parseFrameSizeMode(v);
        if (!m)
            throw InputError("--size wants full, half or auto, not '" + v + "'");
        s.sizeMode = *m;
    } else if (name == "--main-view") {
        const auto view = parseViewType(v);
        if (!view)
            throw InputError("unknown view '" + v + "'");
        s.mainView = *view;
    } else if (name == "--drag")
        o.drag = parseDrag(v);
    else if (name == "--save-frames")
        o.saveFramesDir = v;
    else if (name == "--save-plain-frames")
        o.savePlainDir = v;
    else if (name == "--save-payloads")
        o.savePayloadsDir = v;
    else if (name == "--stats")
        o.statsPath = v;
    else if (name == "--display-ms")
        s.displayIntervalMs = parseInt(name, v, 0, 10000);
    else if (name == "--timeout")
        s.replyTimeoutMs = parseInt(name, v, 1, 86400) * 1000;
    else if (name == "--tls-ca")
        s.tls.caFile = v, s.tls.enabled = true;
    else if (name == "--tls-pin")
        s.tls.pinnedSha256 = v, s.tls.enabled = true;
    else if (name == "--name")
        s.clientName = v;
}

} // namespace

const char* headlessUsage() {
    return "usage: wvc-client --headless ADDR:PORT --token T [--play N] [--series S]\n"
           "         [--codec raw|zlib|png|jpeg|fs|fs-png|ccc|ccc-zlib] [--quality Q]\n"
           "         [--size full|half|auto] [--main-view V] [--drag x1,y1;x2,y2;...]\n"
           "         [--zoom-drag] [--pause-after K] [--pipelined] [--display-ms MS]\n"
           "         [--save-frames DIR] [--save-plain-frames DIR] [--save-payloads DIR]\n"
           "         [--stats FILE.json]\n"
           "         [--timeout S]\n"
           "         [--tls] [--tls-ca CA.pem] [--tls-pin SHA256] [--name NAME]\n"
           "Connects, shows one still (refresh), then does the drag, then plays N frames in\n"
           "series of S (pausing once after K of them when asked), then says goodbye.\n"
           "Drag positions are full-frame (480x576) pixels. --timeout: longest silence from\n"
           "the server while waiting for an answer (default 120 s).\n"
           "Exits 0 on success; otherwise prints one line and exits non-zero.\n";
}

HeadlessOptions parseHeadlessOptions(const std::vector<std::string>& args) {
    HeadlessOptions o;
    o.settings.displayIntervalMs = 0;
    std::map<std::string, std::string> values;
    CLI::App app("wvc-client --headless");
    cli::configure(app);
    for (const char* name : kValueOptions)
        app.add_option(name, values[name]);
    app.add_flag("--pipelined", o.settings.pipelined);
    app.add_flag("--tls", o.settings.tls.enabled);
    app.add_flag("--zoom-drag", o.zoomDrag);
    cli::Wording wording;
    wording.usage = headlessUsage();
    wording.unknownOption = "unknown option %s";
    wording.extraArgument = wording.unknownOption;
    wording.missingValue = "option %s is unknown or lacks its value";
    wording.unknownLast = wording.missingValue;
    if (!cli::parse(app, args, wording)) {
        o.help = true;
        return o;
    }
    for (const char* name : kValueOptions)
        if (app.count(name))
            applyValueOption(name, values[name], o);
    if (!app.count("--headless"))
        throw InputError("--headless ADDR:PORT is required");
    if (o.settings.token.empty())
        throw InputError("--token is required");
    return o;
}

} // namespace wvc
