#pragma once
/// @file LoadBenchClients.h
/// @brief The viewers of `wvc-bench load`: N real client sessions (the client library the
/// handheld and headless clients use), each from a loopback address of its own as on a ward
/// network, all playing continuously (turning at either end of the path); what each shows
/// inside a measured window.

#include "wvc/client/RemoteSession.h"

#include <QObject>

#include <memory>
#include <string>
#include <vector>

namespace wvc::bench {

/// @brief What one load client measured inside the window.
struct LoadClientResult {
    std::string address;
    std::size_t frames = 0;    ///< frames shown inside the window
    double fps = 0;            ///< of them per second
    std::vector<double> waitS; ///< per play command sent inside it: to its first frame shown
    int serverErrors = 0;      ///< ErrorReports over the whole run
    std::string failure;       ///< why the session failed, if it did
};

/// @brief N playing sessions, driven on the creating thread's event loop.
class LoadClients : public QObject {
public:
    /// `base`: server (or relay) address, token, codec, size, pipelining. Client i connects
    /// from 127.0.0.(10 + i).
    LoadClients(int count, const ViewerSettings& base, QObject* parent = nullptr);
    ~LoadClients() override;

    /// Every session is ready and has shown a frame of its play.
    bool allPlaying() const;
    /// Some session failed (the reason is in its result).
    bool anyFailed() const;
    /// The window starts / ends now.
    void startWindow();
    void endWindow();
    /// Goodbye on every session.
    void stop();
    std::vector<LoadClientResult> results() const;

private:
    struct Client;
    void wire(Client& c);
    std::vector<std::unique_ptr<Client>> clients_;
    double windowS_ = 0;
    bool stopping_ = false;
};

} // namespace wvc::bench
