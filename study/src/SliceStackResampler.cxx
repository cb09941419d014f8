#include "SliceStackResampler.h"

#include "VolumeChecks.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace wvc {

SliceStackResampler::SliceStackResampler(const SliceStack& stack, const SeriesGeometry& geometry)
    : stack_(stack), geometry_(geometry) {
    int inDims[3];
    stack.hu->GetDimensions(inDims);
    double loI = 0, hiI = 0, loJ = 0, hiJ = 0;
    for (const auto& shift : geometry.shifts()) {
        loI = std::min(loI, shift[0]);
        hiI = std::max(hiI, shift[0]);
        loJ = std::min(loJ, shift[1]);
        hiJ = std::max(hiJ, shift[1]);
    }
    startI_ = loI;
    startJ_ = loJ;
    spacingK_ = geometry.medianSpacing();
    const double extentK = geometry.offsets().back();
    // Bounded before anything is allocated: checkVolumeSize runs on these dims.
    const double slices = std::min(std::floor(extentK / spacingK_ + 0.01) + 1.0, 1e6);
    const double extraI = std::min(std::ceil((hiI - loI) / stack.pixelSpacingI - 0.05), 1e6);
    const double extraJ = std::min(std::ceil((hiJ - loJ) / stack.pixelSpacingJ - 0.05), 1e6);
    dims_ = {inDims[0] + int(std::max(extraI, 0.0)), inDims[1] + int(std::max(extraJ, 0.0)),
             int(slices)};
}

SliceStackResampler::SliceSample SliceStackResampler::sampleFor(int slice) const {
    const auto& shift = geometry_.shifts()[slice];
    // Input column of output column i: i + (startI - shiftI) / spacing.
    const double ai = (startI_ - shift[0]) / stack_.pixelSpacingI;
    const double aj = (startJ_ - shift[1]) / stack_.pixelSpacingJ;
    SliceSample s;
    s.slice = slice;
    s.offsetI = int(std::floor(ai));
    s.offsetJ = int(std::floor(aj));
    s.fracI = float(ai - std::floor(ai));
    s.fracJ = float(aj - std::floor(aj));
    return s;
}

void SliceStackResampler::accumulateSlice(const SliceSample& s, float weight, float* plane) const {
    int inDims[3];
    stack_.hu->GetDimensions(inDims);
    const short* in = static_cast<const short*>(stack_.hu->GetScalarPointer(0, 0, s.slice));
    auto at = [&](int i, int j) -> float {
        if (i < 0 || j < 0 || i >= inDims[0] || j >= inDims[1])
            return float(kMinHu);
        return float(in[size_t(j) * inDims[0] + i]);
    };
    const float wi1 = s.fracI, wi0 = 1.0f - s.fracI;
    const float wj1 = s.fracJ, wj0 = 1.0f - s.fracJ;
    for (int j = 0; j < dims_[1]; ++j) {
        const int j0 = j + s.offsetJ;
        float* row = plane + size_t(j) * dims_[0];
        for (int i = 0; i < dims_[0]; ++i) {
            const int i0 = i + s.offsetI;
            const float top = wi0 * at(i0, j0) + wi1 * at(i0 + 1, j0);
            const float bottom = wi0 * at(i0, j0 + 1) + wi1 * at(i0 + 1, j0 + 1);
            row[i] += weight * (wj0 * top + wj1 * bottom);
        }
    }
}

vtkSmartPointer<vtkImageData> SliceStackResampler::resample(const Progress& progress) const {
    auto out = vtkSmartPointer<vtkImageData>::New();
    out->SetDimensions(dims_[0], dims_[1], dims_[2]);
    out->SetSpacing(stack_.pixelSpacingI, stack_.pixelSpacingJ, spacingK_);
    Vec3 origin = stack_.positions.front();
    for (int a = 0; a < 3; ++a)
        origin[a] += startI_ * stack_.rowDirection[a] + startJ_ * stack_.columnDirection[a];
    out->SetOrigin(origin.data());
    out->AllocateScalars(VTK_SHORT, 1);
    const auto& offsets = geometry_.offsets();
    const size_t planeSize = size_t(dims_[0]) * dims_[1];
    std::vector<float> plane(planeSize);
    size_t below = 0; // input slice at or below the current output position
    for (int k = 0; k < dims_[2]; ++k) {
        progress.check();
        const double s = std::min(k * spacingK_, offsets.back());
        while (below + 2 < offsets.size() && offsets[below + 1] <= s)
            ++below;
        const double t =
            std::clamp((s - offsets[below]) / (offsets[below + 1] - offsets[below]), 0.0, 1.0);
        std::fill(plane.begin(), plane.end(), 0.0f);
        if (t < 1.0 - 1e-6)
            accumulateSlice(sampleFor(int(below)), float(1.0 - t), plane.data());
        if (t > 1e-6)
            accumulateSlice(sampleFor(int(below + 1)), float(t), plane.data());
        short* dst = static_cast<short*>(out->GetScalarPointer(0, 0, k));
        for (size_t v = 0; v < planeSize; ++v)
            dst[v] = short(std::clamp(std::floor(plane[v] + 0.5f), float(kMinHu), float(kMaxHu)));
        progress("load", 0.8 + 0.2 * (k + 1) / dims_[2]);
    }
    return out;
}

} // namespace wvc
