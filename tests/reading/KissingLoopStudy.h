#pragma once
/// @file KissingLoopStudy.h
/// @brief A synthetic study of a colon loop whose two legs kiss: their walls touch and the
/// lumens merge over 25 mm, and the centerline is forced through the merge, so that the
/// fly-through skips the loop beyond it (what a centerline finder does on such a colon).

#include "wvc/study/Study.h"

#include <glm/vec3.hpp>

namespace wvc::test {

/// @brief The loop: two parallel legs of a tube (radius 10 mm) 30 mm apart along z, joined
/// by a half-circle bend at the top; near the bottom the legs bow towards each other (axes
/// 14 mm apart at z = kWaistZ), so the lumens merge there.
struct KissingLoop {
    static constexpr double kRadius = 10.0;
    static constexpr double kLegX[2] = {0.0, 30.0};
    static constexpr double kBottomZ = 5.0;
    static constexpr double kTopZ = 200.0;  ///< where the legs meet the bend
    static constexpr double kWaistZ = 45.0; ///< middle of the merge
    /// The skipped loop's wall: above this height (beyond the viewing distance from every
    /// camera of the forced path).
    static constexpr double kSkippedAboveZ = 130.0;
};

/// CT (-1000 HU lumen, 40 HU tissue, 1.5 mm edge), lumen (HU < -450), distance field and
/// the forced path: up leg 0 to the waist, across the merge, down leg 1, 1 mm apart.
Study makeKissingLoopStudy();

} // namespace wvc::test
