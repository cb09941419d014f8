#include "PhantomRandom.h"

#include <cmath>

namespace wvc {

namespace {
constexpr double kTwoPi = 6.283185307179586;
}

double PhantomRandom::uniform() {
    const std::uint32_t a = engine_() >> 5; // 27 bits
    const std::uint32_t b = engine_() >> 6; // 26 bits
    return (a * 67108864.0 + b) * (1.0 / 9007199254740992.0);
}

int PhantomRandom::uniformInt(int lo, int hi) {
    const double span = static_cast<double>(hi) - lo + 1.0;
    const int v = lo + static_cast<int>(std::floor(uniform() * span));
    return v > hi ? hi : v;
}

double PhantomRandom::normal() {
    if (haveSpare_) {
        haveSpare_ = false;
        return spare_;
    }
    const double u1 = 1.0 - uniform(); // (0, 1]
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(kTwoPi * u2);
    haveSpare_ = true;
    return r * std::cos(kTwoPi * u2);
}

} // namespace wvc
