#include "wvc/server/ConnectionAdmission.h"

namespace wvc {

/// @brief The shared counters behind an admission and its tickets.
struct ConnectionAdmission::Counts {
    std::mutex mutex;
    int total = 0;
    std::map<std::string, int> byAddress;
};

ConnectionAdmission::Ticket::Ticket(std::shared_ptr<Counts> counts, std::string address)
    : counts_(std::move(counts)), address_(std::move(address)) {}

ConnectionAdmission::Ticket::Ticket(Ticket&& other) noexcept
    : counts_(std::move(other.counts_)), address_(std::move(other.address_)) {
    other.counts_.reset();
}

ConnectionAdmission::Ticket& ConnectionAdmission::Ticket::operator=(Ticket&& other) noexcept {
    if (this != &other) {
        release();
        counts_ = std::move(other.counts_);
        address_ = std::move(other.address_);
        other.counts_.reset();
    }
    return *this;
}

ConnectionAdmission::Ticket::~Ticket() {
    release();
}

void ConnectionAdmission::Ticket::release() {
    if (!counts_)
        return;
    {
        std::lock_guard<std::mutex> lock(counts_->mutex);
        --counts_->total;
        const auto it = counts_->byAddress.find(address_);
        if (it != counts_->byAddress.end() && --it->second <= 0)
            counts_->byAddress.erase(it);
    }
    counts_.reset();
}

ConnectionAdmission::ConnectionAdmission(AdmissionLimits limits)
    : limits_(limits), counts_(std::make_shared<Counts>()) {}

std::optional<ConnectionAdmission::Ticket> ConnectionAdmission::admit(const std::string& address,
                                                                      std::string* why) {
    std::lock_guard<std::mutex> lock(counts_->mutex);
    if (limits_.maxConnections > 0 && counts_->total >= limits_.maxConnections) {
        if (why)
            *why = "more than " + std::to_string(limits_.maxConnections) + " connections";
        return std::nullopt;
    }
    const auto it = counts_->byAddress.find(address);
    const int fromAddress = it == counts_->byAddress.end() ? 0 : it->second;
    if (limits_.maxConnectionsPerAddress > 0 && fromAddress >= limits_.maxConnectionsPerAddress) {
        if (why)
            *why = "more than " + std::to_string(limits_.maxConnectionsPerAddress) +
                   " connections from " + address;
        return std::nullopt;
    }
    ++counts_->total;
    ++counts_->byAddress[address];
    return Ticket(counts_, address);
}

int ConnectionAdmission::total() const {
    std::lock_guard<std::mutex> lock(counts_->mutex);
    return counts_->total;
}

int ConnectionAdmission::from(const std::string& address) const {
    std::lock_guard<std::mutex> lock(counts_->mutex);
    const auto it = counts_->byAddress.find(address);
    return it == counts_->byAddress.end() ? 0 : it->second;
}

} // namespace wvc
