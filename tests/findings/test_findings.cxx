/// The findings model: C-RADS from size, segment names, findings.json round trip and its
/// refusals, the store's undo/redo, another program's change kept, and kill -9 while editing.

#include "wvc/core/Error.h"
#include "wvc/findings/CRads.h"
#include "wvc/findings/ColonSegmentEstimator.h"
#include "wvc/findings/FindingsStore.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace wvc;
namespace fs = std::filesystem;

namespace {
std::string gEditLoop;

std::string scratch(const std::string& name) {
    const char* base = std::getenv("WVC_TEST_TMP");
    const fs::path dir = fs::path(base ? base : "/tmp") / ("findings-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir.string();
}

Finding polyp(double size, std::array<double, 3> at = {1, 2, 3}) {
    Finding f;
    f.type = FindingType::Polyp;
    f.sizeMm = size;
    f.positionMm = at;
    return f;
}

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
}
} // namespace

TEST(CRads, SizesGiveTheCategoriesOfTheIssue) {
    EXPECT_FALSE(suggestedCRads(polyp(0.0)).has_value()); // not measured yet
    EXPECT_EQ(*suggestedCRads(polyp(5.0)), CRadsCategory::C1);
    EXPECT_EQ(*suggestedCRads(polyp(5.6)), CRadsCategory::C2); // reports round to whole mm
    EXPECT_EQ(*suggestedCRads(polyp(6.0)), CRadsCategory::C2);
    EXPECT_EQ(*suggestedCRads(polyp(9.0)), CRadsCategory::C2);
    EXPECT_EQ(*suggestedCRads(polyp(10.0)), CRadsCategory::C3);
    EXPECT_EQ(*suggestedCRads(polyp(29.0)), CRadsCategory::C3);
    Finding mass = polyp(30.0);
    mass.type = FindingType::Mass;
    EXPECT_EQ(*suggestedCRads(mass), CRadsCategory::C4);
    Finding diverticulum = polyp(12.0);
    diverticulum.type = FindingType::Diverticulum;
    EXPECT_FALSE(suggestedCRads(diverticulum).has_value());
    EXPECT_EQ(studyCRads({}), CRadsCategory::C1);
    EXPECT_EQ(studyCRads({polyp(7), polyp(4)}), CRadsCategory::C2);
    EXPECT_EQ(studyCRads({polyp(7), polyp(8), polyp(6)}), CRadsCategory::C3); // three of 6-9
    EXPECT_EQ(studyCRads({polyp(7), mass}), CRadsCategory::C4);
}

TEST(Names, TypesAndSegmentsRoundTrip) {
    for (int i = 0; i < kFindingTypeCount; ++i)
        EXPECT_EQ(*parseFindingType(findingTypeName(FindingType(i))), FindingType(i));
    for (int i = 0; i < kColonSegmentCount; ++i)
        EXPECT_EQ(*parseColonSegment(colonSegmentName(ColonSegment(i))), ColonSegment(i));
    EXPECT_FALSE(parseFindingType("tumour"));
    EXPECT_FALSE(parseColonSegment("splenic flexure"));
}

TEST(SegmentEstimator, ShortPathFallsBackToFractionsInOrder) {
    std::vector<std::array<double, 3>> path;
    for (int i = 0; i < 100; ++i) // a straight line: no flexures to find
        path.push_back({0.0, 0.0, double(i)});
    const ColonSegmentEstimator e(path, {1, 0, 0, 0, 1, 0, 0, 0, 1});
    EXPECT_EQ(e.segmentAt(0), ColonSegment::Rectum);
    EXPECT_EQ(e.segmentAt(20), ColonSegment::Sigmoid);
    EXPECT_EQ(e.segmentAt(60), ColonSegment::Transverse);
    EXPECT_EQ(e.segmentAt(99), ColonSegment::Cecum);
    for (int i = 1; i < 100; ++i)
        EXPECT_GE(int(e.segmentAt(i)), int(e.segmentAt(i - 1)));
    EXPECT_EQ(e.nearestIndex({0.2, 0.0, 41.3}), 41);
}

TEST(FindingsFile, RoundTripKeepsEveryField) {
    FindingsDocument doc;
    Finding f = polyp(8.5, {-12.25, 33.5, 7.125});
    f.id = 4;
    f.segment = ColonSegment::Descending;
    f.segmentEdited = true;
    f.note = "sessile, \"flat\"\nsecond line";
    FindingCamera c;
    c.state.cameraIndex = 120;
    c.state.direction = -1;
    c.state.flipped = true;
    c.state.yawDeg = 12.5f;
    c.state.pitchDeg = -3.0f;
    c.state.viewAngleDeg = 60.0f;
    c.eyeMm = {1, 2, 3};
    c.focalMm = {4, 5, 6};
    c.up = {0, 0, 1};
    f.camera = c;
    f.ruler = Ruler{{0, 0, 0}, {3, 4, 0}};
    f.source = "workstation";
    f.created = "2026-12-16T10:00:00Z";
    doc.findings.push_back(f);
    Finding b = polyp(0.0);
    b.id = 7;
    b.type = FindingType::Bookmark;
    doc.findings.push_back(b);
    doc.nextId = 9;
    const std::string text = FindingsFile::format(doc);
    EXPECT_NE(text.find("\"c_rads\": \"C2\""), std::string::npos);
    EXPECT_NE(text.find("\"study_c_rads\": \"C2\""), std::string::npos);
    EXPECT_EQ(FindingsFile::parse(text, "x"), doc);
    EXPECT_DOUBLE_EQ(f.ruler->lengthMm(), 5.0);
}

TEST(FindingsFile, RefusesBadFilesWithOneSentence) {
    const auto refused = [](const std::string& text) {
        try {
            FindingsFile::parse(text, "findings.json");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(refused("{"), "findings.json is not valid JSON");
    EXPECT_NE(refused(R"({"format":"other","version":1})").find("not a wvc findings file"),
              std::string::npos);
    EXPECT_NE(refused(R"({"format":"wvc-findings","version":2,"findings":[]})")
                  .find("unsupported version"),
              std::string::npos);
    const std::string head = R"({"format":"wvc-findings","version":1,"findings":[)";
    EXPECT_NE(refused(head + R"({"id":1,"type":"tumour","position_mm":[0,0,0],
        "segment":"rectum"}]})")
                  .find("\"type\" must be"),
              std::string::npos);
    EXPECT_NE(refused(head + R"({"id":1,"type":"polyp","position_mm":[0,0],
        "segment":"rectum"}]})")
                  .find("position_mm"),
              std::string::npos);
    EXPECT_NE(refused(head + R"({"id":1,"type":"polyp","position_mm":[0,0,0],"segment":"rectum"},
        {"id":1,"type":"polyp","position_mm":[0,0,0],"segment":"rectum"}]})")
                  .find("used twice"),
              std::string::npos);
    // Whole numbers that would not fit an int, or would overflow the next id, are refused.
    for (const char* id : {"2147483647", "-9223372036854775808", "18446744073709551615"})
        EXPECT_NE(refused(head + R"({"id":)" + id +
                          R"(,"type":"polyp","position_mm":[0,0,0],"segment":"rectum"}]})")
                      .find("\"id\" must be a whole number"),
                  std::string::npos)
            << id;
    EXPECT_NE(refused(head + R"(],"next_id":4294967297})").find("\"next_id\" must be a whole"),
              std::string::npos);
}

TEST(FindingsStore, AddRemoveUpdateUndoRedoAreWrittenAtOnce) {
    const std::string dir = scratch("store");
    FindingsStore store(dir);
    EXPECT_TRUE(store.findings().empty());
    const int a = store.add(polyp(6));
    const int b = store.add(polyp(11));
    EXPECT_EQ(a, 1);
    EXPECT_EQ(b, 2);
    Finding edited = *store.find(b);
    edited.note = "pedunculated";
    store.update(edited);
    store.remove(a);
    const auto onDisk = [&] { return FindingsStore(dir).findings(); };
    ASSERT_EQ(onDisk().size(), 1u);
    EXPECT_EQ(onDisk()[0].note, "pedunculated");
    EXPECT_EQ(store.undoText(), "remove finding 1");
    ASSERT_TRUE(store.undo()); // the removal
    EXPECT_EQ(onDisk().size(), 2u);
    ASSERT_TRUE(store.undo()); // the edit
    EXPECT_EQ(FindingsStore(dir).find(b)->note, "");
    EXPECT_EQ(store.redoText(), "edit finding 2");
    ASSERT_TRUE(store.redo());
    EXPECT_EQ(FindingsStore(dir).find(b)->note, "pedunculated");
    ASSERT_TRUE(store.undo());
    ASSERT_TRUE(store.undo()); // b's addition
    ASSERT_TRUE(store.undo()); // a's addition
    EXPECT_TRUE(onDisk().empty());
    EXPECT_FALSE(store.undo());
    ASSERT_TRUE(store.redo());
    ASSERT_TRUE(store.redo());
    EXPECT_EQ(onDisk().size(), 2u);
    EXPECT_EQ(store.add(polyp(3)), 3); // ids are never reused
    EXPECT_FALSE(store.canRedo());     // a new change ends the redo history
    EXPECT_THROW(store.remove(42), InputError);
}

TEST(FindingsStore, AnotherProgramsFindingIsKept) {
    const std::string dir = scratch("two-writers");
    FindingsStore workstation(dir);
    FindingsStore script(dir);
    const int mine = workstation.add(polyp(6));
    const int theirs = script.add(polyp(12)); // reads the workstation's first
    EXPECT_NE(mine, theirs);
    workstation.add(polyp(7)); // must not drop the script's finding
    EXPECT_EQ(FindingsStore(dir).findings().size(), 3u);
    EXPECT_TRUE(workstation.undo()); // the workstation's own last change only
    const FindingsStore after(dir);
    EXPECT_EQ(after.findings().size(), 2u);
    EXPECT_NE(after.find(theirs), nullptr);
    EXPECT_TRUE(script.reload());
}

TEST(FindingsStore, ReadingLeavesTheStudyFolderAsItIs) {
    // Opening and reloading take no lock (writes are renames), so a study in a folder the
    // reader may not write opens, and a reader adds nothing to the folder.
    const std::string dir = scratch("read-only");
    { FindingsStore(dir).add(polyp(8)); }
    fs::remove(dir + "/findings.json.lock");
    FindingsStore reader(dir);
    EXPECT_FALSE(reader.reload());
    EXPECT_EQ(reader.findings().size(), 1u);
    EXPECT_FALSE(fs::exists(dir + "/findings.json.lock"));
}

TEST(FindingsStore, UnreadableFileIsRefusedAndLeftAsItIs) {
    const std::string dir = scratch("corrupt");
    const std::string path = dir + "/findings.json";
    std::ofstream(path) << "{\"format\":\"wvc-findings\",\"version\":1,\"findings\":[{";
    EXPECT_THROW(FindingsStore store(dir), InputError);
    EXPECT_EQ(slurp(path), "{\"format\":\"wvc-findings\",\"version\":1,\"findings\":[{");
}

TEST(FindingsStore, KillNineDuringEditingKeepsEveryFindingButTheEditInFlight) {
    ASSERT_FALSE(gEditLoop.empty());
    std::mt19937 random(7);
    for (int round = 0; round < 6; ++round) {
        const std::string dir = scratch("kill9-" + std::to_string(round));
        int out[2];
        ASSERT_EQ(::pipe(out), 0);
        const pid_t pid = ::fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            ::dup2(out[1], 1);
            ::close(out[0]);
            ::execl(gEditLoop.c_str(), gEditLoop.c_str(), dir.c_str(), nullptr);
            ::_exit(127);
        }
        ::close(out[1]);
        FILE* lines = ::fdopen(out[0], "r");
        std::set<int> confirmed;
        char line[64];
        const int wanted = 10 + int(random() % 30);
        while (int(confirmed.size()) < wanted && std::fgets(line, sizeof line, lines)) {
            int id = 0;
            if (std::sscanf(line, "added %d", &id) == 1)
                confirmed.insert(id);
        }
        // Somewhere inside the next write (each takes a little under a millisecond or more).
        std::this_thread::sleep_for(std::chrono::microseconds(random() % 3000));
        ::kill(pid, SIGKILL);
        int status = 0;
        ::waitpid(pid, &status, 0);
        while (std::fgets(line, sizeof line, lines)) { // lines already in the pipe
            int id = 0;
            if (std::sscanf(line, "added %d", &id) == 1)
                confirmed.insert(id);
        }
        std::fclose(lines);
        ASSERT_TRUE(WIFSIGNALED(status)) << "round " << round;
        const FindingsStore reopened(dir); // must parse: never a torn file
        std::set<int> present;
        for (const Finding& f : reopened.findings()) {
            present.insert(f.id);
            if (confirmed.count(f.id) && f.id % 3 == 0) {
                EXPECT_EQ(f.note, "edited") << "finding " << f.id;
            }
        }
        for (int id : confirmed)
            EXPECT_TRUE(present.count(id)) << "finding " << id << " lost in round " << round;
        // At most the one add that was in flight made it to disk before its line.
        EXPECT_LE(present.size(), confirmed.size() + 1) << "round " << round;
        for (int id : present)
            EXPECT_LE(id, *confirmed.rbegin() + 1);
    }
}

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    if (argc > 1)
        gEditLoop = argv[1];
    return RUN_ALL_TESTS();
}
