/// @file test_paper_bench_smoke.cxx
/// @brief `wvc-bench paper --quick` on the small phantom study: it succeeds and every table
/// of results.json is filled (values are not asserted: performance is for the bench).

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {
std::string gBench, gStudy;

fs::path scratch() {
    const char* tmp = std::getenv("WVC_TEST_TMP");
    fs::path dir = fs::path(tmp ? tmp : "/tmp") / "paperbench-smoke";
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void expectRows(const nlohmann::json& rows, std::size_t atLeast, const char* what) {
    ASSERT_TRUE(rows.is_array()) << what;
    EXPECT_GE(rows.size(), atLeast) << what;
}
} // namespace

TEST(PaperBenchSmoke, QuickRunFillsEveryTable) {
    if (!fs::exists(fs::path(gStudy) / "study.json"))
        GTEST_SKIP() << "small study missing: " << gStudy;
    const fs::path out = scratch();
    const std::string cmd = "'" + gBench + "' paper --quick --study '" + gStudy + "' -o '" +
                            out.string() + "' > '" + (out / "log.txt").string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    std::ifstream log(out / "log.txt");
    const std::string logText((std::istreambuf_iterator<char>(log)), {});
    ASSERT_EQ(rc, 0) << logText;
    std::ifstream in(out / "results.json");
    ASSERT_TRUE(in) << "no results.json";
    const nlohmann::json r = nlohmann::json::parse(in);
    EXPECT_EQ(r["profile"]["name"], "paper");
    EXPECT_FALSE(r["machine"]["cpu"].get<std::string>().empty());
    expectRows(r["fig8_codecs"]["codecs"], 8, "Fig. 8 codecs");
    for (const auto& c : r["fig8_codecs"]["codecs"])
        EXPECT_GT(c["bytes_per_frame"].get<double>(), 0.0) << c.dump();
    EXPECT_GT(r["table1_separation"]["image_and_vector"]["psnr_db"].get<double>(), 0.0);
    EXPECT_GT(r["table1_separation"]["image_only"]["psnr_db"].get<double>(), 0.0);
    expectRows(r["series"]["table2"], 24, "Table 2");
    for (const auto& row : r["series"]["table2"])
        EXPECT_GT(row["frames_shown"].get<int>(), 0) << row.dump();
    expectRows(r["series"]["sweep"], 10, "Figs. 9-11 sweep");
    expectRows(r["pipeline"]["rows"], 2, "pipelined client");
    expectRows(r["latency_sweep"]["rows"], 2, "latency sweep");
    for (const auto& row : r["latency_sweep"]["rows"])
        EXPECT_GT(row["series1"]["frames_shown"].get<int>(), 0) << row.dump();
    expectRows(r["separation_sweep"]["rows"], 8, "separation sweep");
    for (const auto& row : r["separation_sweep"]["rows"])
        EXPECT_GT(row["psnr_image_only_db"].get<double>(), 0.0) << row.dump();
    expectRows(r["table3_drags"]["rows"], 8, "Table 3");
    for (const auto& row : r["table3_drags"]["rows"])
        EXPECT_GT(row["frames_shown"].get<int>(), 0) << row.dump();
    expectRows(r["live_series"]["rows"], 2, "live series");
    expectRows(r["table4_render"]["rows"], 12, "Table 4");
    EXPECT_LE(r["link"]["max_pacer_excess_bytes"].get<double>(), 0.0);
    for (const char* f :
         {"report.md", "fig8_codecs.png", "fig9_speed.png", "fig10_fps.png", "fig11_wait.png"})
        EXPECT_GT(fs::file_size(out / f), 100u) << f;
}

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    if (argc < 3) {
        fprintf(stderr, "usage: test_paper_bench_smoke WVC_BENCH SMALL_STUDY_DIR\n");
        return 2;
    }
    gBench = argv[1];
    gStudy = argv[2];
    return RUN_ALL_TESTS();
}
