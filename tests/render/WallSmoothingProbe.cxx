#include "WallSmoothingProbe.h"

#include "wvc/rendering/RgbImagePng.h"

#include <vtkCamera.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace wvc::test {

namespace {

glm::dmat4 ndcToWorld(vtkCamera* camera, double aspect) {
    vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0);
    glm::dmat4 g(1.0);
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col)
            g[col][row] = m->GetElement(row, col);
    return glm::inverse(g);
}

double luminance(const ProbeFrame& f, int pixel) {
    const std::uint8_t* p = &f.rgb[3 * size_t(pixel)];
    return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

} // namespace

SceneProbe::SceneProbe(EndoscopicScene& scene, int side)
    : scene_(scene), window_(vtkSmartPointer<vtkRenderWindow>::New()) {
    window_->SetOffScreenRendering(1);
    window_->SetMultiSamples(0);
    window_->SetSize(side, side);
    window_->AddRenderer(scene.renderer());
}

SceneProbe::~SceneProbe() {
    window_->RemoveRenderer(scene_.renderer());
    window_->Finalize();
}

ProbeFrame SceneProbe::render(const CameraPose& pose) {
    scene_.setPose(pose);
    window_->Render();
    ProbeFrame f;
    const int* size = window_->GetSize();
    f.width = size[0];
    f.height = size[1];
    auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
    window_->GetPixelData(0, 0, f.width - 1, f.height - 1, 0, colours);
    f.rgb.assign(colours->GetPointer(0), colours->GetPointer(0) + 3 * f.width * f.height);
    auto depth = vtkSmartPointer<vtkFloatArray>::New();
    window_->GetZbufferData(0, 0, f.width - 1, f.height - 1, depth);
    const glm::dmat4 inverse =
        ndcToWorld(scene_.renderer()->GetActiveCamera(), double(f.width) / f.height);
    f.surface.resize(size_t(f.width) * f.height);
    f.hit.resize(f.surface.size());
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const int i = y * f.width + x;
            const double z = depth->GetValue(i);
            f.hit[size_t(i)] = z < 1.0;
            const glm::dvec4 ndc(2.0 * (x + 0.5) / f.width - 1.0, 2.0 * (y + 0.5) / f.height - 1.0,
                                 2.0 * z - 1.0, 1.0);
            const glm::dvec4 world = inverse * ndc;
            f.surface[size_t(i)] = glm::dvec3(world) / world.w;
        }
    return f;
}

double framePsnr(const ProbeFrame& a, const ProbeFrame& b) {
    if (a.rgb.size() != b.rgb.size() || a.rgb.empty())
        return 0.0;
    double sum = 0.0;
    for (size_t i = 0; i < a.rgb.size(); ++i) {
        const double d = double(a.rgb[i]) - double(b.rgb[i]);
        sum += d * d;
    }
    const double mse = sum / double(a.rgb.size());
    return mse <= 0.0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

std::vector<bool> polypSilhouette(const ProbeFrame& f, const glm::dvec3& centreMm,
                                  double radiusMm) {
    std::vector<bool> mask(f.surface.size(), false);
    for (size_t i = 0; i < mask.size(); ++i)
        mask[i] = f.hit[i] && glm::length(f.surface[i] - centreMm) <= radiusMm;
    return mask;
}

double polypContrast(const ProbeFrame& f, const std::vector<bool>& mask) {
    double cx = 0.0, cy = 0.0;
    int n = 0;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x)
            if (mask[size_t(y) * f.width + x]) {
                cx += x;
                cy += y;
                ++n;
            }
    if (n == 0)
        return 0.0;
    cx /= n;
    cy /= n;
    const double radius = 1.5 * std::sqrt(n / 3.141592653589793);
    double sum = 0.0, sumSq = 0.0;
    int count = 0;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const int i = y * f.width + x;
            if (!f.hit[size_t(i)] || std::hypot(x - cx, y - cy) > radius)
                continue;
            const double l = luminance(f, i);
            sum += l;
            sumSq += l * l;
            ++count;
        }
    if (count == 0)
        return 0.0;
    const double mean = sum / count;
    return std::sqrt(std::max(0.0, sumSq / count - mean * mean));
}

void writeFramePng(const std::string& path, const ProbeFrame& f) {
    RgbImage image(f.width, f.height);
    for (int y = 0; y < f.height; ++y)
        std::copy_n(&f.rgb[3 * size_t(f.height - 1 - y) * f.width], 3 * size_t(f.width),
                    image.row(y));
    RgbImagePng::write(path, image);
}

int countOf(const std::vector<bool>& mask) {
    int n = 0;
    for (bool b : mask)
        n += b;
    return n;
}

} // namespace wvc::test
