// Writes the fuzz seed corpus: one file per kind of message (each prefixed with the fuzz
// target's control byte), for both senders. Usage: make_seed_corpus OUT_DIR
#include "wvc/protocol/MessageEncoder.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

using namespace wvc::protocol;

namespace {

void write(const std::filesystem::path& dir, const std::string& name, std::uint8_t control,
           const std::vector<Message>& messages) {
    std::vector<std::uint8_t> bytes{control};
    for (const Message& m : messages)
        MessageEncoder::encodeInto(m, bytes);
    std::ofstream out(dir / name, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
}

std::vector<Message> clientMessages() {
    Hello hello;
    hello.token = "0123456789abcdef";
    hello.clientName = "seed";
    std::vector<Message> all = {hello, CommandHello{7, Secret{1, 2, 3}}, KeepAlive{}};
    for (std::uint8_t k = kFirstCommandKind; k <= kLastCommandKind; ++k) {
        Command c;
        c.kind = static_cast<CommandKind>(k);
        if (std::string(commandKindName(c.kind)) == "unknown") // a number kept for another use
            continue;
        c.seq = k;
        if (c.kind == CommandKind::Direction)
            c.direction = -1;
        if (c.kind == CommandKind::SeriesLength)
            c.seriesLength = 5;
        if (c.kind == CommandKind::RotateDrag || c.kind == CommandKind::ZoomDrag)
            c.pen = {{85, 415}, {110, 280}, {247, 130}, {383, 115}};
        all.push_back(c);
    }
    return all;
}

std::vector<Message> serverMessages() {
    Welcome w;
    w.clientId = 3;
    w.studyName = "seed";
    Frame f;
    f.image.assign(300, 7);
    f.vector.assign(20, 1);
    f.seriesPos = 2;
    f.seriesCount = 5;
    f.flags = kFrameHasPen;
    return {w,
            Refusal{RefusalReason::BadToken, "wrong token"},
            CommandWelcome{3},
            f,
            CommandDone{},
            ErrorReport{ErrorCode::RenderFailed, 1, "x"},
            KeepAlive{}};
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: make_seed_corpus OUT_DIR\n";
        return 2;
    }
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    const std::vector<Message> client = clientMessages();
    const std::vector<Message> server = serverMessages();
    for (std::size_t i = 0; i < client.size(); ++i)
        write(dir, "client-" + std::to_string(i), 0, {client[i]});
    for (std::size_t i = 0; i < server.size(); ++i)
        write(dir, "server-" + std::to_string(i), 1, {server[i]});
    write(dir, "client-all-bytewise", 0, client);
    write(dir, "client-all-chunked", 2 * 20, client);
    write(dir, "server-all-chunked", 1 + 2 * 3, server);
    return 0;
}
