/// @file LoadBenchServer.cxx
#include "LoadBenchServer.h"

#include "wvc/core/Error.h"

#include <QElapsedTimer>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace wvc::bench {

namespace {
std::string ownFolder() {
    return std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
}
} // namespace

LoadBenchServer::LoadBenchServer(const std::string& studyDir, const std::string& scratchDir) {
    std::filesystem::create_directories(scratchDir);
    stderrPath_ = (std::filesystem::path(scratchDir) / "server-stderr.txt").string();
    process_.setStandardErrorFile(QString::fromStdString(stderrPath_));
    const std::string program = ownFolder() + "/wvc-server";
    process_.start(QString::fromStdString(program),
                   {QString::fromStdString(studyDir), "--port", "0"});
    if (!process_.waitForStarted(10000))
        throw IoError("cannot start " + program);
    QElapsedTimer waited;
    waited.start();
    while (!process_.canReadLine() && process_.state() == QProcess::Running &&
           waited.elapsed() < 120000)
        process_.waitForReadyRead(500);
    const QString line = QString::fromUtf8(process_.readLine()).trimmed();
    const QRegularExpressionMatch m =
        QRegularExpression("^listening on (\\S+):(\\d+) token (\\S+)$").match(line);
    if (!m.hasMatch()) {
        process_.waitForFinished(2000);
        std::string last = log();
        while (!last.empty() && last.back() == '\n')
            last.pop_back();
        const auto nl = last.rfind('\n');
        throw IoError("wvc-server did not start: " +
                      (nl == std::string::npos ? last : last.substr(nl + 1)));
    }
    port_ = static_cast<std::uint16_t>(m.captured(2).toUInt());
    token_ = m.captured(3).toStdString();
}

LoadBenchServer::~LoadBenchServer() {
    if (process_.state() != QProcess::NotRunning) {
        process_.kill();
        process_.waitForFinished(5000);
    }
}

double LoadBenchServer::rssMiB() const {
    std::ifstream in("/proc/" + std::to_string(process_.processId()) + "/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmRSS:", 0) == 0)
            return std::atof(line.c_str() + 6) / 1024.0;
    return 0.0;
}

int LoadBenchServer::stop() {
    if (process_.state() == QProcess::NotRunning)
        return -1;
    process_.terminate();
    if (!process_.waitForFinished(20000))
        return -1;
    return process_.exitStatus() == QProcess::NormalExit ? process_.exitCode() : -1;
}

std::string LoadBenchServer::log() const {
    std::ifstream in(stderrPath_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

double RssSeries::at(double fraction) const {
    if (samples.empty())
        return 0.0;
    const double t =
        samples.front().first + fraction * (samples.back().first - samples.front().first);
    auto best = samples.front();
    for (const auto& s : samples)
        if (std::abs(s.first - t) < std::abs(best.first - t))
            best = s;
    return best.second;
}

double RssSeries::lastHalfGrowth() const {
    if (samples.size() < 2)
        return 0.0;
    const double half = at(0.5);
    const double mid = samples.front().first + 0.5 * (samples.back().first - samples.front().first);
    double largest = half;
    for (const auto& s : samples)
        if (s.first >= mid)
            largest = std::max(largest, s.second);
    return half > 0 ? (largest - half) / half : 0.0;
}

} // namespace wvc::bench
