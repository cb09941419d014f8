#pragma once
/// @file StorageListener.h
/// @brief wvc's own storage SCP for the time of a C-MOVE: listens on a port, accepts only
/// the PACS's AE title calling wvc's, and writes each image it is sent into a folder.

#include "wvc/pacs/PacsNode.h"

#include <dcmtk/config/osconfig.h>

#include <dcmtk/dcmnet/assoc.h>

#include <atomic>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace wvc::pacs {

/// @brief Receives C-STORE sub-operations on a thread of its own between start() and stop().
class StorageListener {
public:
    /// Binds `port` now (PacsError when it cannot, e.g. in use). `ourAet` is the called AE
    /// title it answers to, `peer` the PACS whose AE title may call it. Once `expected`
    /// images (0: unknown) have come and their association has ended, the thread ends.
    StorageListener(int port, std::string ourAet, PacsNode peer, std::string folder, int timeoutS,
                    int expected = 0);
    ~StorageListener();
    StorageListener(const StorageListener&) = delete;
    StorageListener& operator=(const StorageListener&) = delete;

    void start();
    /// Stops accepting, aborts an association the PACS still holds open, joins the thread.
    void stop();
    /// The files written so far.
    std::vector<std::string> files() const;
    /// The first failure of the thread ("" when none).
    std::string failure() const;

private:
    void run();
    bool acceptAssociation(T_ASC_Association* assoc);
    void serve(T_ASC_Association* assoc);
    void fail(const std::string& message);

    int port_;
    std::string ourAet_;
    PacsNode peer_;
    std::string folder_;
    int timeoutS_;
    int expected_;
    T_ASC_Network* net_ = nullptr;
    std::atomic<bool> stopping_{false};
    std::thread thread_;
    mutable std::mutex mutex_;
    std::vector<std::string> files_;
    std::string failure_;
};

} // namespace wvc::pacs
