#pragma once
/// @file SeenMarks.h
/// @brief Which surface elements each pass of a reading has shown, and the coverage that
/// follows, kept up to date element by element.

#include "wvc/core/NavigationState.h"
#include "wvc/reading/SurfaceElements.h"

#include <cstdint>
#include <vector>

namespace wvc {

/// @brief Where a rendered frame's marks go. A fly-through frame (no look-around) looking
/// towards the cecum is the forward pass, towards the rectum the backward pass (the flip
/// turns the view, so a flipped forward flight reviews backwards); a frame turned by
/// look-around (a missed-region view among them) is an other view.
enum class ReadingPass : std::uint8_t { Forward = 0, Backward = 1, Other = 2 };
constexpr int kReadingPassCount = 3;
/// "forward", "backward", "other".
const char* readingPassName(ReadingPass pass);
/// The pass a frame of `state` belongs to.
ReadingPass readingPassOf(const NavigationState& state);

/// Mark bits of one element.
constexpr std::uint8_t kSeenForward = 1;
constexpr std::uint8_t kSeenBackward = 2;
constexpr std::uint8_t kSeenOther = 4;
constexpr std::uint8_t kSeenAny = kSeenForward | kSeenBackward | kSeenOther;
/// A "next missed region" view was aimed at the element (it need not have shown it).
constexpr std::uint8_t kReviewed = 8;
constexpr std::uint8_t kKnownMarkBits = kSeenAny | kReviewed;
/// The seen bit of a pass.
std::uint8_t seenBit(ReadingPass pass);

/// @brief Seen area as fractions (0..1) of the whole wall, and the wall area.
struct Coverage {
    double surfaceAreaMm2 = 0.0;
    double forward = 0.0;  ///< seen by the forward pass
    double backward = 0.0; ///< seen by the backward pass
    double both = 0.0;     ///< seen by either pass
    double seen = 0.0;     ///< seen by any frame (passes and other views)
};

/// @brief One byte of mark bits per surface element, and the seen area per kind kept as
/// running sums, so coverage costs nothing to ask for. Not thread-safe on its own.
class SeenMarks {
public:
    /// Keeps a reference to `elements`, which must outlive it.
    explicit SeenMarks(const SurfaceElements& elements);

    /// Sets `bits` on `element`; true when that changed something.
    bool mark(int element, std::uint8_t bits);
    std::uint8_t bits(int element) const { return bits_[static_cast<std::size_t>(element)]; }
    bool seen(int element) const { return (bits(element) & kSeenAny) != 0; }
    Coverage coverage() const;
    /// Clears every mark.
    void reset();
    /// The marks as stored (one byte per element).
    const std::vector<std::uint8_t>& bytes() const { return bits_; }
    /// Replaces the marks (unknown bits dropped); throws InputError on a count mismatch.
    void assign(const std::vector<std::uint8_t>& bytes);
    /// Sets every bit of `other` here too (the same elements).
    void merge(const std::vector<std::uint8_t>& other);
    /// Increases whenever a mark changes.
    std::uint64_t generation() const { return generation_; }

private:
    void addArea(std::uint8_t before, std::uint8_t after, double area);

    const SurfaceElements& elements_;
    std::vector<std::uint8_t> bits_;
    double forward_ = 0.0, backward_ = 0.0, both_ = 0.0, seen_ = 0.0;
    std::uint64_t generation_ = 0;
};

} // namespace wvc
