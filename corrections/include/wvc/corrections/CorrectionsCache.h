#pragma once
/// @file CorrectionsCache.h
/// @brief What one correction re-run hands to the next over the same study.

#include <memory>

namespace wvc {

/// @brief What one correction re-run hands to the next over the same study: the exact
/// distance field of the lumen it ended with (the next one transforms only around its own
/// edit, DistanceFieldUpdate), that lumen's surface, and the centerline's piece routes
/// (CenterlineCache). Filled by CorrectionsApplier::warm (a workstation does that in the
/// background when the reader first picks a correction tool) or by the first re-run. Thread-safe: a
/// re-run and a warm-up take their turns. The lumen images a re-run makes are not changed
/// afterwards, so the cache keeps the last one by reference.
class CorrectionsCache {
public:
    CorrectionsCache();
    ~CorrectionsCache();
    CorrectionsCache(const CorrectionsCache&) = delete;
    CorrectionsCache& operator=(const CorrectionsCache&) = delete;

    /// Whether it holds the fields of some lumen.
    bool warmed() const;

    struct State; ///< private to CorrectionsApplier
    State& state() { return *state_; }

private:
    std::unique_ptr<State> state_;
};

} // namespace wvc
