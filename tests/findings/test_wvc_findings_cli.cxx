/// wvc-findings as a script drives it, on a copy of the small phantom study: add the
/// phantom's known polyps, list them (text and JSON), remove one; bad command lines are one
/// line on stderr and exit 2.

#include "wvc/findings/FindingsStore.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {
std::string gStudy;

struct CliRun {
    int code = -1;
    std::string out;
};

CliRun run(const std::string& args) {
    const std::string command =
        std::string(std::getenv("WVC_BIN_DIR")) + "/wvc-findings " + args + " 2>&1";
    CliRun r;
    FILE* p = ::popen(command.c_str(), "r");
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, p))
        r.out.append(buffer, n);
    const int status = ::pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::string copyOfStudy(const std::string& name) {
    const char* tmp = std::getenv("WVC_TEST_TMP");
    const fs::path dir = fs::path(tmp ? tmp : "/tmp") / name;
    fs::remove_all(dir);
    fs::copy(gStudy, dir, fs::copy_options::recursive);
    fs::remove(dir / "findings.json");
    return dir.string();
}

nlohmann::json truth() {
    std::ifstream in(fs::path(gStudy).parent_path() / "small" / "ct.truth.json");
    return nlohmann::json::parse(in);
}
} // namespace

TEST(WvcFindings, AddListRemoveThePhantomPolyps) {
    const std::string study = copyOfStudy("findings-cli");
    EXPECT_EQ(run(study + " list").out, "no findings\nstudy C-RADS: C1 (normal colon or benign "
                                        "lesion)\n");
    const nlohmann::json polyps = truth()["polyps"];
    ASSERT_GE(polyps.size(), 3u);
    int expectedId = 1;
    for (const auto& p : polyps) {
        const auto c = p["center_mm"];
        char point[128];
        std::snprintf(point, sizeof point, "%.3f,%.3f,%.3f", c[0].get<double>(), c[1].get<double>(),
                      c[2].get<double>());
        const CliRun added = run(study + " add --point " + point + " --size " +
                                 std::to_string(p["diameter_mm"].get<double>()) +
                                 " --type polyp --note 'phantom polyp'");
        ASSERT_EQ(added.code, 0) << added.out;
        EXPECT_EQ(added.out, std::to_string(expectedId++) + "\n"); // prints the new id
    }
    const CliRun listed = run(study + " list --json");
    ASSERT_EQ(listed.code, 0) << listed.out;
    const nlohmann::json doc = nlohmann::json::parse(listed.out);
    ASSERT_EQ(doc["findings"].size(), polyps.size());
    for (std::size_t i = 0; i < polyps.size(); ++i) {
        // The segment estimated from the centerline is the phantom's true one.
        EXPECT_EQ(doc["findings"][i]["segment"], polyps[i]["segment"]) << "polyp " << i;
        EXPECT_EQ(doc["findings"][i]["note"], "phantom polyp");
    }
    EXPECT_EQ(doc["study_c_rads"], "C3"); // the 10 mm polyp
    const CliRun text = run(study + " list");
    EXPECT_NE(text.out.find("study C-RADS: C3"), std::string::npos) << text.out;
    EXPECT_EQ(run(study + " remove 2").code, 0);
    const wvc::FindingsStore store(study);
    EXPECT_EQ(store.findings().size(), polyps.size() - 1);
    EXPECT_EQ(store.find(2), nullptr);
}

TEST(WvcFindings, MistakesAreOneLineAndExitTwo) {
    const std::string study = copyOfStudy("findings-cli-bad");
    for (const std::string args :
         {study + " remove 9", study + " add --point 1,2", study + " add --point 1e9,0,0",
          study + " add --point 0,0,0 --type tumour", study + " add --point 0,0,0 --size -3",
          study + " frobnicate", std::string("/nonexistent list"), study + " remove x"}) {
        const CliRun r = run(args);
        EXPECT_EQ(r.code, 2) << args << ": " << r.out;
        EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << ": " << r.out;
        EXPECT_EQ(r.out.rfind("wvc-findings: ", 0), 0u) << r.out;
    }
    EXPECT_EQ(run("--help").code, 0);
}

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    if (argc > 1)
        gStudy = argv[1];
    return RUN_ALL_TESTS();
}
