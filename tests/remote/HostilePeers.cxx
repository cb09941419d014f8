#include "HostilePeers.h"

#include "ServerProcess.h"

#include "wvc/protocol/MessageEncoder.h"

#include <arpa/inet.h>
#include <cerrno>
#include <chrono>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sstream>
#include <sys/socket.h>
#include <unistd.h>

namespace wvc::test {

using namespace protocol;

namespace {
double nowS() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}
} // namespace

int connectFrom(const std::string& source, std::uint16_t port, bool blocking) {
    const int fd =
        ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | (blocking ? 0 : SOCK_NONBLOCK), 0);
    if (fd < 0)
        return -1;
    sockaddr_in from{};
    from.sin_family = AF_INET;
    ::inet_pton(AF_INET, source.c_str(), &from.sin_addr);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(port);
    ::inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
    if (::bind(fd, reinterpret_cast<sockaddr*>(&from), sizeof from) != 0 ||
        (::connect(fd, reinterpret_cast<sockaddr*>(&to), sizeof to) != 0 && errno != EINPROGRESS)) {
        ::close(fd);
        return -1;
    }
    return fd;
}

bool sendAll(int fd, const std::vector<std::uint8_t>& bytes) {
    std::size_t at = 0;
    while (at < bytes.size()) {
        const ssize_t n = ::send(fd, bytes.data() + at, bytes.size() - at, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        at += static_cast<std::size_t>(n);
    }
    return true;
}

std::optional<Message> receive(int fd, MessageParser& parser, int timeoutMs) {
    const double end = nowS() + timeoutMs / 1000.0;
    std::vector<std::uint8_t> buffer(64 * 1024);
    while (nowS() < end) {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, std::max(1, int((end - nowS()) * 1000))) <= 0)
            continue;
        const ssize_t n = ::recv(fd, buffer.data(), buffer.size(), 0);
        if (n <= 0)
            return std::nullopt;
        ParseResult r = parser.feed(buffer.data(), static_cast<std::size_t>(n));
        if (!r.messages.empty())
            return std::move(r.messages.front()); // the first message is all a raw peer needs
        if (r.error)
            return std::nullopt;
    }
    return std::nullopt;
}

bool closedByPeer(int fd, int timeoutMs) {
    const double end = nowS() + timeoutMs / 1000.0;
    char buffer[4096];
    while (nowS() < end) {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, 50) <= 0)
            continue;
        const ssize_t n = ::recv(fd, buffer, sizeof buffer, MSG_DONTWAIT);
        if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR))
            return true;
    }
    return false;
}

bool RawSession::open(const std::string& source, std::uint16_t port, const std::string& token,
                      FrameSizeMode size) {
    rendering = connectFrom(source, port);
    if (rendering < 0)
        return false;
    Hello hello;
    hello.token = token;
    hello.codec = 0; // raw: the largest frames, the most to pile up
    hello.sizeMode = size;
    hello.clientName = "hostile";
    MessageParser parser(Sender::Server);
    if (!sendAll(rendering, MessageEncoder::encode(hello)))
        return false;
    std::optional<Message> w = receive(rendering, parser, 10000);
    if (!w || !std::holds_alternative<Welcome>(*w))
        return false;
    welcome = std::get<Welcome>(*w);
    command = connectFrom(source, port);
    MessageParser commandParser(Sender::Server);
    if (command < 0 ||
        !sendAll(command, MessageEncoder::encode(CommandHello{welcome.clientId, welcome.secret})))
        return false;
    std::optional<Message> cw = receive(command, commandParser, 10000);
    return cw && std::holds_alternative<CommandWelcome>(*cw);
}

bool RawSession::send(const Command& c) {
    return command >= 0 && sendAll(command, MessageEncoder::encode(c));
}

void RawSession::close() {
    for (int* fd : {&rendering, &command})
        if (*fd >= 0) {
            ::close(*fd);
            *fd = -1;
        }
}

Attack::Attack(std::function<void(const std::atomic<bool>&)> body)
    : thread_([this, body] { body(stop_); }) {}

void Attack::stop() {
    stop_ = true;
    if (thread_.joinable())
        thread_.join();
}

RssWatch::RssWatch(qint64 pid) : pid_(pid) {
    thread_ = std::thread([this] {
        while (!stop_) {
            const long kib = processRssKiB(pid_);
            if (kib > max_)
                max_ = kib;
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
    });
}

RssWatch::~RssWatch() {
    stop_ = true;
    thread_.join();
}

GoodClients::GoodClients(std::uint16_t port, const std::string& token, int count) {
    for (int i = 0; i < count; ++i) {
        clients_.push_back(std::make_unique<TestClient>());
        clients_.back()->connect(port, token, 3 /* jpeg */, FrameSizeMode::Half);
        direction_.push_back(1);
        waiting_.emplace_back();
    }
}

void GoodClients::ask(std::size_t i) {
    waiting_[i].push_back(clients_[i]->send(play(2, static_cast<std::int8_t>(direction_[i]))));
}

double GoodClients::fps(double seconds) {
    for (std::size_t i = 0; i < clients_.size(); ++i)
        while (waiting_[i].size() < 2)
            ask(i);
    const double start = nowS();
    std::size_t frames = 0;
    while (nowS() - start < seconds) {
        for (std::size_t i = 0; i < clients_.size(); ++i) {
            CommandDone done;
            frames += clients_[i]->collect(waiting_[i].front(), &done, 30000).size();
            waiting_[i].pop_front();
            if (done.atEnd)
                direction_[i] = -done.direction;
            ask(i);
        }
    }
    return frames / (nowS() - start);
}

double UnderAttack::baseline() const {
    double sum = 0;
    for (double v : without)
        sum += v;
    return without.empty() ? 0.0 : sum / without.size();
}

double UnderAttack::during() const {
    double sum = 0;
    for (double v : with)
        sum += v;
    return with.empty() ? 0.0 : sum / with.size();
}

std::string UnderAttack::describe() const {
    std::ostringstream s;
    s << "good clients: fps without the attack";
    for (double v : without)
        s << " " << v;
    s << ", with it";
    for (double v : with)
        s << " " << v;
    s << " (kept " << kept() * 100 << " %); server RSS " << rssBeforeKiB / 1024
      << " MiB before, at most " << rssMaxKiB / 1024 << " MiB during";
    return s.str();
}

UnderAttack measureUnderAttack(GoodClients& good, qint64 serverPid,
                               const std::function<void(const std::atomic<bool>&)>& attack,
                               double windowS, double settleS, int rounds) {
    UnderAttack r;
    good.fps(0.5); // warm up: the pipeline is full from here on
    r.rssBeforeKiB = processRssKiB(serverPid);
    RssWatch watch(serverPid);
    for (int round = 0; round < rounds; ++round) {
        r.without.push_back(good.fps(windowS));
        Attack running(attack);
        good.fps(settleS);
        r.with.push_back(good.fps(windowS));
        running.stop();
    }
    r.without.push_back(good.fps(windowS));
    r.rssMaxKiB = watch.maxKiB();
    return r;
}

} // namespace wvc::test
