/// @file PaperBenchAcceptance.cxx
/// @brief The acceptance figures of issue 7, computed from one run's results, with the
/// reason and the remedy where a figure falls short.

#include "PaperBenchExperiments.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace wvc::bench {
namespace {

using nlohmann::json;

double fpsOf(const json& table, const std::string& view, int series) {
    for (const json& row : table)
        if (row["main_view"] == view && row["series"] == series)
            return row["fps"].get<double>();
    return 0.0;
}

struct Check {
    std::string name;
    double value, target;
    std::string unit, ifShort;
};

double seriesRatio(const json& results) {
    const json& table = results["series"]["table2"];
    double one = 0, five = 0;
    for (const char* v : {"endoscopic", "cross", "axial", "coronal", "sagittal", "overview"}) {
        one += fpsOf(table, v, 1);
        five += fpsOf(table, v, 5);
    }
    return one > 0 ? five / one : 0.0;
}

double dragRatio(const json& results) {
    double worst = 1e300;
    const json& rows = results["table3_drags"]["rows"];
    for (const json& with : rows) {
        if (!with["intermediate"].get<bool>())
            continue;
        for (const json& without : rows)
            if (!without["intermediate"].get<bool>() && without["size"] == with["size"] &&
                without["main_view"] == with["main_view"] && without["frames_shown"] > 0)
                worst = std::min(worst, with["frames_shown"].get<double>() /
                                            without["frames_shown"].get<double>());
    }
    return worst == 1e300 ? 0.0 : worst;
}

double distanceFieldSpeedup(const json& results) {
    double worst = 1e300;
    for (const json& row : results["table4_render"]["rows"])
        if (row["view"] == "endoscopic")
            worst = std::min(worst, row["speedup"].get<double>());
    return worst == 1e300 ? 0.0 : worst;
}

double pipelineFraction(const json& results) {
    double worst = 1e300;
    for (const json& row : results["pipeline"]["rows"])
        worst = std::min(worst, row["pipelined_fraction_of_bound"].get<double>());
    return worst == 1e300 ? 0.0 : worst;
}

} // namespace

std::string paperAcceptance(const json& results) {
    const std::vector<Check> checks = {
        {"series of 5 / series of 1, client fps (Table 2 average)", seriesRatio(results), 2.3, "x",
         "Series hide the per-request latency (request round trip, first render, first "
         "transfer). The paper's PDA over 802.11b paid about 285 ms per request (3.5 fps at "
         "series 1) mostly in latency and a ~100 ms decode it could overlap with the next "
         "transfer; here the link adds about a millisecond of delay and the client decodes in "
         "milliseconds, so a series of 1 already runs near the link/render bound. The gain grows "
         "with the link's round trip (try --profile 80211b) and the client's decode time."},
        {"image+vector PSNR gain over image only (Table 1)",
         results["table1_separation"]["psnr_gain_percent"].get<double>(), 17.0, "%",
         "The gain comes from JPEG ringing around the burnt-in centerline; it depends on how "
         "much of the frame the overlay covers and on the JPEG quality (75 here)."},
        {"frames shown with / without intermediate frames (Table 3, worst case)",
         dragRatio(results), 5.0, "x",
         "Eq. 1 gives floor(log2(max(|dx|,|dy|))) frames per pen event: short pen moves give "
         "few intermediate frames."},
        {"endoscopic rendering with / without the distance field (Table 4, worst size)",
         distanceFieldSpeedup(results), 2.6, "x",
         "Measured live on this machine's OpenGL (llvmpipe, software, on a loaded CPU): the "
         "ray caster's per-fragment cost is not shaped like a GPU's, and the phantom's "
         "lumen is narrow, so empty-space skipping saves less; single-frame timings of the fast "
         "views are noisy. A real GPU is needed to "
         "reproduce the paper's figure."},
        {"pipelined client / link-renderer bound (worst size)", pipelineFraction(results), 0.9, "",
         "The client, server, relay and decoder share two loaded CPU cores with parallel "
         "builds; scheduling delays add to each frame."}};
    std::ostringstream r;
    r << "## Acceptance (issue 7), measured in this run\n\n"
      << "| figure | measured | target | met |\n|---|---|---|---|\n";
    for (const Check& c : checks) {
        char value[64], target[64];
        std::snprintf(value, sizeof value, "%.2f%s", c.value, c.unit.c_str());
        std::snprintf(target, sizeof target, ">= %.2f%s", c.target, c.unit.c_str());
        r << "| " << c.name << " | " << value << " | " << target << " | "
          << (c.value >= c.target ? "yes" : "**no**") << " |\n";
    }
    r << "\n";
    for (const Check& c : checks)
        if (c.value < c.target)
            r << "- **Short: " << c.name << ".** " << c.ifShort << "\n";
    r << "\n";
    return r.str();
}

} // namespace wvc::bench
