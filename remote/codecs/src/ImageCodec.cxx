/// @file ImageCodec.cxx
/// @brief makeCodec: the one place that maps a CodecId to its implementation.

#include "wvc/codecs/ImageCodec.h"

#include "CccCodec.h"
#include "FsCodec.h"
#include "JpegCodec.h"
#include "PngCodec.h"
#include "RawCodec.h"
#include "ZlibCodec.h"
#include "wvc/core/Error.h"

#include <algorithm>

namespace wvc {

std::unique_ptr<ImageCodec> makeCodec(CodecId id, const CodecParams& params) {
    const int level = std::clamp(params.zlibLevel, 0, 9);
    switch (id) {
    case CodecId::Raw:
        return std::make_unique<codecs::RawCodec>();
    case CodecId::Zlib:
        return std::make_unique<codecs::ZlibCodec>(level);
    case CodecId::Png:
        return std::make_unique<codecs::PngCodec>(level);
    case CodecId::Jpeg:
        return std::make_unique<codecs::JpegCodec>(params.jpegQuality, params.subsampling);
    case CodecId::Fs:
        return std::make_unique<codecs::FsCodec>(false, level);
    case CodecId::FsPng:
        return std::make_unique<codecs::FsCodec>(true, level);
    case CodecId::Ccc:
        return std::make_unique<codecs::CccCodec>(false, params.cccColors, level);
    case CodecId::CccZlib:
        return std::make_unique<codecs::CccCodec>(true, params.cccColors, level);
    }
    throw InputError("unknown codec id " + std::to_string(static_cast<int>(id)));
}

} // namespace wvc
