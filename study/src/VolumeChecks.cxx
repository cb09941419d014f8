#include "VolumeChecks.h"

#include "wvc/core/Error.h"

#include <vtkPointData.h>
#include <vtkTemplateAliasMacro.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace wvc {
namespace {

std::string format(const char* pattern, double a, double b = 0.0) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, pattern, a, b);
    return buffer;
}

template <typename T>
void convertToHu(const T* in, short* out, vtkIdType voxelsPerSlice, int slices,
                 const std::vector<HuRescale>& rescale, HuConversionStats* stats) {
    double lo = std::numeric_limits<double>::max();
    double hi = std::numeric_limits<double>::lowest();
    long long nonFinite = 0;
    for (int k = 0; k < slices; ++k) {
        const HuRescale& r = rescale.size() == 1 ? rescale[0] : rescale[k];
        const vtkIdType base = static_cast<vtkIdType>(k) * voxelsPerSlice;
        for (vtkIdType v = 0; v < voxelsPerSlice; ++v) {
            const double hu = static_cast<double>(in[base + v]) * r.slope + r.intercept;
            if (!std::isfinite(hu)) {
                ++nonFinite;
                out[base + v] = kMinHu;
                continue;
            }
            lo = std::min(lo, hu);
            hi = std::max(hi, hu);
            const double clamped = std::clamp(std::floor(hu + 0.5), double(kMinHu), double(kMaxHu));
            out[base + v] = static_cast<short>(clamped);
        }
    }
    if (stats) {
        stats->minValue = lo <= hi ? lo : 0.0;
        stats->maxValue = lo <= hi ? hi : 0.0;
        stats->nonFiniteVoxels = nonFinite;
    }
}

} // namespace

void checkVolumeSize(const std::array<int, 3>& dims, int bytesPerVoxel, const std::string& what) {
    if (dims[0] <= 0 || dims[1] <= 0 || dims[2] <= 0)
        throw InputError(what + " holds no image data");
    const double bytes = double(dims[0]) * dims[1] * dims[2] * std::max(bytesPerVoxel, 1);
    if (dims[0] > kMaxInPlaneVoxels || dims[1] > kMaxInPlaneVoxels || dims[2] > kMaxSlices ||
        bytes > kMaxVolumeBytes)
        throw InputError(what + " is too large (" + std::to_string(dims[0]) + "x" +
                         std::to_string(dims[1]) + "x" + std::to_string(dims[2]) +
                         " voxels; at most 1024x1024x2048 voxels and 2 GiB are accepted)");
}

void checkEnoughSlices(const std::array<int, 3>& dims, const std::string& what) {
    if (dims[2] == 1)
        throw InputError(what + " is a single slice, not a volume (give the folder or file " +
                         "that holds the whole series)");
    if (dims[2] < kMinSlices)
        throw InputError(what + " has only " + std::to_string(dims[2]) +
                         " slices; a CT volume needs at least " + std::to_string(kMinSlices));
    if (dims[0] < kMinInPlaneVoxels || dims[1] < kMinInPlaneVoxels)
        throw InputError(what + " has slices of only " + std::to_string(dims[0]) + "x" +
                         std::to_string(dims[1]) + " pixels, too small for a CT scan");
}

void checkSingleComponent(int components, const std::string& what) {
    if (components == 3 || components == 4)
        throw InputError(what + " is a colour (RGB) image, not a CT scan");
    if (components != 1)
        throw InputError(what + " has " + std::to_string(components) +
                         " values per voxel; a CT scan has one");
}

vtkSmartPointer<vtkImageData> toHounsfieldInt16(vtkImageData* in,
                                                const std::vector<HuRescale>& rescalePerSlice,
                                                HuConversionStats* stats) {
    int dims[3];
    in->GetDimensions(dims);
    if (in->GetNumberOfScalarComponents() != 1 || !in->GetPointData()->GetScalars())
        throw InputError("the image has no single-component scalar data");
    if (rescalePerSlice.size() != 1 && rescalePerSlice.size() != size_t(dims[2]))
        throw InputError("internal: rescale list does not match the slice count");
    auto out = vtkSmartPointer<vtkImageData>::New();
    out->SetDimensions(dims);
    out->SetOrigin(in->GetOrigin());
    out->SetSpacing(in->GetSpacing());
    out->AllocateScalars(VTK_SHORT, 1);
    auto* dst = static_cast<short*>(out->GetScalarPointer());
    const vtkIdType voxelsPerSlice = vtkIdType(dims[0]) * dims[1];
    switch (in->GetScalarType()) {
        vtkTemplateAliasMacro(convertToHu(static_cast<const VTK_TT*>(in->GetScalarPointer()), dst,
                                          voxelsPerSlice, dims[2], rescalePerSlice, stats));
    default:
        throw InputError("the image has an unsupported voxel type (" +
                         std::string(in->GetScalarTypeAsString()) + ")");
    }
    return out;
}

void checkLooksLikeHounsfield(const HuConversionStats& stats, const std::string& what) {
    const std::string range = format("%.0f..%.0f", stats.minValue, stats.maxValue);
    if (stats.minValue < -32768.0 || stats.maxValue > 65535.0)
        throw InputError(what + " has values " + range +
                         ", implausible for CT in Hounsfield units");
    if (stats.maxValue - stats.minValue < 100.0)
        throw InputError(what + " is almost constant (values " + range + "), not a CT scan");
    if (stats.minValue > -500.0)
        throw InputError(what + " does not look like CT in Hounsfield units (values " + range +
                         ", no air below -500 HU)");
}

void reverseSlicesInPlace(vtkImageData* image) {
    int dims[3];
    image->GetDimensions(dims);
    auto* data = static_cast<short*>(image->GetScalarPointer());
    const size_t slice = size_t(dims[0]) * dims[1];
    for (int lo = 0, hi = dims[2] - 1; lo < hi; ++lo, --hi)
        std::swap_ranges(data + lo * slice, data + (lo + 1) * slice, data + hi * slice);
}

} // namespace wvc
