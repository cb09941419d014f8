/// @file MedianCutPalette.cxx
/// @brief Median-cut palette and cached nearest-colour search.

#include "MedianCutPalette.h"

#include <algorithm>
#include <climits>

namespace wvc::codecs {
namespace {
constexpr int kBinCount = 1 << 15;
int binKey(int r, int g, int b) {
    return ((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3);
}
int keyChannel(int key, int axis) {
    return (key >> (10 - 5 * axis)) & 31;
}
} // namespace

MedianCutPalette::MedianCutPalette() = default;

void MedianCutPalette::clear() {
    for (std::uint16_t key : used_)
        bins_[key] = Bin{0, {0, 0, 0}};
    used_.clear();
}

void MedianCutPalette::add(std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint32_t weight) {
    if (weight == 0)
        return;
    if (bins_.empty()) // allocated on first use: decode-only codec objects never need it
        bins_.assign(kBinCount, Bin{0, {0, 0, 0}});
    const int key = binKey(r, g, b);
    Bin& bin = bins_[key];
    if (bin.count == 0)
        used_.push_back(static_cast<std::uint16_t>(key));
    bin.count += weight;
    bin.sum[0] += std::uint64_t(r) * weight;
    bin.sum[1] += std::uint64_t(g) * weight;
    bin.sum[2] += std::uint64_t(b) * weight;
}

MedianCutPalette::Box MedianCutPalette::makeBox(int begin, int end) const {
    int lo[3] = {31, 31, 31}, hi[3] = {0, 0, 0};
    std::uint64_t count = 0;
    for (int i = begin; i < end; ++i) {
        count += bins_[used_[i]].count;
        for (int a = 0; a < 3; ++a) {
            const int v = keyChannel(used_[i], a);
            lo[a] = std::min(lo[a], v);
            hi[a] = std::max(hi[a], v);
        }
    }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
        if (hi[a] - lo[a] > hi[axis] - lo[axis])
            axis = a;
    return Box{begin, end, count, axis, hi[axis] - lo[axis]};
}

int MedianCutPalette::chooseBoxToSplit(const std::vector<Box>& boxes) const {
    // Largest (pixel count x longest side): keeps splitting populous, wide boxes, so smooth
    // gradients get many entries and rare outliers still get some.
    int best = -1;
    double bestScore = 0.0;
    for (size_t i = 0; i < boxes.size(); ++i) {
        const double score = double(boxes[i].count) * double(boxes[i].range);
        if (boxes[i].range > 0 && score > bestScore) {
            bestScore = score;
            best = static_cast<int>(i);
        }
    }
    return best;
}

void MedianCutPalette::split(std::vector<Box>& boxes, int which) {
    const Box box = boxes[which];
    const int a = box.axis;
    std::sort(
        used_.begin() + box.begin, used_.begin() + box.end,
        [a](std::uint16_t x, std::uint16_t y) { return keyChannel(x, a) < keyChannel(y, a); });
    // Cut at the weighted median, but never inside a run of equal values on the axis, and
    // never leaving a side empty (range > 0 guarantees two distinct values).
    const std::uint64_t half = box.count / 2;
    std::uint64_t seen = 0;
    int cut = box.begin;
    while (cut < box.end && seen + bins_[used_[cut]].count <= half)
        seen += bins_[used_[cut++]].count;
    const int first = keyChannel(used_[box.begin], a);
    const int last = keyChannel(used_[box.end - 1], a);
    int value = keyChannel(used_[std::min(cut, box.end - 1)], a);
    if (value == first)
        value = first + 1; // first value strictly above the lowest
    value = std::min(value, last);
    cut = box.begin;
    while (keyChannel(used_[cut], a) < value)
        ++cut;
    boxes[which] = makeBox(box.begin, cut);
    boxes.push_back(makeBox(cut, box.end));
}

PaletteColor MedianCutPalette::meanColor(const Box& box) const {
    std::uint64_t sum[3] = {0, 0, 0}, count = 0;
    for (int i = box.begin; i < box.end; ++i) {
        const Bin& bin = bins_[used_[i]];
        count += bin.count;
        for (int a = 0; a < 3; ++a)
            sum[a] += bin.sum[a];
    }
    PaletteColor c{0, 0, 0};
    if (count)
        for (int a = 0; a < 3; ++a)
            c[a] = static_cast<std::uint8_t>((sum[a] + count / 2) / count);
    return c;
}

Palette MedianCutPalette::build(int maxColors) {
    maxColors = std::clamp(maxColors, 1, 256);
    if (used_.empty())
        return Palette{PaletteColor{0, 0, 0}};
    std::vector<Box> boxes{makeBox(0, static_cast<int>(used_.size()))};
    while (static_cast<int>(boxes.size()) < maxColors) {
        const int which = chooseBoxToSplit(boxes);
        if (which < 0)
            break;
        split(boxes, which);
    }
    Palette palette;
    palette.reserve(boxes.size());
    for (const Box& b : boxes)
        palette.push_back(meanColor(b));
    return palette;
}

NearestColorCache::NearestColorCache(const Palette& palette)
    : palette_(palette), cache_(1 << 18, -1) {}

std::uint8_t NearestColorCache::nearest(int r, int g, int b) {
    const int key = ((r >> 2) << 12) | ((g >> 2) << 6) | (b >> 2);
    std::int16_t& slot = cache_[key];
    if (slot < 0)
        slot = search((r & ~3) + 2, (g & ~3) + 2, (b & ~3) + 2);
    return static_cast<std::uint8_t>(slot);
}

std::uint8_t NearestColorCache::search(int r, int g, int b) const {
    int best = 0, bestDist = INT_MAX;
    for (size_t i = 0; i < palette_.size(); ++i) {
        const int dr = r - palette_[i][0], dg = g - palette_[i][1], db = b - palette_[i][2];
        const int d = dr * dr + dg * dg + db * db;
        if (d < bestDist) {
            bestDist = d;
            best = static_cast<int>(i);
        }
    }
    return static_cast<std::uint8_t>(best);
}

} // namespace wvc::codecs
