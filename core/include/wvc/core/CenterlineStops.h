#pragma once
/// @file CenterlineStops.h
/// @brief Which camera positions a fly-through stops at. Where the colon is collapsed, the
/// centerline bridges the gap with a straight line through tissue; playing and stepping jump
/// over those cameras to the next segment instead of showing frames of solid wall.

#include <vector>

namespace wvc {

/// @brief The camera positions of a centerline that are inside the lumen (stops), and
/// moves from stop to stop. A jump to any camera by index stays possible (a slider).
class CenterlineStops {
public:
    /// Every one of `cameraCount` cameras is a stop.
    explicit CenterlineStops(int cameraCount = 0);
    /// `isStop[i]`: camera i is a stop. When none is, every camera counts as one (a path
    /// wholly outside the lumen is still a path to fly along).
    explicit CenterlineStops(std::vector<bool> isStop);

    int cameraCount() const { return static_cast<int>(isStop_.size()); }
    bool isStop(int camera) const;
    /// The first stop after `camera` in `direction` (+1 or -1), or -1 when there is none.
    int nextStop(int camera, int direction) const;
    /// Cameras that are not stops (on bridges across collapsed segments).
    int skippedCount() const;

private:
    std::vector<bool> isStop_;
};

} // namespace wvc
