/// @file DistanceField.cxx
/// @brief Separable exact squared Euclidean distance transform (lower envelope of parabolas).

#include "wvc/study/DistanceField.h"

#include "MaskBytes.h"

#include "wvc/core/Error.h"

#include <vtkDataArray.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <thread>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace wvc {
namespace {

/// Grid facts of the mask, the lumen's bounding box and the squared-distance weights.
/// Outside the box every voxel is background, so the transform runs inside it only: the
/// virtual background just outside each line of the box is real background (or outside).
struct Grid {
    int nx = 0, ny = 0, nz = 0;
    int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0}; ///< lumen bounding box, hi exclusive
    double minSpacing = 1.0;
    float weight[3] = {1, 1, 1}; ///< (spacing / minSpacing)^2 per axis
    size_t count() const { return size_t(nx) * size_t(ny) * size_t(nz); }
    size_t at(int i, int j, int k) const { return size_t(i) + size_t(nx) * (j + size_t(ny) * k); }
    int size(int axis) const { return hi[axis] - lo[axis]; }
    bool empty() const { return hi[0] <= lo[0]; }
};

/// Asks the kernel for huge pages over a large fresh buffer before it is first touched:
/// first-touch page faults otherwise cost more than the transform itself.
void adviseHugePages(void* data, size_t bytes) {
#ifdef MADV_HUGEPAGE
    constexpr uintptr_t kPage = 4096;
    const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + kPage - 1) & ~(kPage - 1);
    const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(kPage - 1);
    if (end > begin + (1u << 21))
        madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
    (void)data;
    (void)bytes;
#endif
}

/// n zeros, in huge pages where the system offers them.
std::vector<float> zeros(size_t n) {
    std::vector<float> v;
    v.reserve(n);
    adviseHugePages(v.data(), n * sizeof(float));
    v.resize(n, 0.f);
    return v;
}

constexpr int kBlock = 16; ///< columns gathered together in the z pass (one cache line)

/// Per-thread scratch for the lines of the lower-envelope passes.
struct LineScratch {
    std::vector<float> in, out, block;
    std::vector<int> vertex;
    std::vector<double> boundary;
    explicit LineScratch(int n)
        : in(n), out(n), block(size_t(n) * kBlock), vertex(n + 3), boundary(n + 4) {}
};

/// 1D lower envelope: out[q] = min over p in [-1, n] of w (q-p)^2 + f(p), where f(-1) =
/// f(n) = 0 stand for the background outside the volume. The minimum is evaluated as
/// w * float((q-p)^2) + f(p), the same arithmetic a brute-force reference uses.
void lowerEnvelope(const float* f, int n, float w, float* out, int* v, double* z) {
    auto value = [&](int p) { return (p < 0 || p >= n) ? 0.f : f[p]; };
    const double w2 = 2.0 * double(w);
    int k = 0;
    v[0] = -1;
    z[0] = -std::numeric_limits<double>::infinity();
    z[1] = std::numeric_limits<double>::infinity();
    for (int q = 0; q <= n; ++q) {
        const double fq = double(value(q)) + double(w) * double(q) * double(q);
        double s = 0;
        for (;;) {
            const int p = v[k];
            const double fp = double(value(p)) + double(w) * double(p) * double(p);
            s = (fq - fp) / (w2 * double(q - p));
            if (s > z[k] || k == 0)
                break;
            --k;
        }
        ++k;
        v[k] = q;
        z[k] = s;
        z[k + 1] = std::numeric_limits<double>::infinity();
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
        while (z[k + 1] < double(q))
            ++k;
        const int p = v[k];
        out[q] = w * float((q - p) * (q - p)) + value(p);
    }
}

/// Runs fn(item) for item in [0, count) on `threads` threads, polling cancellation.
template <class Fn> void parallelFor(int count, int threads, const Progress& progress, Fn fn) {
    std::atomic<int> next{0};
    std::atomic<bool> stop{false};
    auto worker = [&](int thread) {
        for (;;) {
            const int item = next.fetch_add(1);
            if (item >= count || stop.load())
                return;
            if (progress.cancelled()) {
                stop = true;
                return;
            }
            fn(item, thread);
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back(worker, t);
    worker(0);
    for (auto& t : pool)
        t.join();
    progress.check();
}

/// Pass along x (1D distance to the nearest background voxel) then along y, one k plane.
void transformPlane(const uint8_t* mask, float* sq, const Grid& g, int k, LineScratch& s) {
    const int n = g.size(0);
    std::vector<char> columnUsed(size_t(n), 0);
    for (int j = g.lo[1]; j < g.hi[1]; ++j) {
        const uint8_t* m = mask + g.at(g.lo[0], j, k);
        float* row = sq + g.at(g.lo[0], j, k);
        int last = -1; // last background position (virtual just before the box)
        for (int i = 0; i < n; ++i) {
            if (!m[i])
                last = i;
            row[i] = float(i - last); // forward distance, corrected below
        }
        last = n;
        for (int i = n - 1; i >= 0; --i) {
            if (!m[i])
                last = i;
            const int d = std::min(int(row[i]), last - i);
            row[i] = m[i] ? float(d * d) * g.weight[0] : 0.f;
            columnUsed[size_t(i)] |= m[i] != 0;
        }
    }
    const int rows = g.size(1);
    for (int i = 0; i < n; ++i) {
        if (!columnUsed[size_t(i)])
            continue;
        float* column = sq + g.at(g.lo[0] + i, g.lo[1], k);
        for (int j = 0; j < rows; ++j)
            s.in[size_t(j)] = column[size_t(j) * g.nx];
        lowerEnvelope(s.in.data(), rows, g.weight[1], s.out.data(), s.vertex.data(),
                      s.boundary.data());
        for (int j = 0; j < rows; ++j)
            column[size_t(j) * g.nx] = s.out[size_t(j)];
    }
}

/// Pass along z for one j row, kBlock neighbouring columns at a time (gathered per cache
/// line, transformed column by column, written back only where a column holds lumen).
void transformRowZ(float* sq, const Grid& g, int j, LineScratch& s) {
    const int depth = g.size(2);
    const size_t nxny = size_t(g.nx) * g.ny;
    for (int i0 = g.lo[0]; i0 < g.hi[0]; i0 += kBlock) {
        const int width = std::min(kBlock, g.hi[0] - i0);
        float* base = sq + g.at(i0, j, g.lo[2]);
        unsigned used = 0;
        for (int k = 0; k < depth; ++k) {
            const float* line = base + nxny * size_t(k);
            for (int c = 0; c < width; ++c) {
                s.block[size_t(k) * kBlock + c] = line[c];
                used |= (line[c] != 0.f ? 1u : 0u) << c;
            }
        }
        if (!used)
            continue;
        for (int c = 0; c < width; ++c) {
            if (!(used >> c & 1u))
                continue;
            for (int k = 0; k < depth; ++k)
                s.in[size_t(k)] = s.block[size_t(k) * kBlock + c];
            lowerEnvelope(s.in.data(), depth, g.weight[2], s.out.data(), s.vertex.data(),
                          s.boundary.data());
            for (int k = 0; k < depth; ++k)
                s.block[size_t(k) * kBlock + c] = s.out[size_t(k)];
        }
        for (int k = 0; k < depth; ++k)
            std::copy_n(&s.block[size_t(k) * kBlock], width, base + nxny * size_t(k));
    }
}

/// The bounding box of the non-zero voxels (empty box when there are none).
void boundLumen(const uint8_t* mask, Grid& g) {
    int lo[3] = {g.nx, g.ny, g.nz}, hi[3] = {-1, -1, -1};
    for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < g.ny; ++j) {
            const uint8_t* row = mask + g.at(0, j, k);
            const uint8_t* first = std::find_if(row, row + g.nx, [](uint8_t v) { return v; });
            if (first == row + g.nx)
                continue;
            const int i0 = int(first - row);
            int i1 = g.nx - 1;
            while (!row[i1])
                --i1;
            lo[0] = std::min(lo[0], i0);
            hi[0] = std::max(hi[0], i1);
            lo[1] = std::min(lo[1], j);
            hi[1] = std::max(hi[1], j);
            lo[2] = std::min(lo[2], k);
            hi[2] = std::max(hi[2], k);
        }
    for (int a = 0; a < 3; ++a) {
        g.lo[a] = hi[a] < 0 ? 0 : lo[a];
        g.hi[a] = hi[a] < 0 ? 0 : hi[a] + 1;
    }
}

Grid gridOf(vtkImageData* mask) {
    if (!mask)
        throw InputError("distance field: no lumen mask");
    vtkDataArray* scalars = mask->GetPointData() ? mask->GetPointData()->GetScalars() : nullptr;
    int dims[3];
    mask->GetDimensions(dims);
    Grid g;
    g.nx = dims[0];
    g.ny = dims[1];
    g.nz = dims[2];
    if (!scalars || scalars->GetNumberOfComponents() != 1 ||
        scalars->GetNumberOfTuples() != vtkIdType(g.count()) || g.count() == 0)
        throw InputError("distance field: the lumen mask has no single-component voxel values");
    const double* spacing = mask->GetSpacing();
    if (!(spacing[0] > 0 && spacing[1] > 0 && spacing[2] > 0))
        throw InputError("distance field: voxel spacing must be positive");
    g.minSpacing = std::min({spacing[0], spacing[1], spacing[2]});
    for (int a = 0; a < 3; ++a)
        g.weight[a] = float((spacing[a] / g.minSpacing) * (spacing[a] / g.minSpacing));
    return g;
}

/// Squared distances in units of the smallest spacing squared, 0 outside the lumen.
std::vector<float> squaredDistances(vtkImageData* mask, Grid& g, const Progress& progress,
                                    int threads) {
    std::vector<uint8_t> copy;
    const uint8_t* bytes = maskBytes(mask, copy, "distance field");
    if (threads <= 0)
        threads = int(std::max(1u, std::thread::hardware_concurrency()));
    progress("distance", 0.0);
    boundLumen(bytes, g);
    std::vector<float> sq = zeros(g.count());
    if (g.empty())
        return sq;
    std::vector<LineScratch> scratch(threads, LineScratch(std::max({g.nx, g.ny, g.nz})));
    parallelFor(g.size(2), threads, progress, [&](int k, int t) {
        transformPlane(bytes, sq.data(), g, g.lo[2] + k, scratch[t]);
    });
    progress("distance", 0.5);
    parallelFor(g.size(1), threads, progress,
                [&](int j, int t) { transformRowZ(sq.data(), g, g.lo[1] + j, scratch[t]); });
    progress("distance", 1.0);
    return sq;
}

/// Applies fn(voxel index) to every voxel of the lumen's bounding box.
template <class Fn> void forBox(const Grid& g, Fn fn) {
    for (int k = g.lo[2]; k < g.hi[2]; ++k)
        for (int j = g.lo[1]; j < g.hi[1]; ++j)
            for (size_t v = g.at(g.lo[0], j, k), end = g.at(g.hi[0], j, k); v < end; ++v)
                fn(v);
}

vtkSmartPointer<vtkImageData> byteImageLike(vtkImageData* mask) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetExtent(mask->GetExtent());
    image->SetSpacing(mask->GetSpacing());
    image->SetOrigin(mask->GetOrigin());
    image->SetDirectionMatrix(mask->GetDirectionMatrix());
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    image->GetPointData()->GetScalars()->SetName("distance");
    auto* bytes = static_cast<unsigned char*>(image->GetScalarPointer());
    adviseHugePages(bytes, size_t(image->GetNumberOfPoints()));
    std::fill_n(bytes, size_t(image->GetNumberOfPoints()), 0);
    return image;
}

} // namespace

unsigned char DistanceField::toByte(float squared) {
    const float root = std::floor(std::sqrt(squared));
    return root >= 255.f ? 255 : static_cast<unsigned char>(root);
}

DistanceField::Fields DistanceField::computeBoth(vtkImageData* lumenMask, const Progress& progress,
                                                 int threads) {
    Grid g = gridOf(lumenMask);
    Fields fields;
    fields.mm = squaredDistances(lumenMask, g, progress, threads);
    fields.voxels = byteImageLike(lumenMask);
    auto* out = static_cast<unsigned char*>(fields.voxels->GetScalarPointer());
    const float unit = float(g.minSpacing);
    forBox(g, [&](size_t v) {
        const float squared = fields.mm[v];
        out[v] = toByte(squared);
        fields.mm[v] = std::sqrt(squared) * unit;
    });
    return fields;
}

vtkSmartPointer<vtkImageData> DistanceField::compute(vtkImageData* lumenMask,
                                                     const Progress& progress, int threads) {
    Grid g = gridOf(lumenMask);
    const std::vector<float> sq = squaredDistances(lumenMask, g, progress, threads);
    auto image = byteImageLike(lumenMask);
    auto* out = static_cast<unsigned char*>(image->GetScalarPointer());
    forBox(g, [&](size_t v) { out[v] = toByte(sq[v]); });
    return image;
}

std::vector<float> DistanceField::computeMm(vtkImageData* lumenMask, const Progress& progress,
                                            int threads) {
    Grid g = gridOf(lumenMask);
    std::vector<float> mm = squaredDistances(lumenMask, g, progress, threads);
    const float unit = float(g.minSpacing);
    forBox(g, [&](size_t v) { mm[v] = std::sqrt(mm[v]) * unit; });
    return mm;
}

} // namespace wvc
