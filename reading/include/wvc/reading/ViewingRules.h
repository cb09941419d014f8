#pragma once
/// @file ViewingRules.h
/// @brief When a rendered frame counts a piece of the colon wall as seen (docs/READING.md).

namespace wvc {

/// @brief What counts as seen. A surface element is seen by a frame when one of the frame's
/// sample rays has its first visible wall point in it (the depth the mapper wrote), no
/// farther than `viewingDistanceMm` from the eye, and meets the wall at most `maxGrazingDeg`
/// from the element's normal. The rays form a grid of `samplesAcross` rays across the longer
/// side of the view (every 4th pixel of a 480 x 480 view), whatever the image size, so a
/// handheld's half frame and the workstation's large view count the same wall.
struct ViewingRules {
    /// 60 mm: about 2.5 colon diameters ahead. A 5 mm patch there still spans about 30
    /// pixels of a 480-pixel, 70-degree view (6 pixels at the grazing limit).
    double viewingDistanceMm = 60.0;
    /// 80 degrees: beyond it the wall is foreshortened more than 5.8 times.
    double maxGrazingDeg = 80.0;
    /// 120 rays across: 0.58 degrees apart at 70 degrees, 0.6 mm on a wall 60 mm away.
    int samplesAcross = 120;
};

} // namespace wvc
