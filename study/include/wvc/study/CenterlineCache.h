#pragma once
/// @file CenterlineCache.h
/// @brief Routes of the lumen's pieces, kept from one centerline extraction for the next.

#include <memory>

namespace wvc {

/// @brief Routes of the lumen's pieces, kept from one centerline extraction for the next.
///
/// A piece's route is a function of the piece alone: its graph cells, their distances to
/// the wall and the waypoints in it. A piece that comes back identical in all three (compared
/// in full, not by a hash) gets its earlier route, so a correction re-routes only the pieces
/// it touched. Entries an extraction did not use are dropped at its end. One extraction at a
/// time may use a cache.
class CenterlineCache {
public:
    CenterlineCache();
    ~CenterlineCache();
    CenterlineCache(const CenterlineCache&) = delete;
    CenterlineCache& operator=(const CenterlineCache&) = delete;

    /// Pieces the last extraction took from the cache, and those it routed.
    int reusedPieces() const;
    int routedPieces() const;

    struct Entries; ///< private to the centerline code
    Entries& entries() { return *entries_; }

private:
    std::unique_ptr<Entries> entries_;
};

} // namespace wvc
