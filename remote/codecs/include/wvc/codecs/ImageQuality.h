#pragma once
/// @file ImageQuality.h
/// @brief Image quality as the paper measures it (section 7, Eq. 4 and 5) and what its PDA
/// shows (RGB565).

#include <cstddef> // before RgbImage.h, which uses size_t without it

#include "wvc/core/RgbImage.h"

#include <array>

namespace wvc {

/// PSNR given to a channel whose MSE is 0 (identical channels). Capping keeps averages finite:
/// an exact channel counts as 99 dB, above anything a lossy 8-bit channel reaches (MSE of
/// 1/65025, i.e. a single pixel off by one in a 255x255 image, is 96.3 dB).
constexpr double kPsnrIdenticalDb = 99.0;

/// Per channel PSNR (R, G, B) in dB: 10*log10(255^2 / MSE_c), MSE_c the mean squared
/// difference of channel c over all pixels (Eq. 4 and 5); kPsnrIdenticalDb where MSE_c is 0.
/// Throws InputError when the sizes differ or the images are empty.
std::array<double, 3> channelPsnr(const RgbImage& reference, const RgbImage& shown);
/// The paper's quality figure: the average of the three channel PSNRs of channelPsnr.
double psnr(const RgbImage& reference, const RgbImage& shown);

/// What a 16-bit (5-6-5) display shows: each channel truncated to 5, 6, 5 bits and expanded
/// back to 8 bits by bit replication (r5 -> r5<<3 | r5>>2, g6 -> g6<<2 | g6>>4).
RgbImage quantizeRgb565(const RgbImage& image);

} // namespace wvc
