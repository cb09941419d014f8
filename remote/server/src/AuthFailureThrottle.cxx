#include "wvc/server/AuthFailureThrottle.h"

#include <algorithm>

namespace wvc {

AuthFailureThrottle::AuthFailureThrottle(AuthThrottleLimits limits,
                                         std::function<Clock::time_point()> now)
    : limits_(limits), now_(std::move(now)) {}

void AuthFailureThrottle::forgetStale(Clock::time_point now) {
    const auto quiet = std::chrono::milliseconds(limits_.forgetAfterMs);
    for (auto it = entries_.begin(); it != entries_.end();)
        it = now - it->second.last >= quiet ? entries_.erase(it) : std::next(it);
    while (limits_.maxAddresses > 0 && entries_.size() >= std::size_t(limits_.maxAddresses)) {
        auto oldest = std::min_element(entries_.begin(), entries_.end(), [](auto& a, auto& b) {
            return a.second.last < b.second.last;
        });
        entries_.erase(oldest);
    }
}

AuthFailureThrottle::Verdict AuthFailureThrottle::recordFailure(const std::string& address) {
    const Clock::time_point now = now_();
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = entries_.find(address);
    if (it != entries_.end() &&
        now - it->second.last >= std::chrono::milliseconds(limits_.forgetAfterMs)) {
        entries_.erase(it);
        it = entries_.end();
    }
    if (it == entries_.end()) {
        forgetStale(now);
        it = entries_.emplace(address, Entry{}).first;
    }
    Entry& e = it->second;
    ++e.failures;
    e.last = now;
    Verdict v;
    v.failures = e.failures;
    v.log = (e.failures & (e.failures - 1)) == 0; // 1, 2, 4, 8, ...
    const int slowed = e.failures - limits_.freeFailures;
    if (slowed > 0) {
        double ms = limits_.firstDelayMs;
        for (int i = 1; i < slowed && ms < limits_.maxDelayMs; ++i)
            ms *= 2;
        v.delay = std::chrono::milliseconds(
            static_cast<long long>(std::min<double>(ms, limits_.maxDelayMs)));
    }
    return v;
}

void AuthFailureThrottle::recordSuccess(const std::string& address) {
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.erase(address);
}

int AuthFailureThrottle::failures(const std::string& address) const {
    const Clock::time_point now = now_();
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = entries_.find(address);
    if (it == entries_.end() ||
        now - it->second.last >= std::chrono::milliseconds(limits_.forgetAfterMs))
        return 0;
    return it->second.failures;
}

std::size_t AuthFailureThrottle::trackedAddresses() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return entries_.size();
}

std::string AuthFailureThrottle::describe(const std::string& address, const Verdict& verdict) {
    std::string line =
        "wrong access token from " + address + " (failure " + std::to_string(verdict.failures);
    if (verdict.delay.count() > 0)
        line += "; answered after " + std::to_string(verdict.delay.count()) + " ms";
    return line + ")";
}

} // namespace wvc
