/// @file StudyPreparation.cxx
/// @brief Runs and times the five preparation stages.

#include "wvc/study/StudyPreparation.h"

#include "wvc/core/Error.h"
#include "wvc/study/CenterlineExtractor.h"
#include "wvc/study/DistanceField.h"
#include "wvc/study/StudyRegions.h"

#include "FluidOnRoute.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <algorithm>
#include <chrono>
#include <sstream>

namespace wvc {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

/// @brief Times the stages and reports each one as it ends.
class StageClock {
public:
    StageClock(Study& study, const PreparationOptions& o, const Progress& p)
        : study_(study), options_(o), progress_(p) {}
    void begin(const char* stage) {
        progress_.check();
        progress_(stage, 0.0);
        start_ = Clock::now();
    }
    void end(const char* stage, const std::string& summary, double seconds = -1.0) {
        if (seconds < 0)
            seconds = secondsSince(start_);
        study_.info.timingsS[stage] = seconds;
        progress_(stage, 1.0);
        if (options_.onStageDone)
            options_.onStageDone({++index_, 5, stage, seconds, summary});
        progress_.check();
    }

private:
    Study& study_;
    const PreparationOptions& options_;
    const Progress& progress_;
    Clock::time_point start_;
    int index_ = 0;
};

/// Tagged regions larger than this are not a fluid-filled segment (bone, most likely).
constexpr double kMaxRouteFluidMl = 1000.0;

long long countLumen(vtkImageData* lumen) {
    const auto* m = static_cast<const std::uint8_t*>(lumen->GetScalarPointer());
    return std::count_if(m, m + lumen->GetNumberOfPoints(), [](std::uint8_t v) { return v != 0; });
}

std::string plural(long long n, const char* word) {
    return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

void fillGrid(StudyInfo& info, vtkImageData* ct) {
    int dims[3];
    double spacing[3], origin[3];
    ct->GetDimensions(dims);
    ct->GetSpacing(spacing);
    ct->GetOrigin(origin);
    int extent[6];
    ct->GetExtent(extent);
    for (int a = 0; a < 3; ++a) {
        info.dims[a] = dims[a];
        info.spacingMm[a] = spacing[a];
        // The study grid starts at index 0.
        info.originMm[a] = origin[a] + extent[2 * a] * spacing[a];
    }
}

} // namespace

vtkSmartPointer<vtkPolyData> makeCenterlinePolyData(const std::vector<CenterlinePoint>& path) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToDouble();
    auto radius = vtkSmartPointer<vtkDoubleArray>::New();
    radius->SetName("radius_mm");
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    if (!path.empty())
        lines->InsertNextCell(vtkIdType(path.size()));
    for (std::size_t n = 0; n < path.size(); ++n) {
        points->InsertNextPoint(path[n].xyzMm.data());
        radius->InsertNextValue(path[n].radiusMm);
        lines->InsertCellPoint(vtkIdType(n));
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetLines(lines);
    poly->GetPointData()->AddArray(radius);
    poly->GetPointData()->SetActiveScalars("radius_mm");
    return poly;
}

Study prepareLoadedStudy(const LoadedVolume& volume, const PreparationOptions& options,
                         const Progress& progress, double loadSeconds) {
    if (!volume.ct)
        throw InputError("no CT volume to prepare");
    Study study;
    StageClock clock(study, options, progress);
    study.ct = volume.ct;
    study.info.axesLps = volume.axesLps;
    study.info.notes = volume.notes;
    study.info.dicom = volume.dicom;
    fillGrid(study.info, volume.ct);
    // Loading happened before (prepareStudy) or elsewhere: only its time is recorded here.
    clock.end("load", volume.description, loadSeconds);

    clock.begin("segment");
    LumenSegmenter::Options seg = options.segmentation;
    seg.threads = options.threads;
    LumenSegmentation lumen = LumenSegmenter::segment(volume.ct, volume.axesLps, seg, progress);
    study.lumen = lumen.lumen;
    study.regions = lumen.regionIds;
    study.info.regions = lumen.regions;
    study.info.lumenVoxels = lumen.stats.lumenVoxels;
    study.info.notes.insert(study.info.notes.end(), lumen.stats.notes.begin(),
                            lumen.stats.notes.end());
    clock.end("segment", plural(lumen.stats.lumenVoxels, "lumen voxel") + ", " +
                             plural(lumen.stats.componentsKept, "gas region") + " kept, " +
                             std::to_string(lumen.stats.fluidVoxelsCleansed) +
                             " fluid voxels cleansed");

    clock.begin("distance");
    DistanceField::Fields fields =
        DistanceField::computeBoth(study.lumen, progress, options.threads);
    study.distance = fields.voxels;
    clock.end("distance", "exact Euclidean distance field");

    clock.begin("centerline");
    CenterlineExtractor::Options co;
    co.stepMm = options.stepMm;
    co.ct = study.ct;
    co.rectumHint = lumen.stats.catheterEnd;
    CenterlineResult line =
        CenterlineExtractor::extract(study.lumen, fields.mm, volume.axesLps, co, progress);
    std::vector<std::string> routeNotes;
    if (FluidOnRoute::include(study.ct, study.lumen, line.joins, seg.fluidHu, kMaxRouteFluidMl,
                              routeNotes, study.regions, &study.info.regions) > 0) {
        // Fluid on the route joined the lumen: its distance field and path again.
        fields = DistanceField::computeBoth(study.lumen, progress, options.threads);
        study.distance = fields.voxels;
        study.info.lumenVoxels = countLumen(study.lumen);
        line = CenterlineExtractor::extract(study.lumen, fields.mm, volume.axesLps, co, progress);
    }
    std::vector<float>().swap(fields.mm);
    study.path = std::move(line.points);
    study.centerline = makeCenterlinePolyData(study.path);
    study.info.centerlineLengthMm = line.lengthMm;
    study.info.cameraCount = int(study.path.size());
    study.info.segments = line.segments;
    study.info.pathLumenCoverage = line.lumenCoverage;
    study.info.bridges = StudyRegions::bridgesOf(line.joins, study.info);
    StudyRegions::updateKept(study);
    study.info.notes.insert(study.info.notes.end(), routeNotes.begin(), routeNotes.end());
    study.info.notes.insert(study.info.notes.end(), line.notes.begin(), line.notes.end());
    std::ostringstream cl;
    cl.precision(0);
    cl << std::fixed << line.lengthMm << " mm, " << plural(study.info.cameraCount, "camera") << ", "
       << plural(line.segments, "segment");
    clock.end("centerline", cl.str());

    clock.begin("surface");
    SurfaceExtractor::Options so = options.surface;
    so.threads = options.threads;
    study.surface = SurfaceExtractor::extract(study.lumen, so, progress);
    clock.end("surface", plural(study.surface->GetNumberOfPolys(), "triangle"));
    return study;
}

Study prepareStudy(const std::string& input, const PreparationOptions& options,
                   const Progress& progress) {
    progress.check();
    progress("load", 0.0);
    const auto start = Clock::now();
    VolumeReadOptions read;
    read.dicomSeries = options.dicomSeries;
    LoadedVolume volume = readCtVolume(input, progress, read);
    const double loadSeconds = secondsSince(start);
    Study study = prepareLoadedStudy(volume, options, progress, loadSeconds);
    study.info.source = input;
    return study;
}

} // namespace wvc
