#pragma once
/// @file PacsSendDialog.h
/// @brief Sends DICOM files (a report, key images) to a configured PACS with C-STORE, with
/// progress and cancel. The findings work hands its report and key images to send().

#include "wvc/workstation/PacsSettings.h"

#include <QDialog>
#include <QStringList>

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace wvc {

class PacsTask;

/// @brief Which PACS, then Send; says how it went in one line.
class PacsSendDialog : public QDialog {
    Q_OBJECT
public:
    PacsSendDialog(const QStringList& files, QWidget* parent = nullptr);

    /// The hook for results: opens the dialog (window-modal, deleted on close) for `files`.
    static void send(QWidget* parent, const QStringList& files);
    /// File > Send to PACS: asks for DICOM files, then send().
    static void chooseAndSend(QWidget* parent);

    /// C-STORE of the files to the chosen node.
    void start();
    QString message() const;

signals:
    void sent(int count);
    void operationFailed(const QString& message);

private:
    void say(const QString& text, bool error);

    QStringList files_;
    std::vector<PacsNodeEntry> entries_;
    QComboBox* nodes_;
    QProgressBar* progress_;
    QLabel* message_;
    QPushButton* send_;
    QPushButton* cancel_;
    PacsTask* task_;
};

} // namespace wvc
