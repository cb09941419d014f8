#include "ServerProcess.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QRegularExpression>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace wvc::test {

namespace {
std::string env(const char* name) {
    const char* v = std::getenv(name);
    return v ? v : "";
}
} // namespace

std::string smallStudyDir() {
    const std::filesystem::path bin = env("WVC_BIN_DIR");
    const std::filesystem::path study = bin.parent_path() / "test-data" / "small-study";
    return std::filesystem::exists(study / "study.json") ? study.string() : "";
}

std::string scratchDir(const std::string& name) {
    std::filesystem::path root = env("WVC_TEST_TMP");
    if (root.empty())
        root = std::filesystem::temp_directory_path();
    const std::filesystem::path dir =
        root / ("remote-" + name + "-" + std::to_string(QCoreApplication::applicationPid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

int scaledMs(int ms) {
    const std::string text = env("WVC_TEST_TIME_SCALE");
    const double scale = text.empty() ? 1.0 : std::atof(text.c_str());
    return scale > 1.0 ? static_cast<int>(ms * scale) : ms;
}

ServerProcess::ServerProcess(const std::string& study, const std::vector<std::string>& args,
                             const std::string& scratch) {
    stderrPath_ = (std::filesystem::path(scratch) / "server-stderr.txt").string();
    process_.setStandardErrorFile(QString::fromStdString(stderrPath_));
    QStringList list{QString::fromStdString(study)};
    for (const std::string& a : args)
        list << QString::fromStdString(a);
    const std::string program = (std::filesystem::path(env("WVC_BIN_DIR")) / "wvc-server").string();
    process_.start(QString::fromStdString(program), list);
    if (!process_.waitForStarted(scaledMs(10000)))
        return;
    // The first stdout line, within 60 s (reading the study and creating the GL context).
    QElapsedTimer waited;
    waited.start();
    while (!process_.canReadLine() && process_.state() == QProcess::Running &&
           waited.elapsed() < scaledMs(60000))
        process_.waitForReadyRead(1000);
    readyLine_ = process_.readLine().trimmed().toStdString();
    const QRegularExpression re("^listening on (\\S+):(\\d+) token (\\S+)$");
    const QRegularExpressionMatch m = re.match(QString::fromStdString(readyLine_));
    if (!m.hasMatch())
        return;
    address_ = m.captured(1).toStdString();
    token_ = m.captured(3).toStdString();
    port_ = static_cast<std::uint16_t>(m.captured(2).toUInt());
}

ServerProcess::~ServerProcess() {
    if (process_.state() != QProcess::NotRunning) {
        process_.kill();
        process_.waitForFinished(5000);
    }
}

std::string ServerProcess::log() const {
    std::ifstream in(stderrPath_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

long processRssKiB(qint64 pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmRSS:", 0) == 0)
            return std::atol(line.c_str() + 6);
    return 0;
}

long ServerProcess::rssKiB() const {
    return running() ? processRssKiB(pid()) : 0;
}

void ServerProcess::signal(int signal) {
    if (running())
        ::kill(static_cast<pid_t>(process_.processId()), signal);
}

int ServerProcess::waitExit(int timeoutMs) {
    if (running() && !process_.waitForFinished(timeoutMs))
        return -1;
    return process_.exitStatus() == QProcess::NormalExit ? process_.exitCode() : -1;
}

int ServerProcess::terminate() {
    if (process_.state() == QProcess::NotRunning)
        return process_.exitStatus() == QProcess::NormalExit ? process_.exitCode() : -1;
    process_.terminate(); // SIGTERM
    if (!process_.waitForFinished(20000))
        return -1;
    return process_.exitStatus() == QProcess::NormalExit ? process_.exitCode() : -1;
}

} // namespace wvc::test
