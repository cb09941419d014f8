/// @file PrepareBench.cxx
/// @brief `wvc-bench prepare [--size full|medium|small] [--threads N] [--no-vtk]`: times each
/// preparation stage on the synthetic phantom, the peak memory of the preparation, and our
/// distance field beside vtkImageEuclideanDistance on the same lumen mask.

#include "BenchOptions.h"
#include "BenchRegistry.h"

#include "wvc/core/Error.h"
#include "wvc/phantom/Phantom.h"
#include "wvc/study/DistanceField.h"
#include "wvc/study/StudyFolder.h"
#include "wvc/study/StudyPreparation.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageEuclideanDistance.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>
#include <vtkXMLImageDataReader.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <ftw.h>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

/// VmHWM of this process in MiB (peak resident set), 0 when unknown.
double peakResidentMiB() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmHWM:", 0) == 0)
            return std::atof(line.c_str() + 6) / 1024.0;
    return 0.0;
}

/// User + system CPU seconds of this process so far (all threads).
double processCpuSeconds() {
    struct rusage u {};
    ::getrusage(RUSAGE_SELF, &u);
    return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// The preparation itself, in a child process so that its peak memory is its own.
[[noreturn]] void prepareInChild(const std::string& ct, const std::string& studyDir, int threads) {
    int code = 0;
    try {
        wvc::PreparationOptions options;
        options.threads = threads;
        // CPU seconds beside wall seconds: on a shared machine the wall time also counts waits.
        double cpuBefore = processCpuSeconds();
        options.onStageDone = [&cpuBefore](const wvc::PreparationStageReport& r) {
            const double cpu = processCpuSeconds();
            std::printf("  %-10s %7.2f s wall %7.2f s cpu   %s\n", r.stage.c_str(), r.seconds,
                        cpu - cpuBefore, r.summary.c_str());
            cpuBefore = cpu;
            std::fflush(stdout);
        };
        const auto start = Clock::now();
        wvc::Study study = wvc::prepareStudy(ct, options);
        const double prepareS = since(start);
        const double prepareCpuS = processCpuSeconds();
        const auto writeStart = Clock::now();
        wvc::StudyFolder::write(studyDir, study);
        std::printf("  %-10s %7.2f s wall %7.2f s cpu   (all five stages)\n", "total", prepareS,
                    prepareCpuS);
        std::printf("  %-10s %7.2f s   study folder (LZ4-compressed VTK XML)\n", "write",
                    since(writeStart));
        std::printf("  peak memory of the preparation (VmHWM): %.0f MiB\n", peakResidentMiB());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "wvc-bench prepare: %s\n", e.what());
        code = 1;
    }
    std::fflush(stdout);
    std::_Exit(code);
}

vtkSmartPointer<vtkImageData> readLumen(const std::string& studyDir) {
    auto reader = vtkSmartPointer<vtkXMLImageDataReader>::New();
    reader->SetFileName((studyDir + "/lumen.vti").c_str());
    reader->Update();
    vtkSmartPointer<vtkImageData> lumen = reader->GetOutput();
    return lumen;
}

/// Our distance field and VTK's on the same mask: times and agreement of the stored bytes.
void compareDistance(vtkImageData* anisotropic, int threads) {
    // Compared on unit spacing: VTK 9.1's ConsiderAnisotropy does not scale the axes the way
    // mm distances do (a 1.4 mm step counts 1, a 2.0 mm step 2), so only voxel units give
    // comparable numbers. The work is the same.
    auto lumen = vtkSmartPointer<vtkImageData>::New();
    lumen->ShallowCopy(anisotropic);
    lumen->SetSpacing(1.0, 1.0, 1.0);
    auto t = Clock::now();
    vtkSmartPointer<vtkImageData> ours = wvc::DistanceField::compute(lumen, {}, threads);
    const double oursS = since(t);
    auto vtk = vtkSmartPointer<vtkImageEuclideanDistance>::New();
    vtk->SetInputData(lumen);
    vtk->InitializeOn();
    vtk->ConsiderAnisotropyOff();
    vtk->SetAlgorithmToSaito();
    t = Clock::now();
    vtk->Update();
    const double vtkS = since(t);
    vtkImageData* ref = vtk->GetOutput();
    const auto* o = static_cast<const unsigned char*>(ours->GetScalarPointer());
    const auto* m = static_cast<const unsigned char*>(lumen->GetScalarPointer());
    long long differ = 0, lumenVoxels = 0;
    for (vtkIdType v = 0; v < lumen->GetNumberOfPoints(); ++v) {
        if (!m[v])
            continue;
        ++lumenVoxels;
        const double d2 = ref->GetPointData()->GetScalars()->GetComponent(v, 0);
        // A relative 1e-6 keeps exact squares (4.0 computed as 3.9999999) on the right side
        // of the floor.
        differ += o[v] != wvc::DistanceField::toByte(float(d2 * (1.0 + 1e-6)));
    }
    std::printf("distance field on the same %lld-voxel lumen mask (unit spacing):\n", lumenVoxels);
    std::printf("  wvc DistanceField          %7.2f s\n", oursS);
    std::printf("  vtkImageEuclideanDistance  %7.2f s   (%.1fx slower; %lld stored bytes differ)\n",
                vtkS, vtkS / std::max(oursS, 1e-9), differ);
}

int removeEntry(const char* path, const struct stat*, int, struct FTW*) {
    return ::remove(path);
}

/// Deletes the bench's scratch folder and everything in it.
void removeTree(const std::string& dir) {
    ::nftw(dir.c_str(), removeEntry, 16, FTW_DEPTH | FTW_PHYS);
}

int runPrepareBench(int argc, char** argv) {
    const wvc::bench::PrepareBenchOptions a =
        wvc::bench::parsePrepareBenchOptions(std::vector<std::string>(argv + 1, argv + argc));
    if (a.help) // the usage was printed
        return 0;
    const int threads = a.threads > 0 ? a.threads : int(std::thread::hardware_concurrency());
    std::printf("wvc-bench prepare: %s phantom, %d thread(s)\n", wvc::phantomSizeName(a.size),
                threads);
    char tmpl[] = "/tmp/wvc-bench-prepare-XXXXXX";
    if (!::mkdtemp(tmpl))
        throw wvc::IoError("cannot create a scratch folder in /tmp");
    const std::string dir = tmpl, ct = dir + "/phantom.nii", studyDir = dir + "/study";
    {
        auto t = Clock::now();
        wvc::PhantomOptions po;
        po.size = a.size;
        wvc::Phantom phantom = wvc::generatePhantom(po);
        wvc::writePhantom(phantom, ct);
        std::printf("phantom generated and written in %.1f s (not part of the preparation)\n",
                    since(t));
    }
    std::fflush(stdout);
    const pid_t child = ::fork();
    if (child < 0)
        throw wvc::IoError("cannot fork the preparation process");
    if (child == 0)
        prepareInChild(ct, studyDir, threads);
    int status = 0;
    struct rusage usage {};
    ::wait4(child, &status, 0, &usage);
    std::printf("  peak memory (ru_maxrss of the preparation process): %.0f MiB\n",
                usage.ru_maxrss / 1024.0);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (ok && a.compareVtk)
        compareDistance(readLumen(studyDir), threads);
    removeTree(dir);
    return ok ? 0 : 1;
}

} // namespace

WVC_BENCH("prepare",
          "preparation stages on the phantom (--size full|medium|small): times, peak memory, "
          "distance field vs vtkImageEuclideanDistance",
          runPrepareBench);
