/// @file PaperBenchReport.cxx
/// @brief report.md of `wvc-bench paper`: each table beside the paper's numbers (from its
/// text, section 7), and the acceptance checks of issue 7.

#include "PaperBenchExperiments.h"

#include "wvc/core/AtomicFile.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

namespace wvc::bench {
namespace {

using nlohmann::json;

std::string num(double v, int digits = 1) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

double d(const json& j, const char* key) {
    return j.contains(key) ? j[key].get<double>() : 0.0;
}

/// Table 2 of the paper (half frames): fps per main view for series 1, 5, 10, 20.
const std::map<std::string, std::vector<double>> kPaperTable2 = {
    {"endoscopic", {3.5, 8.2, 8.2, 9.3}}, {"cross", {3.6, 8.6, 10.8, 11.5}},
    {"axial", {3.6, 8.0, 9.6, 10.5}},     {"coronal", {3.5, 8.3, 9.6, 10.4}},
    {"sagittal", {3.4, 8.3, 10.0, 10.6}}, {"overview", {3.5, 7.7, 9.1, 10.4}}};

void codecSection(std::ostringstream& r, const json& fig8) {
    r << "## Fig. 8: time per frame and quality per codec\n\n"
      << "Full frames (480x576), endoscopic main view, " << fig8["frames"].get<int>()
      << " real rendered frames; transfer = bytes at the link rate (as the paper, which\n"
      << "computed it for 1 MB/s). PSNR of the RGB565 frame the client shows against the\n"
      << "server's image (Eq. 4/5, per channel, averaged). Paper: only a bar chart; its text\n"
      << "gives 39.1 dB for the lossless codecs (the RGB565 ceiling) and picks JPEG.\n\n"
      << "| codec | render live ms | render model ms | encode ms | transfer ms | decode ms "
         "| display ms | bytes/frame | PSNR dB |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const json& c : fig8["codecs"])
        r << "| " << c["codec"].get<std::string>() << " | " << num(d(c, "render_ms_live")) << " | "
          << num(d(c, "render_ms_model")) << " | " << num(d(c, "encode_ms"), 2) << " | "
          << num(d(c, "transfer_ms"), 2) << " | " << num(d(c, "decode_ms"), 2) << " | "
          << num(d(c, "display_ms"), 2) << " | " << num(d(c, "bytes_per_frame"), 0) << " | "
          << num(d(c, "psnr_db"), 2) << " |\n";
    r << "\n![per codec](fig8_codecs.png)\n\n";
}

void separationSection(std::ostringstream& r, const json& t1) {
    const json& a = t1["image_and_vector"];
    const json& b = t1["image_only"];
    r << "## Table 1: image and vector against image only (JPEG quality "
      << t1["jpeg_quality"].get<int>() << ")\n\n"
      << "| | ours image+vector | ours image only | paper image+vector | paper image only |\n"
      << "|---|---|---|---|---|\n"
      << "| PSNR dB | " << num(d(a, "psnr_db"), 2) << " | " << num(d(b, "psnr_db"), 2)
      << " | 35.7 | 30.5 |\n"
      << "| separating & encoding ms | " << num(d(a, "separate_encode_ms"), 2) << " | "
      << num(d(b, "encode_ms"), 2) << " | 19.6 | 15.9 |\n"
      << "| decoding & display ms | " << num(d(a, "decode_display_ms"), 2) << " | "
      << num(d(b, "decode_display_ms"), 2) << " | 100.5 | 96.0 |\n"
      << "| bytes per frame | " << num(d(a, "bytes_per_frame"), 0) << " | "
      << num(d(b, "bytes_per_frame"), 0) << " | 24719 | 21899 |\n\n"
      << "PSNR gain: " << num(d(t1, "psnr_gain_percent"), 1) << "% (paper about 17%).\n\n";
}

double table2Fps(const json& table, const std::string& view, int series) {
    for (const json& row : table)
        if (row["main_view"] == view && row["series"] == series)
            return d(row, "fps");
    return 0.0;
}

void seriesSection(std::ostringstream& r, const json& s) {
    r << "## Table 2: client fps by main view and series length (half frames)\n\n"
      << s["frames_per_run"].get<int>() << " frames per fly-through (the paper: 1000), render "
      << "time " << s["render_time"].get<std::string>() << ". Ours / paper.\n\n"
      << "| main view | 1 | 5 | 10 | 20 |\n|---|---|---|---|---|\n";
    for (const auto& [view, paper] : kPaperTable2) {
        r << "| " << view;
        const int lengths[] = {1, 5, 10, 20};
        for (int i = 0; i < 4; ++i)
            r << " | " << num(table2Fps(s["table2"], view, lengths[i])) << " / " << num(paper[i]);
        r << " |\n";
    }
    r << "\n## Figs. 9-11: speed, fps and wait against series length (endoscopic)\n\n"
      << "| size | series | KB/s | fps | wait before a series s |\n|---|---|---|---|---|\n";
    for (const json& row : s["sweep"])
        r << "| " << row["size"].get<std::string>() << " | " << row["series"].get<int>() << " | "
          << num(d(row, "bytes_per_s") / 1000.0) << " | " << num(d(row, "fps")) << " | "
          << num(d(row, "mean_wait_s"), 3) << " |\n";
    r << "\n![fps](fig10_fps.png) ![speed](fig9_speed.png) ![wait](fig11_wait.png)\n\n";
}

void pipelineAndLive(std::ostringstream& r, const json& p, const json& live) {
    r << "## Beyond the paper: pipelined client (series of 5, endoscopic)\n\n"
      << "Bound = min(link rate / bytes per frame, server frame rate), the server frame rate "
         "being 1000 / (modelled render + measured compose and encode ms per frame).\n\n"
      << "| size | link fps | server fps | bound fps | waiting fps | pipelined fps | waiting / "
         "bound | pipelined / "
         "bound |\n|---|---|---|---|---|---|---|---|\n";
    for (const json& row : p["rows"])
        r << "| " << row["size"].get<std::string>() << " | " << num(d(row, "link_fps_bound"))
          << " | " << num(d(row, "render_fps_bound")) << " | " << num(d(row, "bound_fps")) << " | "
          << num(d(row["waiting"], "fps")) << " | " << num(d(row["pipelined"], "fps")) << " | "
          << num(d(row, "waiting_fraction_of_bound") * 100, 0) << "% | "
          << num(d(row, "pipelined_fraction_of_bound") * 100, 0) << "% |\n";
    r << "\n## Live rendering (no cache, this machine's renderer)\n\n"
      << "| series | frames | fps | wait s |\n|---|---|---|---|\n";
    for (const json& row : live["rows"])
        r << "| " << row["series"].get<int>() << " | " << row["frames_shown"].get<int>() << " | "
          << num(d(row, "fps"), 2) << " | " << num(d(row, "mean_wait_s"), 2) << " |\n";
    r << "\n";
}

void dragSection(std::ostringstream& r, const json& t3) {
    static const std::map<std::string, std::pair<int, double>> paper = {
        {"half endoscopic 0", {500, 3.7}}, {"half endoscopic 1", {3250, 8.5}},
        {"half overview 0", {500, 3.7}},   {"half overview 1", {3050, 8.4}},
        {"full endoscopic 0", {500, 2.9}}, {"full endoscopic 1", {3700, 4.0}},
        {"full overview 0", {500, 3.2}},   {"full overview 1", {3550, 4.2}}};
    r << "## Table 3: rotation drags with and without intermediate frames\n\n"
      << "Ten random pen events (seed " << t3["pen_path_seed"].get<int>() << ") repeated "
      << t3["repeats"].get<int>() << " times (the paper: 100 repetitions of its events, 500 "
      << "events). Without: " << t3["without_method"].get<std::string>() << ".\n\n"
      << "| size | main view | inter. | pen events | frames | fps | paper frames | paper fps "
         "|\n|---|---|---|---|---|---|---|---|\n";
    for (const json& row : t3["rows"]) {
        const std::string key = row["size"].get<std::string>() + " " +
                                row["main_view"].get<std::string>() + " " +
                                (row["intermediate"].get<bool>() ? "1" : "0");
        const auto& pp = paper.at(key);
        r << "| " << row["size"].get<std::string>() << " | " << row["main_view"].get<std::string>()
          << " | " << (row["intermediate"].get<bool>() ? "with" : "without") << " | "
          << row["pen_events"].get<int>() << " | " << row["frames_shown"].get<int>() << " | "
          << num(d(row, "fps")) << " | " << pp.first << " | " << num(pp.second) << " |\n";
    }
    r << "\n";
}

void renderSection(std::ostringstream& r, const json& t4) {
    static const std::map<std::string, std::vector<double>> paper = {
        {"endoscopic", {42.8, 21.1, 23.2, 8.1}}, {"cross", {64, 64, 60.6, 56.2}},
        {"axial", {64, 64, 60.5, 56.2}},         {"coronal", {64, 64, 60.4, 56.0}},
        {"sagittal", {64, 64, 59.2, 53.8}},      {"overview", {64, 64, 60.5, 53.1}}};
    r << "## Table 4: rendering fps with and without the distance field (live)\n\n"
      << "One view alone at side x side (the paper's 240x288 / 480x576 frame sizes; its main "
         "tile is 240 / 480 square).\n\n"
      << "| view | side | with DF | without DF | speedup | paper with | paper without | "
         "paper speedup |\n|---|---|---|---|---|---|---|---|\n";
    for (const json& row : t4["rows"]) {
        const auto& pv = paper.at(row["view"].get<std::string>());
        const bool half = row["side"].get<int>() == 240;
        const double pw = pv[half ? 0 : 1], po = pv[half ? 2 : 3];
        r << "| " << row["view"].get<std::string>() << " | " << row["side"].get<int>() << " | "
          << num(d(row, "fps_with_df"), 2) << " | " << num(d(row, "fps_without_df"), 2) << " | "
          << num(d(row, "speedup"), 2) << "x | " << num(pw) << " | " << num(po) << " | "
          << num(pw / po, 2) << "x |\n";
    }
    r << "\n";
}

void sensitivitySection(std::ostringstream& r, const json& latency, const json& separation) {
    r << "## What the two short figures depend on\n\n"
      << "Series of 1 against 5 (the paper's waiting client, and ours pipelined), "
      << latency["size"].get<std::string>() << " frames, "
      << latency["main_view"].get<std::string>() << " main view, "
      << latency["frames_per_run"].get<int>()
      << " frames a run, render time modelled, the link's one-way delay set per row (same "
         "rate, no jitter). The paper's own Table 2 implies about 285 ms a frame at series 1 "
         "against about 120 ms at series 5.\n\n"
      << "| round trip ms | series 1 fps | series 5 fps | 5 / 1 | series 5 pipelined fps | "
         "pipelined / 1 |\n|---|---|---|---|---|---|\n";
    for (const json& row : latency["rows"])
        r << "| " << num(d(row, "round_trip_ms")) << " | " << num(d(row["series1"], "fps")) << " | "
          << num(d(row["series5"], "fps")) << " | " << num(d(row, "ratio"), 2) << "x | "
          << num(d(row["series5_pipelined"], "fps")) << " | " << num(d(row, "ratio_pipelined"), 2)
          << "x |\n";
    r << "\nTable 1 at other JPEG settings and overlays (the same "
      << separation["frames"].get<int>() << " full frames; \"as served\" is what the product "
      << "sends: centerline polylines and camera markers at their widths):\n\n"
      << "| JPEG quality | chroma | overlays | image+vector dB | image only dB | gain |\n"
      << "|---|---|---|---|---|---|\n";
    for (const json& row : separation["rows"])
        r << "| " << row["jpeg_quality"].get<int>() << " | " << row["chroma"].get<std::string>()
          << " | " << row["overlays"].get<std::string>() << " | "
          << num(d(row, "psnr_image_and_vector_db"), 2) << " | "
          << num(d(row, "psnr_image_only_db"), 2) << " | " << num(d(row, "psnr_gain_percent"), 1)
          << "% |\n";
    r << "\n";
}

} // namespace

void writePaperReport(const json& results, const PaperOptions& o) {
    std::ostringstream r;
    const json& m = results["machine"];
    r << "# wvc-bench paper: the paper's experiments, side by side\n\n"
      << "Machine: " << m["cpu"].get<std::string>() << ", " << m["cores"].get<int>()
      << " cores, OpenGL: " << m["gl_renderer"].get<std::string>()
      << ", load average at start: " << m["load_average"].get<std::string>()
      << ". Git revision: " << m["git_revision"].get<std::string>() << ".\n\n"
      << "Link profile `" << results["profile"]["name"].get<std::string>() << "` ("
      << num(d(results["profile"], "bytes_per_s") / 1e6, 3) << " MB/s, one-way delay "
      << num(d(results["profile"], "one_way_delay_s") * 1000, 1) << " ms + jitter up to "
      << num(d(results["profile"], "jitter_s") * 1000, 1) << " ms"
      << (d(results["profile"], "device_frame_s") > 0
              ? ", the viewer device " + num(d(results["profile"], "device_frame_s") * 1000, 0) +
                    " ms per frame to decode and show"
              : std::string())
      << ")" << (o.quick ? ", --quick" : "") << ".\n\nExperiments 1-4 replay frames rendered once ("
      << results["cached_samples"].get<int>()
      << " positions along the centerline per size and main view; each state is served the "
         "frame of its nearest position) through the real server, link and client; the server "
         "sleeps the paper's render time (Table 4, with the distance field: 1/42.8 s "
         "endoscopic half, 1/21.1 s full, 1/64 s other main views). The live run below renders "
         "every frame.\n\n";
    r << paperAcceptance(results);
    sensitivitySection(r, results["latency_sweep"], results["separation_sweep"]);
    codecSection(r, results["fig8_codecs"]);
    separationSection(r, results["table1_separation"]);
    seriesSection(r, results["series"]);
    pipelineAndLive(r, results["pipeline"], results["live_series"]);
    dragSection(r, results["table3_drags"]);
    renderSection(r, results["table4_render"]);
    writeFileAtomically((std::filesystem::path(o.outDir) / "report.md").string(), r.str());
}

} // namespace wvc::bench
