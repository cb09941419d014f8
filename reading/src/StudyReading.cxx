#include "wvc/reading/StudyReading.h"

#include "wvc/core/Error.h"

#include <ctime>
#include <random>

namespace wvc {

namespace {

std::string utcNow() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return text;
}

std::uint64_t newReadingId() {
    std::random_device device;
    const std::uint64_t high = device(), low = device();
    const auto clock =
        static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count());
    return ((high << 32) ^ low ^ clock) | 1u; // never 0
}

std::vector<glm::dvec3> cameraPositions(const Study& study) {
    std::vector<glm::dvec3> cameras;
    cameras.reserve(study.path.size());
    for (const CenterlinePoint& p : study.path)
        cameras.emplace_back(p.xyzMm[0], p.xyzMm[1], p.xyzMm[2]);
    return cameras;
}

std::string percent(double fraction) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f %%", 100.0 * fraction);
    return text;
}

} // namespace

LumenGrid lumenGridOf(const Study& study) {
    if (!study.lumen || study.lumen->GetScalarType() != VTK_UNSIGNED_CHAR ||
        study.lumen->GetNumberOfScalarComponents() != 1)
        throw InputError("reading: the study has no lumen mask");
    LumenGrid grid;
    int dims[3];
    double spacing[3], origin[3];
    study.lumen->GetDimensions(dims);
    study.lumen->GetSpacing(spacing);
    study.lumen->GetOrigin(origin);
    for (int a = 0; a < 3; ++a) {
        grid.dims[a] = dims[a];
        grid.spacingMm[a] = spacing[a];
        grid.originMm[a] = origin[a];
    }
    grid.voxels = static_cast<const std::uint8_t*>(study.lumen->GetScalarPointer());
    return grid;
}

StudyReading::StudyReading(const Study& study, std::string folder, ViewingRules rules)
    : study_(study), folder_(std::move(folder)), rules_(rules),
      elements_(std::make_unique<SurfaceElements>(lumenGridOf(study))),
      finder_(std::make_unique<MissedRegionFinder>(*elements_, cameraPositions(study),
                                                   centerlineStops(study))),
      planner_(std::make_unique<WallViewPlanner>(*elements_, cameraPositions(study),
                                                 centerlineStops(study), rules)),
      marks_(*elements_), lastSave_(std::chrono::steady_clock::now()) {
    startNew();
    if (!folder_.empty())
        load();
}

void StudyReading::startNew() {
    marks_.reset();
    record_ = ReadingRecord{};
    record_.readingId = newReadingId();
    record_.started = utcNow();
    savedGeneration_ = marks_.generation();
}

void StudyReading::load() {
    try {
        std::optional<ReadingRecord> loaded = ReadingFiles::load(folder_, *elements_);
        if (!loaded) {
            note_ = "a new reading";
            return;
        }
        marks_.assign(loaded->marks);
        record_ = std::move(*loaded);
        savedGeneration_ = marks_.generation();
        note_ = "reading restored: " + percent(marks_.coverage().seen) + " of the wall seen";
    } catch (const Error& e) {
        std::string moved;
        try {
            moved = ReadingFiles::moveAside(folder_);
        } catch (const Error& m) {
            moved = m.what();
        }
        startNew();
        note_ =
            std::string("a new reading (") + e.what() + (moved.empty() ? "" : "; ") + moved + ")";
    }
}

ViewMarker::Result StudyReading::markView(const RenderedView& view, ReadingPass pass) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ViewMarker::Result r = ViewMarker::mark(view, *elements_, marks_, seenBit(pass), rules_);
    ++record_.frames[static_cast<std::size_t>(pass)];
    return r;
}

Coverage StudyReading::coverage() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return marks_.coverage();
}

ReadingSummary StudyReading::summary() const {
    const Coverage c = coverage();
    return {c.seen, c.forward, c.backward};
}

std::array<long long, 3> StudyReading::frames() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return record_.frames;
}

std::uint64_t StudyReading::generation() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return marks_.generation();
}

std::shared_ptr<const std::vector<MissedRegion>> StudyReading::missedRegions() const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!regions_ || regionsGeneration_ != marks_.generation()) {
        regions_ = std::make_shared<const std::vector<MissedRegion>>(
            finder_->find(marks_, MissedRegionFinder::kListedMinDiameterMm));
        regionsGeneration_ = marks_.generation();
    }
    return regions_;
}

std::vector<MissedRegion> StudyReading::findRegions(double minDiameterMm) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return finder_->find(marks_, minDiameterMm);
}

std::optional<MissedRegion> StudyReading::takeNextMissedRegion() {
    const auto regions = missedRegions();
    for (const MissedRegion& r : *regions)
        if (r.reviewedFraction < 0.5) {
            markReviewed(r);
            return aimed(r);
        }
    return std::nullopt;
}

MissedRegion StudyReading::aimed(MissedRegion region) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const PlannedView view = planner_->bestView(region.elements, marks_);
    if (view.cameraIndex >= 0) {
        region.cameraIndex = view.cameraIndex;
        region.aimMm = view.aimMm;
    }
    return region;
}

SeenMarks StudyReading::marksNow() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return marks_;
}

void StudyReading::markReviewed(const MissedRegion& region) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (int e : region.elements)
        if (e >= 0 && e < elements_->count())
            marks_.mark(e, kReviewed);
}

double StudyReading::seenFraction(const MissedRegion& region) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return finder_->seenFraction(region, marks_);
}

std::uint8_t StudyReading::marksOf(int element) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return element >= 0 && element < elements_->count() ? marks_.bits(element) : 0;
}

std::vector<bool> StudyReading::unseen(const std::vector<int>& elements) const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<bool> out(elements.size(), false);
    for (std::size_t i = 0; i < elements.size(); ++i)
        out[i] = elements[i] >= 0 && elements[i] < elements_->count() && !marks_.seen(elements[i]);
    return out;
}

void StudyReading::reset() {
    std::lock_guard<std::mutex> lock(mutex_);
    startNew();
    ++savedGeneration_; // unsaved until written
    if (!folder_.empty())
        saveLocked();
}

void StudyReading::saveLocked() {
    // Another program (a server beside the workstation) may have saved marks for the same
    // reading since: keep them too.
    try {
        if (auto disk = ReadingFiles::load(folder_, *elements_);
            disk && disk->readingId == record_.readingId)
            marks_.merge(disk->marks);
    } catch (const Error&) {
        // a damaged file on disk is replaced by ours
    }
    record_.marks = marks_.bytes();
    record_.updated = utcNow();
    ReadingFiles::save(folder_, *elements_, record_, marks_.coverage(), rules_);
    record_.marks.clear();
    record_.marks.shrink_to_fit();
    savedGeneration_ = marks_.generation();
    lastSave_ = std::chrono::steady_clock::now();
    lastSaveError_.clear();
}

void StudyReading::save() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!folder_.empty())
        saveLocked();
}

bool StudyReading::saveIfDue(double intervalS) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (folder_.empty() || savedGeneration_ == marks_.generation())
        return false;
    const double since =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - lastSave_).count();
    if (since < intervalS)
        return false;
    try {
        saveLocked();
        return true;
    } catch (const Error& e) {
        lastSaveError_ = e.what();
        lastSave_ = std::chrono::steady_clock::now(); // retry after another interval
        return false;
    }
}

bool StudyReading::unsaved() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return !folder_.empty() && savedGeneration_ != marks_.generation();
}

std::string StudyReading::lastSaveError() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return lastSaveError_;
}

} // namespace wvc
