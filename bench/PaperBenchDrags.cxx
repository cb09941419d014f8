/// @file PaperBenchDrags.cxx
/// @brief Experiments 4 and 5: rotation drags with and without intermediate frames
/// (Table 3, through the real path) and live rendering with and without the distance field
/// (Table 4).

#include "PaperBenchExperiments.h"

#include "wvc/rendering/StudyFrameSource.h"

#include <algorithm>
#include <iostream>
#include <random>

namespace wvc::bench {

namespace {

/// Ten random pen events inside the main view (full-frame pixels), fixed seed: one path of
/// eleven positions (the start and the ten events).
std::vector<protocol::PenPosition> randomPenPath() {
    std::mt19937 rng(20070401);
    std::uniform_int_distribution<int> pos(10, 469); // inside the 480x480 main view
    std::vector<protocol::PenPosition> path;
    for (int i = 0; i < 11; ++i)
        path.push_back({static_cast<std::int16_t>(pos(rng)), static_cast<std::int16_t>(pos(rng))});
    return path;
}

nlohmann::json dragRun(PaperHarness& h, FrameSize size, ViewType view, int repeats,
                       bool intermediate) {
    ViewerSettings s = h.clientSettings();
    s.sizeMode =
        size == FrameSize::Full ? protocol::FrameSizeMode::Full : protocol::FrameSizeMode::Half;
    s.mainView = view;
    s.codec = CodecId::Jpeg;
    const std::vector<std::vector<protocol::PenPosition>> paths(repeats, randomPenPath());
    const ClientRun r = h.drags(s, paths, intermediate);
    return {{"size", size == FrameSize::Full ? "full" : "half"},
            {"main_view", viewTypeName(view)},
            {"intermediate", intermediate},
            {"pen_events", repeats * 10},
            {"frames_shown", r.framesShown},
            {"elapsed_s", r.elapsedS},
            {"fps", r.fps()}};
}

} // namespace

nlohmann::json runDragExperiment(PaperHarness& h, const PaperOptions& o) {
    h.onSource([](CachedFrameSource& s) {
        s.setLive(false);
        s.setModelRenderTime(true);
    });
    nlohmann::json rows = nlohmann::json::array();
    for (FrameSize size : {FrameSize::Half, FrameSize::Full})
        for (ViewType v : {ViewType::Endoscopic, ViewType::Overview})
            for (bool inter : {false, true}) {
                rows.push_back(dragRun(h, size, v, o.dragRepeats, inter));
                std::cerr << "  drag " << rows.back().dump() << "\n";
            }
    return {
        {"pen_path_seed", 20070401},
        {"repeats", o.dragRepeats},
        {"without_method", "one single-frame drag per pen event (1 px segment: Eq. 1 gives N = 1)"},
        {"rows", rows}};
}

nlohmann::json runRenderExperiment(PaperHarness& h, const PaperOptions& o) {
    nlohmann::json rows = nlohmann::json::array();
    h.onSource([&](CachedFrameSource& cache) {
        auto* study = dynamic_cast<StudyFrameSource*>(&cache.inner());
        if (!study)
            return;
        const int count = study->cameraCount();
        for (int vi = 0; vi < kViewTypeCount; ++vi) {
            const ViewType v = static_cast<ViewType>(vi);
            // Only the endoscopic ray caster uses the distance field; the others (fast, and
            // the same either way) a few times, to average out single-frame noise.
            const int repeats =
                v == ViewType::Endoscopic ? o.renderRepeats : std::max(2, o.renderRepeats / 2);
            for (int side : {240, 480}) {
                nlohmann::json row{{"view", viewTypeName(v)}, {"side", side}};
                NavigationState s;
                for (bool skipping : {true, false}) { // warm up (textures, shaders)
                    study->setSkipping(skipping);
                    study->renderView(s, v, side, side);
                }
                // With and without in turn, first one then the other first, so that load slows
                // both alike; each at its own position (neighbours), as the slice views keep
                // the last image of a position.
                double seconds[2] = {0.0, 0.0};
                for (int i = 0; i < repeats; ++i) {
                    for (int turn = 0; turn < 2; ++turn) {
                        const int mode = (i + turn) % 2;
                        s.cameraIndex =
                            std::min(count - 1, (i + 1) * (count - 1) / (repeats + 1) + mode);
                        study->setSkipping(mode == 0);
                        const double t0 = paperNowS();
                        study->renderView(s, v, side, side);
                        seconds[mode] += paperNowS() - t0;
                    }
                }
                row["fps_with_df"] = seconds[0] > 0 ? repeats / seconds[0] : 0.0;
                row["fps_without_df"] = seconds[1] > 0 ? repeats / seconds[1] : 0.0;
                study->setSkipping(true);
                row["speedup"] =
                    row["fps_without_df"].get<double>() > 0
                        ? row["fps_with_df"].get<double>() / row["fps_without_df"].get<double>()
                        : 0.0;
                std::cerr << "  render " << row.dump() << "\n";
                rows.push_back(row);
            }
        }
    });
    return {{"repeats_endoscopic", o.renderRepeats},
            {"rows", rows},
            {"note", "one view rendered alone at side x side pixels (the main tile)"}};
}

} // namespace wvc::bench
