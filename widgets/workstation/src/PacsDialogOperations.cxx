// PacsDialog: what its buttons do (echo, search, retrieve), each as a PacsTask.
#include "wvc/workstation/PacsDialog.h"

#include "wvc/pacs/PacsClient.h"
#include "wvc/pacs/SeriesCache.h"
#include "wvc/workstation/PacsQueryForm.h"
#include "wvc/workstation/PacsResultsTable.h"
#include "wvc/workstation/PacsTask.h"

#include <QPushButton>

namespace wvc {

void PacsDialog::echo() {
    const auto node = currentNode();
    if (!node || isBusy())
        return;
    auto seconds = std::make_shared<double>(0.0);
    const pacs::PacsClientOptions options = PacsSettings::clientOptions();
    const pacs::PacsNode pacsNode = node->node;
    disconnect(task_, &PacsTask::succeeded, this, nullptr);
    connect(task_, &PacsTask::succeeded, this, [this, seconds, node] {
        setIdle();
        say(tr("%1 answers wvc (C-ECHO in %2 ms).")
                .arg(node->name)
                .arg(*seconds * 1000.0, 0, 'f', 0));
    });
    setBusy(tr("Asking %1 for a C-ECHO...").arg(node->name));
    task_->start([seconds, options, pacsNode](const Progress&) {
        pacs::PacsClient client(pacsNode, options);
        *seconds = client.echo();
    });
}

void PacsDialog::search() {
    const auto node = currentNode();
    if (!node) {
        say(tr("No PACS configured: add one first."), true);
        return;
    }
    if (isBusy())
        return;
    const pacs::FindQuery query = form_->query();
    const pacs::PacsClientOptions options = PacsSettings::clientOptions();
    const pacs::PacsNode pacsNode = node->node;
    auto found = found_;
    disconnect(task_, &PacsTask::succeeded, this, nullptr);
    connect(task_, &PacsTask::succeeded, this, [this, found] {
        results_->showStudies(*found);
        setIdle();
        const int n = int(results_->series().size());
        const QString studies =
            found->size() == 1 ? tr("1 study") : tr("%1 studies").arg(found->size());
        say(n == 0 ? tr("No series matches.")
                   : tr("%1 series in %2. Pick one and retrieve it.").arg(n).arg(studies));
        emit searchFinished(n);
    });
    setBusy(tr("Searching %1...").arg(node->name));
    task_->start([found, query, options, pacsNode](const Progress&) {
        pacs::PacsClient client(pacsNode, options);
        *found = client.findStudies(query);
    });
}

void PacsDialog::retrieveSelected() {
    const auto node = currentNode();
    const auto series = results_->selectedSeries();
    if (!node || !series || isBusy())
        return;
    const pacs::PacsClientOptions options = PacsSettings::clientOptions();
    const pacs::PacsNode pacsNode = node->node;
    const std::string uid = series->seriesUid;
    auto folder = retrievedFolder_;
    retrievingUid_ = QString::fromStdString(uid);
    disconnect(task_, &PacsTask::succeeded, this, nullptr);
    connect(task_, &PacsTask::succeeded, this, [this, folder] {
        setIdle();
        say(tr("Retrieved series %1.").arg(retrievingUid_));
        emit retrieved(*folder, retrievingUid_);
    });
    setBusy(tr("Retrieving series #%1 \"%2\" (%3 images) from %4...")
                .arg(QString::fromStdString(series->number))
                .arg(QString::fromStdString(series->description))
                .arg(series->imageCount)
                .arg(node->name));
    task_->start([folder, uid, options, pacsNode](const Progress& progress) {
        pacs::PacsClient client(pacsNode, options);
        pacs::SeriesCache cache;
        *folder = QString::fromStdString(cache.fetch(client, uid, {}, progress));
    });
}

void PacsDialog::cancel() {
    task_->cancel();
}

} // namespace wvc
