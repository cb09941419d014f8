/// @file CorrectionsApplier.cxx
/// @brief The corrected lumen from the prepared one and the regions, then the stages after
/// segmentation again.

#include "wvc/corrections/CorrectionsApplier.h"

#include "CorrectionsCacheState.h"
#include "LumenEditor.h"

#include "wvc/core/Error.h"
#include "wvc/study/CenterlineExtractor.h"
#include "wvc/study/DistanceField.h"
#include "wvc/study/DistanceFieldUpdate.h"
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
#include <future>
#include <mutex>
#include <utility>

namespace wvc {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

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
                       const Progress& progress, CenterlineCache& cache) {
    CenterlineExtractor::Options co;
    co.stepMm = o.stepMm;
    co.ct = study.ct;
    co.waypointsMm = c.waypointsMm;
    co.cache = &cache;
    if (!study.path.empty()) {
        for (int a = 0; a < 3; ++a)
            co.rectumHint[size_t(a)] = int(std::lround(study.path.front().ijk[size_t(a)]));
        co.rectumHintReason = "where the prepared path began";
    }
    return CenterlineExtractor::extract(study.lumen, distanceMm, study.info.axesLps, co, progress);
}

/// The corrected lumen: the prepared one itself when no region is included or excluded (the
/// applier never writes into a lumen it handed out), the cache's when it was edited with the
/// same regions from the same prepared lumen, else an edited copy.
vtkSmartPointer<vtkImageData>
correctedLumen(const Study& study, vtkImageData* prepared, const Corrections& c,
               const std::vector<std::uint8_t>& what, const CorrectionsApplier::Options& o,
               CorrectionsCache::State::LumenEdit& last, CorrectionOutcome& outcome) {
    if (c.include.empty() && c.exclude.empty())
        return prepared;
    if (last.lumen && last.from == prepared && last.include == c.include &&
        last.exclude == c.exclude && last.growVoxels == o.growVoxels &&
        last.boundaryHu == o.boundaryHu && last.gasHu == o.gasHu) {
        outcome.voxelsAdded = last.added;
        outcome.voxelsRemoved = last.removed;
        return last.lumen;
    }
    vtkSmartPointer<vtkImageData> lumen = copyOf(prepared);
    LumenEditor(study, lumen, o).apply(what, outcome);
    last = {prepared,
            lumen,
            c.include,
            c.exclude,
            o.growVoxels,
            o.boundaryHu,
            o.gasHu,
            outcome.voxelsAdded,
            outcome.voxelsRemoved};
    return lumen;
}

bool sameGrid(vtkImageData* a, vtkImageData* b) {
    int da[3], db[3];
    a->GetDimensions(da);
    b->GetDimensions(db);
    return da[0] == db[0] && da[1] == db[1] && da[2] == db[2];
}

/// The cache's fields brought to `lumen`: around the edit when it holds another lumen's of
/// the same grid, else transformed whole.
void updateFields(CorrectionsCache::State& state, vtkImageData* lumen,
                  const CorrectionsApplier::Options& o, const Progress& progress,
                  CorrectionOutcome& outcome) {
    if (state.lumen && sameGrid(state.lumen, lumen)) {
        const DistanceFieldUpdate::Outcome update =
            DistanceFieldUpdate::apply(state.lumen, lumen, state.fields, progress, o.threads);
        outcome.lumenChanged = update.changed;
        outcome.distanceShare = update.boxFraction;
    } else {
        state.fields = DistanceField::computeBoth(lumen, progress, o.threads);
        outcome.lumenChanged = true;
        outcome.distanceShare = 1.0;
    }
    if (outcome.lumenChanged)
        state.surface = nullptr;
    state.lumen = lumen;
}

/// The surface of `lumen` on a thread of its own (while the centerline is routed), or the
/// cached one when the lumen is the cache's.
using SurfaceJob = std::future<std::pair<vtkSmartPointer<vtkPolyData>, double>>;

SurfaceJob surfaceOf(const CorrectionsCache::State& state, vtkImageData* lumen,
                     const Progress& progress) {
    if (state.surface) {
        std::promise<std::pair<vtkSmartPointer<vtkPolyData>, double>> kept;
        kept.set_value({state.surface, 0.0});
        return kept.get_future();
    }
    Progress cancelOnly;
    cancelOnly.cancel = progress.cancel; // reports come from the caller's thread only
    vtkSmartPointer<vtkImageData> held = lumen;
    return std::async(std::launch::async, [held, cancelOnly] {
        const auto start = Clock::now();
        SurfaceExtractor::Options so;
        so.threads = 1; // the centerline has the other core
        vtkSmartPointer<vtkPolyData> surface = SurfaceExtractor::extract(held, so, cancelOnly);
        return std::make_pair(surface, secondsSince(start));
    });
}

/// The study's facts and notes after a re-run.
void recordOutcome(Study& study, const Corrections& corrections, bool sameLumen,
                   CenterlineResult& line, CorrectionOutcome& outcome) {
    StudyInfo& info = study.info;
    if (!sameLumen) // the lumen's own facts stay when the study kept its lumen image
        info.lumenVoxels = countLumen(study.lumen);
    info.centerlineLengthMm = line.lengthMm;
    info.cameraCount = int(study.path.size());
    info.segments = line.segments;
    info.pathLumenCoverage = line.lumenCoverage;
    info.bridges = StudyRegions::bridgesOf(line.joins, info);
    if (!sameLumen)
        StudyRegions::updateKept(study);
    for (int id : corrections.include)
        outcome.notes.push_back(regionNote(study, id, true));
    for (int id : corrections.exclude)
        outcome.notes.push_back(regionNote(study, id, false));
    info.notes.erase(
        std::remove_if(info.notes.begin(), info.notes.end(), CorrectionsApplier::isRouteNote),
        info.notes.end());
    info.notes.insert(info.notes.end(), outcome.notes.begin(), outcome.notes.end());
    info.notes.insert(info.notes.end(), line.notes.begin(), line.notes.end());
}

void checkPrepared(const Study& study) {
    if (!study.lumen || !study.ct || study.ct->GetScalarType() != VTK_SHORT)
        throw InputError("corrections need a prepared study (CT and lumen)");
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

void CorrectionsApplier::warm(const Study& study, const Corrections& applied,
                              CorrectionsCache& cache, const Options& options,
                              const Progress& progress) {
    checkPrepared(study);
    CorrectionsCache::State& state = cache.state();
    std::lock_guard<std::mutex> turn(state.turn);
    state.lumen = nullptr;
    state.fields = DistanceField::computeBoth(study.lumen, progress, options.threads);
    state.lumen = study.lumen;
    state.surface = study.surface;
    route(study, state.fields.mm, applied, options, progress, state.centerline);
}

CorrectionOutcome CorrectionsApplier::apply(Study& study, const Corrections& corrections,
                                            const Options& options, const Progress& progress,
                                            CorrectionsCache* cache) {
    checkPrepared(study);
    // Unknown region ids are refused before anything changes.
    const std::vector<std::uint8_t> what = actions(study, corrections);
    CorrectionsCache once;
    CorrectionsCache::State& state = (cache ? *cache : once).state();
    std::lock_guard<std::mutex> turn(state.turn);
    CorrectionOutcome outcome;
    auto start = Clock::now();
    vtkSmartPointer<vtkImageData> prepared =
        study.preparedLumen ? study.preparedLumen : study.lumen;
    const vtkImageData* incoming = study.lumen;
    study.lumen = correctedLumen(study, prepared, corrections, what, options, state.edit, outcome);
    const bool sameLumen = study.lumen.Get() == incoming;
    study.preparedLumen = corrections.empty() ? nullptr : prepared;
    outcome.timingsS["lumen"] = secondsSince(start);
    progress.check();

    start = Clock::now();
    updateFields(state, study.lumen, options, progress, outcome);
    study.distance = state.fields.voxels;
    outcome.timingsS["distance"] = secondsSince(start);

    SurfaceJob surface = surfaceOf(state, study.lumen, progress);
    start = Clock::now();
    CenterlineResult line =
        route(study, state.fields.mm, corrections, options, progress, state.centerline);
    outcome.timingsS["centerline"] = secondsSince(start);
    outcome.piecesReused = state.centerline.reusedPieces();
    outcome.piecesRouted = state.centerline.routedPieces();
    study.path = std::move(line.points);
    study.centerline = makeCenterlinePolyData(study.path);
    const auto [mesh, surfaceSeconds] = surface.get();
    outcome.timingsS["surface"] = surfaceSeconds;
    study.surface = mesh;
    state.surface = mesh;
    recordOutcome(study, corrections, sameLumen, line, outcome);
    return outcome;
}

} // namespace wvc
