// The browser viewer's port (ServerConfig::webPort): the page's files over HTTP, the
// protocol's two channels over WebSockets (the same handshake, frames, tokens and viewer
// table as TCP), and the hostile-input limits on that port: the handshake timeout, the
// largest message, the per-address cap, a slow or oversized request head, another site's page.
#include "ServerTestSupport.h"

#include "wvc/protocol/MessageEncoder.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QProcess>
#include <QSslConfiguration>
#include <QTcpSocket>
#include <QTimer>
#include <QWebSocket>

#include <gtest/gtest.h>

#include <deque>
#include <filesystem>

using namespace wvc;
using namespace wvc::protocol;
using namespace wvc::test;

namespace {

/// @brief A StreamServer with a web port on its own network thread (the fake source).
class WebServer {
public:
    explicit WebServer(ServerLimits limits = ServerFixture::testLimits(),
                       const std::string& tlsCert = "", const std::string& tlsKey = "") {
        auto stats = std::make_shared<FakeStats>();
        worker_ = std::make_unique<RenderWorker>(
            [stats] { return std::make_unique<FakeFrameSource>(60, stats); });
        thread_.start();
        anchor_ = new QObject;
        anchor_->moveToThread(&thread_);
        ServerConfig config;
        config.limits = limits;
        config.webPort = 0;
        config.token = "right-token";
        config.tlsCertPath = tlsCert;
        config.tlsKeyPath = tlsKey;
        config.log = [](const std::string&) {};
        QMetaObject::invokeMethod(
            anchor_,
            [this, config] {
                server_ = new StreamServer(config, *worker_);
                server_->start();
            },
            Qt::BlockingQueuedConnection);
    }
    ~WebServer() {
        QMetaObject::invokeMethod(
            anchor_, [this] { delete server_; }, Qt::BlockingQueuedConnection);
        worker_.reset();
        QMetaObject::invokeMethod(
            anchor_, [this] { delete anchor_; }, Qt::BlockingQueuedConnection);
        thread_.quit();
        thread_.wait();
    }
    StreamServer& server() { return *server_; }
    std::uint16_t webPort() const { return server_->webPort(); }

private:
    std::unique_ptr<RenderWorker> worker_;
    QThread thread_;
    QObject* anchor_ = nullptr;
    StreamServer* server_ = nullptr;
};

/// Runs this thread's event loop until `done()` or `timeoutMs`.
template <class F> bool waitFor(F done, int timeoutMs) {
    QElapsedTimer timer;
    timer.start();
    while (!done() && timer.elapsed() < timeoutMs) {
        QEventLoop loop;
        QTimer::singleShot(10, &loop, &QEventLoop::quit);
        loop.exec();
    }
    return done();
}

/// @brief One WebSocket speaking the protocol, as the page does.
class WebChannel {
public:
    /// `origin`: the Origin header a browser page sends (none by default, as a native client).
    explicit WebChannel(const QString& origin = {}) : socket_(origin) {
        QObject::connect(&socket_, &QWebSocket::sslErrors,
                         [this](const QList<QSslError>& errors) { sslErrors_ = errors; });
        QObject::connect(&socket_, &QWebSocket::binaryMessageReceived, [this](const QByteArray& m) {
            ParseResult r = parser_.feed(reinterpret_cast<const std::uint8_t*>(m.constData()),
                                         static_cast<std::size_t>(m.size()));
            for (Message& message : r.messages)
                inbox_.push_back(std::move(message));
        });
        QObject::connect(&socket_, &QWebSocket::disconnected, [this] { closed_ = true; });
    }
    /// `ca`: wss, verifying the server against these certificates.
    bool open(std::uint16_t port, const QList<QSslCertificate>& ca = {}) {
        if (!ca.isEmpty()) {
            QSslConfiguration tls = QSslConfiguration::defaultConfiguration();
            tls.setCaCertificates(ca);
            socket_.setSslConfiguration(tls);
        }
        socket_.open(
            QUrl(QString("%1://127.0.0.1:%2/socket").arg(ca.isEmpty() ? "ws" : "wss").arg(port)));
        return waitFor([this] { return opened() || closed_; }, 5000) && opened();
    }
    bool opened() const { return socket_.state() == QAbstractSocket::ConnectedState; }
    void send(const Message& message) {
        const std::vector<std::uint8_t> bytes = MessageEncoder::encode(message);
        socket_.sendBinaryMessage(
            QByteArray(reinterpret_cast<const char*>(bytes.data()), int(bytes.size())));
    }
    std::optional<Message> next(int timeoutMs = 5000) {
        waitFor([this] { return !inbox_.empty() || closed_; }, timeoutMs);
        if (inbox_.empty())
            return std::nullopt;
        Message m = std::move(inbox_.front());
        inbox_.pop_front();
        return m;
    }
    bool waitClosed(int timeoutMs) {
        return waitFor([this] { return closed_; }, timeoutMs);
    }
    QWebSocket& socket() { return socket_; }
    const QList<QSslError>& sslErrors() const { return sslErrors_; }

private:
    QWebSocket socket_;
    QList<QSslError> sslErrors_;
    MessageParser parser_{Sender::Server};
    std::deque<Message> inbox_;
    bool closed_ = false;
};

Hello helloWith(const std::string& token) {
    Hello hello;
    hello.token = token;
    hello.codec = 0;
    hello.clientName = "test web viewer";
    return hello;
}

/// The whole response to `request` on a raw TCP connection to the web port.
std::string httpExchange(std::uint16_t port, const std::string& request, int timeoutMs = 5000) {
    QTcpSocket socket;
    socket.connectToHost("127.0.0.1", port);
    if (!socket.waitForConnected(5000))
        return "";
    socket.write(request.data(), static_cast<qint64>(request.size()));
    QByteArray reply;
    QElapsedTimer timer;
    timer.start();
    while (socket.state() == QAbstractSocket::ConnectedState && timer.elapsed() < timeoutMs) {
        socket.waitForReadyRead(100);
        reply += socket.readAll();
    }
    reply += socket.readAll();
    return reply.toStdString();
}

} // namespace

TEST(ServerWeb, PrintsTheViewerLinkWithTheTokenInTheFragment) {
    WebServer web;
    ASSERT_NE(web.webPort(), 0);
    EXPECT_NE(web.webPort(), web.server().port());
    EXPECT_EQ(web.server().webViewerLine(),
              "web viewer at http://127.0.0.1:" + std::to_string(web.webPort()) +
                  "/#token=right-token");
}

TEST(ServerWeb, ServesThePageItsModulesAndNothingElse) {
    WebServer web;
    const std::string page = httpExchange(web.webPort(), "GET / HTTP/1.1\r\nHost: x\r\n\r\n");
    EXPECT_EQ(page.rfind("HTTP/1.1 200 OK\r\n", 0), 0u) << page.substr(0, 200);
    EXPECT_NE(page.find("Content-Type: text/html; charset=utf-8"), std::string::npos);
    EXPECT_NE(page.find("Content-Security-Policy: default-src 'self'"), std::string::npos);
    EXPECT_NE(page.find("<script type=\"module\" src=\"main.js\"></script>"), std::string::npos);
    for (const char* module : {"main.js", "protocol.js", "session.js", "view.js", "overlay.js",
                               "frames.js", "connection.js"}) {
        const std::string reply = httpExchange(
            web.webPort(), std::string("GET /") + module + "?v=1 HTTP/1.1\r\nHost: x\r\n\r\n");
        EXPECT_EQ(reply.rfind("HTTP/1.1 200 OK\r\n", 0), 0u) << module;
        EXPECT_NE(reply.find("Content-Type: text/javascript"), std::string::npos) << module;
    }
    EXPECT_EQ(httpExchange(web.webPort(), "GET /../CMakeLists.txt HTTP/1.1\r\n\r\n")
                  .rfind("HTTP/1.1 404", 0),
              0u);
    EXPECT_EQ(httpExchange(web.webPort(), "GET /web.qrc HTTP/1.1\r\n\r\n").rfind("HTTP/1.1 404", 0),
              0u);
    EXPECT_EQ(httpExchange(web.webPort(), "POST / HTTP/1.1\r\n\r\n").rfind("HTTP/1.1 405", 0), 0u);
    EXPECT_EQ(httpExchange(web.webPort(), "hello\r\n\r\n").rfind("HTTP/1.1 400", 0), 0u);
    const std::string head = httpExchange(web.webPort(), "HEAD /viewer.css HTTP/1.1\r\n\r\n");
    EXPECT_EQ(head.rfind("HTTP/1.1 200 OK\r\n", 0), 0u);
    EXPECT_EQ(head.substr(head.find("\r\n\r\n") + 4), "") << "HEAD has no body";
}

TEST(ServerWeb, BothChannelsOverWebSocketsShowInTheViewerTable) {
    WebServer web;
    WebChannel rendering;
    ASSERT_TRUE(rendering.open(web.webPort()));
    rendering.send(helloWith("right-token"));
    const std::optional<Message> welcome = rendering.next();
    ASSERT_TRUE(welcome && std::holds_alternative<Welcome>(*welcome));
    const Welcome& w = std::get<Welcome>(*welcome);
    WebChannel command;
    ASSERT_TRUE(command.open(web.webPort()));
    command.send(CommandHello{w.clientId, w.secret});
    const std::optional<Message> commandWelcome = command.next();
    ASSERT_TRUE(commandWelcome && std::holds_alternative<CommandWelcome>(*commandWelcome));
    Command refresh = simple(CommandKind::Refresh);
    refresh.seq = 1;
    command.send(refresh);
    Command series = play(5, 1);
    series.seq = 2;
    command.send(series);
    std::vector<Frame> frames;
    int dones = 0;
    while (dones < 2) {
        const std::optional<Message> m = rendering.next(10000);
        ASSERT_TRUE(m) << "no CommandDone for the refresh and the play";
        if (const auto* f = std::get_if<Frame>(&*m))
            frames.push_back(*f);
        dones += std::holds_alternative<CommandDone>(*m) ? 1 : 0;
    }
    ASSERT_EQ(frames.size(), 6u); // the connect frame and a series of five
    for (std::size_t i = 0; i < frames.size(); ++i)
        EXPECT_EQ(frames[i].frameIndex, i + 1);
    EXPECT_EQ(frames[0].commandSeq, 1u);
    EXPECT_EQ(rawRed(frames[5]), 5); // the fake source paints the camera index
    const std::vector<ViewerStatus> viewers = web.server().viewers();
    ASSERT_EQ(viewers.size(), 1u);
    EXPECT_EQ(viewers[0].clientId, w.clientId);
    EXPECT_EQ(viewers[0].name, "test web viewer");
    EXPECT_EQ(viewers[0].framesSent, 6u);
    EXPECT_EQ(viewers[0].peer.rfind("127.0.0.1:", 0), 0u);
}

TEST(ServerWeb, WrongTokenIsRefusedOverTheWebSocket) {
    WebServer web;
    WebChannel rendering;
    ASSERT_TRUE(rendering.open(web.webPort()));
    rendering.send(helloWith("wrong-token"));
    const std::optional<Message> m = rendering.next();
    ASSERT_TRUE(m && std::holds_alternative<Refusal>(*m));
    EXPECT_EQ(std::get<Refusal>(*m).reason, RefusalReason::BadToken);
    EXPECT_TRUE(rendering.waitClosed(5000));
    EXPECT_TRUE(web.server().viewers().empty());
}

TEST(ServerWeb, NoHelloWithinTheHandshakeTimeoutIsRefused) {
    WebServer web; // testLimits: 1.5 s
    WebChannel silent;
    ASSERT_TRUE(silent.open(web.webPort()));
    const std::optional<Message> m = silent.next(6000);
    ASSERT_TRUE(m && std::holds_alternative<Refusal>(*m));
    EXPECT_EQ(std::get<Refusal>(*m).reason, RefusalReason::Timeout);
}

TEST(ServerWeb, AMessageOverTheLargestCommandClosesTheSocketUnbuffered) {
    WebServer web;
    WebChannel big;
    ASSERT_TRUE(big.open(web.webPort()));
    big.socket().sendBinaryMessage(QByteArray(70 * 1024, 'x'));
    EXPECT_TRUE(big.waitClosed(5000));
    EXPECT_EQ(big.socket().closeCode(), QWebSocketProtocol::CloseCodeTooMuchData);
}

TEST(ServerWeb, BytesThatAreNoProtocolMessageAreAProtocolViolation) {
    WebServer web;
    WebChannel text;
    ASSERT_TRUE(text.open(web.webPort()));
    text.socket().sendTextMessage("GET /index.html");
    const std::optional<Message> m = text.next();
    ASSERT_TRUE(m && std::holds_alternative<Refusal>(*m));
    EXPECT_EQ(std::get<Refusal>(*m).reason, RefusalReason::ProtocolViolation);
}

TEST(ServerWeb, AnotherSitesPageMayNotOpenTheSocket) {
    WebServer web;
    WebChannel foreign("http://elsewhere.example");
    EXPECT_FALSE(foreign.open(web.webPort()));
    WebChannel own(QString("http://127.0.0.1:%1").arg(web.webPort()));
    EXPECT_TRUE(own.open(web.webPort())); // the page the server itself served
    const std::string reply = httpExchange(
        web.webPort(), "GET /socket HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\n"
                       "Connection: Upgrade\r\nOrigin: http://elsewhere.example\r\n"
                       "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                       "Sec-WebSocket-Version: 13\r\n\r\n");
    EXPECT_EQ(reply.rfind("HTTP/1.1 403", 0), 0u) << reply.substr(0, 100);
}

TEST(ServerWeb, ASlowOrOversizedRequestHeadIsAnswered) {
    WebServer web; // handshake timeout 1.5 s
    QElapsedTimer timer;
    timer.start();
    const std::string slow = httpExchange(web.webPort(), "GET / HTTP/1.1\r\nHost: x\r\n", 6000);
    EXPECT_EQ(slow.rfind("HTTP/1.1 408", 0), 0u) << slow.substr(0, 100);
    EXPECT_LT(timer.elapsed(), 4000);
    const std::string huge =
        httpExchange(web.webPort(), "GET / HTTP/1.1\r\nX: " + std::string(9000, 'a') + "\r\n\r\n");
    EXPECT_EQ(huge.rfind("HTTP/1.1 431", 0), 0u) << huge.substr(0, 100);
}

TEST(ServerWeb, ThePerAddressCapCountsTheWebPortToo) {
    ServerLimits limits = ServerFixture::testLimits();
    limits.admission.maxConnectionsPerAddress = 2;
    WebServer web(limits);
    RawChannel tcp; // one of the two places, on the TCP port
    ASSERT_TRUE(tcp.connectTo(web.server().port()));
    WebChannel first;
    ASSERT_TRUE(first.open(web.webPort()));
    const std::string third = httpExchange(web.webPort(), "GET / HTTP/1.1\r\n\r\n");
    EXPECT_EQ(third.rfind("HTTP/1.1 503", 0), 0u) << third.substr(0, 100);
}

TEST(ServerWeb, WithTlsThePageIsHttpsAndTheChannelsWss) {
    const std::string dir = (std::filesystem::temp_directory_path() /
                             ("wvc-web-tls-" + std::to_string(QCoreApplication::applicationPid())))
                                .string();
    std::filesystem::create_directories(dir);
    const std::string cert = dir + "/cert.pem", key = dir + "/key.pem";
    QProcess openssl;
    openssl.start("openssl",
                  {"req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "1", "-subj",
                   "/CN=127.0.0.1", "-addext", "subjectAltName=IP:127.0.0.1", "-keyout",
                   QString::fromStdString(key), "-out", QString::fromStdString(cert)});
    if (!openssl.waitForFinished(30000) || openssl.exitCode() != 0)
        GTEST_SKIP() << "openssl could not make a test certificate";
    QFile pem(QString::fromStdString(cert));
    ASSERT_TRUE(pem.open(QIODevice::ReadOnly));
    const QList<QSslCertificate> ca = QSslCertificate::fromData(pem.readAll());
    WebServer web(ServerFixture::testLimits(), cert, key);
    EXPECT_EQ(web.server().webViewerLine().rfind("web viewer at https://127.0.0.1:", 0), 0u);
    // The page over https, verified against the server's certificate.
    QSslSocket https;
    QSslConfiguration tls = QSslConfiguration::defaultConfiguration();
    tls.setCaCertificates(ca);
    https.setSslConfiguration(tls);
    https.connectToHostEncrypted("127.0.0.1", web.webPort());
    ASSERT_TRUE(https.waitForEncrypted(5000)) << https.errorString().toStdString();
    https.write("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
    QByteArray page;
    while (https.waitForReadyRead(2000))
        page += https.readAll();
    EXPECT_TRUE(page.startsWith("HTTP/1.1 200 OK\r\n")) << page.left(100).toStdString();
    EXPECT_TRUE(page.contains("main.js"));
    // Both channels over wss, more frames than the send limit of 3.
    WebChannel rendering, command;
    ASSERT_TRUE(rendering.open(web.webPort(), ca));
    EXPECT_TRUE(rendering.sslErrors().isEmpty());
    rendering.send(helloWith("right-token"));
    const std::optional<Message> welcome = rendering.next();
    ASSERT_TRUE(welcome && std::holds_alternative<Welcome>(*welcome));
    ASSERT_TRUE(command.open(web.webPort(), ca));
    command.send(
        CommandHello{std::get<Welcome>(*welcome).clientId, std::get<Welcome>(*welcome).secret});
    ASSERT_TRUE(command.next());
    Command series = play(12, 1);
    series.seq = 1;
    command.send(series);
    int frames = 0;
    for (std::optional<Message> m = rendering.next(10000);
         m && !std::holds_alternative<CommandDone>(*m); m = rendering.next(10000))
        frames += std::holds_alternative<Frame>(*m) ? 1 : 0;
    EXPECT_EQ(frames, 12);
    // Plain HTTP to the TLS port gets no page.
    EXPECT_EQ(httpExchange(web.webPort(), "GET / HTTP/1.1\r\n\r\n", 2000).find("200 OK"),
              std::string::npos);
    std::filesystem::remove_all(dir);
}
