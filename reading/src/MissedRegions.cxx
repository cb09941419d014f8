#include "wvc/reading/MissedRegions.h"

#include "PatchGeometry.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>

namespace wvc {

namespace {
constexpr int kViewpointCandidates = 64;
constexpr float kFar = std::numeric_limits<float>::infinity();
} // namespace

MissedRegionFinder::MissedRegionFinder(const SurfaceElements& elements,
                                       std::vector<glm::dvec3> cameras, CenterlineStops stops)
    : elements_(elements), cameras_(std::move(cameras)), stops_(std::move(stops)) {
    if (stops_.cameraCount() != static_cast<int>(cameras_.size()))
        stops_ = CenterlineStops(static_cast<int>(cameras_.size()));
}

std::vector<MissedRegion> MissedRegionFinder::find(const SeenMarks& marks,
                                                   double minDiameterMm) const {
    const int n = elements_.count();
    std::vector<int> inPatch(static_cast<std::size_t>(n), -1);
    std::vector<float> distance(static_cast<std::size_t>(n), kFar);
    std::vector<MissedRegion> regions;
    const double pi = 3.14159265358979323846;
    // A patch too small for a disc of the asked diameter cannot qualify (generous bound).
    const double minArea = 0.25 * pi * 0.25 * minDiameterMm * minDiameterMm;
    int patchId = 0;
    std::vector<int> queue;
    for (int seed = 0; seed < n; ++seed) {
        if (marks.seen(seed) || inPatch[static_cast<std::size_t>(seed)] >= 0)
            continue;
        MissedRegion region;
        queue.assign(1, seed);
        inPatch[static_cast<std::size_t>(seed)] = patchId;
        for (std::size_t at = 0; at < queue.size(); ++at) {
            int count = 0;
            const std::uint32_t* next = elements_.neighbours(queue[at], count);
            for (int i = 0; i < count; ++i) {
                const int e = static_cast<int>(next[i]);
                if (!marks.seen(e) && inPatch[static_cast<std::size_t>(e)] < 0) {
                    inPatch[static_cast<std::size_t>(e)] = patchId;
                    queue.push_back(e);
                }
            }
        }
        region.elements = queue;
        double area = 0.0;
        for (int e : region.elements)
            area += elements_.areaMm2(e);
        if (area >= minArea) {
            measure(region, marks);
            const double depth = depthToEdge(region, inPatch, patchId, distance);
            // The thickness along the wall, but no more than the outline's smallest width: a
            // patch that wraps around the colon (a whole loop) is as thick as it is long.
            if (depth >= 0.0)
                region.minDiameterMm =
                    std::min(region.minDiameterMm, 2.0 * depth + elements_.elementSizeMm());
            region.maxDiameterMm = std::max(region.maxDiameterMm, region.minDiameterMm);
            if (region.minDiameterMm >= minDiameterMm) {
                region.cameraIndex = viewpoint(region.centerMm);
                region.aimMm = region.centerMm;
                regions.push_back(std::move(region));
            }
        }
        ++patchId;
    }
    std::sort(regions.begin(), regions.end(), [](const MissedRegion& a, const MissedRegion& b) {
        return a.areaMm2 > b.areaMm2 ||
               (a.areaMm2 == b.areaMm2 && a.centerElement < b.centerElement);
    });
    return regions;
}

void MissedRegionFinder::measure(MissedRegion& region, const SeenMarks& marks) const {
    std::vector<glm::dvec3> points;
    std::vector<double> weights;
    points.reserve(region.elements.size());
    weights.reserve(region.elements.size());
    double reviewed = 0.0;
    region.areaMm2 = 0.0;
    for (int e : region.elements) {
        points.push_back(elements_.positionMm(e));
        weights.push_back(elements_.areaMm2(e));
        region.areaMm2 += elements_.areaMm2(e);
        if (marks.bits(e) & kReviewed)
            reviewed += elements_.areaMm2(e);
    }
    region.reviewedFraction = region.areaMm2 > 0.0 ? reviewed / region.areaMm2 : 0.0;
    const PatchGeometry g = PatchGeometry::of(points, weights);
    const double size = elements_.elementSizeMm();
    region.minDiameterMm = g.minWidth + size; // at most; the thickness where it has an edge
    region.maxDiameterMm = g.maxWidth + size;
    double best = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double d = glm::distance(points[i], g.centroid);
        if (d < best) {
            best = d;
            region.centerElement = region.elements[i];
            region.centerMm = points[i];
        }
    }
}

double MissedRegionFinder::depthToEdge(const MissedRegion& region, const std::vector<int>& inPatch,
                                       int patchId, std::vector<float>& distance) const {
    using Item = std::pair<float, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    const auto& dims = elements_.grid().dims;
    for (int e : region.elements) {
        int count = 0;
        const std::uint32_t* next = elements_.neighbours(e, count);
        bool edge = false;
        for (int i = 0; i < count && !edge; ++i)
            edge = inPatch[next[i]] != patchId;
        const auto v = elements_.voxel(e);
        for (int a = 0; a < 3 && !edge; ++a)
            edge = v[a] == 0 || v[a] == dims[a] - 1;
        if (edge) {
            distance[static_cast<std::size_t>(e)] = 0.0f;
            heap.push({0.0f, e});
        }
    }
    double deepest = heap.empty() ? -1.0 : 0.0;
    while (!heap.empty()) {
        const auto [d, e] = heap.top();
        heap.pop();
        if (d > distance[static_cast<std::size_t>(e)])
            continue;
        deepest = std::max(deepest, double(d));
        int count = 0;
        const std::uint32_t* next = elements_.neighbours(e, count);
        const glm::dvec3 p = elements_.positionMm(e);
        for (int i = 0; i < count; ++i) {
            const int m = static_cast<int>(next[i]);
            if (inPatch[static_cast<std::size_t>(m)] != patchId)
                continue;
            const float dm = d + static_cast<float>(glm::distance(p, elements_.positionMm(m)));
            if (dm < distance[static_cast<std::size_t>(m)]) {
                distance[static_cast<std::size_t>(m)] = dm;
                heap.push({dm, m});
            }
        }
    }
    for (int e : region.elements)
        distance[static_cast<std::size_t>(e)] = kFar;
    return deepest;
}

int MissedRegionFinder::viewpoint(const glm::dvec3& targetMm) const {
    std::vector<int> order;
    for (int i = 0; i < static_cast<int>(cameras_.size()); ++i)
        if (stops_.isStop(i))
            order.push_back(i);
    if (order.empty())
        return -1;
    const int candidates = std::min<int>(kViewpointCandidates, static_cast<int>(order.size()));
    auto nearer = [&](int a, int b) {
        return glm::distance(cameras_[static_cast<std::size_t>(a)], targetMm) <
               glm::distance(cameras_[static_cast<std::size_t>(b)], targetMm);
    };
    std::partial_sort(order.begin(), order.begin() + candidates, order.end(), nearer);
    for (int c = 0; c < candidates; ++c)
        if (elements_.clearLine(cameras_[static_cast<std::size_t>(order[c])], targetMm))
            return order[c];
    return order.front();
}

double MissedRegionFinder::seenFraction(const MissedRegion& region, const SeenMarks& marks) const {
    double seen = 0.0, total = 0.0;
    for (int e : region.elements) {
        total += elements_.areaMm2(e);
        if (marks.seen(e))
            seen += elements_.areaMm2(e);
    }
    return total > 0.0 ? seen / total : 0.0;
}

} // namespace wvc
