/// @file CccCodec.cxx
#include "CccCodec.h"

#include "ByteReader.h"
#include "ByteWriter.h"
#include "CccCell.h"
#include "CodecChecks.h"
#include "wvc/codecs/Zlib.h"

namespace wvc::codecs {
namespace {
int cellsAcross(int width) {
    return (width + 3) / 4;
}
size_t cellCount(int width, int height) {
    return static_cast<size_t>(cellsAcross(width)) * cellsAcross(height);
}
} // namespace

size_t CccCodec::maxPayloadSize(int width, int height) {
    const size_t paletteMode = 1 + 2 + 256 * 3 + cellCount(width, height) * 4;
    const size_t rgb565Mode = 1 + cellCount(width, height) * 6;
    return std::max(paletteMode, rgb565Mode);
}

void CccCodec::splitCells(const RgbImage& image) {
    const int across = cellsAcross(image.width), down = cellsAcross(image.height);
    cells_.resize(static_cast<size_t>(across) * down);
    for (int cy = 0; cy < down; ++cy)
        for (int cx = 0; cx < across; ++cx) {
            const CccCellView view(image, cx, cy);
            int lumaSum = 0;
            for (int dy = 0; dy < view.h; ++dy) {
                const std::uint8_t* p = image.row(view.y0 + dy) + view.x0 * 3;
                for (int dx = 0; dx < view.w; ++dx, p += 3)
                    lumaSum += cccLuminance(p);
            }
            const int n = view.w * view.h;
            int sum[2][3] = {{0, 0, 0}, {0, 0, 0}};
            std::uint32_t count[2] = {0, 0};
            for (int dy = 0; dy < view.h; ++dy) {
                const std::uint8_t* p = image.row(view.y0 + dy) + view.x0 * 3;
                for (int dx = 0; dx < view.w; ++dx, p += 3) {
                    const int group = cccLuminance(p) * n >= lumaSum ? 1 : 0;
                    ++count[group];
                    for (int c = 0; c < 3; ++c)
                        sum[group][c] += p[c];
                }
            }
            Cell& cell = cells_[static_cast<size_t>(cy) * across + cx];
            for (int g = 0; g < 2; ++g) {
                // An empty group takes the other one's colour (a flat cell).
                const int from = count[g] ? g : 1 - g;
                cell.count[g] = count[g];
                for (int c = 0; c < 3; ++c)
                    cell.color[g][c] =
                        static_cast<int>((sum[from][c] + count[from] / 2) / count[from]);
            }
        }
}

std::vector<std::uint8_t> CccCodec::encodePalette(const RgbImage& image) {
    histogram_.clear();
    for (const Cell& cell : cells_)
        for (int g = 0; g < 2; ++g)
            histogram_.add(static_cast<std::uint8_t>(cell.color[g][0]),
                           static_cast<std::uint8_t>(cell.color[g][1]),
                           static_cast<std::uint8_t>(cell.color[g][2]), cell.count[g]);
    const Palette palette = histogram_.build(256);
    NearestColorCache nearest(palette);
    std::vector<std::uint8_t> out;
    out.reserve(3 + palette.size() * 3 + cells_.size() * 4);
    ByteWriter w(out);
    w.u8(static_cast<std::uint8_t>(CccColors::Palette));
    w.u16(static_cast<std::uint16_t>(palette.size()));
    for (const PaletteColor& c : palette)
        w.bytes(c.data(), 3);
    const int across = cellsAcross(image.width);
    for (size_t i = 0; i < cells_.size(); ++i) {
        const Cell& cell = cells_[i];
        std::uint8_t index[2];
        int stored[2][3];
        for (int g = 0; g < 2; ++g) {
            index[g] = nearest.nearest(cell.color[g][0], cell.color[g][1], cell.color[g][2]);
            for (int c = 0; c < 3; ++c)
                stored[g][c] = palette[index[g]][c];
        }
        const CccCellView view(image, static_cast<int>(i % across), static_cast<int>(i / across));
        w.u16(cccMask(image, view, stored[0], stored[1]));
        w.u8(index[0]);
        w.u8(index[1]);
    }
    return out;
}

std::vector<std::uint8_t> CccCodec::encodeRgb565(const RgbImage& image) {
    std::vector<std::uint8_t> out;
    out.reserve(1 + cells_.size() * 6);
    ByteWriter w(out);
    w.u8(static_cast<std::uint8_t>(CccColors::Rgb565));
    const int across = cellsAcross(image.width);
    for (size_t i = 0; i < cells_.size(); ++i) {
        std::uint16_t packed[2];
        int stored[2][3];
        for (int g = 0; g < 2; ++g) {
            packed[g] = toRgb565(cells_[i].color[g]);
            std::uint8_t expanded[3];
            fromRgb565(packed[g], expanded);
            for (int c = 0; c < 3; ++c)
                stored[g][c] = expanded[c];
        }
        const CccCellView view(image, static_cast<int>(i % across), static_cast<int>(i / across));
        w.u16(packed[0]);
        w.u16(packed[1]);
        w.u16(cccMask(image, view, stored[0], stored[1]));
    }
    return out;
}

std::vector<std::uint8_t> CccCodec::encode(const RgbImage& image) {
    checkEncodable(image, deflated_ ? "ccc-zlib" : "ccc");
    splitCells(image);
    std::vector<std::uint8_t> plain =
        colors_ == CccColors::Rgb565 ? encodeRgb565(image) : encodePalette(image);
    if (!deflated_)
        return plain;
    return zlibCompress(plain.data(), plain.size(), level_);
}

RgbImage CccCodec::decodePlain(const std::uint8_t* data, std::size_t size, int width,
                               int height) const {
    ByteReader in(data, size, "ccc");
    const std::uint8_t mode = in.u8();
    if (mode > static_cast<std::uint8_t>(CccColors::Rgb565))
        in.fail("unknown colour mode " + std::to_string(mode));
    const bool palette = mode == static_cast<std::uint8_t>(CccColors::Palette);
    int tableSize = 0;
    const std::uint8_t* table = nullptr;
    if (palette) {
        tableSize = in.u16();
        if (tableSize < 1 || tableSize > 256)
            in.fail("colour table of " + std::to_string(tableSize) + " entries");
        table = in.take(static_cast<size_t>(tableSize) * 3);
    }
    const size_t cells = cellCount(width, height);
    if (in.remaining() != cells * (palette ? 4 : 6))
        in.fail(std::to_string(in.remaining()) + " cell bytes for " + std::to_string(cells) +
                " cells");
    RgbImage image(width, height);
    const int across = cellsAcross(width);
    for (size_t i = 0; i < cells; ++i) {
        std::uint8_t colors[2][3];
        std::uint16_t mask = 0;
        if (palette) {
            mask = in.u16();
            for (int g = 0; g < 2; ++g) {
                const int index = in.u8();
                if (index >= tableSize)
                    in.fail("colour index " + std::to_string(index) + " out of range");
                std::copy(table + index * 3, table + index * 3 + 3, colors[g]);
            }
        } else {
            fromRgb565(in.u16(), colors[0]);
            fromRgb565(in.u16(), colors[1]);
            mask = in.u16();
        }
        const CccCellView view(image, static_cast<int>(i % across), static_cast<int>(i / across));
        for (int dy = 0; dy < view.h; ++dy) {
            std::uint8_t* p = image.row(view.y0 + dy) + view.x0 * 3;
            for (int dx = 0; dx < view.w; ++dx, p += 3) {
                const std::uint8_t* c = colors[(mask >> (dy * 4 + dx)) & 1];
                p[0] = c[0];
                p[1] = c[1];
                p[2] = c[2];
            }
        }
    }
    return image;
}

RgbImage CccCodec::decode(const std::uint8_t* data, std::size_t size, int expectedWidth,
                          int expectedHeight) {
    checkExpectedSize(expectedWidth, expectedHeight, deflated_ ? "ccc-zlib" : "ccc");
    if (!deflated_)
        return decodePlain(data, size, expectedWidth, expectedHeight);
    const std::vector<std::uint8_t> plain =
        zlibDecompress(data, size, maxPayloadSize(expectedWidth, expectedHeight));
    return decodePlain(plain.data(), plain.size(), expectedWidth, expectedHeight);
}

} // namespace wvc::codecs
