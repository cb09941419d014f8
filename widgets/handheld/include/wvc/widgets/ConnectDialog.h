#pragma once
/// @file ConnectDialog.h
/// @brief Asks for the server address, port and access token; remembers the last server.

#include <QDialog>

class QLineEdit;
class QSpinBox;

namespace wvc {

/// @brief The handheld's connection dialog. Pre-filled with the last server (QSettings).
class ConnectDialog : public QDialog {
    Q_OBJECT
public:
    explicit ConnectDialog(QWidget* parent = nullptr);
    QString host() const;
    quint16 port() const;
    QString token() const;
    /// Stores the entered server as the last one.
    void remember() const;

private:
    QLineEdit* host_;
    QSpinBox* port_;
    QLineEdit* token_;
};

} // namespace wvc
