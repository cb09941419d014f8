#include "wvc/protocol/DragPositions.h"

#include <algorithm>
#include <cmath>

namespace wvc::protocol {

int intermediateCount(double dx, double dy) {
    const double largest = std::max(std::fabs(dx), std::fabs(dy));
    if (largest < 2.0)
        return 1; // log2 of 0 or 1 pixel is <= 0
    return std::max(1, static_cast<int>(std::floor(std::log2(largest))));
}

std::vector<DragPoint> intermediatePositions(DragPoint start, DragPoint end) {
    const double dx = end.x - start.x;
    const double dy = end.y - start.y;
    const int n = intermediateCount(dx, dy);
    std::vector<DragPoint> points;
    points.reserve(static_cast<std::size_t>(n));
    for (int i = 1; i <= n; ++i) {
        const double t = static_cast<double>(i) / n;
        points.push_back({start.x + dx * t, start.y + dy * t});
    }
    points.back() = end; // exactly the pen position, free of rounding
    return points;
}

std::vector<DragPoint> intermediatePath(const std::vector<DragPoint>& pen) {
    std::vector<DragPoint> all;
    for (std::size_t i = 1; i < pen.size(); ++i) {
        const std::vector<DragPoint> step = intermediatePositions(pen[i - 1], pen[i]);
        all.insert(all.end(), step.begin(), step.end());
    }
    return all;
}

} // namespace wvc::protocol
