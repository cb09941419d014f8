#include "wvc/workstation/PacsDialog.h"

#include "wvc/pacs/SeriesCache.h"
#include "wvc/workstation/PacsNodeDialog.h"
#include "wvc/workstation/PacsQueryForm.h"
#include "wvc/workstation/PacsResultsTable.h"
#include "wvc/workstation/PacsTask.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace wvc {

PacsDialog::PacsDialog(QWidget* parent)
    : QDialog(parent), nodes_(new QComboBox), form_(new PacsQueryForm),
      results_(new PacsResultsTable), progress_(new QProgressBar), message_(new QLabel),
      search_(new QPushButton(tr("&Search"))), retrieve_(new QPushButton(tr("&Retrieve and open"))),
      cancel_(new QPushButton(tr("Cancel"))), task_(new PacsTask(this)),
      found_(std::make_shared<std::vector<pacs::StudyRecord>>()),
      retrievedFolder_(std::make_shared<QString>()) {
    setWindowTitle(tr("Open from PACS"));
    setObjectName("pacsDialog");
    auto* layout = new QVBoxLayout(this);
    buildNodeRow(layout);
    layout->addWidget(form_);
    layout->addWidget(results_, 1);
    progress_->setObjectName("pacsProgress");
    progress_->setRange(0, 1000);
    progress_->setValue(0);
    progress_->setTextVisible(false);
    message_->setObjectName("pacsMessage");
    message_->setWordWrap(true);
    search_->setObjectName("pacsSearch");
    retrieve_->setObjectName("pacsRetrieve");
    cancel_->setObjectName("pacsCancel");
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(progress_, 1);
    bottom->addWidget(search_);
    bottom->addWidget(retrieve_);
    bottom->addWidget(cancel_);
    layout->addWidget(message_);
    layout->addLayout(bottom);
    connect(search_, &QPushButton::clicked, this, &PacsDialog::search);
    connect(form_, &PacsQueryForm::submitted, this, &PacsDialog::search);
    connect(retrieve_, &QPushButton::clicked, this, &PacsDialog::retrieveSelected);
    connect(results_, &QTableWidget::cellDoubleClicked, this, &PacsDialog::retrieveSelected);
    connect(cancel_, &QPushButton::clicked, this, [this] { isBusy() ? cancel() : reject(); });
    connect(task_, &PacsTask::progressed, this,
            [this](double f) { progress_->setValue(int(f * 1000.0)); });
    connect(task_, &PacsTask::failed, this, [this](const QString& m) {
        setIdle();
        say(m, true);
        emit operationFailed(m);
    });
    connect(task_, &PacsTask::cancelled, this, [this] {
        setIdle();
        say(tr("Cancelled; nothing was kept."));
        emit operationFailed(tr("cancelled"));
    });
    resize(1120, 520);
    reloadNodes(PacsSettings::currentNode());
    setIdle();
    say(entries_.empty() ? tr("Add the PACS (its AE title, host and port) with \"Add...\".")
                         : tr("Search the PACS, then pick a series."));
}

PacsDialog::~PacsDialog() = default;

void PacsDialog::openFor(QWidget* parent, std::function<void(const QString&)> open) {
    auto* dialog = new PacsDialog(parent);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &PacsDialog::retrieved, dialog,
            [dialog, open](const QString& folder, const QString&) {
                dialog->accept();
                open(folder);
            });
    dialog->open();
}

void PacsDialog::buildNodeRow(QBoxLayout* layout) {
    auto* row = new QHBoxLayout;
    nodes_->setObjectName("pacsNode");
    nodes_->setMinimumContentsLength(28);
    auto* add = new QPushButton(tr("Add..."));
    auto* edit = new QPushButton(tr("Edit..."));
    auto* remove = new QPushButton(tr("Remove"));
    auto* echo = new QPushButton(tr("Echo"));
    echo->setObjectName("pacsEcho");
    echo->setToolTip(tr("C-ECHO: does the PACS answer wvc?"));
    row->addWidget(new QLabel(tr("PACS")));
    row->addWidget(nodes_, 1);
    row->addWidget(add);
    row->addWidget(edit);
    row->addWidget(remove);
    row->addWidget(echo);
    layout->addLayout(row);
    connect(add, &QPushButton::clicked, this, &PacsDialog::addNode);
    connect(edit, &QPushButton::clicked, this, &PacsDialog::editNode);
    connect(remove, &QPushButton::clicked, this, &PacsDialog::removeNode);
    connect(echo, &QPushButton::clicked, this, &PacsDialog::echo);
    connect(nodes_, QOverload<int>::of(&QComboBox::activated), this,
            [](int i) { PacsSettings::setCurrentNode(i); });
}

void PacsDialog::reloadNodes(int select) {
    entries_ = PacsSettings::nodes();
    nodes_->clear();
    for (const PacsNodeEntry& e : entries_)
        nodes_->addItem(e.name + "  (" + QString::fromStdString(e.node.text()) + ")");
    if (!entries_.empty())
        nodes_->setCurrentIndex(std::clamp(select, 0, int(entries_.size()) - 1));
}

void PacsDialog::addNode() {
    PacsNodeEntry fresh;
    fresh.node.port = 104;
    PacsNodeDialog d(fresh, PacsSettings::callingAeTitle(), this);
    if (d.exec() != QDialog::Accepted)
        return;
    entries_.push_back(d.entry());
    PacsSettings::setNodes(entries_);
    PacsSettings::setCallingAeTitle(d.callingAeTitle());
    PacsSettings::setCurrentNode(int(entries_.size()) - 1);
    reloadNodes(int(entries_.size()) - 1);
}

void PacsDialog::editNode() {
    const int i = nodes_->currentIndex();
    if (i < 0 || i >= int(entries_.size()))
        return addNode();
    PacsNodeDialog d(entries_[std::size_t(i)], PacsSettings::callingAeTitle(), this);
    if (d.exec() != QDialog::Accepted)
        return;
    entries_[std::size_t(i)] = d.entry();
    PacsSettings::setNodes(entries_);
    PacsSettings::setCallingAeTitle(d.callingAeTitle());
    reloadNodes(i);
}

void PacsDialog::removeNode() {
    const int i = nodes_->currentIndex();
    if (i < 0 || i >= int(entries_.size()))
        return;
    entries_.erase(entries_.begin() + i);
    PacsSettings::setNodes(entries_);
    reloadNodes(std::max(0, i - 1));
}

std::optional<PacsNodeEntry> PacsDialog::currentNode() const {
    const int i = nodes_->currentIndex();
    if (i < 0 || i >= int(entries_.size()))
        return std::nullopt;
    return entries_[std::size_t(i)];
}

QString PacsDialog::message() const {
    return message_->text();
}

bool PacsDialog::isBusy() const {
    return task_->isRunning();
}

void PacsDialog::say(const QString& text, bool error) {
    message_->setText(text);
    message_->setStyleSheet(error ? "color: #b00020" : "");
}

void PacsDialog::setBusy(const QString& what) {
    say(what);
    progress_->setValue(0);
    search_->setEnabled(false);
    retrieve_->setEnabled(false);
    cancel_->setText(tr("Cancel"));
}

void PacsDialog::setIdle() {
    search_->setEnabled(true);
    retrieve_->setEnabled(!results_->series().empty());
    cancel_->setText(tr("Close"));
}

} // namespace wvc
