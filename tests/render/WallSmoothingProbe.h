#pragma once
/// @file WallSmoothingProbe.h
/// @brief Renders an endoscopic scene off screen with its depth, and measures what the wall
/// smoothing acceptance asks: PSNR between frames, a polyp's silhouette (the pixels whose
/// visible surface lies on the polyp) and its contrast against the wall around it.

#include "wvc/rendering/EndoscopicScene.h"

#include <glm/vec3.hpp>

#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>
#include <vector>

class vtkRenderWindow;

namespace wvc::test {

/// @brief One rendered frame: RGB and the visible surface point (mm) of every pixel (rows
/// bottom first); `hit` false where the ray left the volume without meeting the wall.
struct ProbeFrame {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;
    std::vector<glm::dvec3> surface;
    std::vector<bool> hit;
};

/// @brief An off-screen window of `side` x `side` pixels that renders one scene at given poses.
class SceneProbe {
public:
    SceneProbe(EndoscopicScene& scene, int side);
    ~SceneProbe();
    ProbeFrame render(const CameraPose& pose);

private:
    EndoscopicScene& scene_;
    vtkSmartPointer<vtkRenderWindow> window_;
};

/// PSNR (dB, MAX 255) over all channels; 99 for identical frames.
double framePsnr(const ProbeFrame& a, const ProbeFrame& b);
/// The pixels whose visible surface lies within `radiusMm` of `centreMm` (the polyp's
/// silhouette: where the polyp shrinks, rays past its edge meet the wall farther out).
std::vector<bool> polypSilhouette(const ProbeFrame& f, const glm::dvec3& centreMm, double radiusMm);
/// The polyp's contrast against the wall around it: the RMS deviation of luminance (grey
/// levels) over the disc of 1.5 times the silhouette's radius around its centroid, `mask`
/// (a silhouette, usually the reference's, so that every frame is measured on the same pixels).
double polypContrast(const ProbeFrame& f, const std::vector<bool>& mask);
/// Writes the frame as a PNG (top row first), for looking at.
void writeFramePng(const std::string& path, const ProbeFrame& f);
/// Number of true entries.
int countOf(const std::vector<bool>& mask);

} // namespace wvc::test
