#pragma once
/// @file PhantomRandom.h
/// @brief Portable seeded random numbers for the phantom.

#include <cstdint>
#include <random>

namespace wvc {

/// @brief mt19937 (whose output the C++ standard fixes) with uniform and normal
/// distributions implemented here, so a seed gives the same numbers with every standard
/// library (std:: distributions are implementation-defined).
class PhantomRandom {
public:
    explicit PhantomRandom(std::uint32_t seed) : engine_(seed) {}
    /// Uniform in [0, 1) with 53 random bits.
    double uniform();
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// Integer uniform in [lo, hi] (inclusive).
    int uniformInt(int lo, int hi);
    /// Standard normal (Box-Muller; the second value of each pair is kept for the next call).
    double normal();

private:
    std::mt19937 engine_;
    bool haveSpare_ = false;
    double spare_ = 0;
};

} // namespace wvc
