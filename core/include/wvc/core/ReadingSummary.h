#pragma once
/// @file ReadingSummary.h
/// @brief How much of the colon wall a study's reading has shown, as a small value type that
/// the server can pass on without knowing how it is measured (reading/ measures it).

namespace wvc {

/// @brief Seen wall area as fractions (0..1) of the whole colon wall.
struct ReadingSummary {
    double seen = 0.0;     ///< by any frame
    double forward = 0.0;  ///< by the forward pass (looking towards the cecum)
    double backward = 0.0; ///< by the backward pass (looking towards the rectum)

    bool operator==(const ReadingSummary& o) const {
        return seen == o.seen && forward == o.forward && backward == o.backward;
    }
    bool operator!=(const ReadingSummary& o) const { return !(*this == o); }
};

} // namespace wvc
