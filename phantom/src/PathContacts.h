#pragma once
/// @file PathContacts.h
/// @brief Where stretches of the colon far apart along the path lie against each other:
/// bringing two stretches into contact (touching loops), keeping every other stretch apart,
/// and measuring the contacts.

#include "ColonPath.h"

#include <vector>

namespace wvc {

/// @brief A contact between two stretches of a path: arc lengths (mm) of the first and the
/// second stretch, and the length over which the tube surfaces are within the septum.
struct PathContact {
    double firstBeginS = 0, firstEndS = 0;
    double secondBeginS = 0, secondEndS = 0;
    double lengthMm = 0;
};

/// @brief Deforms and measures a path where its tube meets itself.
///
/// Two samples "meet" when they are far apart along the path (more than 1.6 times the sum
/// of their reaches). Loops pressed against each other flatten where they meet: their axes
/// come closer than the sum of the radii, by a `press` fraction of it, and the rasterizer
/// splits the overlap along the bisector with a septum thinner than a voxel.
class PathContacts {
public:
    /// Moves the stretch [aBeginS, aEndS] and the stretch [bBeginS, bEndS] towards each other
    /// until their axes are (1 - press) times the sum of their radii apart over the middle
    /// of the shorter one, with smooth 25 mm tapers on either side. Returns the new path.
    static ColonPath bringTogether(const ColonPath& path, double aBeginS, double aEndS,
                                   double bBeginS, double bEndS, double press);
    /// Pushes apart every pair of meeting samples whose axes are closer than (1 - press)
    /// times the sum of their radii (smoothly along the path): loops press against each
    /// other but never deeper.
    static ColonPath keepApart(const ColonPath& path, double press);
    /// Every contact: stretches whose surfaces touch or overlap (axis distance at most the
    /// sum of the radii), longer than 2 mm.
    static std::vector<PathContact> contacts(const ColonPath& path);
    /// Whether two samples are far enough apart along the path to count as two stretches.
    static bool farAlong(const PathSample& a, const PathSample& b);
};

} // namespace wvc
