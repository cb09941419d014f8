#include "wvc/reading/WallViewPlanner.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace wvc {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// Margins of the prediction against the viewing rules (see the class comment).
constexpr double kReachShare = 0.9;
constexpr double kGrazingMarginDeg = 10.0;
constexpr double kConeMarginDeg = 5.0;
/// Bounds on the work of one bestView: elements looked at (a larger set is sampled evenly,
/// each sample standing for its share) and stops tried (the nearest).
constexpr std::size_t kMaxElements = 1500;
constexpr std::size_t kMaxStops = 160;
/// Aims tried per stop: directions to this many of the elements in view, then the mean
/// direction of those inside the best.
constexpr std::size_t kAimCandidates = 48;

double radians(double deg) {
    return deg * kPi / 180.0;
}

} // namespace

WallViewPlanner::WallViewPlanner(const SurfaceElements& elements, std::vector<glm::dvec3> cameras,
                                 CenterlineStops stops, ViewingRules rules, double viewAngleDeg)
    : elements_(elements), cameras_(std::move(cameras)) {
    if (stops.cameraCount() != static_cast<int>(cameras_.size()))
        stops = CenterlineStops(static_cast<int>(cameras_.size()));
    for (int i = 0; i < static_cast<int>(cameras_.size()); ++i)
        if (stops.isStop(i))
            stopIndex_.push_back(i);
    reachMm_ = kReachShare * rules.viewingDistanceMm;
    minCos_ = std::cos(radians(std::max(0.0, rules.maxGrazingDeg - kGrazingMarginDeg)));
    coneCos_ = std::cos(radians(std::max(1.0, 0.5 * viewAngleDeg - kConeMarginDeg)));
    rayAngleRad_ = radians(viewAngleDeg) / std::max(1, rules.samplesAcross);
}

double WallViewPlanner::weightFrom(int element, const glm::dvec3& eye,
                                   glm::dvec3& direction) const {
    const glm::dvec3 p = elements_.positionMm(element);
    const glm::dvec3 v = p - eye;
    const double d = glm::length(v);
    if (!(d > 1e-6) || d > reachMm_)
        return 0.0;
    direction = v / d;
    const glm::vec3 n = elements_.normal(element);
    const double facing = n == glm::vec3(0.0f) ? 1.0 : -glm::dot(glm::dvec3(n), direction);
    if (facing < minCos_ || !elements_.clearLine(eye, p))
        return 0.0;
    const double area = elements_.areaMm2(element);
    const double between = (d * rayAngleRad_) * (d * rayAngleRad_);
    return area * std::min(1.0, area * facing / between);
}

glm::dvec3 WallViewPlanner::bestAim(const std::vector<ElementInView>& seen, double& insideMm2,
                                    std::vector<int>* inside) const {
    insideMm2 = 0.0;
    if (seen.empty())
        return {0.0, 0.0, 1.0};
    auto weightInside = [&](const glm::dvec3& aim) {
        double w = 0.0;
        for (const ElementInView& s : seen)
            if (glm::dot(s.direction, aim) >= coneCos_)
                w += s.weightMm2;
        return w;
    };
    glm::dvec3 best = seen.front().direction;
    double bestW = -1.0;
    const std::size_t stride = std::max<std::size_t>(1, seen.size() / kAimCandidates);
    for (std::size_t i = 0; i < seen.size(); i += stride) {
        const double w = weightInside(seen[i].direction);
        if (w > bestW) {
            bestW = w;
            best = seen[i].direction;
        }
    }
    // Centre the cone on what it holds: the weighted mean direction of the elements inside.
    glm::dvec3 mean(0.0);
    for (const ElementInView& s : seen)
        if (glm::dot(s.direction, best) >= coneCos_)
            mean += s.weightMm2 * s.direction;
    if (glm::length(mean) > 1e-9) {
        const glm::dvec3 centred = glm::normalize(mean);
        const double w = weightInside(centred);
        if (w >= bestW) {
            bestW = w;
            best = centred;
        }
    }
    insideMm2 = bestW;
    if (inside)
        for (const ElementInView& s : seen)
            if (glm::dot(s.direction, best) >= coneCos_)
                inside->push_back(s.element);
    return best;
}

PlannedView WallViewPlanner::bestView(const std::vector<int>& elements,
                                      const SeenMarks& marks) const {
    PlannedView view;
    std::vector<int> unseen;
    for (int e : elements)
        if (e >= 0 && e < elements_.count() && !marks.seen(e))
            unseen.push_back(e);
    if (unseen.empty() || stopIndex_.empty())
        return view;
    // A large set is sampled evenly; each sample stands for `share` elements.
    const std::size_t stride = (unseen.size() + kMaxElements - 1) / kMaxElements;
    std::vector<int> sample;
    for (std::size_t i = 0; i < unseen.size(); i += stride)
        sample.push_back(unseen[i]);
    const double share = double(unseen.size()) / double(sample.size());
    glm::dvec3 centre(0.0);
    for (int e : sample)
        centre += elements_.positionMm(e);
    centre /= double(sample.size());
    double radius = 0.0;
    for (int e : sample)
        radius = std::max(radius, glm::distance(centre, elements_.positionMm(e)));
    std::vector<int> near;
    for (int s : stopIndex_)
        if (glm::distance(cameras_[static_cast<std::size_t>(s)], centre) <= reachMm_ + radius)
            near.push_back(s);
    std::sort(near.begin(), near.end(), [&](int a, int b) {
        return glm::distance(cameras_[static_cast<std::size_t>(a)], centre) <
               glm::distance(cameras_[static_cast<std::size_t>(b)], centre);
    });
    if (near.size() > kMaxStops)
        near.resize(kMaxStops);
    std::vector<ElementInView> seen;
    for (int s : near) {
        const glm::dvec3& eye = cameras_[static_cast<std::size_t>(s)];
        seen.clear();
        for (int e : sample) {
            ElementInView v;
            v.element = e;
            v.weightMm2 = share * weightFrom(e, eye, v.direction);
            if (v.weightMm2 > 0.0)
                seen.push_back(v);
        }
        double inside = 0.0;
        const glm::dvec3 aim = bestAim(seen, inside, nullptr);
        if (inside > view.expectedMm2) { // ties: the nearer stop
            view.expectedMm2 = inside;
            view.cameraIndex = s;
            view.aimMm = eye + 10.0 * aim;
            view.expected.clear();
            bestAim(seen, inside, &view.expected);
        }
    }
    return view;
}

} // namespace wvc
