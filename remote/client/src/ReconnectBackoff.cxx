#include "wvc/client/ReconnectBackoff.h"

#include <algorithm>

namespace wvc {

ReconnectBackoff::ReconnectBackoff(Policy policy, std::uint32_t seed)
    : policy_(policy), rng_(seed) {}

int ReconnectBackoff::nextDelayMs() {
    double ms = policy_.firstDelayMs;
    for (int i = 0; i < attempts_ && ms < policy_.maxDelayMs; ++i)
        ms *= 2;
    ms = std::min<double>(ms, policy_.maxDelayMs);
    ++attempts_;
    std::uniform_real_distribution<double> factor(1.0 - policy_.jitter, 1.0 + policy_.jitter);
    return std::max(1, static_cast<int>(ms * (policy_.jitter > 0 ? factor(rng_) : 1.0)));
}

} // namespace wvc
