#include "ReviewFlight.h"

#include "wvc/rendering/OverviewScene.h"

#include <cstdio>

namespace wvc {

namespace {
/// After the listed regions, the missed-region pass turns to thinner unseen patches down to
/// this smallest diameter (a small polyp, or a larger one seen edge-on, may still hide there).
constexpr double kThinPatchMm = 2.0;

std::string percent(double fraction) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f %%", 100.0 * fraction);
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

int ReviewFlight::flyThinPatches(int frameBudget) {
    NavigationState state;
    state.viewAngleDeg = options_.fovDeg;
    int frames = 0;
    while (frames < frameBudget) {
        std::optional<NavigationState> view;
        for (const MissedRegion& r : reading_.findRegions(kThinPatchMm)) {
            if (r.reviewedFraction >= 0.5)
                continue;
            reading_.markReviewed(r); // offered once, like a listed region
            if ((view = source_.regionView(state, r)))
                break;
        }
        if (!view)
            break;
        state = *view;
        render(state);
        ++frames;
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
        // The listed regions, each once; then thinner patches while the frames stay within
        // a fifth of the passes'.
        const int passes = r.forwardFrames + r.backwardFrames;
        r.missedFrames = flyMissedRegions(std::max(1, passes));
        r.thinFrames = flyThinPatches(passes / 5 - r.missedFrames);
        r.missedFrames += r.thinFrames;
        r.seenAfterMissed = reading_.coverage().seen;
        for (const MissedRegion& p : r.patches)
            r.patchSeenAfterMissed.push_back(reading_.seenFraction(p));
        log("missed-region pass: " + std::to_string(r.missedFrames) + " frames (" +
            std::to_string(r.thinFrames) + " at thinner patches), " + percent(*r.seenAfterMissed) +
            " seen, " + std::to_string(reading_.missedRegions()->size()) +
            " missed regions of 5 mm or more left");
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
