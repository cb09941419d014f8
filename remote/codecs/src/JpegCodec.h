#pragma once
/// @file JpegCodec.h
/// @brief JPEG through TurboJPEG, with quality and chroma subsampling.

#include "wvc/codecs/ImageCodec.h"

namespace wvc::codecs {

/// @brief Baseline JPEG. Keeps one TurboJPEG compressor and one decompressor handle (and the
/// output buffer) for the life of the object. Decoding treats libjpeg warnings (e.g. a
/// truncated stream) as errors and limits progressive scans, so corrupt payloads are refused.
class JpegCodec : public ImageCodec {
public:
    JpegCodec(int quality, JpegSubsampling subsampling);
    ~JpegCodec() override;
    JpegCodec(const JpegCodec&) = delete;
    JpegCodec& operator=(const JpegCodec&) = delete;

    CodecId id() const override { return CodecId::Jpeg; }
    std::vector<std::uint8_t> encode(const RgbImage& image) override;
    RgbImage decode(const std::uint8_t* data, std::size_t size, int expectedWidth,
                    int expectedHeight) override;

private:
    int quality_;
    int tjSubsampling_;
    void* compressor_ = nullptr;   ///< tjhandle, created on first encode
    void* decompressor_ = nullptr; ///< tjhandle, created on first decode
    std::vector<unsigned char> buffer_;
};

} // namespace wvc::codecs
