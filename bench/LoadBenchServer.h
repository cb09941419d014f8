#pragma once
/// @file LoadBenchServer.h
/// @brief The real wvc-server for `wvc-bench load`: started as its own process (from the
/// folder wvc-bench is in), its ready line parsed, its resident memory sampled over time,
/// stopped with SIGTERM.

#include <QProcess>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace wvc::bench {

/// @brief One wvc-server process serving a study on 127.0.0.1.
class LoadBenchServer {
public:
    /// Starts `wvc-server STUDY --port 0` and waits for its ready line; throws IoError with
    /// the server's own last line when it does not come.
    LoadBenchServer(const std::string& studyDir, const std::string& scratchDir);
    ~LoadBenchServer();
    LoadBenchServer(const LoadBenchServer&) = delete;
    LoadBenchServer& operator=(const LoadBenchServer&) = delete;

    std::uint16_t port() const { return port_; }
    const std::string& token() const { return token_; }
    /// Resident memory now (MiB, from /proc; 0 when it is gone).
    double rssMiB() const;
    /// SIGTERM and wait; the exit code (-1 when it crashed or hung).
    int stop();
    /// What the server wrote to stderr.
    std::string log() const;

private:
    QProcess process_;
    std::string stderrPath_;
    std::uint16_t port_ = 0;
    std::string token_;
};

/// @brief RSS samples (seconds since the start, MiB) and what they say about growth.
struct RssSeries {
    std::vector<std::pair<double, double>> samples;
    /// Growth over the second half: (largest sample in it - the sample at half time) / the
    /// sample at half time; 0 with fewer than two samples.
    double lastHalfGrowth() const;
    double at(double fraction) const; ///< the sample nearest to that fraction of the run
};

} // namespace wvc::bench
