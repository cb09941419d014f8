#include "wvc/reading/SeenMarks.h"

#include "wvc/core/Error.h"

#include <algorithm>

namespace wvc {

const char* readingPassName(ReadingPass pass) {
    switch (pass) {
    case ReadingPass::Forward:
        return "forward";
    case ReadingPass::Backward:
        return "backward";
    case ReadingPass::Other:
        return "other";
    }
    return "other";
}

ReadingPass readingPassOf(const NavigationState& state) {
    if (state.yawDeg != 0.0f || state.pitchDeg != 0.0f)
        return ReadingPass::Other;
    const bool towardsCecum = (state.direction >= 0) != state.flipped;
    return towardsCecum ? ReadingPass::Forward : ReadingPass::Backward;
}

std::uint8_t seenBit(ReadingPass pass) {
    switch (pass) {
    case ReadingPass::Forward:
        return kSeenForward;
    case ReadingPass::Backward:
        return kSeenBackward;
    case ReadingPass::Other:
        return kSeenOther;
    }
    return kSeenOther;
}

SeenMarks::SeenMarks(const SurfaceElements& elements)
    : elements_(elements), bits_(static_cast<std::size_t>(elements.count()), 0) {}

void SeenMarks::addArea(std::uint8_t before, std::uint8_t after, double area) {
    auto gained = [&](std::uint8_t kind) { return !(before & kind) && (after & kind); };
    if (gained(kSeenForward))
        forward_ += area;
    if (gained(kSeenBackward))
        backward_ += area;
    if (gained(kSeenForward | kSeenBackward))
        both_ += area;
    if (gained(kSeenAny))
        seen_ += area;
}

bool SeenMarks::mark(int element, std::uint8_t bits) {
    std::uint8_t& b = bits_[static_cast<std::size_t>(element)];
    const std::uint8_t after = static_cast<std::uint8_t>(b | (bits & kKnownMarkBits));
    if (after == b)
        return false;
    addArea(b, after, elements_.areaMm2(element));
    b = after;
    ++generation_;
    return true;
}

Coverage SeenMarks::coverage() const {
    Coverage c;
    c.surfaceAreaMm2 = elements_.totalAreaMm2();
    if (c.surfaceAreaMm2 <= 0.0)
        return c;
    auto fraction = [&](double area) { return std::clamp(area / c.surfaceAreaMm2, 0.0, 1.0); };
    c.forward = fraction(forward_);
    c.backward = fraction(backward_);
    c.both = fraction(both_);
    c.seen = fraction(seen_);
    return c;
}

void SeenMarks::reset() {
    std::fill(bits_.begin(), bits_.end(), 0);
    forward_ = backward_ = both_ = seen_ = 0.0;
    ++generation_;
}

void SeenMarks::assign(const std::vector<std::uint8_t>& bytes) {
    if (bytes.size() != bits_.size())
        throw InputError("seen marks: " + std::to_string(bytes.size()) + " marks for " +
                         std::to_string(bits_.size()) + " surface elements");
    reset();
    merge(bytes);
}

void SeenMarks::merge(const std::vector<std::uint8_t>& other) {
    const std::size_t n = std::min(other.size(), bits_.size());
    for (std::size_t e = 0; e < n; ++e)
        if (other[e] & ~bits_[e] & kKnownMarkBits)
            mark(static_cast<int>(e), other[e]);
}

} // namespace wvc
