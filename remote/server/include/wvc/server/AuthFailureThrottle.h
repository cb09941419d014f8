#pragma once
/// @file AuthFailureThrottle.h
/// @brief Slows down and logs repeated authentication failures (wrong access tokens) from
/// one peer address. Plain C++ (no Qt), one instance per server, shared by every endpoint
/// (the TCP channels now, a WebSocket endpoint later).

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>

namespace wvc {

/// @brief How failures are slowed down (docs/PROTOCOL.md, "Limits").
struct AuthThrottleLimits {
    int freeFailures = 2;      ///< failures per address answered at once
    int firstDelayMs = 500;    ///< the delay of the first slowed failure; doubles after
    int maxDelayMs = 8000;     ///< the longest delay
    int forgetAfterMs = 60000; ///< an address quiet this long starts again from zero
    int maxAddresses = 4096;   ///< addresses remembered at once (the oldest is forgotten)
};

/// @brief Counts wrong tokens per address and says how long to hold each refusal.
///
/// The caller holds the refused connection for the returned delay before answering, so a
/// client guessing tokens in a loop gets slower and slower answers while its connections
/// count against the per-address cap (ConnectionAdmission). Log volume stays bounded: only
/// the 1st, 2nd, 4th, 8th ... failure of a run is marked for logging. Thread-safe.
class AuthFailureThrottle {
public:
    using Clock = std::chrono::steady_clock;

    /// @brief What to do with one failure.
    struct Verdict {
        std::chrono::milliseconds delay{0}; ///< hold the refusal this long
        int failures = 0;                   ///< failures from the address in this run
        bool log = false;                   ///< this failure should be logged
    };

    explicit AuthFailureThrottle(AuthThrottleLimits limits = {},
                                 std::function<Clock::time_point()> now = Clock::now);

    /// Records a failure from `address` and returns what to do with it.
    Verdict recordFailure(const std::string& address);
    /// A success from `address` ends its run of failures.
    void recordSuccess(const std::string& address);
    /// Failures from `address` in its current run (0 when forgotten).
    int failures(const std::string& address) const;
    /// Addresses remembered now.
    std::size_t trackedAddresses() const;

    /// One log line for a verdict: "wrong access token from ADDR (failure N; answered
    /// after D ms)".
    static std::string describe(const std::string& address, const Verdict& verdict);

private:
    struct Entry {
        int failures = 0;
        Clock::time_point last;
    };
    void forgetStale(Clock::time_point now);

    AuthThrottleLimits limits_;
    std::function<Clock::time_point()> now_;
    mutable std::mutex mutex_;
    std::map<std::string, Entry> entries_;
};

} // namespace wvc
