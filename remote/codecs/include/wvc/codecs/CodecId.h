#pragma once
/// @file CodecId.h
/// @brief The eight image codecs of paper section 7, their command-line names and parameters.

#include <cstdint>
#include <optional>
#include <string>

namespace wvc {

/// @brief Which image codec a frame payload uses. The values travel on the wire: never
/// renumber them.
enum class CodecId : std::uint8_t {
    Raw = 0,     ///< packed RGB8, no compression
    Zlib = 1,    ///< deflate (zlib format) of packed RGB8
    Png = 2,     ///< 24-bit RGB PNG
    Jpeg = 3,    ///< baseline JFIF from TurboJPEG
    Fs = 4,      ///< Floyd-Steinberg dithering to an adaptive 256-colour palette
    FsPng = 5,   ///< the same dithered image stored as an 8-bit palette PNG
    Ccc = 6,     ///< Color Cell Compression, 4x4 cells, about 2 bits per pixel
    CccZlib = 7, ///< CCC payload compressed again with zlib
};
constexpr int kCodecCount = 8;

/// @brief JPEG chroma subsampling. Values travel on the wire.
enum class JpegSubsampling : std::uint8_t { S444 = 0, S422 = 1, S420 = 2 };

/// @brief How Color Cell Compression stores the two colours of a cell. Values travel on the
/// wire (first byte of a CCC payload).
enum class CccColors : std::uint8_t {
    Palette = 0, ///< two 8-bit indices into a 256-colour table sent with the frame: 32 bits
                 ///< per cell = 2 bits per pixel (+768 bytes of table), as in the paper
    Rgb565 = 1,  ///< two RGB565 colours: 48 bits per cell = 3 bits per pixel, no table
};

/// @brief Encoder settings; decoders need none of them (payloads are self-describing).
struct CodecParams {
    int jpegQuality = 85; ///< 1..100
    JpegSubsampling subsampling = JpegSubsampling::S420;
    int zlibLevel = 1; ///< 0..9, for zlib, PNG and CCC+ZLIB
    CccColors cccColors = CccColors::Palette;
};

/// Command-line name: raw zlib png jpeg fs fs-png ccc ccc-zlib.
const char* codecName(CodecId id);
/// Parses a name written by codecName (exact, lower case); empty when unknown.
std::optional<CodecId> parseCodecId(const std::string& name);
/// The codec whose wire value is `value`; empty when it is not one.
std::optional<CodecId> codecIdFromWire(std::uint8_t value);
/// True for raw, zlib and png, which reproduce the image exactly.
bool isLossless(CodecId id);

/// "444", "422" or "420".
const char* subsamplingName(JpegSubsampling s);
/// Parses "444", "422", "420" (also "4:4:4" etc.); empty when unknown.
std::optional<JpegSubsampling> parseSubsampling(const std::string& name);

} // namespace wvc
