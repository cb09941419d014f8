#pragma once
/// @file JoinRouter.h
/// @brief Private to CenterlineExtractor: the way between two pieces of lumen through what
/// lies between them (collapsed colon, tagged fluid), not a straight line through tissue.

#include "CenterlineGeometry.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace wvc {

struct SearchBox;

/// @brief A join between two lumen pieces and what it crossed.
struct LumenJoin {
    std::vector<CenterlineVec> path; ///< mm, from the first piece's end to the second's
    double lengthMm = 0;
    double fluidMm = 0;          ///< through tagged fluid (above 200 HU)
    double tissueMm = 0;         ///< through soft tissue (collapsed lumen, wall): -50 to 200 HU
    double fatMm = 0;            ///< through fat (-500 to -50 HU)
    double gasMm = 0;            ///< through gas outside the kept lumen (below -500 HU)
    double lumenMm = 0;          ///< inside kept lumen
    double cost = 0;             ///< the minimal path's cost (straight: its length)
    std::string summary() const; ///< "71 mm: 58 mm soft tissue, 13 mm fat"
};

/// @brief Minimal paths between lumen pieces on a cost built from HU and the lumen.
///
/// Per mm: the lumen of the two joined pieces near their ends costs least, then tagged
/// fluid (a submerged segment), a cord of soft tissue in fat (a collapsed segment: its walls
/// pressed together in their pericolic fat), other soft tissue, other gas, other kept lumen (routed
/// on its own: a join through it would be a shortcut), fat (which lies around the colon, not in it)
/// and, dearest, bone-dense voxels. The bowel does not kink where it collapses: it goes on the way
/// it was going on both sides. So the cost also grows with the distance from the smooth curve (a
/// cubic Hermite) that leaves the first piece and enters the second along their directions, up to
/// twice; tagged fluid or a cord in fat off that curve still draws the path to it. The search runs
/// on a grid of about 2 mm in a box around the two ends; the result is the path and what it
/// crossed.
class JoinRouter {
public:
    /// `hu`: smoothed or raw CT (int16), `lumen`: the mask, both on the grid of `dims` and
    /// `spacing` (positions in mm from voxel 0, as CenterlineGeometry's).
    JoinRouter(const std::int16_t* hu, const std::uint8_t* lumen, const std::array<int, 3>& dims,
               const std::array<double, 3>& spacing);
    /// The join from `from` (leaving along `fromDirection`) to `to` (entered along
    /// `toDirection`), mm; directions need not be unit length (zero: no direction known).
    LumenJoin route(const CenterlineVec& from, const CenterlineVec& fromDirection,
                    const CenterlineVec& to, const CenterlineVec& toDirection) const;
    /// Straight join, for when there is no CT to route through.
    static LumenJoin straight(const CenterlineVec& from, const CenterlineVec& to);

private:
    double costPerMm(std::size_t voxel) const;
    double nodeCost(const SearchBox& box, const int c[3], bool nearEnds) const;
    bool embeddedInFat(std::size_t voxel) const;
    void account(LumenJoin& join) const;

    const std::int16_t* hu_;
    const std::uint8_t* lumen_;
    std::array<int, 3> dims_;
    std::array<double, 3> spacing_;
};

} // namespace wvc
