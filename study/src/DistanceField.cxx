/// @file DistanceField.cxx
/// @brief Separable exact squared Euclidean distance transform (lower envelope of parabolas).

#include "wvc/study/DistanceField.h"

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

namespace wvc {
namespace {

/// Grid facts of the mask and the squared-distance weight of each axis.
struct Grid {
    int nx = 0, ny = 0, nz = 0;
    double minSpacing = 1.0;
    float weight[3] = {1, 1, 1}; ///< (spacing / minSpacing)^2 per axis
    size_t count() const { return size_t(nx) * size_t(ny) * size_t(nz); }
};

/// Per-thread scratch for one line of the lower-envelope pass.
struct LineScratch {
    std::vector<float> in, out;
    std::vector<int> vertex;
    std::vector<double> boundary;
    explicit LineScratch(int n) : in(n), out(n), vertex(n + 3), boundary(n + 4) {}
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
template <class Fn>
void parallelFor(int count, int threads, const Progress& progress, Fn fn) {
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
    const size_t plane = size_t(g.nx) * g.ny * k;
    for (int j = 0; j < g.ny; ++j) {
        const uint8_t* m = mask + plane + size_t(j) * g.nx;
        float* row = sq + plane + size_t(j) * g.nx;
        int last = -1; // last background position (virtual at -1)
        for (int i = 0; i < g.nx; ++i) {
            if (!m[i])
                last = i;
            row[i] = float(i - last); // forward distance, corrected below
        }
        last = g.nx;
        for (int i = g.nx - 1; i >= 0; --i) {
            if (!m[i])
                last = i;
            const int d = std::min(int(row[i]), last - i);
            row[i] = m[i] ? float(d * d) * g.weight[0] : 0.f;
        }
    }
    for (int i = 0; i < g.nx; ++i) {
        bool any = false;
        for (int j = 0; j < g.ny; ++j) {
            s.in[j] = sq[plane + size_t(j) * g.nx + i];
            any = any || s.in[j] != 0.f;
        }
        if (!any)
            continue;
        lowerEnvelope(s.in.data(), g.ny, g.weight[1], s.out.data(), s.vertex.data(),
                      s.boundary.data());
        for (int j = 0; j < g.ny; ++j)
            sq[plane + size_t(j) * g.nx + i] = s.out[j];
    }
}

/// Pass along z for one j row: gathers the (i, k) slab, transforms each column, writes back.
void transformRowZ(float* sq, const Grid& g, int j, std::vector<float>& slab, LineScratch& s) {
    const size_t nxny = size_t(g.nx) * g.ny;
    for (int k = 0; k < g.nz; ++k) {
        const float* row = sq + nxny * k + size_t(j) * g.nx;
        for (int i = 0; i < g.nx; ++i)
            slab[size_t(i) * g.nz + k] = row[i];
    }
    for (int i = 0; i < g.nx; ++i) {
        float* column = slab.data() + size_t(i) * g.nz;
        if (std::all_of(column, column + g.nz, [](float v) { return v == 0.f; }))
            continue;
        lowerEnvelope(column, g.nz, g.weight[2], s.out.data(), s.vertex.data(),
                      s.boundary.data());
        std::copy(s.out.begin(), s.out.begin() + g.nz, column);
    }
    for (int k = 0; k < g.nz; ++k) {
        float* row = sq + nxny * k + size_t(j) * g.nx;
        for (int i = 0; i < g.nx; ++i)
            row[i] = slab[size_t(i) * g.nz + k];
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

/// The mask as bytes: the array itself when it already is uint8, else a 0/1 copy.
const uint8_t* maskBytes(vtkImageData* mask, std::vector<uint8_t>& copy) {
    vtkDataArray* scalars = mask->GetPointData()->GetScalars();
    if (auto* bytes = vtkUnsignedCharArray::SafeDownCast(scalars))
        return bytes->GetPointer(0);
    copy.resize(size_t(scalars->GetNumberOfTuples()));
    for (vtkIdType v = 0; v < scalars->GetNumberOfTuples(); ++v)
        copy[size_t(v)] = scalars->GetTuple1(v) != 0 ? 1 : 0;
    return copy.data();
}

/// Squared distances in units of the smallest spacing squared, 0 outside the lumen.
std::vector<float> squaredDistances(vtkImageData* mask, const Grid& g, const Progress& progress,
                                    int threads) {
    std::vector<uint8_t> copy;
    const uint8_t* bytes = maskBytes(mask, copy);
    if (threads <= 0)
        threads = int(std::max(1u, std::thread::hardware_concurrency()));
    std::vector<float> sq(g.count());
    progress("distance", 0.0);
    {
        std::vector<LineScratch> scratch(threads, LineScratch(std::max(g.nx, g.ny)));
        parallelFor(g.nz, threads, progress, [&](int k, int t) {
            transformPlane(bytes, sq.data(), g, k, scratch[t]);
        });
    }
    progress("distance", 0.5);
    std::vector<LineScratch> scratch(threads, LineScratch(g.nz));
    std::vector<std::vector<float>> slabs(threads, std::vector<float>(size_t(g.nx) * g.nz));
    parallelFor(g.ny, threads, progress, [&](int j, int t) {
        transformRowZ(sq.data(), g, j, slabs[t], scratch[t]);
    });
    progress("distance", 1.0);
    return sq;
}

vtkSmartPointer<vtkImageData> byteImageLike(vtkImageData* mask) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetExtent(mask->GetExtent());
    image->SetSpacing(mask->GetSpacing());
    image->SetOrigin(mask->GetOrigin());
    image->SetDirectionMatrix(mask->GetDirectionMatrix());
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    image->GetPointData()->GetScalars()->SetName("distance");
    return image;
}

} // namespace

unsigned char DistanceField::toByte(float squared) {
    const float root = std::floor(std::sqrt(squared));
    return root >= 255.f ? 255 : static_cast<unsigned char>(root);
}

DistanceField::Fields DistanceField::computeBoth(vtkImageData* lumenMask, const Progress& progress,
                                                 int threads) {
    const Grid g = gridOf(lumenMask);
    Fields fields;
    fields.mm = squaredDistances(lumenMask, g, progress, threads);
    fields.voxels = byteImageLike(lumenMask);
    auto* out = static_cast<unsigned char*>(fields.voxels->GetScalarPointer());
    const float unit = float(g.minSpacing);
    for (size_t v = 0; v < fields.mm.size(); ++v) {
        const float squared = fields.mm[v];
        out[v] = toByte(squared);
        fields.mm[v] = std::sqrt(squared) * unit;
    }
    return fields;
}

vtkSmartPointer<vtkImageData> DistanceField::compute(vtkImageData* lumenMask,
                                                     const Progress& progress, int threads) {
    const Grid g = gridOf(lumenMask);
    const std::vector<float> sq = squaredDistances(lumenMask, g, progress, threads);
    auto image = byteImageLike(lumenMask);
    auto* out = static_cast<unsigned char*>(image->GetScalarPointer());
    for (size_t v = 0; v < sq.size(); ++v)
        out[v] = toByte(sq[v]);
    return image;
}

std::vector<float> DistanceField::computeMm(vtkImageData* lumenMask, const Progress& progress,
                                            int threads) {
    const Grid g = gridOf(lumenMask);
    std::vector<float> mm = squaredDistances(lumenMask, g, progress, threads);
    const float unit = float(g.minSpacing);
    for (float& v : mm)
        v = std::sqrt(v) * unit;
    return mm;
}

} // namespace wvc
