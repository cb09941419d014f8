#pragma once
/// @file ReconnectBackoff.h
/// @brief How long a viewer waits before each try to reconnect: doubling from a first delay
/// up to a cap, with some jitter so that the viewers of a server that went away do not all
/// knock at the same moment when it (or another one behind a load balancer) is back.

#include <cstdint>
#include <random>

namespace wvc {

/// @brief Exponential backoff with jitter; reset() after a success.
class ReconnectBackoff {
public:
    struct Policy {
        int firstDelayMs = 500;
        int maxDelayMs = 10000;
        double jitter = 0.2; ///< each delay is scaled by a factor in [1 - jitter, 1 + jitter]
    };
    explicit ReconnectBackoff(Policy policy, std::uint32_t seed = std::random_device{}());
    ReconnectBackoff() : ReconnectBackoff(Policy{}) {}

    /// The delay before the next try (and counts the try).
    int nextDelayMs();
    /// Tries since the last reset().
    int attempts() const { return attempts_; }
    void reset() { attempts_ = 0; }

private:
    Policy policy_;
    std::minstd_rand rng_;
    int attempts_ = 0;
};

} // namespace wvc
