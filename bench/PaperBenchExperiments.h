#pragma once
/// @file PaperBenchExperiments.h
/// @brief The experiments of `wvc-bench paper` (paper section 7 and issue 7), each filling
/// one part of results.json, and the report writer.

#include "PaperBenchHarness.h"
#include "PaperOptions.h"

#include <nlohmann/json.hpp>

#include <string>

namespace wvc::bench {

/// Fig. 8: per codec render/encode/transfer/decode/display ms, bytes and PSNR (RGB565).
nlohmann::json runCodecExperiment(PaperHarness& h, const PaperOptions& o);
/// Table 1: image+vector against image-only (overlay burnt in), same JPEG quality.
nlohmann::json runSeparationExperiment(PaperHarness& h, const PaperOptions& o);
/// Figs. 9-11, Table 2: series lengths, sizes and main views through the real path.
nlohmann::json runSeriesExperiment(PaperHarness& h, const PaperOptions& o);
/// Why the series figure depends on the link: series 1 and 5 (waiting and pipelined) at
/// one-way delays from 0.5 to 100 ms, endoscopic half frames, modelled render time.
nlohmann::json runLatencySweep(PaperHarness& h, const PaperOptions& o);
/// Why the Table 1 gain depends on the frames: the gain at JPEG qualities and line widths.
nlohmann::json runSeparationSweep(PaperHarness& h, const PaperOptions& o);
/// Beyond the paper: pipelined against waiting client, with the link/renderer bound.
nlohmann::json runPipelineExperiment(PaperHarness& h, const PaperOptions& o);
/// The live-rendering run of the series sweep (no cache), fewer frames.
nlohmann::json runLiveSeriesExperiment(PaperHarness& h, const PaperOptions& o);
/// Table 3: rotation drags with and without intermediate frames.
nlohmann::json runDragExperiment(PaperHarness& h, const PaperOptions& o);
/// Table 4: live rendering fps with and without the distance field, per view and size.
nlohmann::json runRenderExperiment(PaperHarness& h, const PaperOptions& o);

/// The acceptance figures of issue 7 from one run's results, as report lines: a table of
/// measured against target, and for each figure that falls short why, from the run's own
/// sweeps (PaperBenchAcceptance.cxx).
std::string paperAcceptance(const nlohmann::json& results);
/// Writes report.md and the PNG plots into o.outDir from the results.
void writePaperReport(const nlohmann::json& results, const PaperOptions& o);
/// Draws the plots (PaperBenchPlots.cxx); returns the file names written.
std::vector<std::string> writePaperPlots(const nlohmann::json& results, const std::string& dir);

/// Seconds of a monotonic clock.
double paperNowS();
/// Mean of a vector (0 when empty).
double paperMean(const std::vector<double>& v);

} // namespace wvc::bench
