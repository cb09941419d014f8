#pragma once
/// @file MissedRegions.h
/// @brief The colon wall a reading has not seen, as connected patches with their size,
/// centre and the centerline position to look at them from.

#include "wvc/core/CenterlineStops.h"
#include "wvc/reading/SeenMarks.h"
#include "wvc/reading/SurfaceElements.h"

#include <glm/vec3.hpp>

#include <vector>

namespace wvc {

/// @brief One connected patch of unseen wall.
struct MissedRegion {
    double areaMm2 = 0.0;
    /// Thickness: the diameter of the largest disc the patch holds (twice the largest
    /// distance, along the wall, from a patch element to the patch's edge, plus one
    /// element), but no more than the smallest width of its outline seen face-on (a patch
    /// that wraps around the colon has edges only at its ends).
    double minDiameterMm = 0.0;
    /// Extent: the diameter of the patch's outline seen face-on (projected onto its
    /// best-fitting plane), plus one element (and at least the smallest diameter).
    double maxDiameterMm = 0.0;
    glm::dvec3 centerMm{0.0}; ///< the patch element nearest the patch's area centroid
    int centerElement = -1;
    /// The nearest fly-through stop from which a straight line through the lumen reaches
    /// the centre (the nearest stop when none does), -1 without cameras; the stop planned
    /// for it once StudyReading::aimed has run.
    int cameraIndex = -1;
    /// The point to face from cameraIndex: the centre, unless a view was planned for the
    /// region (StudyReading::aimed).
    glm::dvec3 aimMm{0.0};
    double reviewedFraction = 0.0; ///< area share already aimed at by "next missed region"
    std::vector<int> elements;     ///< the patch's surface elements
};

/// @brief Finds missed regions: connected components (26-neighbourhood) of the surface
/// elements no frame has seen. Keeps references to the elements, which must outlive it.
class MissedRegionFinder {
public:
    /// The regions listed for the reader: smallest diameter at least 5 mm (a polyp that
    /// size could hide there).
    static constexpr double kListedMinDiameterMm = 5.0;

    /// `cameras`: the centerline camera positions (mm), `stops` which of them a fly-through
    /// stops at (the viewpoints).
    MissedRegionFinder(const SurfaceElements& elements, std::vector<glm::dvec3> cameras,
                       CenterlineStops stops);

    /// Every unseen patch with a smallest diameter of at least `minDiameterMm`, largest
    /// area first, with its viewpoint.
    std::vector<MissedRegion> find(const SeenMarks& marks, double minDiameterMm) const;
    /// The nearest stop from which a straight line through the lumen reaches `targetMm`;
    /// the nearest stop when none of the 64 nearest does; -1 without cameras.
    int viewpoint(const glm::dvec3& targetMm) const;
    /// Share of the region's area seen now.
    double seenFraction(const MissedRegion& region, const SeenMarks& marks) const;

private:
    /// Fills area, diameters, centre and the reviewed share of a component.
    void measure(MissedRegion& region, const SeenMarks& marks) const;
    /// Largest distance along the wall from a patch element to the patch's edge; -1 when
    /// the patch has no edge. `inPatch[e] == patchId` marks the patch; `distance` is scratch
    /// space (one value per element, left as found).
    double depthToEdge(const MissedRegion& region, const std::vector<int>& inPatch, int patchId,
                       std::vector<float>& distance) const;

    const SurfaceElements& elements_;
    std::vector<glm::dvec3> cameras_;
    CenterlineStops stops_;
};

} // namespace wvc
