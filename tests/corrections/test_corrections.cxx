/// @file test_corrections.cxx
/// @brief corrections.json, the undo history, and corrections applied to a prepared phantom
/// with a stomach (dropped by preparation): include it, add a waypoint, undo back to the
/// prepared study exactly; the study folder keeps the regions and the prepared lumen.

#include "wvc/core/Error.h"
#include "wvc/corrections/CorrectionHistory.h"
#include "wvc/corrections/CorrectionsApplier.h"
#include "wvc/corrections/CorrectionsCache.h"
#include "wvc/phantom/Phantom.h"
#include "wvc/study/StudyFolder.h"
#include "wvc/study/StudyPreparation.h"
#include "wvc/study/StudyRegions.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace {

std::string scratch(const std::string& tag) {
    const char* base = std::getenv("WVC_TEST_TMP");
    const std::filesystem::path dir =
        std::filesystem::path(base ? base : "/tmp") / ("corrections_" + tag);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
}

long long lumenCount(vtkImageData* lumen) {
    const auto* m = static_cast<const unsigned char*>(lumen->GetScalarPointer());
    return std::count_if(m, m + lumen->GetNumberOfPoints(), [](unsigned char v) { return v; });
}

bool sameMask(vtkImageData* a, vtkImageData* b) {
    const auto* pa = static_cast<const unsigned char*>(a->GetScalarPointer());
    const auto* pb = static_cast<const unsigned char*>(b->GetScalarPointer());
    return a->GetNumberOfPoints() == b->GetNumberOfPoints() &&
           std::equal(pa, pa + a->GetNumberOfPoints(), pb);
}

/// The medium phantom with a stomach, prepared in memory (once for the file).
const wvc::Study& preparedWithStomach() {
    static const wvc::Study study = [] {
        wvc::PhantomOptions options;
        options.size = wvc::PhantomSize::Medium;
        options.seed = 3;
        options.hard.stomach = true;
        wvc::LoadedVolume volume;
        volume.ct = wvc::generatePhantom(options).ct;
        return wvc::prepareLoadedStudy(volume, wvc::PreparationOptions{});
    }();
    return study;
}

int stomachRegion(const wvc::Study& study) {
    for (const wvc::StudyRegion& r : study.info.regions)
        if (r.kind == "stomach")
            return r.id;
    return 0;
}

double nearestCamera(const wvc::Study& study, const std::array<double, 3>& p) {
    double best = 1e300;
    for (const auto& c : study.path)
        best = std::min(best, std::hypot(c.xyzMm[0] - p[0], c.xyzMm[1] - p[1], c.xyzMm[2] - p[2]));
    return best;
}

} // namespace

TEST(CorrectionsFile, RoundTripsAndRefusesWhatIsNotOne) {
    const std::string dir = scratch("file");
    wvc::Corrections c;
    c.include = {4, 9};
    c.exclude = {2};
    c.waypointsMm = {{10.5, -3.25, 120.0}};
    const std::string path = wvc::CorrectionsFile::pathIn(dir);
    wvc::CorrectionsFile::write(path, c);
    EXPECT_EQ(wvc::CorrectionsFile::read(path), c);
    const std::pair<const char*, const char*> bad[] = {
        {"not json", "not valid JSON"},
        {R"({"format": "other", "version": 1})", "not a wvc corrections file"},
        {R"({"format": "wvc-corrections", "version": 7})", "unsupported version"},
        {R"({"format": "wvc-corrections", "version": 1, "include": [0]})", "region id"},
        {R"({"format": "wvc-corrections", "version": 1, "waypoints_mm": [[1, 2]]})", "[x, y, z]"},
    };
    for (const auto& [text, words] : bad) {
        writeText(dir + "/bad.json", text);
        try {
            wvc::CorrectionsFile::read(dir + "/bad.json");
            ADD_FAILURE() << "accepted: " << text;
        } catch (const wvc::InputError& e) {
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
        }
    }
    EXPECT_THROW(wvc::CorrectionsFile::read(dir + "/missing.json"), wvc::IoError);
}

TEST(CorrectionHistory, LastWordOnARegionCountsAndUndoIsExact) {
    wvc::CorrectionHistory h;
    EXPECT_FALSE(h.canUndo());
    EXPECT_TRUE(h.include(3));
    EXPECT_FALSE(h.include(3)) << "nothing new";
    EXPECT_TRUE(h.exclude(3));
    EXPECT_TRUE(h.current().include.empty());
    EXPECT_EQ(h.current().exclude, std::vector<int>{3});
    h.addWaypoint({1, 2, 3});
    EXPECT_EQ(h.lastEdit(), "add waypoint 1");
    EXPECT_TRUE(h.undo());
    EXPECT_TRUE(h.current().waypointsMm.empty());
    EXPECT_TRUE(h.undo());
    EXPECT_EQ(h.current().include, std::vector<int>{3});
    EXPECT_TRUE(h.undo());
    EXPECT_TRUE(h.current().empty());
    EXPECT_FALSE(h.undo());
}

TEST(CorrectionsApplier, IncludeTheDroppedStomachAddAWaypointAndUndo) {
    const wvc::Study& prepared = preparedWithStomach();
    const int stomach = stomachRegion(prepared);
    ASSERT_GT(stomach, 0) << "preparation lists the stomach it dropped";
    const wvc::StudyRegion* region = wvc::StudyRegions::find(prepared.info, stomach);
    EXPECT_FALSE(region->kept);
    EXPECT_EQ(wvc::StudyRegions::idAtMm(prepared, region->centreMm), stomach)
        << "the region's centre lies in it";
    wvc::Study study = prepared;
    study.lumen = vtkSmartPointer<vtkImageData>::New();
    study.lumen->DeepCopy(prepared.lumen);

    wvc::CorrectionHistory history;
    history.include(stomach);
    wvc::CorrectionOutcome o = wvc::CorrectionsApplier::apply(study, history.current());
    const double voxelMl = prepared.info.spacingMm[0] * prepared.info.spacingMm[1] *
                           prepared.info.spacingMm[2] / 1000.0;
    EXPECT_GE(o.voxelsAdded * voxelMl, 0.95 * region->volumeMl) << "the stomach's voxels";
    EXPECT_EQ(lumenCount(study.lumen), prepared.info.lumenVoxels + o.voxelsAdded);
    EXPECT_EQ(study.info.lumenVoxels, lumenCount(study.lumen));
    EXPECT_TRUE(wvc::StudyRegions::find(study.info, stomach)->kept);
    ASSERT_TRUE(study.preparedLumen);
    EXPECT_TRUE(sameMask(study.preparedLumen, prepared.lumen));
    EXPECT_NE(
        std::find_if(study.info.notes.begin(), study.info.notes.end(),
                     [](const std::string& n) { return n.rfind("correction: took", 0) == 0; }),
        study.info.notes.end());

    // A waypoint in the stomach: the path now reaches it.
    EXPECT_GT(nearestCamera(prepared, region->centreMm), 20.0);
    history.addWaypoint(region->centreMm);
    o = wvc::CorrectionsApplier::apply(study, history.current());
    EXPECT_LT(nearestCamera(study, region->centreMm), 15.0) << "the path goes to the waypoint";
    EXPECT_LT(std::hypot(study.path.front().xyzMm[0] - prepared.path.front().xyzMm[0],
                         study.path.front().xyzMm[1] - prepared.path.front().xyzMm[1],
                         study.path.front().xyzMm[2] - prepared.path.front().xyzMm[2]),
              10.0)
        << "the rectum end stays";

    // Undo twice: the prepared study again, exactly.
    history.undo();
    history.undo();
    o = wvc::CorrectionsApplier::apply(study, history.current());
    EXPECT_TRUE(sameMask(study.lumen, prepared.lumen));
    EXPECT_FALSE(study.preparedLumen);
    EXPECT_EQ(study.path.size(), prepared.path.size());
    EXPECT_FALSE(wvc::StudyRegions::find(study.info, stomach)->kept);
}

/// The study facts a re-run makes, compared in full.
void expectSameStudy(const wvc::Study& a, const wvc::Study& b, const char* step) {
    SCOPED_TRACE(step);
    EXPECT_TRUE(sameMask(a.lumen, b.lumen));
    EXPECT_TRUE(sameMask(a.distance, b.distance)) << "the distance field, exactly";
    ASSERT_EQ(a.path.size(), b.path.size());
    for (size_t n = 0; n < a.path.size(); ++n)
        for (int c = 0; c < 3; ++c)
            ASSERT_DOUBLE_EQ(a.path[n].xyzMm[size_t(c)], b.path[n].xyzMm[size_t(c)]);
    EXPECT_EQ(a.surface->GetNumberOfPoints(), b.surface->GetNumberOfPoints());
    EXPECT_EQ(a.info.lumenVoxels, b.info.lumenVoxels);
    EXPECT_EQ(a.info.notes, b.info.notes);
    for (size_t n = 0; n < a.info.regions.size(); ++n)
        EXPECT_EQ(a.info.regions[n].kept, b.info.regions[n].kept);
}

TEST(CorrectionsApplier, ACacheChangesNothingButTheWork) {
    const wvc::Study& prepared = preparedWithStomach();
    const int stomach = stomachRegion(prepared);
    ASSERT_GT(stomach, 0);
    wvc::Study cached = prepared, whole = prepared;
    wvc::CorrectionsCache cache;
    const wvc::CorrectionsApplier::Options options;
    wvc::CorrectionsApplier::warm(cached, wvc::Corrections{}, cache, options);
    EXPECT_TRUE(cache.warmed());
    wvc::CorrectionHistory history;
    const auto step = [&](const char* what) {
        const wvc::CorrectionOutcome o =
            wvc::CorrectionsApplier::apply(cached, history.current(), options, {}, &cache);
        wvc::CorrectionsApplier::apply(whole, history.current());
        expectSameStudy(cached, whole, what);
        return o;
    };
    history.include(stomach);
    wvc::CorrectionOutcome o = step("include the stomach");
    EXPECT_TRUE(o.lumenChanged);
    EXPECT_GT(o.distanceShare, 0.0);
    EXPECT_LT(o.distanceShare, 1.0) << "distances transformed again around the stomach only";
    EXPECT_GE(o.piecesReused, 1) << "the colon's route is kept";
    history.addWaypoint(wvc::StudyRegions::find(prepared.info, stomach)->centreMm);
    o = step("add a waypoint in it");
    EXPECT_FALSE(o.lumenChanged) << "a waypoint leaves the lumen as it was";
    EXPECT_EQ(o.distanceShare, 0.0);
    EXPECT_GE(o.piecesRouted, 1) << "the piece with the waypoint is routed again";
    history.undo();
    step("undo the waypoint");
    history.undo();
    o = step("undo the stomach");
    EXPECT_TRUE(o.lumenChanged);
    EXPECT_LT(o.distanceShare, 1.0);
}

TEST(CorrectionsApplier, RefusesARegionTheStudyDoesNotHave) {
    wvc::Study study = preparedWithStomach();
    wvc::Corrections c;
    c.include = {65000};
    EXPECT_THROW(wvc::CorrectionsApplier::apply(study, c), wvc::InputError);
}

TEST(CorrectionsStudyFolder, KeepsRegionsBridgesAndThePreparedLumen) {
    wvc::Study study = preparedWithStomach();
    study.lumen = vtkSmartPointer<vtkImageData>::New();
    study.lumen->DeepCopy(preparedWithStomach().lumen);
    wvc::Corrections c;
    c.include = {stomachRegion(study)};
    wvc::CorrectionsApplier::apply(study, c);
    const std::string dir = scratch("folder");
    wvc::StudyFolder::write(dir, study);
    const wvc::Study back = wvc::StudyFolder::read(dir);
    ASSERT_TRUE(back.regions);
    ASSERT_TRUE(back.preparedLumen);
    EXPECT_TRUE(sameMask(back.preparedLumen, preparedWithStomach().lumen));
    ASSERT_EQ(back.info.regions.size(), study.info.regions.size());
    for (size_t n = 0; n < back.info.regions.size(); ++n) {
        EXPECT_EQ(back.info.regions[n].id, study.info.regions[n].id);
        EXPECT_EQ(back.info.regions[n].kind, study.info.regions[n].kind);
        EXPECT_EQ(back.info.regions[n].kept, study.info.regions[n].kept);
    }
    EXPECT_EQ(back.info.bridges.size(), study.info.bridges.size());
    // Written again without corrections: the prepared lumen's file goes.
    wvc::CorrectionsApplier::apply(study, wvc::Corrections{});
    wvc::StudyFolder::write(dir, study);
    EXPECT_FALSE(std::filesystem::exists(dir + "/lumen_prepared.vti"));
    EXPECT_FALSE(wvc::StudyFolder::read(dir).preparedLumen);
}
