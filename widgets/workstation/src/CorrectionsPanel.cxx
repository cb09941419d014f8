/// @file CorrectionsPanel.cxx
/// @brief Region and bridge lists, correction buttons and the click mode.

#include "wvc/workstation/CorrectionsPanel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace wvc {

namespace {
constexpr int kRegionRole = Qt::UserRole;    ///< region id (0: not a region)
constexpr int kPointRole = Qt::UserRole + 1; ///< x, y, z mm of where it is
const QColor kDroppedColor(200, 110, 20);
const QColor kBridgeColor(200, 30, 30);
} // namespace

CorrectionsPanel::CorrectionsPanel(CorrectionsController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
    setObjectName("correctionsPanel");
    auto* layout = new QVBoxLayout(this);
    facts_ = new QLabel;
    facts_->setWordWrap(true);
    facts_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(facts_);
    list_ = new QTreeWidget;
    list_->setObjectName("regionList");
    list_->setHeaderLabels({tr("What preparation decided"), tr("Volume / length")});
    list_->setRootIsDecorated(true);
    layout->addWidget(list_, 1);
    auto* modeRow = new QHBoxLayout;
    modeRow->addWidget(new QLabel(tr("A click in a slice or the overview:")));
    mode_ = new QComboBox;
    mode_->setObjectName("correctionMode");
    mode_->addItems({tr("navigates"), tr("includes the region"), tr("excludes the region"),
                     tr("adds a waypoint")});
    modeRow->addWidget(mode_, 1);
    layout->addLayout(modeRow);
    auto* buttons = new QHBoxLayout;
    include_ = new QPushButton(tr("Include"));
    include_->setObjectName("includeRegion");
    exclude_ = new QPushButton(tr("Exclude"));
    exclude_->setObjectName("excludeRegion");
    undo_ = new QPushButton(tr("Undo"));
    undo_->setObjectName("undoCorrection");
    for (QPushButton* b : {include_, exclude_, undo_})
        buttons->addWidget(b);
    layout->addLayout(buttons);
    status_ = new QLabel;
    status_->setObjectName("correctionStatus");
    layout->addWidget(status_);

    connect(list_, &QTreeWidget::itemClicked, this,
            [this](QTreeWidgetItem* item, int) { onItemClicked(item); });
    connect(list_, &QTreeWidget::itemSelectionChanged, this, &CorrectionsPanel::updateButtons);
    connect(mode_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this](int index) {
        controller_->setMode(static_cast<CorrectionsController::Mode>(index));
    });
    connect(controller_, &CorrectionsController::modeChanged, this,
            [this](CorrectionsController::Mode m) { mode_->setCurrentIndex(int(m)); });
    connect(include_, &QPushButton::clicked, this, [this] {
        if (const int id = selectedRegion())
            controller_->include(id);
    });
    connect(exclude_, &QPushButton::clicked, this, [this] {
        if (const int id = selectedRegion())
            controller_->exclude(id);
    });
    connect(undo_, &QPushButton::clicked, controller_, &CorrectionsController::undo);
    auto* undoKey = new QShortcut(QKeySequence::Undo, this);
    undoKey->setContext(Qt::WidgetWithChildrenShortcut);
    connect(undoKey, &QShortcut::activated, controller_, &CorrectionsController::undo);
    connect(controller_, &CorrectionsController::historyChanged, this,
            &CorrectionsPanel::updateButtons);
    updateButtons();
}

void CorrectionsPanel::showStudy(const QString& info) {
    facts_->setText(info);
    fill();
    updateButtons();
}

void CorrectionsPanel::showStatus(const QString& text) {
    status_->setText(text);
}

void CorrectionsPanel::fill() {
    list_->clear();
    const std::shared_ptr<const Study> study = controller_->study();
    if (!study)
        return;
    const auto point = [](const std::array<double, 3>& mm) {
        return QVariantList{mm[0], mm[1], mm[2]};
    };
    auto* regions =
        new QTreeWidgetItem(list_, {tr("Regions (%1)").arg(study->info.regions.size())});
    for (const StudyRegion& r : study->info.regions) {
        auto* item = new QTreeWidgetItem(
            regions, {tr("#%1 %2: %3")
                          .arg(r.id)
                          .arg(QString::fromStdString(r.kind), r.kept ? tr("kept") : tr("dropped")),
                      tr("%1 mL").arg(r.volumeMl, 0, 'f', r.volumeMl < 10 ? 1 : 0)});
        item->setData(0, kRegionRole, r.id);
        item->setData(0, kPointRole, point(r.centreMm));
        if (!r.kept)
            item->setForeground(0, kDroppedColor);
    }
    auto* bridges =
        new QTreeWidgetItem(list_, {tr("Bridges (%1)").arg(study->info.bridges.size())});
    int n = 0;
    for (const StudyBridge& b : study->info.bridges) {
        auto* item = new QTreeWidgetItem(
            bridges, {tr("bridge %1: %2").arg(++n).arg(QString::fromStdString(b.crossed)),
                      tr("%1 mm").arg(b.lengthMm, 0, 'f', 0)});
        std::array<double, 3> mid{};
        for (int a = 0; a < 3; ++a)
            mid[size_t(a)] = 0.5 * (b.fromMm[size_t(a)] + b.toMm[size_t(a)]);
        item->setData(0, kRegionRole, 0);
        item->setData(0, kPointRole, point(mid));
        item->setForeground(0, kBridgeColor);
    }
    regions->setExpanded(true);
    bridges->setExpanded(true);
    list_->resizeColumnToContents(0);
}

void CorrectionsPanel::onItemClicked(QTreeWidgetItem* item) {
    const QVariantList p = item->data(0, kPointRole).toList();
    if (p.size() == 3)
        emit goTo(glm::dvec3(p[0].toDouble(), p[1].toDouble(), p[2].toDouble()));
}

int CorrectionsPanel::selectedRegion() const {
    const QList<QTreeWidgetItem*> items = list_->selectedItems();
    return items.isEmpty() ? 0 : items.front()->data(0, kRegionRole).toInt();
}

void CorrectionsPanel::updateButtons() {
    const bool region = selectedRegion() > 0;
    include_->setEnabled(region);
    exclude_->setEnabled(region);
    const CorrectionHistory& h = controller_->history();
    undo_->setEnabled(h.canUndo());
    undo_->setText(h.canUndo() ? tr("Undo %1").arg(QString::fromStdString(h.lastEdit()))
                               : tr("Undo"));
}

} // namespace wvc
