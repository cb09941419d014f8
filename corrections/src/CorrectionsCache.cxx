/// @file CorrectionsCache.cxx
/// @brief The cache's life; CorrectionsApplier fills and reads it.

#include "wvc/corrections/CorrectionsCache.h"

#include "CorrectionsCacheState.h"

namespace wvc {

CorrectionsCache::CorrectionsCache() : state_(std::make_unique<State>()) {}
CorrectionsCache::~CorrectionsCache() = default;

bool CorrectionsCache::warmed() const {
    std::lock_guard<std::mutex> lock(state_->turn);
    return state_->lumen != nullptr;
}

} // namespace wvc
