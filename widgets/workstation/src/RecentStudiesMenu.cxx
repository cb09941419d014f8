#include "wvc/workstation/RecentStudiesMenu.h"

#include <QSettings>

namespace wvc {

namespace {
const char* const kRecentKey = "recentStudies";
constexpr int kKept = 8;
} // namespace

RecentStudiesMenu::RecentStudiesMenu(const QString& title, QWidget* parent) : QMenu(title, parent) {
    rebuild();
}

void RecentStudiesMenu::remember(const QString& path) {
    QSettings settings;
    QStringList recent = settings.value(kRecentKey).toStringList();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > kKept)
        recent.removeLast();
    settings.setValue(kRecentKey, recent);
    rebuild();
}

void RecentStudiesMenu::rebuild() {
    clear();
    const QStringList recent = QSettings().value(kRecentKey).toStringList();
    for (const QString& path : recent)
        addAction(path, this, [this, path] { emit chosen(path); });
    setEnabled(!recent.isEmpty());
}

} // namespace wvc
