#pragma once
/// @file ServerProcess.h
/// @brief Runs the real wvc-server as a process for end-to-end tests: parses its ready line,
/// keeps its stderr in a file (so the pipe never fills), stops it with SIGTERM.

#include <QProcess>

#include <cstdint>
#include <string>
#include <vector>

namespace wvc::test {

/// @brief One wvc-server process.
class ServerProcess {
public:
    /// Starts `WVC_BIN_DIR/wvc-server study args...` and waits for its ready line; ok()
    /// says whether it came.
    ServerProcess(const std::string& study, const std::vector<std::string>& args,
                  const std::string& scratchDir);
    ~ServerProcess();

    bool ok() const { return port_ != 0; }
    std::uint16_t port() const { return port_; }
    const std::string& address() const { return address_; }
    const std::string& token() const { return token_; }
    const std::string& readyLine() const { return readyLine_; }
    /// Everything the server wrote to stderr so far.
    std::string log() const;
    /// SIGTERM, then waits; returns the exit code (-1 when it crashed or hung).
    int terminate();
    /// Sends `signal` (SIGINT, SIGKILL ...) without waiting.
    void signal(int signal);
    /// Waits up to `timeoutMs` for the process to end; returns its exit code, -1 when it
    /// was killed by a signal or is still running.
    int waitExit(int timeoutMs);
    bool running() const { return process_.state() != QProcess::NotRunning; }
    /// The process id (0 when not running).
    qint64 pid() const { return process_.processId(); }
    /// Its resident memory now, from /proc (KiB; 0 when not running).
    long rssKiB() const;

private:
    QProcess process_;
    std::string stderrPath_;
    std::string readyLine_;
    std::string address_;
    std::string token_;
    std::uint16_t port_ = 0;
};

/// Resident memory of process `pid` from /proc/PID/status (KiB; 0 when it is gone).
long processRssKiB(qint64 pid);
/// The prepared small phantom study of the `small_study` ctest fixture, or "" if missing.
std::string smallStudyDir();
/// A fresh scratch folder under WVC_TEST_TMP.
std::string scratchDir(const std::string& name);
/// `ms` times WVC_TEST_TIME_SCALE (a number >= 1; 1 when unset). scripts/test.sh sets it for
/// its sanitizer passes, whose programs start several times slower; the regular suite runs
/// with 1. Only for waits on a program starting or finishing, never for what a test measures.
int scaledMs(int ms);

} // namespace wvc::test
