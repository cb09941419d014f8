/// @file CodecId.cxx
#include "wvc/codecs/CodecId.h"

namespace wvc {
namespace {
constexpr const char* kNames[kCodecCount] = {"raw", "zlib",   "png", "jpeg",
                                             "fs",  "fs-png", "ccc", "ccc-zlib"};
}

const char* codecName(CodecId id) {
    const auto i = static_cast<unsigned>(id);
    return i < static_cast<unsigned>(kCodecCount) ? kNames[i] : "unknown";
}

std::optional<CodecId> parseCodecId(const std::string& name) {
    for (int i = 0; i < kCodecCount; ++i)
        if (name == kNames[i])
            return static_cast<CodecId>(i);
    return std::nullopt;
}

std::optional<CodecId> codecIdFromWire(std::uint8_t value) {
    if (value < kCodecCount)
        return static_cast<CodecId>(value);
    return std::nullopt;
}

bool isLossless(CodecId id) {
    return id == CodecId::Raw || id == CodecId::Zlib || id == CodecId::Png;
}

const char* subsamplingName(JpegSubsampling s) {
    switch (s) {
    case JpegSubsampling::S444:
        return "444";
    case JpegSubsampling::S422:
        return "422";
    case JpegSubsampling::S420:
        return "420";
    }
    return "unknown";
}

std::optional<JpegSubsampling> parseSubsampling(const std::string& name) {
    if (name == "444" || name == "4:4:4")
        return JpegSubsampling::S444;
    if (name == "422" || name == "4:2:2")
        return JpegSubsampling::S422;
    if (name == "420" || name == "4:2:0")
        return JpegSubsampling::S420;
    return std::nullopt;
}

} // namespace wvc
