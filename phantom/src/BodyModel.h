#pragma once
/// @file BodyModel.h
/// @brief The phantom's body outside the colon: shape constants (LPS mm, volume center at
/// the origin) and the background HU of a point.

#include <cstdint>

namespace wvc {

/// @brief Body, spine and lung-base geometry and tissue values of the synthetic phantom.
struct BodyModel {
    // Tissue values (HU).
    static constexpr std::int16_t kAir = -1000;
    static constexpr std::int16_t kFat = -100;
    static constexpr std::int16_t kSoftTissue = 40;
    static constexpr std::int16_t kBone = 700;
    static constexpr std::int16_t kLung = -850;
    static constexpr std::int16_t kSpinalCanal = 15;
    static constexpr std::int16_t kTaggedFluid = 500;
    // Body: elliptic cylinder along z with a subcutaneous fat rim.
    static constexpr double kBodySemiX = 165, kBodySemiY = 125, kFatRim = 18;
    // Spine: vertebral body (disk), spinal canal and spinous process, along z.
    static constexpr double kVertebraY = 80, kVertebraRadius = 17;
    static constexpr double kCanalY = 106, kCanalRadius = 7;
    static constexpr double kSpinousY0 = 113, kSpinousY1 = 122, kSpinousHalfX = 5;
    static constexpr double kLaminaY = 100, kLaminaRadius = 14;
    // Lung bases: two elliptic regions in xy, above a dome-shaped floor z.
    static constexpr double kLungCenterX = 85, kLungCenterY = 15;
    static constexpr double kLungSemiX = 55, kLungSemiY = 80;
    static constexpr double kLungFloorZ = 150, kLungDomeRise = 20;

    /// Background HU at a point (no colon, no small bowel).
    static std::int16_t background(double x, double y, double z);
    /// True when (x, y) lies inside the body's inner (soft tissue) ellipse shrunk by `margin`.
    static bool insideInterior(double x, double y, double margin);
    /// Lowest z of the lungs anywhere (their floor at the lung edges).
    static double lungFloorMinZ() { return kLungFloorZ; }
};

} // namespace wvc
