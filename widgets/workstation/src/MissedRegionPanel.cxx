#include "wvc/workstation/MissedRegionPanel.h"

#include "wvc/reading/StudyReading.h"

#include <QAction>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace wvc {

namespace {
constexpr qint64 kPlayingRefreshMs = 5000;
constexpr int kMaxRows = 200;

QTableWidgetItem* number(double value, int decimals) {
    auto* item = new QTableWidgetItem(QString::number(value, 'f', decimals));
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}
} // namespace

MissedRegionPanel::MissedRegionPanel(QWidget* parent) : QDockWidget(tr("Missed regions"), parent) {
    setObjectName("missedRegionPanel");
    auto* body = new QWidget(this);
    summary_ = new QLabel(tr("No study open"));
    summary_->setObjectName("missedRegionSummary");
    summary_->setWordWrap(true);
    table_ = new QTableWidget(0, 5);
    table_->setObjectName("missedRegionTable");
    table_->setHorizontalHeaderLabels(
        {tr("Area mm²"), tr("Smallest mm"), tr("Largest mm"), tr("Camera"), tr("Shown")});
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setToolTip(tr("Unseen patches of the colon wall with a smallest diameter of 5 mm or "
                          "more, largest first; double-click one to look at it"));
    next_ = new QAction(tr("Next missed region"), this);
    next_->setObjectName("nextMissedRegion");
    next_->setShortcut(QKeySequence(Qt::Key_N));
    next_->setToolTip(tr("Turn the camera to the largest missed region not shown yet (N)"));
    next_->setEnabled(false);
    connect(next_, &QAction::triggered, this, &MissedRegionPanel::nextRequested);
    auto* button = new QPushButton(tr("Next missed region (N)"));
    button->setObjectName("nextMissedButton");
    connect(button, &QPushButton::clicked, next_, &QAction::trigger);
    connect(next_, &QAction::changed, button,
            [this, button] { button->setEnabled(next_->isEnabled()); });
    button->setEnabled(false);
    connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
        if (row >= 0 && row < static_cast<int>(regions_.size()))
            emit regionChosen(regions_[static_cast<std::size_t>(row)]);
    });
    auto* column = new QVBoxLayout(body);
    column->addWidget(summary_);
    column->addWidget(table_);
    column->addWidget(button);
    setWidget(body);
}

void MissedRegionPanel::setReading(StudyReading* reading) {
    reading_ = reading;
    listedGeneration_ = ~0ull;
    regions_.clear();
    next_->setEnabled(reading_ != nullptr);
    fill();
    refresh();
}

void MissedRegionPanel::refresh(bool playing) {
    if (!reading_ || reading_->generation() == listedGeneration_)
        return;
    if (playing && sinceRefresh_.isValid() && sinceRefresh_.elapsed() < kPlayingRefreshMs)
        return;
    listedGeneration_ = reading_->generation();
    regions_ = *reading_->missedRegions();
    sinceRefresh_.start();
    fill();
}

void MissedRegionPanel::fill() {
    if (!reading_) {
        table_->setRowCount(0);
        summary_->setText(tr("No study open"));
        return;
    }
    double area = 0.0;
    for (const MissedRegion& r : regions_)
        area += r.areaMm2;
    summary_->setText(tr("%1 missed regions of 5 mm or more, %2 mm² in all (largest first)")
                          .arg(regions_.size())
                          .arg(area, 0, 'f', 0));
    const int rows = std::min<int>(kMaxRows, static_cast<int>(regions_.size()));
    table_->setRowCount(rows);
    for (int row = 0; row < rows; ++row) {
        const MissedRegion& r = regions_[static_cast<std::size_t>(row)];
        table_->setItem(row, 0, number(r.areaMm2, 0));
        table_->setItem(row, 1, number(r.minDiameterMm, 1));
        table_->setItem(row, 2, number(r.maxDiameterMm, 1));
        table_->setItem(row, 3, number(r.cameraIndex, 0));
        table_->setItem(row, 4,
                        new QTableWidgetItem(r.reviewedFraction >= 0.5 ? tr("yes") : QString()));
    }
}

} // namespace wvc
