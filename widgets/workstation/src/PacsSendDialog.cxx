#include "wvc/workstation/PacsSendDialog.h"

#include "wvc/pacs/PacsClient.h"
#include "wvc/workstation/PacsTask.h"

#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

namespace wvc {

PacsSendDialog::PacsSendDialog(const QStringList& files, QWidget* parent)
    : QDialog(parent), files_(files), entries_(PacsSettings::nodes()), nodes_(new QComboBox),
      progress_(new QProgressBar), message_(new QLabel), send_(new QPushButton(tr("&Send"))),
      cancel_(new QPushButton(tr("Close"))), task_(new PacsTask(this)) {
    setWindowTitle(tr("Send to PACS"));
    setObjectName("pacsSendDialog");
    nodes_->setObjectName("pacsSendNode");
    message_->setObjectName("pacsSendMessage");
    send_->setObjectName("pacsSend");
    message_->setWordWrap(true);
    progress_->setRange(0, 1000);
    progress_->setTextVisible(false);
    for (const PacsNodeEntry& e : entries_)
        nodes_->addItem(e.name + "  (" + QString::fromStdString(e.node.text()) + ")");
    nodes_->setCurrentIndex(PacsSettings::currentNode());
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("%n DICOM file(s) to send to", nullptr, files.size())));
    layout->addWidget(nodes_);
    layout->addWidget(message_);
    auto* row = new QHBoxLayout;
    row->addWidget(progress_, 1);
    row->addWidget(send_);
    row->addWidget(cancel_);
    layout->addLayout(row);
    send_->setEnabled(!entries_.empty() && !files.isEmpty());
    if (entries_.empty())
        say(tr("No PACS configured: add one in File > Open from PACS."), true);
    connect(send_, &QPushButton::clicked, this, &PacsSendDialog::start);
    connect(cancel_, &QPushButton::clicked, this,
            [this] { task_->isRunning() ? task_->cancel() : reject(); });
    connect(task_, &PacsTask::progressed, this,
            [this](double f) { progress_->setValue(int(f * 1000.0)); });
    connect(task_, &PacsTask::succeeded, this, [this] {
        send_->setEnabled(true);
        cancel_->setText(tr("Close"));
        say(tr("Sent %1 file(s) to %2.").arg(files_.size()).arg(nodes_->currentText()), false);
        emit sent(files_.size());
    });
    connect(task_, &PacsTask::failed, this, [this](const QString& m) {
        send_->setEnabled(true);
        cancel_->setText(tr("Close"));
        say(m, true);
        emit operationFailed(m);
    });
    connect(task_, &PacsTask::cancelled, this, [this] {
        send_->setEnabled(true);
        cancel_->setText(tr("Close"));
        say(tr("Cancelled; the files already sent stay on the PACS."), true);
        emit operationFailed(tr("cancelled"));
    });
}

void PacsSendDialog::send(QWidget* parent, const QStringList& files) {
    auto* dialog = new PacsSendDialog(files, parent);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->open();
}

void PacsSendDialog::chooseAndSend(QWidget* parent) {
    QSettings settings;
    const QStringList files = QFileDialog::getOpenFileNames(
        parent, tr("DICOM files to send to the PACS"), settings.value("pacs/sendDir").toString(),
        tr("DICOM files (*.dcm *.DCM);;All files (*)"));
    if (files.isEmpty())
        return;
    settings.setValue("pacs/sendDir", QFileInfo(files.front()).absolutePath());
    send(parent, files);
}

void PacsSendDialog::start() {
    const int i = nodes_->currentIndex();
    if (i < 0 || i >= int(entries_.size()) || task_->isRunning())
        return;
    const pacs::PacsNode node = entries_[std::size_t(i)].node;
    const pacs::PacsClientOptions options = PacsSettings::clientOptions();
    std::vector<std::string> files;
    for (const QString& f : files_)
        files.push_back(f.toStdString());
    send_->setEnabled(false);
    cancel_->setText(tr("Cancel"));
    say(tr("Sending..."), false);
    task_->start([node, options, files](const Progress& progress) {
        pacs::PacsClient client(node, options);
        client.store(files, progress);
    });
}

QString PacsSendDialog::message() const {
    return message_->text();
}

void PacsSendDialog::say(const QString& text, bool error) {
    message_->setText(text);
    message_->setStyleSheet(error ? "color: #b00020" : "");
}

} // namespace wvc
