#pragma once
/// @file SyntheticFrame.h
/// @brief Deterministic images that look like composed renderings (dark background, smooth
/// shaded surfaces, hard edges, grainy slices, no text), for codec tests and benchmarks when
/// no real rendered frames are at hand.

#include <cstddef> // before RgbImage.h, which uses size_t without it

#include "wvc/core/RgbImage.h"

namespace wvc {

/// An image of any size (>= 1x1); `seed` varies the content. The same arguments always give
/// the same pixels.
RgbImage makeSyntheticFrame(int width, int height, unsigned seed);

} // namespace wvc
