#include "wvc/workstation/PacsSettings.h"

#include <QSettings>

#include <algorithm>

namespace wvc {

std::vector<PacsNodeEntry> PacsSettings::nodes() {
    QSettings s;
    std::vector<PacsNodeEntry> out;
    const int n = s.beginReadArray("pacs/nodes");
    for (int i = 0; i < n; ++i) {
        s.setArrayIndex(i);
        PacsNodeEntry e;
        e.name = s.value("name").toString();
        e.node.aeTitle = s.value("aeTitle").toString().toStdString();
        e.node.host = s.value("host").toString().toStdString();
        e.node.port = s.value("port", 104).toInt();
        if (!e.node.aeTitle.empty() && !e.node.host.empty())
            out.push_back(e);
    }
    s.endArray();
    return out;
}

void PacsSettings::setNodes(const std::vector<PacsNodeEntry>& nodes) {
    QSettings s;
    s.remove("pacs/nodes");
    s.beginWriteArray("pacs/nodes", int(nodes.size()));
    for (int i = 0; i < int(nodes.size()); ++i) {
        s.setArrayIndex(i);
        s.setValue("name", nodes[std::size_t(i)].name);
        s.setValue("aeTitle", QString::fromStdString(nodes[std::size_t(i)].node.aeTitle));
        s.setValue("host", QString::fromStdString(nodes[std::size_t(i)].node.host));
        s.setValue("port", nodes[std::size_t(i)].node.port);
    }
    s.endArray();
}

int PacsSettings::currentNode() {
    const int i = QSettings().value("pacs/current", 0).toInt();
    return std::clamp(i, 0, std::max(0, int(nodes().size()) - 1));
}

void PacsSettings::setCurrentNode(int index) {
    QSettings().setValue("pacs/current", index);
}

QString PacsSettings::callingAeTitle() {
    const QString aet = QSettings().value("pacs/aeTitle").toString();
    return aet.isEmpty() ? QStringLiteral("WVC") : aet;
}

void PacsSettings::setCallingAeTitle(const QString& aeTitle) {
    QSettings().setValue("pacs/aeTitle", aeTitle);
}

int PacsSettings::timeoutS() {
    return std::clamp(QSettings().value("pacs/timeoutS", 30).toInt(), 1, 3600);
}

void PacsSettings::setTimeoutS(int seconds) {
    QSettings().setValue("pacs/timeoutS", seconds);
}

pacs::PacsClientOptions PacsSettings::clientOptions() {
    pacs::PacsClientOptions o;
    o.callingAeTitle = callingAeTitle().toStdString();
    o.timeoutS = timeoutS();
    return o;
}

} // namespace wvc
