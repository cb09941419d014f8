#pragma once
/// @file ColonAnatomy.h
/// @brief Everything the synthetic colon is made of: the path, haustral folds, polyps,
/// tagged fluid pools, and the small-bowel gas pockets placed around it.

#include "ColonPath.h"
#include "PathContacts.h"

#include "wvc/phantom/Phantom.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace wvc {

class PhantomRandom;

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

/// @brief Tagged fluid filling the lumen up to one horizontal level over a stretch of the
/// path: fluid wherever the lumen lies more dependent (+y) than `levelY`.
struct LevelPoolSpec {
    int firstIndex = 0, lastIndex = 0;
    double levelY = 0;
};

/// @brief The stomach: an ellipsoid with a soft-tissue wall, gas above a fluid level.
struct StomachSpec {
    bool present = false;
    Vec3 center;
    Vec3 semiAxesMm; ///< of the inside (gas and contents)
    double wallMm = 4.0;
    double fluidLevelY = 0; ///< contents (tagged) where y > fluidLevelY
};

/// @brief A small-bowel loop filled with oral contrast: a tube along a dense axis.
struct BowelLoopSpec {
    std::vector<Vec3> axis; ///< 1 mm steps
    double radiusMm = 10;
    double wallMm = 2.0;
};

/// @brief A rectal catheter: a plastic tube with an air channel from outside the body into
/// the rectum, and an air-filled balloon (its membrane thinner than a voxel) around its tip.
struct RectalTubeSpec {
    bool present = false;
    Vec3 tip, outside; ///< axis from the tip in the rectum to a point outside the scan
    double coreMm = 2.5, wallMm = 1.5;
    Vec3 balloonCenter;
    double balloonMm = 12;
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
    // The hard cases (PhantomHardCases); empty or absent when off.
    /// Per path sample: the lumen radius as a fraction of the tube's (0: collapsed); empty
    /// means 1 everywhere.
    std::vector<double> lumenScaleAtSample;
    std::vector<LevelPoolSpec> levelPools;
    std::vector<int> levelPoolAtSample; ///< index into levelPools, or -1 (empty: none)
    StomachSpec stomach;
    std::vector<BowelLoopSpec> contrastLoops;
    RectalTubeSpec rectalTube;
    bool table = false;
    std::vector<PathContact> contacts; ///< where the tube lies against itself
    /// Lumen radius factor at a sample (1 when no segment is collapsed).
    double lumenScale(int sample) const {
        return lumenScaleAtSample.empty() ? 1.0 : lumenScaleAtSample[std::size_t(sample)];
    }
};

/// Builds the colon for a seed: jittered control points (retried until the tube keeps clear
/// of itself, the spine, the lungs and the skin), folds every 25-35 mm, four polyps, two or
/// three fluid pools and 6-8 small-bowel gas pockets.
ColonAnatomy buildColonAnatomy(std::uint32_t seed);
/// The same with the hard cases asked for (HardCaseAnatomy.cxx); with none it is
/// buildColonAnatomy(seed).
ColonAnatomy buildColonAnatomy(std::uint32_t seed, const PhantomHardCases& hard);

/// Loops that lie against each other press together: their axes are this fraction of the
/// sum of their radii closer than touching, and each flattens against the other.
constexpr double kLoopPress = 0.25;
/// The septum of two pressed loops (mm): thinner than a voxel of every phantom size, so
/// their lumens merge at the voxel grid over the flattened contact.
constexpr double kLoopSeptumMm = 0.5;

/// Internals shared with HardCaseAnatomy.cxx.
namespace colon_anatomy {
/// Jittered control points of the base path; `tangledSigmoid` replaces the sigmoid by a
/// redundant one whose loops pile up in the pelvis; `stomach` lowers the transverse colon
/// to make room for a stomach above it.
std::vector<PathControlPoint> controlPoints(PhantomRandom& rng, double jitter, bool tangledSigmoid,
                                            bool stomach);
/// Folds, polyps, pools and fold lookup for a finished path (consumes rng).
void dressPath(PhantomRandom& rng, ColonAnatomy& a);
/// The small-bowel gas pockets (consumes rng), clear of the colon and the distractors.
void placePockets(PhantomRandom& rng, ColonAnatomy& a);
/// Control point indices (into controlPoints) of the sigmoid's two limbs that `--kissing`
/// brings together: first limb begin/end, second limb begin/end.
std::array<int, 4> kissingLimbs(bool tangledSigmoid);
/// The body, spine and lung clearance of one sample (wall and fat included).
bool keepsClearOfBody(const PathSample& p, double wallMm, double haloMm);
bool bendsGently(const std::vector<PathSample>& s);
} // namespace colon_anatomy

/// True when the path keeps its tube clear of itself, the body edge, spine and lungs.
bool colonPathIsValid(const ColonPath& path, double wallMm, double haloMm);

} // namespace wvc
