/// @file test_reading_files.cxx
/// @brief The reading files in a study folder: a reading survives closing and reopening,
/// can be reset, is merged with what another program saved for the same reading, and a
/// damaged or foreign reading is moved aside with a note instead of failing.

#include "ReadingTestMasks.h"

#include "wvc/core/Error.h"
#include "wvc/reading/StudyReading.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

using namespace wvc;

namespace {

std::string scratch(const std::string& name) {
    const char* root = std::getenv("WVC_TEST_TMP");
    std::string dir =
        std::string(root ? root : "/tmp") + "/reading-" + name + "-" + std::to_string(::getpid());
    std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str());
    return dir;
}

bool exists(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0;
}

/// Looks at the wall from `y`: marks a 16 mm square of it.
void lookAtWall(StudyReading& reading, double y, ReadingPass pass) {
    RenderedView view = test::viewFrom({8, y, 30}, {1, 0, 0});
    const std::vector<float> depths = test::planeDepths(view, 19.8);
    view.depths = depths.data();
    reading.markView(view, pass);
}

} // namespace

TEST(ReadingFiles, AReadingSurvivesReopeningAndCanBeReset) {
    const std::string dir = scratch("reopen");
    const Study s = test::flatWallStudy();
    Coverage before;
    {
        StudyReading reading(s, dir);
        EXPECT_EQ(reading.note(), "a new reading");
        lookAtWall(reading, 12, ReadingPass::Forward);
        lookAtWall(reading, 26, ReadingPass::Backward);
        before = reading.coverage();
        EXPECT_GT(before.forward, 0.0);
        EXPECT_TRUE(reading.unsaved());
        reading.save();
        EXPECT_FALSE(reading.unsaved());
    }
    EXPECT_TRUE(exists(dir + "/reading.json"));
    EXPECT_TRUE(exists(dir + "/reading.marks"));
    StudyReading again(s, dir);
    EXPECT_EQ(again.note().rfind("reading restored", 0), 0u) << again.note();
    EXPECT_DOUBLE_EQ(again.coverage().forward, before.forward);
    EXPECT_DOUBLE_EQ(again.coverage().backward, before.backward);
    EXPECT_EQ(again.frames()[0], 1);
    EXPECT_EQ(again.frames()[1], 1);
    again.reset();
    EXPECT_EQ(again.coverage().seen, 0.0);
    StudyReading afterReset(s, dir);
    EXPECT_EQ(afterReset.coverage().seen, 0.0);
    EXPECT_EQ(afterReset.frames()[0], 0);
}

TEST(ReadingFiles, TwoProgramsSavingTheSameReadingKeepBothTheirMarks) {
    const std::string dir = scratch("merge");
    const Study s = test::flatWallStudy();
    { // the first program starts the reading
        StudyReading first(s, dir);
        first.save();
    }
    StudyReading workstation(s, dir), server(s, dir);
    lookAtWall(workstation, 12, ReadingPass::Forward);
    lookAtWall(server, 28, ReadingPass::Forward);
    const double one = workstation.coverage().forward, other = server.coverage().forward;
    server.save();
    workstation.save(); // merges what the server saved
    StudyReading reopened(s, dir);
    EXPECT_GT(reopened.coverage().forward, std::max(one, other) + 0.5 * std::min(one, other));
}

TEST(ReadingFiles, ADamagedOrForeignReadingIsMovedAside) {
    const std::string dir = scratch("damaged");
    const Study s = test::flatWallStudy();
    {
        StudyReading reading(s, dir);
        lookAtWall(reading, 20, ReadingPass::Forward);
        reading.save();
    }
    { // truncate the marks
        std::FILE* f = std::fopen((dir + "/reading.marks").c_str(), "r+b");
        ASSERT_NE(f, nullptr);
        ASSERT_EQ(::ftruncate(fileno(f), 40), 0);
        std::fclose(f);
    }
    StudyReading damaged(s, dir);
    EXPECT_NE(damaged.note().find("truncated"), std::string::npos) << damaged.note();
    EXPECT_NE(damaged.note().find("reading.marks.old"), std::string::npos) << damaged.note();
    EXPECT_EQ(damaged.coverage().seen, 0.0);
    EXPECT_TRUE(exists(dir + "/reading.marks.old"));
    damaged.save();

    // Another preparation of the study (its wall one voxel further): not this study's reading.
    Study other = test::flatWallStudy(21.0);
    StudyReading foreign(other, dir);
    EXPECT_NE(foreign.note().find("another preparation"), std::string::npos) << foreign.note();

    // Garbage is refused with a sentence, never read as marks.
    std::ofstream(dir + "/reading.marks", std::ios::binary) << "not a reading at all";
    const SurfaceElements e(lumenGridOf(s));
    EXPECT_THROW(ReadingFiles::load(dir, e), InputError);
}

TEST(ReadingFiles, SaveIfDueWaitsForChangesAndTheInterval) {
    const std::string dir = scratch("due");
    const Study s = test::flatWallStudy();
    StudyReading reading(s, dir);
    EXPECT_FALSE(reading.saveIfDue(0.0)); // nothing changed
    lookAtWall(reading, 20, ReadingPass::Forward);
    EXPECT_FALSE(reading.saveIfDue(3600.0)); // not yet
    EXPECT_TRUE(reading.saveIfDue(0.0));
    EXPECT_FALSE(reading.unsaved());
    StudyReading unsavedFolder(s, "");
    lookAtWall(unsavedFolder, 20, ReadingPass::Forward);
    EXPECT_FALSE(unsavedFolder.saveIfDue(0.0)); // no folder: kept in memory only
    EXPECT_NO_THROW(unsavedFolder.save());
}
