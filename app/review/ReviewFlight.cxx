#include "ReviewFlight.h"

#include "wvc/reading/UnseenWallSweep.h"
#include "wvc/rendering/OverviewScene.h"

#include <cstdio>

namespace wvc {

namespace {
/// The sweep over the rest of the unseen wall reports its progress every this many frames.
constexpr int kSweepLogFrames = 50;
std::string percent(double fraction) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f %%", 100.0 * fraction);
    return text;
}

std::string area(double mm2) {
    char text[32];
    std::snprintf(text, sizeof text, "%.0f mm2", mm2);
    return text;
}
} // namespace

ReviewFlight::ReviewFlight(const Study& study, const ReviewOptions& options)
    : study_(study), options_(options), reading_(study, ""), source_(study) {
    source_.setReading(&reading_);
}

void ReviewFlight::render(const NavigationState& state) {
    source_.renderView(state, ViewType::Endoscopic, options_.width, options_.height);
}

int ReviewFlight::flyPass(int direction) {
    const CenterlineStops stops = centerlineStops(study_);
    NavigationState state;
    state.direction = static_cast<std::int8_t>(direction);
    state.viewAngleDeg = options_.fovDeg;
    state.cameraIndex = direction > 0 ? 0 : stops.cameraCount() - 1;
    if (!stops.isStop(state.cameraIndex) && !stepAlongCenterline(state, stops))
        return 0;
    int frames = 0;
    do {
        render(state);
        ++frames;
    } while (stepAlongCenterline(state, stops));
    return frames;
}

int ReviewFlight::flyMissedRegions(int frameBudget) {
    NavigationState state;
    state.viewAngleDeg = options_.fovDeg;
    int frames = 0;
    while (frames < frameBudget) {
        const std::optional<NavigationState> view = source_.missedRegionView(state);
        if (!view)
            break;
        state = *view;
        render(state);
        ++frames;
    }
    return frames;
}

int ReviewFlight::flySweep(int frameBudget, ReviewResult& result,
                           const std::function<void(const std::string&)>& log) {
    std::vector<glm::dvec3> cameras;
    for (const CenterlinePoint& p : study_.path)
        cameras.emplace_back(p.xyzMm[0], p.xyzMm[1], p.xyzMm[2]);
    const WallViewPlanner planner(reading_.elements(), std::move(cameras), centerlineStops(study_),
                                  reading_.rules(), options_.fovDeg);
    UnseenWallSweep sweep(planner, reading_.marksNow());
    result.outOfViewMm2 = sweep.outOfViewMm2();
    NavigationState state;
    state.viewAngleDeg = options_.fovDeg;
    int frames = 0;
    while (frames < frameBudget) {
        const PlannedView planned = sweep.next(reading_.marksNow());
        MissedRegion target;
        target.cameraIndex = planned.cameraIndex;
        target.aimMm = planned.aimMm;
        const std::optional<NavigationState> view = source_.regionView(state, target);
        if (!view)
            break;
        state = *view;
        render(state);
        ++frames;
        sweep.shown(planned, reading_.marksNow());
        if (frames % kSweepLogFrames == 0)
            log("  the rest of the unseen wall: " + std::to_string(frames) + " frames, " +
                percent(reading_.coverage().seen) + " seen");
    }
    return frames;
}

ReviewResult ReviewFlight::fly(const std::function<void(const std::string&)>& log) {
    ReviewResult r;
    r.surfaceAreaMm2 = reading_.coverage().surfaceAreaMm2;
    r.forwardFrames = flyPass(+1);
    r.seenForward = reading_.coverage().forward;
    log("forward pass: " + std::to_string(r.forwardFrames) + " frames, " + percent(*r.seenForward) +
        " of the wall seen");
    if (options_.bothDirections) {
        r.backwardFrames = flyPass(-1);
        r.seenBoth = reading_.coverage().both;
        log("backward pass: " + std::to_string(r.backwardFrames) + " frames, " +
            percent(*r.seenBoth) + " seen by the two passes");
    }
    r.patches = *reading_.missedRegions();
    log(std::to_string(r.patches.size()) + " missed regions of 5 mm or more");
    if (options_.missed) {
        // The listed regions, each once; then the rest of the unseen wall, whatever its
        // patches' size, while the frames stay within a fifth of the passes'.
        const int passes = r.forwardFrames + r.backwardFrames;
        r.missedFrames = flyMissedRegions(std::max(1, passes));
        log("listed missed regions: " + std::to_string(r.missedFrames) + " frames, " +
            percent(reading_.coverage().seen) + " seen");
        r.sweepFrames = flySweep(passes / 5 - r.missedFrames, r, log);
        r.missedFrames += r.sweepFrames;
        r.seenAfterMissed = reading_.coverage().seen;
        for (const MissedRegion& p : r.patches)
            r.patchSeenAfterMissed.push_back(reading_.seenFraction(p));
        log("missed-region pass: " + std::to_string(r.missedFrames) + " frames (" +
            std::to_string(r.sweepFrames) + " at the rest of the unseen wall), " +
            percent(*r.seenAfterMissed) + " seen, " +
            std::to_string(reading_.missedRegions()->size()) +
            " missed regions of 5 mm or more left; " + area(r.outOfViewMm2) +
            " of the wall unseen after the listed regions is in view from no stop");
    }
    return r;
}

RgbImage ReviewFlight::overviewUnseen() {
    source_.setOverviewPaintsUnseen(true);
    source_.overview().paintUnseen(reading_, 0.0);
    return source_
        .renderView(NavigationState{}, ViewType::Overview, options_.width, options_.height)
        .image;
}

} // namespace wvc
