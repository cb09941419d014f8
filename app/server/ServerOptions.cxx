#include "ServerOptions.h"

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"
#include "wvc/protocol/Wire.h"

#include <cstdlib>

namespace wvc {

const char* ServerOptions::usage() {
    return "usage: wvc-server STUDY_DIR [--listen ADDR] [--port P] [--token T]\n"
           "                  [--tls-cert CERT.pem --tls-key KEY.pem]\n"
           "                  [--viewer-codec CODEC] [--viewer-size full|half|auto]\n"
           "                  [--max-connections N] [--max-connections-per-address N]\n"
           "                  [--wall-smoothing off|low|standard|high]\n"
           "                  [--web-port P]\n"
           "Serves a prepared study to wvc clients. Listens on 127.0.0.1 unless --listen\n"
           "names an address; --port 0 (default) picks a free port. Prints one line\n"
           "'listening on ADDR:PORT token T' when ready; stops on SIGINT/SIGTERM.\n"
           "--viewer-codec (raw zlib png jpeg fs fs-png ccc ccc-zlib) and --viewer-size give\n"
           "every viewer that codec and frame size when it connects, whatever it asked for;\n"
           "by default each viewer's own choice holds. Viewers may change both later.\n"
           "--max-connections (default 256) and --max-connections-per-address (default 32,\n"
           "two per viewer) cap the open connections; 0 is no cap. Behind a load balancer\n"
           "every connection comes from its address: raise the second cap there.\n"
           "--web-port P also serves the browser viewer for phones and tablets on port P of\n"
           "the same address (0 picks a free one): the page over HTTP and the protocol over\n"
           "WebSockets (https and wss with --tls-cert/--tls-key). Prints a second line\n"
           "'web viewer at http://ADDR:P/#token=T' to open on the device.";
}

namespace {

std::uint16_t parsePort(const std::string& text, const std::string& option = "--port") {
    char* end = nullptr;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || value < 0 || value > 65535)
        throw InputError(option + " needs a number from 0 to 65535, not '" + text + "'");
    return static_cast<std::uint16_t>(value);
}

std::uint8_t parseViewerCodec(const std::string& text) {
    if (const auto codec = protocol::parseCodecWireName(text))
        return *codec;
    throw InputError("--viewer-codec needs one of raw zlib png jpeg fs fs-png ccc ccc-zlib, not '" +
                     text + "'");
}

int parseCap(const std::string& option, const std::string& text) {
    char* end = nullptr;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || value < 0 || value > 1000000)
        throw InputError(option + " needs a number from 0 (no cap) to 1000000, not '" + text + "'");
    return static_cast<int>(value);
}

std::uint8_t parseViewerSize(const std::string& text) {
    if (const auto mode = protocol::parseFrameSizeMode(text))
        return static_cast<std::uint8_t>(*mode);
    throw InputError("--viewer-size needs full, half or auto, not '" + text + "'");
}

} // namespace

ServerOptions ServerOptions::parse(const std::vector<std::string>& args) {
    ServerOptions o;
    std::string port, webPort, viewerCodec, viewerSize, maxConnections, maxPerAddress;
    CLI::App app("wvc-server");
    cli::configure(app);
    app.add_option("--listen", o.listen);
    app.add_option("--port", port);
    app.add_option("--web-port", webPort);
    app.add_option("--token", o.token);
    app.add_option("--tls-cert", o.tlsCert);
    app.add_option("--tls-key", o.tlsKey);
    app.add_option("--viewer-codec", viewerCodec);
    app.add_option("--viewer-size", viewerSize);
    app.add_option("--max-connections", maxConnections);
    app.add_option("--max-connections-per-address", maxPerAddress);
    std::string smoothing;
    app.add_option("--wall-smoothing", smoothing);
    app.add_option("study", o.studyDir);
    cli::Wording wording;
    wording.usage = usage();
    wording.unknownOption = "unknown option %s (see --help)";
    wording.extraArgument = "more than one study folder given: %s";
    if (!cli::parse(app, args, wording)) {
        o.help = true;
        return o;
    }
    if (app.count("--port"))
        o.port = parsePort(port);
    if (app.count("--web-port"))
        o.webPort = parsePort(webPort, "--web-port");
    if (app.count("--viewer-codec"))
        o.viewerCodec = parseViewerCodec(viewerCodec);
    if (app.count("--viewer-size"))
        o.viewerSize = parseViewerSize(viewerSize);
    if (app.count("--max-connections"))
        o.maxConnections = parseCap("--max-connections", maxConnections);
    if (app.count("--max-connections-per-address"))
        o.maxConnectionsPerAddress = parseCap("--max-connections-per-address", maxPerAddress);
    if (app.count("--wall-smoothing")) {
        const auto preset = parseWallSmoothingPreset(smoothing);
        if (!preset)
            throw InputError("--wall-smoothing needs off, low, standard or high, not '" +
                             smoothing + "'");
        o.wallSmoothing = *preset;
    }
    if (o.studyDir.empty())
        throw InputError("no study folder given (see --help)");
    if (o.tlsCert.empty() != o.tlsKey.empty())
        throw InputError("--tls-cert and --tls-key must be given together");
    if (o.token.size() > 256)
        throw InputError("--token is longer than 256 bytes");
    return o;
}

} // namespace wvc
