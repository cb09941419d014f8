/// @file test_server_options.cxx
/// @brief wvc-server's command line: every option, and each mistake in its own words.

#include "ParseError.h"
#include "ServerOptions.h"

#include "wvc/protocol/Wire.h"

#include <gtest/gtest.h>

namespace {

using wvc::ServerOptions;

std::string serverErrorOf(const std::vector<std::string>& args) {
    return wvc::test::parseError(ServerOptions::parse, args);
}

TEST(ServerOptions, EveryOptionIsParsed) {
    const ServerOptions o = ServerOptions::parse({"--listen", "0.0.0.0",
                                                  "study",    "--port",
                                                  "4242",     "--token",
                                                  "secret",   "--tls-cert",
                                                  "c.pem",    "--tls-key",
                                                  "k.pem",    "--viewer-codec",
                                                  "png",      "--viewer-size",
                                                  "half",     "--max-connections",
                                                  "500",      "--max-connections-per-address",
                                                  "0",        "--wall-smoothing",
                                                  "high",     "--web-port",
                                                  "8443"});
    EXPECT_EQ(o.studyDir, "study");
    EXPECT_EQ(o.listen, "0.0.0.0");
    EXPECT_EQ(o.port, 4242);
    EXPECT_EQ(o.token, "secret");
    EXPECT_EQ(o.tlsCert, "c.pem");
    EXPECT_EQ(o.tlsKey, "k.pem");
    EXPECT_EQ(o.viewerCodec, wvc::protocol::parseCodecWireName("png"));
    EXPECT_EQ(o.viewerSize, static_cast<std::uint8_t>(*wvc::protocol::parseFrameSizeMode("half")));
    EXPECT_EQ(o.maxConnections, 500);
    EXPECT_EQ(o.maxConnectionsPerAddress, 0);
    EXPECT_EQ(o.wallSmoothing, wvc::WallSmoothingPreset::High);
    EXPECT_EQ(o.webPort, 8443);
    EXPECT_FALSE(o.help);
}

TEST(ServerOptions, Defaults) {
    const ServerOptions o = ServerOptions::parse({"study"});
    EXPECT_EQ(o.listen, "127.0.0.1");
    EXPECT_EQ(o.port, 0);
    EXPECT_EQ(o.token, "");
    EXPECT_FALSE(o.viewerCodec);
    EXPECT_FALSE(o.viewerSize);
    EXPECT_FALSE(o.maxConnections); // the server's own defaults (ServerLimits) hold
    EXPECT_FALSE(o.maxConnectionsPerAddress);
    EXPECT_EQ(o.wallSmoothing, wvc::WallSmoothingPreset::Standard);
    EXPECT_FALSE(o.webPort); // no browser viewer unless asked for
}

TEST(ServerOptions, HelpPrintsTheUsage) {
    testing::internal::CaptureStdout();
    EXPECT_TRUE(ServerOptions::parse({"-h"}).help);
    EXPECT_EQ(testing::internal::GetCapturedStdout(), std::string(ServerOptions::usage()) + "\n");
}

TEST(ServerOptions, MistakesInItsOwnWords) {
    EXPECT_EQ(serverErrorOf({"study", "--port"}), "--port needs a value");
    EXPECT_EQ(serverErrorOf({"study", "--bogus"}), "unknown option --bogus (see --help)");
    EXPECT_EQ(serverErrorOf({"a", "b"}), "more than one study folder given: b");
    EXPECT_EQ(serverErrorOf({}), "no study folder given (see --help)");
    EXPECT_EQ(serverErrorOf({"s", "--port", "70000"}),
              "--port needs a number from 0 to 65535, not '70000'");
    EXPECT_EQ(serverErrorOf({"s", "--web-port", "x"}),
              "--web-port needs a number from 0 to 65535, not 'x'");
    EXPECT_EQ(serverErrorOf({"s", "--viewer-codec", "gif"}),
              "--viewer-codec needs one of raw zlib png jpeg fs fs-png ccc ccc-zlib, not 'gif'");
    EXPECT_EQ(serverErrorOf({"s", "--viewer-size", "big"}),
              "--viewer-size needs full, half or auto, not 'big'");
    EXPECT_EQ(serverErrorOf({"s", "--wall-smoothing", "medium"}),
              "--wall-smoothing needs off, low, standard or high, not 'medium'");
    EXPECT_EQ(serverErrorOf({"s", "--tls-cert", "c.pem"}),
              "--tls-cert and --tls-key must be given together");
    EXPECT_EQ(serverErrorOf({"s", "--token", std::string(257, 't')}),
              "--token is longer than 256 bytes");
    EXPECT_EQ(serverErrorOf({"s", "--max-connections", "-3"}),
              "--max-connections needs a number from 0 (no cap) to 1000000, not '-3'");
    EXPECT_EQ(serverErrorOf({"s", "--max-connections-per-address", "x"}),
              "--max-connections-per-address needs a number from 0 (no cap) to 1000000, not 'x'");
}

} // namespace
