#include "ReviewOptions.h"

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"
#include "wvc/core/NavigationState.h"

#include <cmath>
#include <cstdlib>
#include <regex>

namespace wvc {

namespace {

void parseSize(const std::string& s, ReviewOptions& o) {
    static const std::regex re("([0-9]{1,5})x([0-9]{1,5})");
    std::smatch m;
    if (!std::regex_match(s, m, re))
        throw InputError("--size must be WxH (e.g. 480x480), got '" + s + "'");
    o.width = std::atoi(m[1].str().c_str());
    o.height = std::atoi(m[2].str().c_str());
    if (o.width < 16 || o.height < 16 || o.width > 4096 || o.height > 4096)
        throw InputError("--size must be between 16x16 and 4096x4096, got '" + s + "'");
}

float parseFov(const std::string& s) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v) || v < kMinViewAngleDeg ||
        v > kMaxViewAngleDeg)
        throw InputError("--fov must be a view angle from 20 to 120 degrees, got '" + s + "'");
    return static_cast<float>(v);
}

} // namespace

const char* ReviewOptions::usage() {
    return "usage: wvc-review STUDY [--directions forward|both] [--missed] [--size WxH] "
           "[--fov DEG] -o OUT";
}

ReviewOptions ReviewOptions::parse(int argc, char** argv) {
    ReviewOptions o;
    std::string directions, size, fov;
    CLI::App app("wvc-review");
    cli::configure(app);
    app.add_option("study", o.studyDir);
    app.add_option("-o,--output", o.outDir);
    app.add_option("--directions", directions);
    app.add_flag("--missed", o.missed);
    app.add_option("--size", size);
    app.add_option("--fov", fov);
    cli::Wording wording;
    wording.usage = usage();
    if (!cli::parse(app, argc, argv, wording)) {
        o.help = true;
        return o;
    }
    if (o.studyDir.empty())
        throw InputError(std::string("missing the STUDY folder argument (") + usage() + ")");
    if (o.outDir.empty())
        throw InputError(std::string("missing -o OUT (") + usage() + ")");
    if (!directions.empty()) {
        if (directions != "forward" && directions != "both")
            throw InputError("--directions must be forward or both, got '" + directions + "'");
        o.bothDirections = directions == "both";
    }
    if (!size.empty())
        parseSize(size, o);
    if (!fov.empty())
        o.fovDeg = parseFov(fov);
    return o;
}

} // namespace wvc
