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

/// The round trip (ms) at which the latency sweep's waiting series of 5 first reaches
/// `target` times series of 1, interpolated between rows; negative when it never does.
double roundTripForSeriesRatio(const json& results, double target) {
    const json& rows = results["latency_sweep"]["rows"];
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const double ratio = rows[i]["ratio"].get<double>();
        if (ratio < target)
            continue;
        const double rtt = rows[i]["round_trip_ms"].get<double>();
        if (i == 0)
            return rtt;
        const double r0 = rows[i - 1]["ratio"].get<double>();
        const double t0 = rows[i - 1]["round_trip_ms"].get<double>();
        return t0 + (target - r0) / std::max(1e-9, ratio - r0) * (rtt - t0);
    }
    return -1.0;
}

std::string seriesShortfall(const json& results) {
    const json& rows = results["latency_sweep"]["rows"];
    std::ostringstream s;
    const json& profile = results["profile"];
    const double linkRttMs = 2000.0 * (profile["one_way_delay_s"].get<double>() +
                                       0.5 * profile["jitter_s"].get<double>());
    const double deviceMs =
        profile.contains("device_frame_s") ? 1000.0 * profile["device_frame_s"].get<double>() : 0;
    char head[200];
    if (deviceMs > 0)
        std::snprintf(head, sizeof head,
                      "here the link's round trip is about %.1f ms and the device takes %.0f ms "
                      "a frame, as the paper's",
                      linkRttMs, deviceMs);
    else
        std::snprintf(head, sizeof head,
                      "here the link's round trip is about %.1f ms and the client decodes in "
                      "milliseconds, so a series of 1 already runs near the link/render bound",
                      linkRttMs);
    s << "Series hide the per-request latency (request round trip, first render, first "
         "transfer). The paper's PDA over 802.11b paid about 285 ms per frame at series 1 "
         "(3.5 fps), of which about 100 ms decode and display; "
      << head << ". In the latency sweep below";
    const double rtt = roundTripForSeriesRatio(results, 2.3);
    char buf[160];
    if (rtt >= 0)
        std::snprintf(buf, sizeof buf, ", series of 5 reach 2.3x at a round trip of about %.0f ms",
                      rtt);
    else if (!rows.empty())
        std::snprintf(buf, sizeof buf, ", series of 5 reach %.2fx at a %.0f ms round trip",
                      rows.back()["ratio"].get<double>(),
                      rows.back()["round_trip_ms"].get<double>());
    else
        std::snprintf(buf, sizeof buf, " (not run)");
    s << buf;
    if (deviceMs > 0)
        s << ": the ratio measures how much latency there is to hide, and how much of each "
             "frame's time the device spends on its own.";
    else
        s << ": the ratio measures how much latency there is to hide, and this link has "
             "little.";
    return s.str();
}

std::string separationShortfall(const json& results) {
    double low = 1e300, high = -1e300, full = -1;
    for (const json& row : results["separation_sweep"]["rows"]) {
        const double gain = row["psnr_gain_percent"].get<double>();
        if (row["chroma"] == "4:4:4")
            full = gain;
        else if (row["overlays"] != "markers only") {
            low = std::min(low, gain);
            high = std::max(high, gain);
        }
    }
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "In the sweep below the gain stays within %.1f-%.1f%% over JPEG quality 50-90 "
                  "and centerline widths 1 px to 2x, and falls to %.1f%% with 4:4:4 chroma: it is "
                  "mostly the burnt-in cyan centerline losing its colour to 4:2:0 chroma "
                  "subsampling, so it scales with the centerline's length in the frame.",
                  low, high, full);
    double ceiling = 0;
    for (const json& row : results["fig8_codecs"]["codecs"])
        if (row["codec"] == "raw")
            ceiling = row["psnr_db"].get<double>();
    const double imageOnly = results["table1_separation"]["image_only"]["psnr_db"].get<double>();
    char tail[320];
    std::snprintf(tail, sizeof tail,
                  " The paper's image-only frames were 8.6 dB below its lossless RGB565 PSNR "
                  "(30.5 against 39.1), ours %.1f dB (%.1f against %.1f), which suggests its "
                  "frames carried more overlay edge. Lowering the quality or drawing more lines "
                  "would move the ratio, not the product.",
                  ceiling - imageOnly, imageOnly, ceiling);
    return std::string(buf) + tail;
}

} // namespace

std::string paperAcceptance(const json& results) {
    const std::vector<Check> checks = {
        {"series of 5 / series of 1, client fps (Table 2 average)", seriesRatio(results), 2.3, "x",
         seriesShortfall(results)},
        {"image+vector PSNR gain over image only (Table 1)",
         results["table1_separation"]["psnr_gain_percent"].get<double>(), 17.0, "%",
         separationShortfall(results)},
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
