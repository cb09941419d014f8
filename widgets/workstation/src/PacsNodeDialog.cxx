#include "wvc/workstation/PacsNodeDialog.h"

#include "wvc/core/Error.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace wvc {

PacsNodeDialog::PacsNodeDialog(const PacsNodeEntry& entry, const QString& callingAeTitle,
                               QWidget* parent)
    : QDialog(parent), name_(new QLineEdit(entry.name)),
      aeTitle_(new QLineEdit(QString::fromStdString(entry.node.aeTitle))),
      host_(new QLineEdit(QString::fromStdString(entry.node.host))), port_(new QSpinBox),
      callingAeTitle_(new QLineEdit(callingAeTitle)), problem_(new QLabel) {
    setWindowTitle(tr("PACS node"));
    port_->setRange(1, 65535);
    port_->setValue(entry.node.port);
    name_->setPlaceholderText(tr("e.g. Hospital PACS"));
    aeTitle_->setPlaceholderText(tr("the PACS's AE title, e.g. ORTHANC"));
    host_->setPlaceholderText(tr("name or address"));
    aeTitle_->setObjectName("pacsNodeAeTitle");
    host_->setObjectName("pacsNodeHost");
    port_->setObjectName("pacsNodePort");
    callingAeTitle_->setObjectName("pacsCallingAeTitle");
    auto* form = new QFormLayout;
    form->addRow(tr("Name"), name_);
    form->addRow(tr("AE title"), aeTitle_);
    form->addRow(tr("Host"), host_);
    form->addRow(tr("Port"), port_);
    form->addRow(tr("wvc's AE title"), callingAeTitle_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    ok_ = buttons->button(QDialogButtonBox::Ok);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(new QLabel(tr("The PACS must list wvc's AE title with this computer's "
                                    "address to answer queries and retrieves.")));
    layout->addWidget(problem_);
    layout->addWidget(buttons);
    problem_->setStyleSheet("color: #b00020");
    for (QLineEdit* e : {name_, aeTitle_, host_, callingAeTitle_})
        connect(e, &QLineEdit::textChanged, this, &PacsNodeDialog::check);
    check();
}

PacsNodeEntry PacsNodeDialog::entry() const {
    PacsNodeEntry e;
    e.node.aeTitle = aeTitle_->text().trimmed().toStdString();
    e.node.host = host_->text().trimmed().toStdString();
    e.node.port = port_->value();
    e.name = name_->text().trimmed().isEmpty() ? QString::fromStdString(e.node.text())
                                               : name_->text().trimmed();
    return e;
}

QString PacsNodeDialog::callingAeTitle() const {
    return callingAeTitle_->text().trimmed();
}

QString PacsNodeDialog::problem() const {
    try {
        pacs::checkAeTitle(aeTitle_->text().trimmed().toStdString(), "The PACS's AE title");
        pacs::checkAeTitle(callingAeTitle().toStdString(), "wvc's AE title");
    } catch (const InputError& e) {
        return QString::fromStdString(e.what());
    }
    if (host_->text().trimmed().isEmpty())
        return tr("The host is missing.");
    return {};
}

void PacsNodeDialog::check() {
    const QString p = problem();
    problem_->setText(p);
    ok_->setEnabled(p.isEmpty());
}

} // namespace wvc
