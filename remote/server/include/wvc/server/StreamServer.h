#pragma once
/// @file StreamServer.h
/// @brief The remote rendering server (paper section 2): one listening port for both
/// channels of every client, per-client sessions, a command thread, and the shared render
/// worker scheduled round-robin. Lives on the thread that creates it (the network thread).

#include "wvc/server/RenderWorker.h"
#include "wvc/server/ServerConfig.h"
#include "wvc/server/ViewerStatus.h"

#include <QObject>

#include <memory>
#include <string>
#include <vector>

namespace wvc {

class StreamServerCore;

/// @brief Serves a study to handheld clients over the wvc protocol (docs/PROTOCOL.md).
class StreamServer : public QObject {
public:
    /// `worker` must outlive the server.
    StreamServer(ServerConfig config, RenderWorker& worker, QObject* parent = nullptr);
    ~StreamServer() override;

    /// Starts listening; throws InputError (bad address, TLS files) or IoError (bind).
    void start();
    /// Refuses every client with "shutting down" and stops listening.
    void stop();

    std::string address() const; ///< the bound address, e.g. "127.0.0.1"
    std::uint16_t port() const;  ///< the bound port (the real one when 0 was asked for)
    const std::string& token() const;
    bool tls() const;
    /// `listening on ADDR:PORT token T`
    std::string readyLine() const;
    /// The browser viewer's port (0 when ServerConfig::webPort is empty).
    std::uint16_t webPort() const;
    /// `web viewer at http://ADDR:P/#token=T` (https with TLS); "" without a web port. The
    /// token travels in the URL's fragment, which a browser sends to no server.
    std::string webViewerLine() const;
    /// Sessions with a rendering channel right now.
    int clientCount() const;
    /// The connected viewers, by client id: codec, frame size, frames sent and their rate.
    /// Thread-safe (a consistent copy per viewer); empty when not serving.
    std::vector<ViewerStatus> viewers() const;

private:
    std::unique_ptr<StreamServerCore> core_;
};

} // namespace wvc
