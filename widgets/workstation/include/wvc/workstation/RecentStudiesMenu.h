#pragma once
/// @file RecentStudiesMenu.h
/// @brief File > Recent studies: the last eight studies opened, kept in QSettings.

#include <QMenu>

namespace wvc {

/// @brief The recent studies, newest first; choosing one emits chosen().
class RecentStudiesMenu : public QMenu {
    Q_OBJECT
public:
    explicit RecentStudiesMenu(const QString& title, QWidget* parent = nullptr);
    /// Puts `path` first (once) and keeps eight.
    void remember(const QString& path);

signals:
    void chosen(const QString& path);

private:
    void rebuild();
};

} // namespace wvc
