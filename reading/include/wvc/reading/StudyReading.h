#pragma once
/// @file StudyReading.h
/// @brief One study's reading: which colon wall the frames rendered for it have shown, its
/// coverage per pass, its missed regions, kept in the study folder.

#include "wvc/core/ReadingSummary.h"
#include "wvc/reading/MissedRegions.h"
#include "wvc/reading/ReadingFiles.h"
#include "wvc/reading/SeenMarks.h"
#include "wvc/reading/SurfaceElements.h"
#include "wvc/reading/ViewMarker.h"
#include "wvc/reading/ViewingRules.h"
#include "wvc/reading/WallViewPlanner.h"
#include "wvc/study/Study.h"

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace wvc {

/// The lumen mask of a study as a LumenGrid (the study keeps the memory).
LumenGrid lumenGridOf(const Study& study);

/// @brief The reading of one study: surface elements, seen marks, frames per pass, missed
/// regions, and its files (ReadingFiles) when it has a folder.
///
/// Every frame rendered for the study marks what it shows (markView); the workstation, the
/// composed frames of handhelds, wvc-render and wvc-review all feed the same object while
/// the study is open. Thread-safe: one mutex guards the marks (the server marks on its
/// render thread and asks for the next missed region on its command thread).
class StudyReading {
public:
    /// Builds the study's surface elements and, when `folder` is not empty, loads the
    /// reading kept there. A reading that does not fit the study (another preparation) or
    /// cannot be read is moved aside (ReadingFiles::moveAside) and a new one starts; note()
    /// says so. Keeps a reference to `study`, which must outlive it.
    StudyReading(const Study& study, std::string folder, ViewingRules rules = {});

    const std::string& folder() const { return folder_; }
    /// What opening found: a restored reading, a new one, or one moved aside and why.
    const std::string& note() const { return note_; }
    const SurfaceElements& elements() const { return *elements_; }
    const ViewingRules& rules() const { return rules_; }

    /// Marks what a rendered view shows, for `pass`; counts the frame.
    ViewMarker::Result markView(const RenderedView& view, ReadingPass pass);
    Coverage coverage() const;
    ReadingSummary summary() const;
    /// Frames marked per ReadingPass.
    std::array<long long, 3> frames() const;
    /// Changes whenever a mark does (also by review and reset).
    std::uint64_t generation() const;

    /// The listed missed regions (smallest diameter at least 5 mm), largest first; computed
    /// again only when the marks changed.
    std::shared_ptr<const std::vector<MissedRegion>> missedRegions() const;
    /// Unseen patches with a smallest diameter of at least `minDiameterMm` (not cached).
    std::vector<MissedRegion> findRegions(double minDiameterMm) const;
    /// The largest listed region less than half looked at, marked looked at (kReviewed) from
    /// now on, aimed(); nothing when none is left.
    std::optional<MissedRegion> takeNextMissedRegion();
    /// `region` with the view that shows the most of its unseen wall (WallViewPlanner): the
    /// stop as cameraIndex and the point to face as aimMm; unchanged when no stop has any of
    /// it in view.
    MissedRegion aimed(MissedRegion region) const;
    /// Predicts views of the wall (the study's stops, these rules, a 70 degree view).
    const WallViewPlanner& planner() const { return *planner_; }
    /// A copy of the marks as they are now.
    SeenMarks marksNow() const;
    /// Marks a region looked at (a click on it in the list).
    void markReviewed(const MissedRegion& region);
    /// Share of a region's area seen now.
    double seenFraction(const MissedRegion& region) const;
    /// The mark bits of one element (SeenMarks).
    std::uint8_t marksOf(int element) const;
    /// For each element index (-1 allowed), whether it is unseen (false for -1).
    std::vector<bool> unseen(const std::vector<int>& elements) const;

    /// Clears every mark and frame count and starts a new reading (saved at once when the
    /// reading has a folder).
    void reset();
    /// Writes the reading files (merging marks another program saved meanwhile for the
    /// same reading). Throws IoError; does nothing without a folder.
    void save();
    /// save() when something changed and `intervalS` passed since the last save; errors are
    /// kept in lastSaveError() instead of thrown. True when it wrote.
    bool saveIfDue(double intervalS = 5.0);
    bool unsaved() const;
    std::string lastSaveError() const;

private:
    void load();
    void startNew();
    void saveLocked();

    const Study& study_;
    std::string folder_;
    ViewingRules rules_;
    std::unique_ptr<SurfaceElements> elements_;
    std::unique_ptr<MissedRegionFinder> finder_;
    std::unique_ptr<WallViewPlanner> planner_;
    mutable std::mutex mutex_;
    SeenMarks marks_;
    ReadingRecord record_; ///< marks_ is the live copy of record_.marks
    std::string note_;
    std::uint64_t savedGeneration_ = 0;
    std::chrono::steady_clock::time_point lastSave_;
    std::string lastSaveError_;
    mutable std::shared_ptr<const std::vector<MissedRegion>> regions_;
    mutable std::uint64_t regionsGeneration_ = ~0ull;
};

} // namespace wvc
