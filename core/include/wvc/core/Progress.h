#pragma once
/// @file Progress.h
/// @brief Progress reporting and cooperative cancellation for long operations.

#include "wvc/core/Error.h"

#include <atomic>
#include <functional>
#include <string>

namespace wvc {

/// @brief Passed into long operations: reports (stage, fraction 0..1) and carries a cancel
/// flag that the operation polls through check(). Cheap to copy; all members optional.
struct Progress {
    std::function<void(const std::string& stage, double fraction)> report;
    const std::atomic<bool>* cancel = nullptr;

    void operator()(const std::string& stage, double fraction) const {
        if (report)
            report(stage, fraction);
    }
    bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
    /// Throws CancelledError when cancellation was requested.
    void check() const {
        if (cancelled())
            throw CancelledError();
    }
};

} // namespace wvc
