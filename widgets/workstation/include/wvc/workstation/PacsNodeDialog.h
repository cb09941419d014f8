#pragma once
/// @file PacsNodeDialog.h
/// @brief Adds or edits one PACS node (name, AE title, host, port) and wvc's own AE title.

#include "wvc/workstation/PacsSettings.h"

#include <QDialog>

class QLabel;
class QLineEdit;
class QSpinBox;

namespace wvc {

/// @brief A small form; OK only when the AE titles and the port are valid.
class PacsNodeDialog : public QDialog {
    Q_OBJECT
public:
    PacsNodeDialog(const PacsNodeEntry& entry, const QString& callingAeTitle, QWidget* parent);
    PacsNodeEntry entry() const;
    QString callingAeTitle() const;

    /// Why the form cannot be accepted ("" when it can).
    QString problem() const;

private:
    void check();

    QLineEdit* name_;
    QLineEdit* aeTitle_;
    QLineEdit* host_;
    QSpinBox* port_;
    QLineEdit* callingAeTitle_;
    QLabel* problem_;
    QPushButton* ok_ = nullptr;
};

} // namespace wvc
