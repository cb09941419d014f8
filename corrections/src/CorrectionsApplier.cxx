/// @file CorrectionsApplier.cxx
/// @brief The corrected lumen from the prepared one and the regions, then the stages after
/// segmentation again.

#include "wvc/corrections/CorrectionsApplier.h"

#include "wvc/core/Error.h"
#include "wvc/study/CenterlineExtractor.h"
#include "wvc/study/DistanceField.h"
#include "wvc/study/StudyPreparation.h"
#include "wvc/study/StudyRegions.h"
#include "wvc/study/SurfaceExtractor.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace wvc {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

/// @brief Voxel arithmetic of the study grid.
struct Grid {
    int n[3] = {0, 0, 0};
    std::size_t voxels() const { return std::size_t(n[0]) * n[1] * n[2]; }
};

vtkSmartPointer<vtkImageData> copyOf(vtkImageData* image) {
    auto copy = vtkSmartPointer<vtkImageData>::New();
    copy->DeepCopy(image);
    return copy;
}

/// Per region id: 1 include, 2 exclude, 0 neither. Throws for an id the study lacks.
std::vector<std::uint8_t> actions(const Study& study, const Corrections& c) {
    if ((!c.include.empty() || !c.exclude.empty()) && !study.regions)
        throw InputError("the study has no region map (prepared by an older wvc): prepare it "
                         "again to include or exclude regions");
    std::vector<std::uint8_t> what(65536, 0);
    const auto mark = [&](const std::vector<int>& ids, std::uint8_t action) {
        for (int id : ids) {
            if (!StudyRegions::find(study.info, id))
                throw InputError("the study has no region " + std::to_string(id));
            what[size_t(id)] = action;
        }
    };
    mark(c.include, 1);
    mark(c.exclude, 2);
    return what;
}

/// @brief Builds the corrected lumen in place.
class LumenEditor {
public:
    LumenEditor(const Study& study, vtkImageData* lumen, const CorrectionsApplier::Options& o)
        : o_(o) {
        lumen->GetDimensions(g_.n);
        mask_ = static_cast<std::uint8_t*>(lumen->GetScalarPointer());
        hu_ = static_cast<const std::int16_t*>(study.ct->GetScalarPointer());
        ids_ = study.regions ? static_cast<const std::uint16_t*>(study.regions->GetScalarPointer())
                             : nullptr;
    }

    /// Applies `what` (per id: 1 include, 2 exclude); counts into `outcome`. Only the
    /// bounding box of the corrected regions (grown by the growth depth) is visited twice.
    void apply(const std::vector<std::uint8_t>& what, CorrectionOutcome& outcome) {
        if (!ids_)
            return;
        std::vector<std::uint8_t> mark(g_.voxels(), 0); // 1 included, 2 excluded
        int lo[3] = {g_.n[0], g_.n[1], g_.n[2]}, hi[3] = {-1, -1, -1};
        for (int k = 0; k < g_.n[2]; ++k)
            for (int j = 0; j < g_.n[1]; ++j) {
                const std::size_t row = (std::size_t(k) * g_.n[1] + j) * g_.n[0];
                for (int i = 0; i < g_.n[0]; ++i) {
                    const std::uint16_t id = ids_[row + size_t(i)];
                    if (!id || !what[id])
                        continue;
                    const std::size_t v = row + size_t(i);
                    mark[v] = what[id];
                    if (mark[v] == 1 && !mask_[v])
                        mask_[v] = 1, ++outcome.voxelsAdded;
                    else if (mark[v] == 2 && mask_[v])
                        mask_[v] = 0, ++outcome.voxelsRemoved;
                    const int c[3] = {i, j, k};
                    for (int a = 0; a < 3; ++a)
                        lo[a] = std::min(lo[a], c[a]), hi[a] = std::max(hi[a], c[a]);
                }
            }
        if (hi[0] < 0)
            return;
        for (int a = 0; a < 3; ++a) {
            lo_[a] = std::max(0, lo[a] - o_.growVoxels);
            hi_[a] = std::min(g_.n[a] - 1, hi[a] + o_.growVoxels);
        }
        for (int it = 0; it < o_.growVoxels; ++it)
            growStep(mark, outcome);
    }

private:
    /// One layer: lumen grows from included voxels into the wall's edge (below
    /// boundaryHu); the shell around excluded voxels that no region holds leaves it.
    void growStep(std::vector<std::uint8_t>& mark, CorrectionOutcome& outcome) {
        const std::ptrdiff_t step[3] = {1, g_.n[0], std::ptrdiff_t(g_.n[0]) * g_.n[1]};
        std::vector<std::size_t> grown, shed;
        for (int k = lo_[2]; k <= hi_[2]; ++k)
            for (int j = lo_[1]; j <= hi_[1]; ++j)
                for (int i = lo_[0]; i <= hi_[0]; ++i) {
                    const std::size_t v = (std::size_t(k) * g_.n[1] + j) * g_.n[0] + i;
                    if (mark[v] || ids_[v])
                        continue;
                    const int c[3] = {i, j, k};
                    std::uint8_t near = 0;
                    for (int a = 0; a < 3 && near != 3; ++a) {
                        if (c[a] > 0)
                            near |= mark[v - size_t(step[a])];
                        if (c[a] + 1 < g_.n[a])
                            near |= mark[v + size_t(step[a])];
                    }
                    if ((near & 1) && !mask_[v] && hu_[v] < o_.boundaryHu)
                        grown.push_back(v);
                    else if ((near & 2) && mask_[v] && hu_[v] >= o_.gasHu)
                        shed.push_back(v);
                }
        for (std::size_t v : grown)
            mask_[v] = 1, mark[v] = 1;
        for (std::size_t v : shed)
            mask_[v] = 0, mark[v] = 2;
        outcome.voxelsAdded += (long long)grown.size();
        outcome.voxelsRemoved += (long long)shed.size();
    }

    int lo_[3] = {0, 0, 0}, hi_[3] = {-1, -1, -1}; ///< the corrected regions' box, grown
    Grid g_;
    CorrectionsApplier::Options o_;
    std::uint8_t* mask_ = nullptr;
    const std::int16_t* hu_ = nullptr;
    const std::uint16_t* ids_ = nullptr;
};

std::string regionNote(const Study& study, int id, bool include) {
    const StudyRegion* r = StudyRegions::find(study.info, id);
    char text[200];
    std::snprintf(text, sizeof text, "correction: %s region %d (%s, %.1f mL) %s the lumen",
                  include ? "took" : "left", id, r ? r->kind.c_str() : "?", r ? r->volumeMl : 0.0,
                  include ? "into" : "out of");
    return text;
}

long long countLumen(vtkImageData* lumen) {
    const auto* m = static_cast<const std::uint8_t*>(lumen->GetScalarPointer());
    return std::count_if(m, m + lumen->GetNumberOfPoints(), [](std::uint8_t v) { return v; });
}

/// The centerline through the corrected lumen, its rectum end where the prepared path began.
CenterlineResult route(const Study& study, const std::vector<float>& distanceMm,
                       const Corrections& c, const CorrectionsApplier::Options& o,
                       const Progress& progress) {
    CenterlineExtractor::Options co;
    co.stepMm = o.stepMm;
    co.ct = study.ct;
    co.waypointsMm = c.waypointsMm;
    if (!study.path.empty()) {
        for (int a = 0; a < 3; ++a)
            co.rectumHint[size_t(a)] = int(std::lround(study.path.front().ijk[size_t(a)]));
        co.rectumHintReason = "where the prepared path began";
    }
    return CenterlineExtractor::extract(study.lumen, distanceMm, study.info.axesLps, co, progress);
}

} // namespace

bool CorrectionsApplier::isRouteNote(const std::string& note) {
    static const char* const kPrefixes[] = {"rectum end:", "joined ",          "ignored ",
                                            "waypoint ",   "the path passes ", "correction:"};
    for (const char* prefix : kPrefixes)
        if (note.rfind(prefix, 0) == 0)
            return true;
    return false;
}

CorrectionOutcome CorrectionsApplier::apply(Study& study, const Corrections& corrections,
                                            const Options& options, const Progress& progress) {
    if (!study.lumen || !study.ct || study.ct->GetScalarType() != VTK_SHORT)
        throw InputError("corrections need a prepared study (CT and lumen)");
    const std::vector<std::uint8_t> what = actions(study, corrections);
    CorrectionOutcome outcome;
    auto start = Clock::now();
    vtkSmartPointer<vtkImageData> prepared =
        study.preparedLumen ? study.preparedLumen : study.lumen;
    study.lumen = copyOf(prepared);
    LumenEditor(study, study.lumen, options).apply(what, outcome);
    study.preparedLumen = corrections.empty() ? nullptr : prepared;
    outcome.timingsS["lumen"] = secondsSince(start);
    progress.check();

    start = Clock::now();
    DistanceField::Fields fields =
        DistanceField::computeBoth(study.lumen, progress, options.threads);
    study.distance = fields.voxels;
    outcome.timingsS["distance"] = secondsSince(start);

    start = Clock::now();
    CenterlineResult line = route(study, fields.mm, corrections, options, progress);
    std::vector<float>().swap(fields.mm);
    study.path = std::move(line.points);
    study.centerline = makeCenterlinePolyData(study.path);
    outcome.timingsS["centerline"] = secondsSince(start);

    start = Clock::now();
    SurfaceExtractor::Options so;
    so.threads = options.threads;
    study.surface = SurfaceExtractor::extract(study.lumen, so, progress);
    outcome.timingsS["surface"] = secondsSince(start);

    StudyInfo& info = study.info;
    info.lumenVoxels = countLumen(study.lumen);
    info.centerlineLengthMm = line.lengthMm;
    info.cameraCount = int(study.path.size());
    info.segments = line.segments;
    info.pathLumenCoverage = line.lumenCoverage;
    info.bridges = StudyRegions::bridgesOf(line.joins, info);
    StudyRegions::updateKept(study);
    for (int id : corrections.include)
        outcome.notes.push_back(regionNote(study, id, true));
    for (int id : corrections.exclude)
        outcome.notes.push_back(regionNote(study, id, false));
    info.notes.erase(std::remove_if(info.notes.begin(), info.notes.end(), isRouteNote),
                     info.notes.end());
    info.notes.insert(info.notes.end(), outcome.notes.begin(), outcome.notes.end());
    info.notes.insert(info.notes.end(), line.notes.begin(), line.notes.end());
    return outcome;
}

} // namespace wvc
