/// @file make_codec_seeds.cxx
/// @brief Writes the seed corpus of fuzz_codec_decoders: one valid payload per codec and
/// frame size (prefixed with the two selector bytes), and one overlay payload.

#include "wvc/codecs/ImageCodec.h"
#include "wvc/codecs/OverlayCodec.h"
#include "wvc/codecs/SyntheticFrame.h"
#include "wvc/core/AtomicFile.h"

#include <filesystem>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: make_codec_seeds DIR\n";
        return 2;
    }
    const std::string dir = argv[1];
    std::filesystem::create_directories(dir);
    const int sizes[][2] = {{1, 1}, {8, 8}, {13, 7}, {64, 48}};
    for (int c = 0; c < wvc::kCodecCount; ++c)
        for (int s = 0; s < 4; ++s) {
            auto codec = wvc::makeCodec(static_cast<wvc::CodecId>(c));
            auto payload = codec->encode(wvc::makeSyntheticFrame(sizes[s][0], sizes[s][1], 5));
            payload.insert(payload.begin(),
                           {static_cast<std::uint8_t>(c), static_cast<std::uint8_t>(s)});
            wvc::writeFileAtomically(dir + "/seed-" + wvc::codecName(static_cast<wvc::CodecId>(c)) +
                                         "-" + std::to_string(s),
                                     payload);
        }
    wvc::OverlayList overlays;
    wvc::OverlayPolyline line;
    line.points = {{1, 2}, {30.5f, 40.25f}, {60, 10}};
    overlays.polylines.push_back(line);
    overlays.markers.push_back(wvc::OverlayMarker{});
    auto payload = wvc::encodeOverlays(overlays);
    payload.insert(payload.begin(), {static_cast<std::uint8_t>(wvc::kCodecCount), 0});
    wvc::writeFileAtomically(dir + "/seed-overlays", payload);
    return 0;
}
