#include "wvc/pacs/LocalOrthanc.h"

#include "wvc/core/Error.h"

#include <nlohmann/json.hpp>

#include <arpa/inet.h>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <netinet/in.h>
#include <spawn.h>
#include <sstream>
#include <sys/socket.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace wvc::pacs {

namespace fs = std::filesystem;

namespace {

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string makeFolder(const std::string& parent) {
    std::string base = parent;
    if (base.empty()) {
        const char* tmp = std::getenv("TMPDIR");
        base = tmp && *tmp ? tmp : "/tmp";
    }
    fs::create_directories(base);
    std::string pattern = base + "/wvc-orthanc-XXXXXX";
    if (!::mkdtemp(pattern.data()))
        throw IoError("cannot create a folder for Orthanc under " + base);
    return pattern;
}

bool exited(int pid, int* status) {
    return ::waitpid(pid, status, WNOHANG) == pid;
}

} // namespace

int LocalOrthanc::freePort() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof addr;
    if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
        if (fd >= 0)
            ::close(fd);
        throw IoError("cannot find a free port on 127.0.0.1");
    }
    ::close(fd);
    return ntohs(addr.sin_port);
}

std::string LocalOrthanc::executable() {
    if (const char* e = std::getenv("WVC_ORTHANC"); e && *e)
        return e;
    std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
    path += ":/usr/sbin:/usr/local/sbin";
    std::istringstream dirs(path);
    for (std::string dir; std::getline(dirs, dir, ':');)
        if (!dir.empty() && ::access((dir + "/Orthanc").c_str(), X_OK) == 0)
            return dir + "/Orthanc";
    return {};
}

LocalOrthanc::LocalOrthanc(LocalOrthancOptions options) : options_(std::move(options)) {
    if (executable().empty())
        throw Error(Error::Kind::Internal,
                    "Orthanc is not installed (Debian package orthanc; scripts/install-deps.sh)");
    folder_ = makeFolder(options_.parentFolder);
    if (options_.wvcMovePort == 0)
        options_.wvcMovePort = freePort();
    // A free port can be taken by another process between freePort() and Orthanc's bind (tests
    // run in parallel): then Orthanc exits saying so, and it starts again on other ports.
    constexpr int kAttempts = 3;
    for (int attempt = 1;; ++attempt) {
        dicomPort_ = freePort();
        httpPort_ = freePort();
        writeConfiguration();
        try {
            start();
            return;
        } catch (const Error&) {
            if (attempt == kAttempts || logTail().find("already in use") == std::string::npos)
                throw;
            std::error_code ec;
            fs::remove(folder_ + "/orthanc.log", ec); // the next attempt's log alone
        }
    }
}

LocalOrthanc::~LocalOrthanc() {
    try {
        stop();
    } catch (...) {
    }
    std::error_code ec;
    if (!std::getenv("WVC_KEEP_TEST_TMP"))
        fs::remove_all(folder_, ec);
}

void LocalOrthanc::writeConfiguration() {
    fs::create_directories(folder_ + "/storage");
    const nlohmann::json config = {
        {"Name", "wvc-test"},
        {"StorageDirectory", folder_ + "/storage"},
        {"IndexDirectory", folder_ + "/storage"},
        {"HttpPort", httpPort_},
        {"DicomPort", dicomPort_},
        {"DicomAet", options_.aeTitle},
        {"RemoteAccessAllowed", false},
        {"AuthenticationEnabled", false},
        {"DicomCheckCalledAet", true},
        {"DicomAlwaysAllowEcho", false},
        {"DicomAlwaysAllowStore", false},
        {"DicomCheckModalityHost", true},
        {"DicomModalities", {{"wvc", {options_.wvcAeTitle, "127.0.0.1", options_.wvcMovePort}}}},
        {"Plugins", nlohmann::json::array()},
        {"StorageCompression", false},
        {"MaximumStorageCacheSize", 0}, // every read comes from the storage folder
        {"HttpCompressionEnabled", false},
        {"SaveJobs", false}};
    std::ofstream(folder_ + "/orthanc.json") << config.dump(2) << "\n";
}

void LocalOrthanc::start() {
    if (running())
        return;
    const std::string exe = executable(), config = folder_ + "/orthanc.json",
                      log = folder_ + "/orthanc.log";
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e)
        if (std::string(*e).rfind("TCP_NODELAY=", 0) != 0)
            env.emplace_back(*e);
    if (options_.tcpNoDelay)
        env.emplace_back("TCP_NODELAY=1");
    std::vector<char*> envp,
        argv{const_cast<char*>(exe.c_str()), const_cast<char*>(config.c_str()), nullptr};
    for (std::string& e : env)
        envp.push_back(e.data());
    envp.push_back(nullptr);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0)
        throw Error(Error::Kind::Internal, "cannot start " + exe);
    pid_ = pid;
    waitUntilUp();
}

void LocalOrthanc::waitUntilUp() {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (std::chrono::steady_clock::now() < deadline) {
        int status = 0;
        if (exited(pid_, &status)) {
            pid_ = -1;
            throw Error(Error::Kind::Internal, "Orthanc exited at start: " + logTail());
        }
        try {
            OrthancRest probe(httpPort_, 2);
            if (probe.get("/system").status == 200)
                return;
        } catch (const IoError&) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    stop();
    throw Error(Error::Kind::Internal, "Orthanc did not come up within 30 s: " + logTail());
}

void LocalOrthanc::stop() {
    if (!running())
        return;
    rest_.reset();
    ::kill(pid_, SIGCONT); // a paused Orthanc cannot act on SIGTERM
    ::kill(pid_, SIGTERM);
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
    while (!exited(pid_, &status)) {
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, &status, 0);
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    pid_ = -1;
}

void LocalOrthanc::pause() {
    if (running())
        ::kill(pid_, SIGSTOP);
}

void LocalOrthanc::resume() {
    if (running())
        ::kill(pid_, SIGCONT);
}

std::string LocalOrthanc::logTail() const {
    const std::string log = readFile(folder_ + "/orthanc.log");
    return log.size() > 2000 ? log.substr(log.size() - 2000) : log;
}

OrthancRest& LocalOrthanc::rest() {
    if (!rest_)
        rest_ = std::make_unique<OrthancRest>(httpPort_);
    return *rest_;
}

std::vector<std::string> LocalOrthanc::upload(const std::vector<std::string>& files) {
    std::vector<std::string> ids;
    for (const std::string& f : files) {
        const HttpAnswer a = rest().post("/instances", readFile(f), "application/dicom");
        if (a.status != 200)
            throw IoError("Orthanc refused " + f + " (HTTP " + std::to_string(a.status) + ": " +
                          a.body.substr(0, 200) + ")");
        ids.push_back(nlohmann::json::parse(a.body).at("ID").get<std::string>());
    }
    return ids;
}

std::string LocalOrthanc::seriesId(const std::string& seriesUid) {
    const HttpAnswer a = rest().post("/tools/lookup", seriesUid, "text/plain");
    if (a.status != 200)
        return {};
    for (const auto& hit : nlohmann::json::parse(a.body))
        if (hit.value("Type", "") == "Series")
            return hit.value("ID", "");
    return {};
}

std::string LocalOrthanc::seriesOfInstance(const std::string& instanceId) {
    const HttpAnswer a = rest().get("/instances/" + instanceId);
    return a.status == 200 ? nlohmann::json::parse(a.body).value("ParentSeries", "") : "";
}

std::string LocalOrthanc::seriesUid(const std::string& seriesId) {
    const HttpAnswer a = rest().get("/series/" + seriesId);
    if (a.status != 200)
        return {};
    return nlohmann::json::parse(a.body)["MainDicomTags"].value("SeriesInstanceUID", "");
}

std::vector<std::string> LocalOrthanc::instancesOf(const std::string& seriesId) {
    const HttpAnswer a = rest().get("/series/" + seriesId);
    if (a.status != 200)
        return {};
    return nlohmann::json::parse(a.body).at("Instances").get<std::vector<std::string>>();
}

std::string LocalOrthanc::storagePath(const std::string& instanceId) {
    const HttpAnswer a = rest().get("/instances/" + instanceId + "/attachments/dicom/info");
    if (a.status != 200)
        throw IoError("Orthanc has no instance " + instanceId);
    const std::string uuid = nlohmann::json::parse(a.body).at("Uuid").get<std::string>();
    return folder_ + "/storage/" + uuid.substr(0, 2) + "/" + uuid.substr(2, 2) + "/" + uuid;
}

} // namespace wvc::pacs
