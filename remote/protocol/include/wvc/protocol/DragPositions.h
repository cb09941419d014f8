#pragma once
/// @file DragPositions.h
/// @brief Intermediate pen positions of a drag (paper section 5, Eq. 1 and 2).

#include <vector>

namespace wvc::protocol {

/// @brief One generated pen position in full-frame pixels.
struct DragPoint {
    double x = 0.0;
    double y = 0.0;
};

/// N = max(1, floor(log2(max(|dx|, |dy|)))) for a step of (dx, dy) pixels (Eq. 1);
/// 1 when the pen did not move.
int intermediateCount(double dx, double dy);

/// The positions P_i = (xs + dx * i / N, ys + dy * i / N), i = 1..N, between two pen
/// positions (Eq. 2): N evenly spaced positions ending at the end position.
std::vector<DragPoint> intermediatePositions(DragPoint start, DragPoint end);

/// All positions for a pen path p0..pm: the intermediate positions of each consecutive
/// pair, in order, so p1..pm are included and p0 is not. Empty for fewer than 2 points.
std::vector<DragPoint> intermediatePath(const std::vector<DragPoint>& pen);

} // namespace wvc::protocol
