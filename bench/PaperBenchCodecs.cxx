/// @file PaperBenchCodecs.cxx
/// @brief Experiments 1 and 2: the codecs of Fig. 8 and the image/vector separation of
/// Table 1, on cached real frames; transfer time is the payload at the link's rate, as in
/// the paper (which computed it for a 1 MB/s channel).

#include "PaperBenchExperiments.h"

#include "wvc/codecs/ImageCodec.h"
#include "wvc/codecs/ImageQuality.h"
#include "wvc/codecs/OverlayCodec.h"
#include "wvc/rendering/OverlayPainter.h"

#include <chrono>

namespace wvc::bench {

double paperNowS() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

double paperMean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v)
        s += x;
    return v.empty() ? 0.0 : s / v.size();
}

namespace {

constexpr int kJpegQuality = 75; ///< the client's default quality, used for both sides

/// The cached full-size endoscopic-main frames of every sample.
std::vector<ComposedFrame> sampleFrames(PaperHarness& h, FrameSize size, double& liveMs) {
    std::vector<ComposedFrame> frames;
    h.onSource([&](CachedFrameSource& s) {
        s.prefill(size, ViewType::Endoscopic);
        const int count = s.cameraCount();
        for (int i = 0; i < s.samples(); ++i) {
            const int cam = s.samples() == 1 ? 0 : i * (count - 1) / (s.samples() - 1);
            frames.push_back(s.frameAt(cam, size, ViewType::Endoscopic));
        }
        liveMs = s.liveRenderMs(size, ViewType::Endoscopic);
    });
    return frames;
}

template <class Fn> double timedMs(Fn fn) {
    const double t0 = paperNowS();
    fn();
    return (paperNowS() - t0) * 1000.0;
}

nlohmann::json measureCodec(CodecId id, const std::vector<ComposedFrame>& frames, double rate) {
    CodecParams params;
    params.jpegQuality = kJpegQuality;
    auto codec = makeCodec(id, params);
    std::vector<double> enc, dec, disp, bytes, quality;
    for (const ComposedFrame& f : frames) {
        std::vector<std::uint8_t> payload;
        enc.push_back(timedMs([&] { payload = codec->encode(f.image); }));
        RgbImage decoded;
        dec.push_back(
            timedMs([&] { decoded = codec->decode(payload, f.image.width, f.image.height); }));
        RgbImage shown;
        disp.push_back(timedMs([&] { shown = quantizeRgb565(decoded); }));
        bytes.push_back(double(payload.size()));
        quality.push_back(psnr(f.image, shown));
    }
    const double b = paperMean(bytes);
    return {{"codec", codecName(id)},           {"encode_ms", paperMean(enc)},
            {"transfer_ms", b / rate * 1000.0}, {"decode_ms", paperMean(dec)},
            {"display_ms", paperMean(disp)},    {"bytes_per_frame", b},
            {"psnr_db", paperMean(quality)}};
}

} // namespace

nlohmann::json runCodecExperiment(PaperHarness& h, const PaperOptions&) {
    double liveMs = 0;
    const auto frames = sampleFrames(h, FrameSize::Full, liveMs);
    nlohmann::json rows = nlohmann::json::array();
    for (int c = 0; c < kCodecCount; ++c) {
        nlohmann::json row =
            measureCodec(*codecIdFromWire(std::uint8_t(c)), frames, h.profile().bytesPerSecond);
        row["render_ms_live"] = liveMs;
        row["render_ms_model"] =
            1000.0 / CachedFrameSource::paperRenderFps(ViewType::Endoscopic, FrameSize::Full);
        rows.push_back(row);
    }
    return {{"frames", frames.size()},
            {"frame_size", "480x576"},
            {"main_view", "endoscopic"},
            {"jpeg_quality", kJpegQuality},
            {"link_bytes_per_s", h.profile().bytesPerSecond},
            {"codecs", rows}};
}

namespace {

/// One point of Table 1: JPEG settings and which overlays, how wide.
struct SeparationPoint {
    int quality = kJpegQuality;
    JpegSubsampling chroma = JpegSubsampling::S420;
    float widthScale = 1.0f; ///< polyline widths times this; 0: 1 px
    bool lines = true, markers = true;
    const char* label = "as served";
};

/// The frame's overlays as `p` selects them.
OverlayList selectedOverlays(const OverlayList& overlays, const SeparationPoint& p) {
    OverlayList out = overlays;
    for (OverlayPolyline& line : out.polylines)
        line.width = p.widthScale > 0 ? line.width * p.widthScale : 1.0f;
    if (!p.lines)
        out.polylines.clear();
    if (!p.markers)
        out.markers.clear();
    return out;
}

/// Table 1 at one point: image+vector against image only.
nlohmann::json separationAt(const std::vector<ComposedFrame>& frames, const SeparationPoint& p) {
    CodecParams params;
    params.jpegQuality = p.quality;
    params.subsampling = p.chroma;
    auto jpeg = makeCodec(CodecId::Jpeg, params);
    std::vector<double> psnrSep, psnrBurnt, encSep, encBurnt, decSep, decBurnt, bSep, bBurnt;
    for (const ComposedFrame& f : frames) {
        const OverlayList overlays = selectedOverlays(f.overlays, p);
        RgbImage reference = f.image;
        OverlayPainter::paint(reference, overlays);
        // Image and vector: JPEG of the clean image, overlays as vectors.
        std::vector<std::uint8_t> img, vec;
        encSep.push_back(timedMs([&] {
            img = jpeg->encode(f.image);
            vec = encodeOverlays(overlays);
        }));
        RgbImage shown;
        decSep.push_back(timedMs([&] {
            shown = quantizeRgb565(jpeg->decode(img, f.image.width, f.image.height));
            OverlayPainter::paint(shown, decodeOverlays(vec));
        }));
        psnrSep.push_back(psnr(reference, shown));
        bSep.push_back(double(img.size() + vec.size()));
        // Image only: the overlay burnt in before JPEG.
        std::vector<std::uint8_t> burnt;
        encBurnt.push_back(timedMs([&] {
            RgbImage withOverlay = f.image;
            OverlayPainter::paint(withOverlay, overlays);
            burnt = jpeg->encode(withOverlay);
        }));
        RgbImage shownBurnt;
        decBurnt.push_back(timedMs([&] {
            shownBurnt = quantizeRgb565(jpeg->decode(burnt, f.image.width, f.image.height));
        }));
        psnrBurnt.push_back(psnr(reference, shownBurnt));
        bBurnt.push_back(double(burnt.size()));
    }
    const double sep = paperMean(psnrSep), burntQ = paperMean(psnrBurnt);
    return {{"frames", frames.size()},
            {"jpeg_quality", p.quality},
            {"image_and_vector",
             {{"psnr_db", sep},
              {"separate_encode_ms", paperMean(encSep)},
              {"decode_display_ms", paperMean(decSep)},
              {"bytes_per_frame", paperMean(bSep)}}},
            {"image_only",
             {{"psnr_db", burntQ},
              {"encode_ms", paperMean(encBurnt)},
              {"decode_display_ms", paperMean(decBurnt)},
              {"bytes_per_frame", paperMean(bBurnt)}}},
            {"psnr_gain_percent", burntQ > 0 ? (sep / burntQ - 1.0) * 100.0 : 0.0}};
}

} // namespace

nlohmann::json runSeparationExperiment(PaperHarness& h, const PaperOptions&) {
    double liveMs = 0;
    return separationAt(sampleFrames(h, FrameSize::Full, liveMs), SeparationPoint{});
}

nlohmann::json runSeparationSweep(PaperHarness& h, const PaperOptions&) {
    double liveMs = 0;
    const auto frames = sampleFrames(h, FrameSize::Full, liveMs);
    using S = JpegSubsampling;
    const SeparationPoint points[] = {{kJpegQuality, S::S420, 1.0f, true, true, "as served"},
                                      {50, S::S420, 1.0f, true, true, "as served"},
                                      {90, S::S420, 1.0f, true, true, "as served"},
                                      {kJpegQuality, S::S444, 1.0f, true, true, "as served"},
                                      {kJpegQuality, S::S420, 0.0f, true, true, "lines 1 px"},
                                      {kJpegQuality, S::S420, 2.0f, true, true, "lines 2x"},
                                      {kJpegQuality, S::S420, 1.0f, true, false, "lines only"},
                                      {kJpegQuality, S::S420, 1.0f, false, true, "markers only"}};
    nlohmann::json rows = nlohmann::json::array();
    for (const SeparationPoint& p : points) {
        const nlohmann::json t = separationAt(frames, p);
        rows.push_back({{"jpeg_quality", p.quality},
                        {"chroma", p.chroma == S::S444 ? "4:4:4" : "4:2:0"},
                        {"overlays", p.label},
                        {"psnr_image_and_vector_db", t["image_and_vector"]["psnr_db"]},
                        {"psnr_image_only_db", t["image_only"]["psnr_db"]},
                        {"psnr_gain_percent", t["psnr_gain_percent"]}});
    }
    return {{"frames", frames.size()}, {"rows", rows}};
}

} // namespace wvc::bench
