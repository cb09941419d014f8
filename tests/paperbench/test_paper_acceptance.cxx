/// @file test_paper_acceptance.cxx
/// @brief The issue 7 acceptance lines of `wvc-bench paper`: each figure against its target,
/// and the reasons computed from the run's sweeps (where the series ratio crosses 2.3x, the
/// range of the Table 1 gains), on a hand-made results object.

#include "PaperBenchExperiments.h"

#include <gtest/gtest.h>

namespace {

using nlohmann::json;

json table2(double one, double five) {
    json rows = json::array();
    for (const char* v : {"endoscopic", "cross", "axial", "coronal", "sagittal", "overview"}) {
        rows.push_back({{"main_view", v}, {"series", 1}, {"fps", one}});
        rows.push_back({{"main_view", v}, {"series", 5}, {"fps", five}});
    }
    return rows;
}

json latencyRow(double roundTripMs, double ratio) {
    return {{"round_trip_ms", roundTripMs}, {"ratio", ratio}};
}

json separationRow(const char* chroma, const char* overlays, double gain) {
    return {{"jpeg_quality", 75},
            {"chroma", chroma},
            {"overlays", overlays},
            {"psnr_gain_percent", gain}};
}

json results() {
    json r;
    r["profile"] = {{"one_way_delay_s", 0.0005}, {"jitter_s", 0.0}};
    r["series"]["table2"] = table2(30.0, 33.0); // 1.10x
    r["table1_separation"] = {{"psnr_gain_percent", 7.0}, {"image_only", {{"psnr_db", 34.5}}}};
    r["fig8_codecs"]["codecs"] = {{{"codec", "raw"}, {"psnr_db", 41.5}}};
    r["table3_drags"]["rows"] = {{{"intermediate", true},
                                  {"size", "half"},
                                  {"main_view", "endoscopic"},
                                  {"frames_shown", 340}},
                                 {{"intermediate", false},
                                  {"size", "half"},
                                  {"main_view", "endoscopic"},
                                  {"frames_shown", 50}}};
    r["table4_render"]["rows"] = {{{"view", "endoscopic"}, {"speedup", 3.0}}};
    r["pipeline"]["rows"] = {{{"pipelined_fraction_of_bound", 0.98}}};
    r["latency_sweep"]["rows"] = {latencyRow(1, 1.3), latencyRow(50, 2.1), latencyRow(100, 2.9)};
    r["separation_sweep"]["rows"] = {
        separationRow("4:2:0", "as served", 7.2), separationRow("4:2:0", "lines 1 px", 6.5),
        separationRow("4:4:4", "as served", 2.1), separationRow("4:2:0", "markers only", 1.2)};
    return r;
}

TEST(PaperAcceptance, EachFigureAgainstItsTarget) {
    const std::string text = wvc::bench::paperAcceptance(results());
    EXPECT_NE(text.find("| 1.10x | >= 2.30x | **no** |"), std::string::npos) << text;
    EXPECT_NE(text.find("| 7.00% | >= 17.00% | **no** |"), std::string::npos) << text;
    EXPECT_NE(text.find("| 6.80x | >= 5.00x | yes |"), std::string::npos) << text;
    EXPECT_NE(text.find("| 3.00x | >= 2.60x | yes |"), std::string::npos) << text;
    EXPECT_NE(text.find("| 0.98 | >= 0.90 | yes |"), std::string::npos) << text;
}

TEST(PaperAcceptance, ShortfallsQuoteTheSweeps) {
    const std::string text = wvc::bench::paperAcceptance(results());
    // 2.1x at 50 ms, 2.9x at 100 ms: 2.3x at 50 + (0.2 / 0.8) * 50 = 62.5 ms.
    EXPECT_NE(text.find("reach 2.3x at a round trip of about 62 ms"), std::string::npos) << text;
    EXPECT_NE(text.find("round trip is about 1.0 ms"), std::string::npos) << text;
    // The 4:2:0 rows other than markers only span 6.5-7.2%; 4:4:4 gives 2.1%.
    EXPECT_NE(text.find("within 6.5-7.2%"), std::string::npos) << text;
    EXPECT_NE(text.find("falls to 2.1% with 4:4:4"), std::string::npos) << text;
    EXPECT_NE(text.find("ours 7.0 dB (34.5 against 41.5)"), std::string::npos) << text;
    // Met figures get no reason.
    EXPECT_EQ(text.find("Short: frames shown"), std::string::npos) << text;
}

TEST(PaperAcceptance, ASweepThatNeverCrossesSaysHowFarItGot) {
    json r = results();
    r["latency_sweep"]["rows"] = {latencyRow(1, 1.3), latencyRow(200, 2.0)};
    const std::string text = wvc::bench::paperAcceptance(r);
    EXPECT_NE(text.find("reach 2.00x at a 200 ms round trip"), std::string::npos) << text;
}

} // namespace
