#pragma once
/// @file ConnectionAdmission.h
/// @brief Caps on the connections a server holds at once, in total and per peer address.
/// Plain C++ (no Qt), so that every endpoint of the server (the TCP channels now, a
/// WebSocket endpoint later) admits its connections through the same instance and the same
/// caps hold across all of them.

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace wvc {

/// @brief The caps (docs/PROTOCOL.md, "Limits"); 0 means no cap.
struct AdmissionLimits {
    int maxConnections = 256;          ///< open connections of every kind, all addresses
    int maxConnectionsPerAddress = 32; ///< open connections from one peer address
};

/// @brief Counts open connections by peer address and refuses those over a cap.
///
/// Each admitted connection holds a Ticket; destroying the ticket (when the connection is
/// gone) gives its place back. Thread-safe; tickets may outlive the admission object.
class ConnectionAdmission {
public:
    struct Counts;

    /// @brief One admitted connection's place; move-only, released on destruction.
    class Ticket {
    public:
        Ticket() = default;
        Ticket(Ticket&& other) noexcept;
        Ticket& operator=(Ticket&& other) noexcept;
        Ticket(const Ticket&) = delete;
        Ticket& operator=(const Ticket&) = delete;
        ~Ticket();
        /// Gives the place back now (idempotent).
        void release();
        bool valid() const { return counts_ != nullptr; }
        const std::string& address() const { return address_; }

    private:
        friend class ConnectionAdmission;
        Ticket(std::shared_ptr<Counts> counts, std::string address);
        std::shared_ptr<Counts> counts_;
        std::string address_;
    };

    explicit ConnectionAdmission(AdmissionLimits limits = {});

    /// A ticket for a new connection from `address` (an IP address without port), or none
    /// when a cap is reached; then `why` (if given) says which, in a few words.
    std::optional<Ticket> admit(const std::string& address, std::string* why = nullptr);
    /// Open connections in all.
    int total() const;
    /// Open connections from `address`.
    int from(const std::string& address) const;
    const AdmissionLimits& limits() const { return limits_; }

private:
    AdmissionLimits limits_;
    std::shared_ptr<Counts> counts_;
};

} // namespace wvc
