#pragma once
/// @file ColonAnatomy.h
/// @brief Everything the synthetic colon is made of: the path, haustral folds, polyps,
/// tagged fluid pools, and the small-bowel gas pockets placed around it.

#include "ColonPath.h"

#include <cstdint>
#include <string>
#include <vector>

namespace wvc {

/// @brief Segment indices along the path, rectum first.
enum ColonSegment : int {
    kRectum = 0,
    kSigmoid,
    kDescending,
    kSplenicFlexure,
    kTransverse,
    kHepaticFlexure,
    kAscending,
    kCecum,
    kSegmentCount
};

/// Name of a segment ("rectum", "sigmoid", ...).
const char* colonSegmentName(int segment);

/// @brief A ring-shaped inward ridge of soft tissue across the lumen.
struct HaustralFold {
    double s = 0;               ///< arc length of the ridge's crest
    double halfWidthMm = 1.5;   ///< half the thickness along the path
    double depthFraction = 0.3; ///< protrusion at the crest, as a fraction of the radius
    double phase = 0;           ///< angle of the gentle 3-lobed modulation (radians)
};

/// @brief A soft-tissue sphere on the wall.
struct PolypSpec {
    int segment = 0;
    int sampleIndex = 0;
    double diameterMm = 0;
    Vec3 center;
};

/// @brief A tagged-fluid pool over an arc-length range.
struct FluidPoolSpec {
    int segment = 0;
    int firstIndex = 0, lastIndex = 0;
    double fillFraction = 0.3;
};

/// @brief An air sphere in the small bowel, not connected to the colon.
struct GasPocketSpec {
    Vec3 center;
    double radiusMm = 0;
};

/// @brief The whole synthetic colon and its distractors, in LPS mm.
struct ColonAnatomy {
    ColonPath path;
    std::vector<HaustralFold> folds;
    std::vector<PolypSpec> polyps;
    std::vector<FluidPoolSpec> pools;
    std::vector<GasPocketSpec> pockets;
    double wallMm = 3.0; ///< colon wall (soft tissue) thickness
    double haloMm = 5.0; ///< pericolic fat around the wall
    /// Per path sample: index of the fold whose crest is within reach, or -1.
    std::vector<int> foldAtSample;
    /// Per path sample: fluid surface height above the axis along +y (mm); fluid fills the
    /// lumen where (p - axis).y > level. A very large value means no fluid.
    std::vector<double> fluidLevelAtSample;
};

/// Builds the colon for a seed: jittered control points (retried until the tube keeps clear
/// of itself, the spine, the lungs and the skin), folds every 25-35 mm, four polyps, two or
/// three fluid pools and 6-8 small-bowel gas pockets.
ColonAnatomy buildColonAnatomy(std::uint32_t seed);

/// True when the path keeps its tube clear of itself, the body edge, spine and lungs.
bool colonPathIsValid(const ColonPath& path, double wallMm, double haloMm);

} // namespace wvc
