#pragma once
/// @file PacsSettings.h
/// @brief The PACS nodes the workstation knows, wvc's AE title and the timeout, kept in
/// QSettings ("pacs/...").

#include "wvc/pacs/PacsClient.h"
#include "wvc/pacs/PacsNode.h"

#include <QString>

#include <vector>

namespace wvc {

/// @brief One configured PACS: a name for people and where it listens.
struct PacsNodeEntry {
    QString name;        ///< e.g. "Hospital PACS"
    pacs::PacsNode node; ///< its AE title, host and port
};

/// @brief Reads and writes the PACS configuration in QSettings.
class PacsSettings {
public:
    static std::vector<PacsNodeEntry> nodes();
    static void setNodes(const std::vector<PacsNodeEntry>& nodes);
    /// The node used last (index into nodes(), 0 when unset or out of range).
    static int currentNode();
    static void setCurrentNode(int index);
    /// wvc's own AE title, as the PACS knows it ("WVC" by default).
    static QString callingAeTitle();
    static void setCallingAeTitle(const QString& aeTitle);
    /// Seconds to wait for a PACS (30 by default).
    static int timeoutS();
    static void setTimeoutS(int seconds);
    /// callingAeTitle() and timeoutS() as client options.
    static pacs::PacsClientOptions clientOptions();
};

} // namespace wvc
