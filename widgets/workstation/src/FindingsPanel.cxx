#include "wvc/workstation/FindingsPanel.h"

#include "wvc/findings/CRads.h"
#include "wvc/workstation/FindingsController.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace wvc {

FindingsPanel::FindingsPanel(FindingsController* findings, QWidget* parent)
    : QDockWidget(tr("Findings"), parent), findings_(findings) {
    setObjectName("findingsPanel");
    auto* body = new QWidget;
    auto* column = new QVBoxLayout(body);
    category_ = new QLabel;
    category_->setObjectName("studyCRads");
    column->addWidget(category_);
    table_ = new QTableWidget(0, 5);
    table_->setObjectName("findingsTable");
    table_->setHorizontalHeaderLabels(
        {tr("#"), tr("segment"), tr("type"), tr("size"), tr("C-RADS")});
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    table_->setMinimumHeight(140);
    column->addWidget(table_, 1);
    auto* form = new QFormLayout;
    type_ = new QComboBox;
    for (int i = 0; i < kFindingTypeCount; ++i)
        type_->addItem(findingTypeName(FindingType(i)));
    segment_ = new QComboBox;
    for (int i = 0; i < kColonSegmentCount; ++i)
        segment_->addItem(colonSegmentName(ColonSegment(i)));
    size_ = new QDoubleSpinBox;
    size_->setRange(0.0, 200.0);
    size_->setDecimals(1);
    size_->setSuffix(tr(" mm"));
    size_->setSpecialValueText(tr("not measured"));
    note_ = new QLineEdit;
    form->addRow(tr("Type"), type_);
    form->addRow(tr("Segment"), segment_);
    form->addRow(tr("Size"), size_);
    form->addRow(tr("Note"), note_);
    column->addLayout(form);
    auto* buttons = new QHBoxLayout;
    useRuler_ = new QPushButton(tr("Ruler as size"));
    useRuler_->setToolTip(tr("Take the ruler's length as the selected finding's size"));
    remove_ = new QPushButton(tr("Remove"));
    undo_ = new QPushButton(tr("Undo"));
    redo_ = new QPushButton(tr("Redo"));
    for (QPushButton* b : {useRuler_, remove_, undo_, redo_})
        buttons->addWidget(b);
    column->addLayout(buttons);
    setWidget(body);

    connect(findings_, &FindingsController::changed, this, &FindingsPanel::rebuild);
    connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) {
        const int id = table_->item(row, 0)->data(Qt::UserRole).toInt();
        findings_->select(id);
        emit goTo(id);
    });
    connect(type_, QOverload<int>::of(&QComboBox::activated), this, &FindingsPanel::applyEdit);
    connect(segment_, QOverload<int>::of(&QComboBox::activated), this, &FindingsPanel::applyEdit);
    connect(size_, &QDoubleSpinBox::editingFinished, this, &FindingsPanel::applyEdit);
    connect(note_, &QLineEdit::editingFinished, this, &FindingsPanel::applyEdit);
    connect(useRuler_, &QPushButton::clicked, this, [this] {
        const Finding* f = findings_->find(findings_->selected());
        if (!f || !(findings_->rulerLengthMm() > 0))
            return;
        Finding edited = *f;
        edited.sizeMm = findings_->rulerLengthMm();
        const SceneRuler r = *findings_->ruler();
        edited.ruler = Ruler{{r.aMm.x, r.aMm.y, r.aMm.z}, {r.bMm.x, r.bMm.y, r.bMm.z}};
        findings_->update(edited);
    });
    connect(remove_, &QPushButton::clicked, this,
            [this] { findings_->remove(findings_->selected()); });
    connect(undo_, &QPushButton::clicked, findings_, &FindingsController::undo);
    connect(redo_, &QPushButton::clicked, findings_, &FindingsController::redo);
    rebuild();
}

QString FindingsPanel::categoryText() const {
    return category_->text();
}

void FindingsPanel::rebuild() {
    updating_ = true;
    const auto& list = findings_->findings();
    table_->setRowCount(int(list.size()));
    for (int row = 0; row < int(list.size()); ++row) {
        const Finding& f = list[std::size_t(row)];
        const auto crads = suggestedCRads(f);
        const QString cells[5] = {QString::number(f.id), colonSegmentName(f.segment),
                                  findingTypeName(f.type),
                                  f.sizeMm > 0 ? QString::number(f.sizeMm, 'f', 1) : "-",
                                  crads ? cradsName(*crads) : "-"};
        for (int c = 0; c < 5; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            item->setData(Qt::UserRole, f.id);
            if (!f.note.empty())
                item->setToolTip(QString::fromStdString(f.note));
            table_->setItem(row, c, item);
        }
        if (f.id == findings_->selected())
            table_->selectRow(row);
    }
    const CRadsCategory c = studyCRads(list);
    category_->setText(findings_->error().isEmpty()
                           ? tr("C-RADS %1: %2").arg(cradsName(c), cradsMeaning(c))
                           : tr("findings.json unreadable: %1").arg(findings_->error()));
    undo_->setEnabled(!findings_->undoText().isEmpty());
    undo_->setToolTip(findings_->undoText());
    redo_->setEnabled(!findings_->redoText().isEmpty());
    redo_->setToolTip(findings_->redoText());
    showSelected();
    updating_ = false;
}

void FindingsPanel::showSelected() {
    const Finding* f = findings_->find(findings_->selected());
    for (QWidget* w :
         std::initializer_list<QWidget*>{type_, segment_, size_, note_, remove_, useRuler_})
        w->setEnabled(f != nullptr);
    if (!f)
        return;
    type_->setCurrentIndex(int(f->type));
    segment_->setCurrentIndex(int(f->segment));
    size_->setValue(f->sizeMm);
    note_->setText(QString::fromStdString(f->note));
}

void FindingsPanel::applyEdit() {
    if (updating_)
        return;
    const Finding* f = findings_->find(findings_->selected());
    if (!f)
        return;
    Finding edited = *f;
    edited.type = FindingType(type_->currentIndex());
    if (ColonSegment(segment_->currentIndex()) != f->segment) {
        edited.segment = ColonSegment(segment_->currentIndex());
        edited.segmentEdited = true;
    }
    edited.sizeMm = size_->value();
    edited.note = note_->text().toStdString();
    if (edited != *f)
        findings_->update(edited);
}

} // namespace wvc
