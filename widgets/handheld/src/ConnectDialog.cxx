#include "wvc/widgets/ConnectDialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>

namespace wvc {

ConnectDialog::ConnectDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Connect to a wvc server"));
    QSettings s;
    host_ = new QLineEdit(s.value("handheld/host", "127.0.0.1").toString());
    port_ = new QSpinBox;
    port_->setRange(1, 65535);
    port_->setValue(s.value("handheld/port", 7878).toInt());
    token_ = new QLineEdit(s.value("handheld/token").toString());
    token_->setPlaceholderText(tr("printed by wvc-server"));
    auto* form = new QFormLayout(this);
    form->addRow(tr("Server"), host_);
    form->addRow(tr("Port"), port_);
    form->addRow(tr("Token"), token_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Connect"));
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

QString ConnectDialog::host() const {
    return host_->text().trimmed();
}
quint16 ConnectDialog::port() const {
    return static_cast<quint16>(port_->value());
}
QString ConnectDialog::token() const {
    return token_->text().trimmed();
}

void ConnectDialog::remember() const {
    QSettings s;
    s.setValue("handheld/host", host());
    s.setValue("handheld/port", port());
    s.setValue("handheld/token", token());
}

} // namespace wvc
