#pragma once
/// @file MedianCutPalette.h
/// @brief Adaptive colour palettes by median cut (Heckbert 1982) and a nearest-colour lookup
/// (private to codecs; used by FS dithering and CCC).

#include <array>
#include <cstdint>
#include <vector>

namespace wvc::codecs {

using PaletteColor = std::array<std::uint8_t, 3>;
using Palette = std::vector<PaletteColor>;

/// @brief Collects weighted colours in a 5-5-5 bit histogram (keeping the exact mean colour of
/// each bin), then splits the colour space by median cut into at most 256 boxes; each palette
/// entry is the weighted mean colour of its box.
class MedianCutPalette {
public:
    MedianCutPalette();
    /// Forgets all colours added so far.
    void clear();
    void add(std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint32_t weight = 1);
    /// A palette of 1..maxColors (<= 256) entries; one black entry when nothing was added.
    Palette build(int maxColors = 256);

private:
    struct Bin {
        std::uint32_t count;
        std::uint64_t sum[3];
    };
    struct Box {
        int begin, end; ///< range in used_
        std::uint64_t count;
        int axis;  ///< channel with the longest side
        int range; ///< length of that side, in 5-bit steps
    };
    Box makeBox(int begin, int end) const;
    int chooseBoxToSplit(const std::vector<Box>& boxes) const;
    void split(std::vector<Box>& boxes, int which);
    PaletteColor meanColor(const Box& box) const;

    std::vector<Bin> bins_;           ///< 32768 bins, key r5<<10 | g5<<5 | b5
    std::vector<std::uint16_t> used_; ///< keys of non-empty bins
};

/// @brief Nearest palette entry (squared RGB distance) for any colour, cached on a 6-6-6 bit
/// grid: the first query of a grid cell searches the palette, later ones are a table read.
class NearestColorCache {
public:
    explicit NearestColorCache(const Palette& palette);
    std::uint8_t nearest(int r, int g, int b);

private:
    std::uint8_t search(int r, int g, int b) const;
    const Palette& palette_;
    std::vector<std::int16_t> cache_; ///< -1: not computed yet
};

} // namespace wvc::codecs
