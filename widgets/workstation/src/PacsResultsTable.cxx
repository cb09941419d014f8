#include "wvc/workstation/PacsResultsTable.h"

#include <QHeaderView>

namespace wvc {

namespace {

QString dateText(const std::string& date) {
    const QString d = QString::fromStdString(date);
    if (d.size() == 8)
        return d.left(4) + "-" + d.mid(4, 2) + "-" + d.right(2);
    return d;
}

QTableWidgetItem* cell(const QString& text, Qt::Alignment align = Qt::AlignLeft) {
    auto* item = new QTableWidgetItem(text);
    item->setTextAlignment(int(align | Qt::AlignVCenter));
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    return item;
}

} // namespace

PacsResultsTable::PacsResultsTable(QWidget* parent) : QTableWidget(parent) {
    setObjectName("pacsResults");
    setColumnCount(9);
    setHorizontalHeaderLabels({tr("Patient"), tr("Patient ID"), tr("Date"), tr("Study"), tr("#"),
                               tr("Series"), tr("Position"), tr("Images"), tr("Modality")});
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    verticalHeader()->hide();
    horizontalHeader()->setStretchLastSection(false);
    horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    horizontalHeader()->setSectionResizeMode(Series, QHeaderView::Stretch);
    setAlternatingRowColors(true);
}

void PacsResultsTable::showStudies(const std::vector<pacs::StudyRecord>& studies) {
    series_.clear();
    setRowCount(0);
    for (const pacs::StudyRecord& st : studies) {
        for (const pacs::SeriesRecord& s : st.series) {
            const int row = rowCount();
            insertRow(row);
            setItem(row, Patient, cell(QString::fromStdString(st.patientName).replace('^', ' ')));
            setItem(row, PatientId, cell(QString::fromStdString(st.patientId)));
            setItem(row, Date, cell(dateText(st.date)));
            setItem(row, Study, cell(QString::fromStdString(st.description)));
            setItem(row, Number, cell(QString::fromStdString(s.number), Qt::AlignRight));
            setItem(row, Series, cell(QString::fromStdString(s.description)));
            setItem(row, Position, cell(QString::fromStdString(pacs::patientPositionLabel(s))));
            setItem(row, Images,
                    cell(s.imageCount < 0 ? QStringLiteral("?") : QString::number(s.imageCount),
                         Qt::AlignRight));
            setItem(row, Modality, cell(QString::fromStdString(s.modality)));
            item(row, Series)
                ->setToolTip(tr("Series Instance UID %1").arg(QString::fromStdString(s.seriesUid)));
            series_.push_back(s);
        }
    }
    if (rowCount() > 0)
        selectRow(0);
}

std::optional<pacs::SeriesRecord> PacsResultsTable::selectedSeries() const {
    const QModelIndexList rows = selectionModel()->selectedRows();
    if (rows.isEmpty() || rows.front().row() >= int(series_.size()))
        return std::nullopt;
    return series_[std::size_t(rows.front().row())];
}

} // namespace wvc
