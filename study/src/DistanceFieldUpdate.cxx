/// @file DistanceFieldUpdate.cxx
/// @brief Local exact re-transform of the distance field around an edit of the lumen.

#include "wvc/study/DistanceFieldUpdate.h"

#include "MaskBytes.h"

#include "wvc/core/Error.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace wvc {
namespace {

/// Share of the volume above which the whole field is transformed instead.
constexpr double kMaxLocalShare = 0.6;

/// @brief An axis-aligned box of voxels, hi exclusive.
struct VoxelBox {
    std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
    bool empty() const { return hi[0] <= lo[0] || hi[1] <= lo[1] || hi[2] <= lo[2]; }
    size_t voxels() const {
        return empty() ? 0 : size_t(hi[0] - lo[0]) * size_t(hi[1] - lo[1]) * size_t(hi[2] - lo[2]);
    }
    int size(int a) const { return hi[size_t(a)] - lo[size_t(a)]; }
};

/// The box of the voxels where the two masks differ (empty when none do).
VoxelBox differingBox(const std::uint8_t* a, const std::uint8_t* b, const std::array<int, 3>& n) {
    VoxelBox box;
    box.lo = n;
    box.hi = {-1, -1, -1};
    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j) {
            const size_t row = (size_t(k) * size_t(n[1]) + size_t(j)) * size_t(n[0]);
            if (std::memcmp(a + row, b + row, size_t(n[0])) == 0)
                continue;
            int i0 = 0, i1 = n[0] - 1;
            while ((a[row + size_t(i0)] != 0) == (b[row + size_t(i0)] != 0) && i0 < i1)
                ++i0;
            while ((a[row + size_t(i1)] != 0) == (b[row + size_t(i1)] != 0) && i1 > i0)
                --i1;
            if ((a[row + size_t(i0)] != 0) == (b[row + size_t(i0)] != 0))
                continue; // the bytes differ, the lumen does not (1 against 255)
            const int c[2] = {j, k};
            box.lo[0] = std::min(box.lo[0], i0);
            box.hi[0] = std::max(box.hi[0], i1);
            for (int a2 = 0; a2 < 2; ++a2) {
                box.lo[size_t(a2 + 1)] = std::min(box.lo[size_t(a2 + 1)], c[a2]);
                box.hi[size_t(a2 + 1)] = std::max(box.hi[size_t(a2 + 1)], c[a2]);
            }
        }
    for (int a = 0; a < 3; ++a)
        ++box.hi[size_t(a)];
    if (box.hi[0] <= 0)
        box = VoxelBox{};
    return box;
}

/// The largest stored distance (bytes, in smallest spacings) outside `box`.
int deepestOutside(const std::uint8_t* bytes, const std::array<int, 3>& n, const VoxelBox& box) {
    std::uint8_t deepest = 0;
    const auto deeper = [&](const std::uint8_t* from, const std::uint8_t* to) {
        if (from < to)
            deepest = std::max(deepest, *std::max_element(from, to));
    };
    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j) {
            const std::uint8_t* row = bytes + (size_t(k) * size_t(n[1]) + size_t(j)) * size_t(n[0]);
            if (j >= box.lo[1] && j < box.hi[1] && k >= box.lo[2] && k < box.hi[2]) {
                deeper(row, row + box.lo[0]);
                deeper(row + box.hi[0], row + n[0]);
            } else {
                deeper(row, row + n[0]);
            }
        }
    return int(deepest);
}

VoxelBox grown(const VoxelBox& box, const std::array<int, 3>& margin, const std::array<int, 3>& n) {
    VoxelBox out;
    for (size_t a = 0; a < 3; ++a) {
        out.lo[a] = std::max(0, box.lo[a] - margin[a]);
        out.hi[a] = std::min(n[a], box.hi[a] + margin[a]);
    }
    return out;
}

/// The edited mask's voxels of `box` as an image of their own (same spacing).
vtkSmartPointer<vtkImageData> cutOut(const std::uint8_t* mask, const std::array<int, 3>& n,
                                     const VoxelBox& box, const double* spacing) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(box.size(0), box.size(1), box.size(2));
    image->SetSpacing(spacing[0], spacing[1], spacing[2]);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    auto* out = static_cast<std::uint8_t*>(image->GetScalarPointer());
    for (int k = box.lo[2]; k < box.hi[2]; ++k)
        for (int j = box.lo[1]; j < box.hi[1]; ++j) {
            const size_t from = (size_t(k) * size_t(n[1]) + size_t(j)) * size_t(n[0]) + box.lo[0];
            const size_t to =
                (size_t(k - box.lo[2]) * size_t(box.size(1)) + size_t(j - box.lo[1])) *
                size_t(box.size(0));
            std::memcpy(out + to, mask + from, size_t(box.size(0)));
        }
    return image;
}

/// Calls fn(full-grid index, index in `outer`) for each voxel of `inner` (inside `outer`).
template <class Fn>
void forInner(const VoxelBox& inner, const VoxelBox& outer, const std::array<int, 3>& n, Fn fn) {
    for (int k = inner.lo[2]; k < inner.hi[2]; ++k)
        for (int j = inner.lo[1]; j < inner.hi[1]; ++j) {
            const size_t full = (size_t(k) * size_t(n[1]) + size_t(j)) * size_t(n[0]);
            const size_t local =
                (size_t(k - outer.lo[2]) * size_t(outer.size(1)) + size_t(j - outer.lo[1])) *
                size_t(outer.size(0));
            for (int i = inner.lo[0]; i < inner.hi[0]; ++i)
                fn(full + size_t(i), local + size_t(i - outer.lo[0]));
        }
}

/// A copy of the byte image, its voxels in huge pages where the system offers them (first
/// touches of a fresh 100 MB buffer otherwise cost more than the copy).
vtkSmartPointer<vtkImageData> copyInHugePages(vtkImageData* image, size_t count) {
    auto copy = vtkSmartPointer<vtkImageData>::New();
    copy->CopyStructure(image);
    copy->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    copy->GetPointData()->GetScalars()->SetName(image->GetPointData()->GetScalars()->GetName());
    void* to = copy->GetScalarPointer();
#ifdef MADV_HUGEPAGE
    constexpr uintptr_t kPage = 4096;
    const uintptr_t begin = (reinterpret_cast<uintptr_t>(to) + kPage - 1) & ~(kPage - 1);
    const uintptr_t end = (reinterpret_cast<uintptr_t>(to) + count) & ~(kPage - 1);
    if (end > begin + (1u << 21))
        madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
    std::memcpy(to, image->GetScalarPointer(), count);
    return copy;
}

std::array<int, 3> dimensionsOf(vtkImageData* image) {
    std::array<int, 3> n{};
    image->GetDimensions(n.data());
    return n;
}

} // namespace

DistanceFieldUpdate::Outcome DistanceFieldUpdate::apply(vtkImageData* before, vtkImageData* after,
                                                        DistanceField::Fields& fields,
                                                        const Progress& progress, int threads) {
    if (!before || !after || !fields.voxels)
        throw InputError("distance update: a mask or the fields are missing");
    const std::array<int, 3> n = dimensionsOf(after);
    const size_t count = size_t(n[0]) * size_t(n[1]) * size_t(n[2]);
    if (dimensionsOf(before) != n || dimensionsOf(fields.voxels) != n || fields.mm.size() != count)
        throw InputError("distance update: the masks and fields are not on one grid");
    std::vector<std::uint8_t> copyBefore, copyAfter;
    const std::uint8_t* was = maskBytes(before, copyBefore, "distance update");
    const std::uint8_t* now = maskBytes(after, copyAfter, "distance update");
    Outcome outcome;
    const VoxelBox changed = differingBox(was, now, n);
    if (changed.empty())
        return outcome;
    outcome.changed = true;
    const double* spacing = after->GetSpacing();
    const double minSpacing = std::min({spacing[0], spacing[1], spacing[2]});
    const auto* oldBytes = static_cast<const std::uint8_t*>(fields.voxels->GetScalarPointer());
    const int deepest = deepestOutside(oldBytes, n, changed);
    double reach = (deepest + 1) * minSpacing; // every distance outside `changed` is below it
    for (int round = 1; deepest < 255; ++round) {
        std::array<int, 3> margin{};
        for (size_t a = 0; a < 3; ++a)
            margin[a] = int(std::ceil(reach / spacing[a]));
        const VoxelBox written = grown(changed, margin, n);
        const VoxelBox transformed = grown(written, margin, n);
        if (double(transformed.voxels()) > kMaxLocalShare * double(count))
            break;
        DistanceField::Fields local =
            DistanceField::computeBoth(cutOut(now, n, transformed, spacing), progress, threads);
        float deepestWritten = 0;
        forInner(written, transformed, n,
                 [&](size_t, size_t v) { deepestWritten = std::max(deepestWritten, local.mm[v]); });
        outcome.rounds = round;
        if (double(deepestWritten) > reach) {
            reach = double(deepestWritten); // a wide new region: grow the boxes to its depth
            continue;
        }
        vtkSmartPointer<vtkImageData> bytes = copyInHugePages(fields.voxels, count);
        auto* out = static_cast<std::uint8_t*>(bytes->GetScalarPointer());
        const auto* in = static_cast<const std::uint8_t*>(local.voxels->GetScalarPointer());
        forInner(written, transformed, n, [&](size_t full, size_t v) {
            out[full] = in[v];
            fields.mm[full] = local.mm[v];
        });
        bytes->Modified();
        fields.voxels = bytes;
        outcome.local = true;
        outcome.box = {transformed.lo[0], transformed.hi[0], transformed.lo[1],
                       transformed.hi[1], transformed.lo[2], transformed.hi[2]};
        outcome.boxFraction = double(transformed.voxels()) / double(count);
        return outcome;
    }
    fields = DistanceField::computeBoth(after, progress, threads);
    outcome.box = {0, n[0], 0, n[1], 0, n[2]};
    outcome.boxFraction = 1.0;
    return outcome;
}

} // namespace wvc
