/// @file DistanceFieldBench.cxx
/// @brief `wvc-bench distance [--size full|medium] [--threads N]`: our exact distance field
/// (all threads, one thread) beside VTK's vtkImageEuclideanDistance on the same lumen mask,
/// plus the centerline on it, in one run.

#include "BenchOptions.h"
#include "BenchRegistry.h"

#include "wvc/core/Error.h"
#include "wvc/study/CenterlineExtractor.h"
#include "wvc/study/DistanceField.h"

#if __has_include("wvc/phantom/Phantom.h")
#include "wvc/phantom/Phantom.h"
#define WVC_BENCH_HAS_PHANTOM 1
#endif

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageEuclideanDistance.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <thread>

namespace {

/// Wall and process-CPU seconds of one call.
struct Timing {
    double wall = 0, cpu = 0;
};

template <class Fn> Timing timed(Fn fn) {
    const auto w0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    fn();
    Timing t;
    t.cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    return t;
}

/// Best of `runs` (by wall time).
template <class Fn> Timing bestOf(int runs, Fn fn) {
    Timing best{1e300, 0};
    for (int r = 0; r < runs; ++r) {
        const Timing t = timed(fn);
        if (t.wall < best.wall)
            best = t;
    }
    return best;
}

#ifndef WVC_BENCH_HAS_PHANTOM
/// Without the phantom library: a colon-sized tube wandering through the grid.
vtkSmartPointer<vtkImageData> syntheticLumen(bool full) {
    const int n[3] = {full ? 512 : 256, full ? 512 : 256, full ? 361 : 180};
    const double s[3] = {full ? 0.7 : 1.4, full ? 0.7 : 1.4, full ? 1.0 : 2.0};
    auto mask = vtkSmartPointer<vtkImageData>::New();
    mask->SetDimensions(n);
    mask->SetSpacing(s);
    mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    auto* m = static_cast<unsigned char*>(mask->GetScalarPointer());
    std::fill_n(m, size_t(n[0]) * n[1] * n[2], 0);
    for (double t = 0; t < 1.0; t += 0.0005) {
        const double a = 2 * M_PI * t;
        const double c[3] = {180 + 100 * std::cos(a), 180 + 90 * std::sin(2 * a),
                             180 + 120 * std::sin(a)};
        const double r = 15 + 8 * std::sin(9 * a);
        for (int k = std::max(0, int((c[2] - r) / s[2]));
             k <= std::min(n[2] - 1, int((c[2] + r) / s[2])); ++k)
            for (int j = std::max(0, int((c[1] - r) / s[1]));
                 j <= std::min(n[1] - 1, int((c[1] + r) / s[1])); ++j)
                for (int i = std::max(0, int((c[0] - r) / s[0]));
                     i <= std::min(n[0] - 1, int((c[0] + r) / s[0])); ++i) {
                    const double dx = i * s[0] - c[0], dy = j * s[1] - c[1], dz = k * s[2] - c[2];
                    if (dx * dx + dy * dy + dz * dz <= r * r)
                        m[size_t(i) + size_t(n[0]) * (j + size_t(n[1]) * k)] = 1;
                }
    }
    return mask;
}
#endif

vtkSmartPointer<vtkImageData> benchLumen(bool full, std::string& what) {
#ifdef WVC_BENCH_HAS_PHANTOM
    wvc::PhantomOptions options;
    options.size = full ? wvc::PhantomSize::Full : wvc::PhantomSize::Medium;
    what = std::string("true lumen of the ") + (full ? "full" : "medium") + " phantom";
    return wvc::generatePhantom(options).truth.trueLumen;
#else
    what = "synthetic tube (phantom library not built)";
    return syntheticLumen(full);
#endif
}

/// Largest |ours - sqrt(vtk)| over the lumen (VTK gives squared distances).
double largestDifferenceMm(vtkImageData* vtkSquared, const std::vector<float>& oursMm) {
    vtkDataArray* values = vtkSquared->GetPointData()->GetScalars();
    double worst = 0;
    for (vtkIdType v = 0; v < values->GetNumberOfTuples(); ++v)
        if (oursMm[size_t(v)] > 0)
            worst = std::max(worst, std::abs(std::sqrt(values->GetTuple1(v)) - oursMm[size_t(v)]));
    return worst;
}

int runDistanceBench(int argc, char** argv) {
    const wvc::bench::DistanceBenchOptions o =
        wvc::bench::parseDistanceBenchOptions(std::vector<std::string>(argv + 1, argv + argc));
    if (o.help) // the usage was printed
        return 0;
    const bool full = o.full;
    const int threads = o.threads;
    std::string what;
    vtkSmartPointer<vtkImageData> lumen = benchLumen(full, what);
    int d[3];
    lumen->GetDimensions(d);
    const int cores = threads ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
    std::printf("distance field on %dx%dx%d, %s; %d threads available\n", d[0], d[1], d[2],
                what.c_str(), cores);

    wvc::DistanceField::Fields fields;
    const Timing all =
        bestOf(3, [&] { fields = wvc::DistanceField::computeBoth(lumen, {}, threads); });
    const Timing one = bestOf(2, [&] { wvc::DistanceField::computeBoth(lumen, {}, 1); });
    // VTK's first pass ignores the spacing even with ConsiderAnisotropy on, so it runs on the
    // same voxels with unit spacing (the same work) and is checked against ours there.
    vtkNew<vtkImageData> unitGrid;
    unitGrid->ShallowCopy(lumen);
    unitGrid->SetSpacing(1, 1, 1);
    vtkNew<vtkImageEuclideanDistance> edt;
    edt->SetInputData(unitGrid);
    edt->ConsiderAnisotropyOn();
    edt->SetAlgorithmToSaitoCached();
    const Timing vtk = timed([&] { edt->Update(); });
    const double diff =
        largestDifferenceMm(edt->GetOutput(), wvc::DistanceField::computeMm(unitGrid));
    std::printf("  ours, %d threads : %7.3f s wall, %7.3f s cpu\n", cores, all.wall, all.cpu);
    std::printf("  ours, 1 thread   : %7.3f s wall, %7.3f s cpu\n", one.wall, one.cpu);
    std::printf(
        "  VTK EDT (Saito)  : %7.3f s wall, %7.3f s cpu (squared voxels, doubles; run once)\n",
        vtk.wall, vtk.cpu);
    std::printf("  VTK / ours (all threads): %.1fx wall; 1 thread / all: %.2fx\n",
                vtk.wall / all.wall, one.wall / all.wall);
    std::printf("  largest |ours - sqrt(VTK)| inside the lumen (unit spacing): %.4f voxels\n",
                diff);

    const std::array<double, 9> axes{1, 0, 0, 0, 1, 0, 0, 0, 1};
    wvc::CenterlineResult centerline;
    const Timing line =
        timed([&] { centerline = wvc::CenterlineExtractor::extract(lumen, fields.mm, axes, {}); });
    std::printf("  centerline       : %7.3f s wall, %7.3f s cpu (%zu points, %.0f mm, %d "
                "segments)\n",
                line.wall, line.cpu, centerline.points.size(), centerline.lengthMm,
                centerline.segments);
    return 0;
}

} // namespace

WVC_BENCH("distance", "distance field (ours, all threads / 1 thread) vs VTK EDT, and centerline",
          runDistanceBench);
