#pragma once
/// @file ViewerTraffic.h
/// @brief Private: counts the frames a session was sent, for ViewerStatus (frame rate, size).

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>

namespace wvc {

/// @brief Thread-safe record of the frames handed to one client: total, last size, and the
/// recent ones (time and bytes) for the rate and the mean size. Bounded memory.
class ViewerTraffic {
public:
    using Clock = std::chrono::steady_clock;

    /// @brief What summary() reports.
    struct Summary {
        std::uint64_t frames = 0;
        int width = 0;
        int height = 0;
        double framesPerSecond = 0.0;
        double bytesPerFrame = 0.0;
    };

    void record(int width, int height, std::size_t bytes, Clock::time_point at = Clock::now());
    Summary summary(Clock::time_point now = Clock::now()) const;

private:
    struct Sample {
        Clock::time_point at;
        std::size_t bytes;
    };
    mutable std::mutex mutex_;
    std::deque<Sample> recent_;            ///< at most ViewerStatus::kRecentFrames, oldest first
    std::deque<Clock::time_point> window_; ///< send times within the rate window
    Clock::time_point first_{};
    std::uint64_t frames_ = 0;
    int width_ = 0;
    int height_ = 0;
};

} // namespace wvc
