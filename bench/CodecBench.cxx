/// @file CodecBench.cxx
/// @brief `wvc-bench codecs`: the paper's Fig. 8 codec comparison on this machine. For each
/// codec and frame size: encode and decode time, bytes per frame, and PSNR (Eq. 4/5) of what
/// a 16-bit client shows (RGB565 of the decoded frame) against the server's image.

#include "BenchOptions.h"
#include "BenchRegistry.h"

#include "wvc/codecs/ImageCodec.h"
#include "wvc/codecs/ImageQuality.h"
#include "wvc/codecs/PngFile.h"
#include "wvc/codecs/SyntheticFrame.h"
#include "wvc/core/Error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
using wvc::bench::CodecBenchOptions;

/// @brief Mean figures of one codec at one frame size.
struct CodecFigures {
    std::string codec;
    int width = 0, height = 0, frames = 0;
    double encodeMs = 0, decodeMs = 0, bytes = 0, psnrShown = 0, psnrDecoded = 0;
    double psnrDecodedMin = 1e9; ///< worst frame
};

int usage() {
    std::cerr << wvc::bench::codecBenchUsage() << "\n";
    return 2;
}

/// 2x2 box average: a full 480x576 frame to the 240x288 one.
wvc::RgbImage halve(const wvc::RgbImage& full) {
    wvc::RgbImage half(full.width / 2, full.height / 2);
    for (int y = 0; y < half.height; ++y)
        for (int x = 0; x < half.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const int s = full.row(2 * y)[6 * x + c] + full.row(2 * y)[6 * x + 3 + c] +
                              full.row(2 * y + 1)[6 * x + c] + full.row(2 * y + 1)[6 * x + 3 + c];
                half.row(y)[3 * x + c] = static_cast<std::uint8_t>((s + 2) / 4);
            }
    return half;
}

/// Frames per size: PNGs of DIR (480x576 ones also halved to 240x288), or synthetic ones.
void loadFrames(const CodecBenchOptions& o, std::vector<wvc::RgbImage>& full,
                std::vector<wvc::RgbImage>& half) {
    if (o.framesDir.empty()) {
        for (int i = 0; i < o.syntheticCount; ++i) {
            full.push_back(wvc::makeSyntheticFrame(480, 576, 100 + i));
            half.push_back(wvc::makeSyntheticFrame(240, 288, 100 + i));
        }
        return;
    }
    std::vector<std::filesystem::path> paths;
    for (const auto& e : std::filesystem::directory_iterator(o.framesDir))
        if (e.path().extension() == ".png")
            paths.push_back(e.path());
    std::sort(paths.begin(), paths.end());
    for (const auto& p : paths) {
        wvc::RgbImage img = wvc::readPngFile(p.string());
        if (img.width == 480 && img.height == 576) {
            half.push_back(halve(img));
            full.push_back(std::move(img));
        } else if (img.width == 240 && img.height == 288) {
            half.push_back(std::move(img));
        } else {
            std::cerr << "codecs: skipping " << p << " (" << img.width << "x" << img.height
                      << ", not 480x576 or 240x288)\n";
        }
    }
    if (full.empty() && half.empty())
        throw wvc::InputError("no 480x576 or 240x288 PNG frames in " + o.framesDir);
}

double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

CodecFigures measure(wvc::CodecId id, const CodecBenchOptions& o,
                     const std::vector<wvc::RgbImage>& frames) {
    CodecFigures f;
    f.codec = wvc::codecName(id);
    f.width = frames.front().width;
    f.height = frames.front().height;
    f.frames = static_cast<int>(frames.size());
    auto codec = wvc::makeCodec(id, o.params);
    codec->decode(codec->encode(frames.front()), f.width, f.height); // warm up
    for (const auto& frame : frames) {
        std::vector<std::uint8_t> payload;
        wvc::RgbImage decoded;
        auto t0 = Clock::now();
        for (int r = 0; r < o.repeat; ++r)
            payload = codec->encode(frame);
        f.encodeMs += msSince(t0) / o.repeat;
        t0 = Clock::now();
        for (int r = 0; r < o.repeat; ++r)
            decoded = codec->decode(payload, frame.width, frame.height);
        f.decodeMs += msSince(t0) / o.repeat;
        f.bytes += static_cast<double>(payload.size());
        f.psnrShown += wvc::psnr(frame, wvc::quantizeRgb565(decoded));
        const double decodedPsnr = wvc::psnr(frame, decoded);
        f.psnrDecoded += decodedPsnr;
        f.psnrDecodedMin = std::min(f.psnrDecodedMin, decodedPsnr);
    }
    const double n = static_cast<double>(frames.size());
    f.encodeMs /= n;
    f.decodeMs /= n;
    f.bytes /= n;
    f.psnrShown /= n;
    f.psnrDecoded /= n;
    return f;
}

void printTable(const std::vector<CodecFigures>& all, const CodecBenchOptions& o) {
    std::printf("codecs: jpeg quality %d, subsampling %s, zlib level %d, %d repeats, frames: %s\n",
                o.params.jpegQuality, wvc::subsamplingName(o.params.subsampling),
                o.params.zlibLevel, o.repeat,
                o.framesDir.empty() ? "synthetic" : o.framesDir.c_str());
    std::printf("%-9s %-8s %6s %10s %10s %10s %8s %11s %9s %9s\n", "codec", "size", "frames",
                "encode ms", "decode ms", "bytes", "bits/px", "PSNR565 dB", "PSNR dB", "min dB");
    for (const auto& f : all)
        std::printf("%-9s %3dx%-4d %6d %10.2f %10.2f %10.0f %8.3f %11.2f %9.2f %9.2f\n",
                    f.codec.c_str(), f.width, f.height, f.frames, f.encodeMs, f.decodeMs, f.bytes,
                    f.bytes * 8.0 / (double(f.width) * f.height), f.psnrShown, f.psnrDecoded,
                    f.psnrDecodedMin);
    std::printf("PSNR565: the decoded frame as a 16-bit client shows it (RGB565) against the "
                "server's image;\nPSNR, min dB: the decoded frame itself (mean, worst frame); "
                "identical channels count %.0f dB.\n",
                wvc::kPsnrIdenticalDb);
}

void printJson(const std::vector<CodecFigures>& all, const CodecBenchOptions& o) {
    nlohmann::json j;
    j["jpeg_quality"] = o.params.jpegQuality;
    j["subsampling"] = wvc::subsamplingName(o.params.subsampling);
    j["zlib_level"] = o.params.zlibLevel;
    j["repeat"] = o.repeat;
    j["frames_source"] = o.framesDir.empty() ? "synthetic" : o.framesDir;
    j["psnr_identical_db"] = wvc::kPsnrIdenticalDb;
    for (const auto& f : all)
        j["results"].push_back({{"codec", f.codec},
                                {"width", f.width},
                                {"height", f.height},
                                {"frames", f.frames},
                                {"encode_ms", f.encodeMs},
                                {"decode_ms", f.decodeMs},
                                {"bytes", f.bytes},
                                {"psnr_rgb565_db", f.psnrShown},
                                {"psnr_decoded_db", f.psnrDecoded},
                                {"psnr_decoded_min_db", f.psnrDecodedMin}});
    std::cout << j.dump(2) << "\n";
}

int runCodecBench(int argc, char** argv) {
    CodecBenchOptions o;
    try {
        o = wvc::bench::parseCodecBenchOptions(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const std::exception& e) {
        std::cerr << "codecs: " << e.what() << "\n";
        return usage();
    }
    if (o.help) // the usage was printed
        return 0;
    std::vector<wvc::RgbImage> full, half;
    loadFrames(o, full, half);
    std::vector<CodecFigures> all;
    for (const auto* frames : {&full, &half}) {
        if (frames->empty())
            continue;
        for (int i = 0; i < wvc::kCodecCount; ++i)
            all.push_back(measure(static_cast<wvc::CodecId>(i), o, *frames));
    }
    if (o.json)
        printJson(all, o);
    else
        printTable(all, o);
    return 0;
}

} // namespace

WVC_BENCH("codecs", "the eight codecs: encode/decode ms, bytes, PSNR of the RGB565 display",
          runCodecBench);
