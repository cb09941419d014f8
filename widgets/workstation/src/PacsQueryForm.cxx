#include "wvc/workstation/PacsQueryForm.h"

#include <QCheckBox>
#include <QDateEdit>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>

namespace wvc {

PacsQueryForm::PacsQueryForm(QWidget* parent)
    : QWidget(parent), patientId_(new QLineEdit), patientName_(new QLineEdit),
      useDates_(new QCheckBox(tr("Study date from"))), from_(new QDateEdit), to_(new QDateEdit),
      modality_(new QLineEdit("CT")) {
    patientId_->setObjectName("pacsPatientId");
    patientName_->setObjectName("pacsPatientName");
    useDates_->setObjectName("pacsUseDates");
    from_->setObjectName("pacsDateFrom");
    to_->setObjectName("pacsDateTo");
    modality_->setObjectName("pacsModality");
    patientName_->setPlaceholderText(tr("e.g. DOE^J*"));
    patientId_->setPlaceholderText(tr("exact"));
    modality_->setPlaceholderText(tr("any"));
    modality_->setMaximumWidth(60);
    for (QDateEdit* d : {from_, to_}) {
        d->setCalendarPopup(true);
        d->setDisplayFormat("yyyy-MM-dd");
        d->setDate(QDate::currentDate());
        d->setEnabled(false);
    }
    from_->setDate(QDate::currentDate().addMonths(-1));
    connect(useDates_, &QCheckBox::toggled, from_, &QWidget::setEnabled);
    connect(useDates_, &QCheckBox::toggled, to_, &QWidget::setEnabled);
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(new QLabel(tr("Patient ID")), 0, 0);
    grid->addWidget(patientId_, 0, 1);
    grid->addWidget(new QLabel(tr("Patient name")), 0, 2);
    grid->addWidget(patientName_, 0, 3);
    grid->addWidget(new QLabel(tr("Modality")), 0, 4);
    grid->addWidget(modality_, 0, 5);
    grid->addWidget(useDates_, 1, 0, 1, 1);
    grid->addWidget(from_, 1, 1);
    grid->addWidget(new QLabel(tr("to")), 1, 2, Qt::AlignRight);
    grid->addWidget(to_, 1, 3);
    for (QLineEdit* e : {patientId_, patientName_, modality_})
        connect(e, &QLineEdit::returnPressed, this, &PacsQueryForm::submitted);
}

pacs::FindQuery PacsQueryForm::query() const {
    pacs::FindQuery q;
    q.patientId = patientId_->text().trimmed().toStdString();
    q.patientName = patientName_->text().trimmed().toStdString();
    q.modality = modality_->text().trimmed().toUpper().toStdString();
    if (useDates_->isChecked())
        q.dateRange = (from_->date().toString("yyyyMMdd") + "-" + to_->date().toString("yyyyMMdd"))
                          .toStdString();
    return q;
}

} // namespace wvc
