/// @file PaperBenchSeries.cxx
/// @brief Experiments 3 and 6 and the live run: fly-throughs through the real server, link
/// and client path with series of consecutive frames (paper section 4, Figs. 9-11, Table 2).

#include "PaperBenchExperiments.h"

#include <algorithm>
#include <iostream>

namespace wvc::bench {

namespace {

const char* sizeName(FrameSize s) {
    return s == FrameSize::Full ? "full" : "half";
}

nlohmann::json runJson(const ClientRun& r) {
    return {{"frames_shown", r.framesShown},
            {"elapsed_s", r.elapsedS},
            {"fps", r.fps()},
            {"bytes_per_s", r.bytesPerSecond()},
            {"bytes_per_frame", r.bytesPerFrame()},
            {"mean_wait_s", r.stats.meanWaitS()},
            {"series_count", r.stats.seriesWaitS.size()}};
}

ClientRun flyThrough(PaperHarness& h, FrameSize size, ViewType view, int series, int frames,
                     bool pipelined) {
    ViewerSettings s = h.clientSettings();
    s.sizeMode =
        size == FrameSize::Full ? protocol::FrameSizeMode::Full : protocol::FrameSizeMode::Half;
    s.mainView = view;
    s.seriesLength = series;
    s.codec = CodecId::Jpeg;
    s.pipelined = pipelined;
    return h.play(s, frames);
}

void prefillAll(PaperHarness& h, const std::vector<FrameSize>& sizes,
                const std::vector<ViewType>& views) {
    h.onSource([&](CachedFrameSource& src) {
        for (FrameSize size : sizes)
            for (ViewType v : views)
                src.prefill(size, v);
    });
}

std::vector<ViewType> allViews() {
    std::vector<ViewType> v;
    for (int i = 0; i < kViewTypeCount; ++i)
        v.push_back(static_cast<ViewType>(i));
    return v;
}

} // namespace

nlohmann::json runSeriesExperiment(PaperHarness& h, const PaperOptions& o) {
    const std::vector<FrameSize> sizes{FrameSize::Half, FrameSize::Full};
    prefillAll(h, sizes, allViews());
    h.onSource([](CachedFrameSource& s) {
        s.setLive(false);
        s.setModelRenderTime(true);
    });
    // Table 2: each main view, half size, series 1, 5, 10, 20.
    const std::vector<int> tableLengths{1, 5, 10, 20};
    nlohmann::json table = nlohmann::json::array();
    for (ViewType v : allViews())
        for (int n : tableLengths) {
            nlohmann::json row = runJson(flyThrough(h, FrameSize::Half, v, n, o.frames, false));
            row["main_view"] = viewTypeName(v);
            row["series"] = n;
            table.push_back(row);
            std::cerr << "  table2 " << viewTypeName(v) << " series " << n << ": "
                      << row["fps"].get<double>() << " fps\n";
        }
    // Figs. 9-11: the sweep to 30, both sizes, endoscopic main view.
    const std::vector<int> sweepLengths =
        o.quick ? std::vector<int>{1, 5, 10, 20, 30}
                : std::vector<int>{1, 2, 3, 4, 5, 6, 8, 10, 12, 14, 16, 20, 25, 30};
    nlohmann::json sweep = nlohmann::json::array();
    for (FrameSize size : sizes)
        for (int n : sweepLengths) {
            nlohmann::json row =
                runJson(flyThrough(h, size, ViewType::Endoscopic, n, o.frames, false));
            row["size"] = sizeName(size);
            row["series"] = n;
            sweep.push_back(row);
            std::cerr << "  sweep " << sizeName(size) << " series " << n << ": "
                      << row["fps"].get<double>() << " fps\n";
        }
    return {{"frames_per_run", o.frames},
            {"render_time", "modelled: the paper's Table 4 rate with the distance field"},
            {"table2", table},
            {"sweep", sweep}};
}

nlohmann::json runPipelineExperiment(PaperHarness& h, const PaperOptions& o) {
    h.onSource([](CachedFrameSource& s) {
        s.setLive(false);
        s.setModelRenderTime(true);
    });
    nlohmann::json rows = nlohmann::json::array();
    for (FrameSize size : {FrameSize::Half, FrameSize::Full}) {
        const ClientRun waiting = flyThrough(h, size, ViewType::Endoscopic, 5, o.frames, false);
        const ClientRun piped = flyThrough(h, size, ViewType::Endoscopic, 5, o.frames, true);
        const double modelFps = CachedFrameSource::paperRenderFps(ViewType::Endoscopic, size);
        // The server's frame rate: modelled render time plus the measured compose/encode.
        const SessionStats& st = piped.stats;
        const double serverMs =
            st.framesReceived
                ? (st.serverRenderMsTotal + st.serverComposeMsTotal + st.serverEncodeMsTotal) /
                      st.framesReceived
                : 1000.0 / modelFps;
        const double renderFps = 1000.0 / std::max(1e-3, serverMs);
        const double bytes = std::max(1.0, piped.bytesPerFrame());
        const double linkFps = h.profile().bytesPerSecond / bytes;
        const double bound = std::min(linkFps, renderFps);
        rows.push_back({{"size", sizeName(size)},
                        {"series", 5},
                        {"link_fps_bound", linkFps},
                        {"model_render_fps", modelFps},
                        {"render_fps_bound", renderFps},
                        {"bound_fps", bound},
                        {"waiting", runJson(waiting)},
                        {"pipelined", runJson(piped)},
                        {"waiting_fraction_of_bound", waiting.fps() / bound},
                        {"pipelined_fraction_of_bound", piped.fps() / bound}});
        std::cerr << "  pipeline " << sizeName(size) << ": waiting " << waiting.fps()
                  << " pipelined " << piped.fps() << " bound " << bound << " fps\n";
    }
    return {{"rows", rows}};
}

nlohmann::json runLiveSeriesExperiment(PaperHarness& h, const PaperOptions& o) {
    h.onSource([](CachedFrameSource& s) { s.setLive(true); });
    nlohmann::json rows = nlohmann::json::array();
    for (int n : {1, 5}) {
        nlohmann::json row =
            runJson(flyThrough(h, FrameSize::Half, ViewType::Endoscopic, n, o.liveFrames, false));
        row["series"] = n;
        row["size"] = "half";
        rows.push_back(row);
        std::cerr << "  live series " << n << ": " << row["fps"].get<double>() << " fps\n";
    }
    h.onSource([](CachedFrameSource& s) { s.setLive(false); });
    return {
        {"frames_per_run", o.liveFrames}, {"render_time", "live (this machine)"}, {"rows", rows}};
}

nlohmann::json runLatencySweep(PaperHarness& h, const PaperOptions& o) {
    h.onSource([](CachedFrameSource& s) {
        s.setLive(false);
        s.setModelRenderTime(true);
    });
    const std::vector<double> delaysMs =
        o.quick ? std::vector<double>{0.5, 50} : std::vector<double>{0.5, 2, 5, 10, 25, 50, 100};
    const int frames = std::min(o.frames, 40);
    nlohmann::json rows = nlohmann::json::array();
    for (double ms : delaysMs) {
        h.setLinkDelay(ms / 1000.0, 0.0);
        const ClientRun one =
            flyThrough(h, FrameSize::Half, ViewType::Endoscopic, 1, frames, false);
        const ClientRun five =
            flyThrough(h, FrameSize::Half, ViewType::Endoscopic, 5, frames, false);
        const ClientRun piped =
            flyThrough(h, FrameSize::Half, ViewType::Endoscopic, 5, frames, true);
        const double ratio = one.fps() > 0 ? five.fps() / one.fps() : 0.0;
        rows.push_back({{"one_way_delay_ms", ms},
                        {"round_trip_ms", 2 * ms},
                        {"series1", runJson(one)},
                        {"series5", runJson(five)},
                        {"series5_pipelined", runJson(piped)},
                        {"ratio", ratio},
                        {"ratio_pipelined", one.fps() > 0 ? piped.fps() / one.fps() : 0.0}});
        std::cerr << "  latency " << ms << " ms one way: series 1 " << one.fps() << ", 5 "
                  << five.fps() << " (" << ratio << "x), pipelined " << piped.fps() << " fps\n";
    }
    h.setLinkDelay(h.profile().oneWayDelayS, h.profile().jitterS);
    return {{"frames_per_run", frames},
            {"size", "half"},
            {"main_view", "endoscopic"},
            {"render_time", "modelled: the paper's Table 4 rate with the distance field"},
            {"rows", rows}};
}

} // namespace wvc::bench
