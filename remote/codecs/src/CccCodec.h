#pragma once
/// @file CccCodec.h
/// @brief CCC and CCC+ZLIB: Color Cell Compression (Campbell et al. 1986).
///
/// The image is cut into 4x4 cells (the last column and row of cells are partial when a side
/// is not a multiple of 4). In each cell the pixels at or above the cell's mean luminance
/// (Y = (77 R + 150 G + 29 B) / 256) form one group, the others the second group; each group
/// gets its mean colour. After the colours are quantized for storage, every pixel is put in
/// the group whose stored colour is nearer, which is what the decoder shows.
///
/// Payload (little endian), cells in row-major order:
/// - u8 mode 0 (CccColors::Palette): u16 table size n (1..256), n*3 bytes RGB, then per cell
///   u16 mask, u8 index of colour 0, u8 index of colour 1: 32 bits per 16 pixels = 2 bits per
///   pixel (+ 3 + 3n bytes), the paper's "approximately two bits per pixel". The table is a
///   median cut over the cells' colours.
/// - u8 mode 1 (CccColors::Rgb565): per cell u16 colour 0, u16 colour 1 (RGB565), u16 mask:
///   3 bits per pixel.
/// Mask bit i (LSB first) is the pixel at (i % 4, i / 4) of the cell: 1 = colour 1. Bits of
/// pixels outside a partial cell are written 0 and ignored on decode.
/// CCC+ZLIB is a zlib stream whose content is exactly such a payload.

#include "MedianCutPalette.h"
#include "wvc/codecs/ImageCodec.h"

namespace wvc::codecs {

/// @brief Color Cell Compression with palette or RGB565 cell colours, optionally deflated.
class CccCodec : public ImageCodec {
public:
    CccCodec(bool deflated, CccColors colors, int zlibLevel)
        : deflated_(deflated), colors_(colors), level_(zlibLevel) {}
    CodecId id() const override { return deflated_ ? CodecId::CccZlib : CodecId::Ccc; }
    std::vector<std::uint8_t> encode(const RgbImage& image) override;
    RgbImage decode(const std::uint8_t* data, std::size_t size, int expectedWidth,
                    int expectedHeight) override;

    /// Largest plain CCC payload of either mode for an image of this size.
    static size_t maxPayloadSize(int width, int height);

private:
    /// One cell after the split: the two mean colours and their pixel counts.
    struct Cell {
        int color[2][3];
        std::uint32_t count[2];
    };
    void splitCells(const RgbImage& image);
    std::vector<std::uint8_t> encodePalette(const RgbImage& image);
    std::vector<std::uint8_t> encodeRgb565(const RgbImage& image);
    RgbImage decodePlain(const std::uint8_t* data, std::size_t size, int width, int height) const;

    bool deflated_;
    CccColors colors_;
    int level_;
    std::vector<Cell> cells_;
    MedianCutPalette histogram_;
};

} // namespace wvc::codecs
