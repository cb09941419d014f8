#pragma once
/// @file PacsDialog.h
/// @brief File > Open from PACS: choose a configured PACS, query it, pick a series, retrieve
/// it into the local cache with progress and cancel; the window then prepares and opens it.

#include "wvc/pacs/PacsRecords.h"
#include "wvc/workstation/PacsSettings.h"

#include <QDialog>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

class QBoxLayout;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace wvc {

class PacsQueryForm;
class PacsResultsTable;
class PacsTask;

/// @brief The query dialog. Talks to the PACS on a worker thread (PacsTask); shows failures
/// as one sentence in the dialog.
class PacsDialog : public QDialog {
    Q_OBJECT
public:
    explicit PacsDialog(QWidget* parent = nullptr);
    ~PacsDialog() override;

    /// Opens the dialog (window-modal, deleted on close) and calls `open` with the folder of
    /// the series the user retrieved.
    static void openFor(QWidget* parent, std::function<void(const QString& folder)> open);

    /// Queries the current node with the form's query.
    void search();
    /// Retrieves the selected series (from the cache when it is there).
    void retrieveSelected();
    /// C-ECHO of the current node.
    void echo();
    void cancel();
    /// The current node (nullopt when none is configured).
    std::optional<PacsNodeEntry> currentNode() const;
    /// What the message line says.
    QString message() const;
    PacsResultsTable* results() const { return results_; }
    PacsQueryForm* form() const { return form_; }
    bool isBusy() const;

signals:
    /// A series is in the cache, complete, at `folder`.
    void retrieved(const QString& folder, const QString& seriesUid);
    void searchFinished(int seriesCount);
    /// The running operation failed (also shown in the message line) or was cancelled.
    void operationFailed(const QString& message);

private:
    void buildNodeRow(QBoxLayout* layout);
    void reloadNodes(int select);
    void addNode();
    void editNode();
    void removeNode();
    void setBusy(const QString& what);
    void setIdle();
    void say(const QString& text, bool error = false);

    QComboBox* nodes_;
    PacsQueryForm* form_;
    PacsResultsTable* results_;
    QProgressBar* progress_;
    QLabel* message_;
    QPushButton* search_;
    QPushButton* retrieve_;
    QPushButton* cancel_;
    PacsTask* task_;
    std::vector<PacsNodeEntry> entries_;
    std::shared_ptr<std::vector<pacs::StudyRecord>> found_;
    std::shared_ptr<QString> retrievedFolder_;
    QString retrievingUid_;
};

} // namespace wvc
