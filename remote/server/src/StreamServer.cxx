#include "wvc/server/StreamServer.h"

#include "StreamServerCore.h"

namespace wvc {

StreamServer::StreamServer(ServerConfig config, RenderWorker& worker, QObject* parent)
    : QObject(parent), core_(std::make_unique<StreamServerCore>(std::move(config), worker, this)) {}

StreamServer::~StreamServer() {
    core_.reset(); // before QObject deletes the connections it parents
}

void StreamServer::start() {
    core_->start();
}

void StreamServer::stop() {
    core_->stop();
}

std::string StreamServer::address() const {
    return core_->address();
}

std::uint16_t StreamServer::port() const {
    return core_->port();
}

const std::string& StreamServer::token() const {
    return core_->token();
}

bool StreamServer::tls() const {
    return core_->tls();
}

std::string StreamServer::readyLine() const {
    return "listening on " + address() + ":" + std::to_string(port()) + " token " + token();
}

std::uint16_t StreamServer::webPort() const {
    return core_->webPort();
}

std::string StreamServer::webViewerLine() const {
    if (!webPort())
        return "";
    return std::string("web viewer at ") + (tls() ? "https" : "http") + "://" +
           core_->webAddress() + ":" + std::to_string(webPort()) + "/#token=" + token();
}

int StreamServer::clientCount() const {
    return core_->clientCount();
}

std::vector<ViewerStatus> StreamServer::viewers() const {
    return core_->viewers();
}

} // namespace wvc
