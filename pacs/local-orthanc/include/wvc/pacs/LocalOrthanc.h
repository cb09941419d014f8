#pragma once
/// @file LocalOrthanc.h
/// @brief A real Orthanc for tests and benches: started on 127.0.0.1 with free ports, a
/// generated configuration (its AE title, wvc's AE title as a known modality, no remote
/// access) and a temporary storage folder; stopped and removed on destruction.

#include "wvc/pacs/OrthancRest.h"
#include "wvc/pacs/PacsNode.h"

#include <memory>
#include <string>
#include <vector>

namespace wvc::pacs {

/// @brief How the local Orthanc is set up.
struct LocalOrthancOptions {
    std::string aeTitle = "ORTHANC"; ///< Orthanc's own AE title
    std::string wvcAeTitle = "WVC";  ///< the modality it knows: wvc at 127.0.0.1
    /// Where Orthanc sends a C-MOVE for wvcAeTitle; 0: a free port is chosen.
    int wvcMovePort = 0;
    /// Start Orthanc with TCP_NODELAY=1: Debian's Orthanc links the system DCMTK, which
    /// leaves Nagle's algorithm on (Orthanc's own builds turn it off at compile time);
    /// without it every C-GET/C-MOVE sub-operation waits for a delayed ACK (~40 ms).
    bool tcpNoDelay = true;
    /// Parent of the temporary folder (config, storage, log); empty: $TMPDIR or /tmp.
    std::string parentFolder;
};

/// @brief One Orthanc process. Throws wvc::Error (with the end of Orthanc's log) when it
/// cannot be found or does not come up within 30 s.
class LocalOrthanc {
public:
    explicit LocalOrthanc(LocalOrthancOptions options = {});
    ~LocalOrthanc();
    LocalOrthanc(const LocalOrthanc&) = delete;
    LocalOrthanc& operator=(const LocalOrthanc&) = delete;

    /// The Orthanc executable: $WVC_ORTHANC, else Orthanc on PATH or in /usr/sbin ("" if none).
    static std::string executable();

    /// Starts it again (same configuration and storage) after stop().
    void start();
    /// Stops it (SIGTERM, then SIGKILL after 15 s) and waits for it to exit.
    void stop();
    /// SIGSTOP / SIGCONT: it keeps its ports but answers nothing (a hung PACS).
    void pause();
    void resume();
    bool running() const { return pid_ > 0; }

    PacsNode node() const { return {options_.aeTitle, "127.0.0.1", dicomPort_}; }
    int dicomPort() const { return dicomPort_; }
    int httpPort() const { return httpPort_; }
    int wvcMovePort() const { return options_.wvcMovePort; }
    const std::string& folder() const { return folder_; }
    std::string logTail() const;

    /// Its REST API (a kept-alive connection).
    OrthancRest& rest();
    /// POST /instances of each file; returns Orthanc's instance IDs. Throws on a refusal.
    std::vector<std::string> upload(const std::vector<std::string>& files);
    /// Orthanc's ID of the series with this DICOM UID ("" when it has none).
    std::string seriesId(const std::string& seriesUid);
    /// Orthanc's ID of the series an instance (by Orthanc's instance ID) belongs to.
    std::string seriesOfInstance(const std::string& instanceId);
    /// The Series Instance UID of a series (by Orthanc's series ID).
    std::string seriesUid(const std::string& seriesId);
    /// Orthanc's instance IDs of a series (by Orthanc's series ID).
    std::vector<std::string> instancesOf(const std::string& seriesId);
    /// The file in Orthanc's storage folder that holds an instance.
    std::string storagePath(const std::string& instanceId);

    /// A free TCP port on 127.0.0.1 (bound, read and closed; another process may take it).
    static int freePort();

private:
    void writeConfiguration();
    void waitUntilUp();

    LocalOrthancOptions options_;
    std::string folder_;
    int dicomPort_ = 0;
    int httpPort_ = 0;
    int pid_ = -1;
    std::unique_ptr<OrthancRest> rest_;
};

} // namespace wvc::pacs
