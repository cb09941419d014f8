// WorkstationWindow, second part: the "no study open" panel and the endoscopic look menu.
#include "wvc/workstation/WorkstationWindow.h"

#include "wvc/workstation/SceneViewWidget.h"
#include "wvc/workstation/SnapshotExporter.h"
#include "wvc/workstation/StudyViews.h"

#include <QAction>
#include <QActionGroup>
#include <QEvent>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

namespace wvc {

namespace {
const char* const kLookKey = "transferFunction";
const char* const kSmoothingKey = "wallSmoothing";
constexpr int kWelcomeWidth = 460; ///< the "no study open" panel, pixels
} // namespace

void WorkstationWindow::buildWelcome() {
    welcome_ = new QWidget;
    welcome_->setObjectName("welcome");
    welcome_->setAttribute(Qt::WA_StyledBackground);
    welcome_->setStyleSheet("#welcome { background: #202020; border-radius: 6px; } "
                            "QLabel { color: #e0e0e0; }");
    auto* column = new QVBoxLayout(welcome_);
    auto* text = new QLabel(tr("<h2>No study open</h2>"
                               "<p>Open a CT colonography scan: a DICOM folder or a volume file "
                               "(.nii, .nii.gz, .mha, .nrrd, .vti). It is prepared once, in five "
                               "stages, and kept beside the scan as a study folder, which "
                               "opens at once the next time.</p>"));
    text->setWordWrap(true);
    column->addWidget(text);
    auto* folder = new QPushButton(tr("Open DICOM or study folder...  (Ctrl+Shift+O)"));
    auto* file = new QPushButton(tr("Open scan file...  (Ctrl+O)"));
    connect(folder, &QPushButton::clicked, this, [this] { chooseAndOpen(true); });
    connect(file, &QPushButton::clicked, this, [this] { chooseAndOpen(false); });
    column->addWidget(folder);
    column->addWidget(file);
    // A child without a layout on the view, so the view's size hint (and the splitter's
    // share) stays as without it; centred on every resize by eventFilter().
    welcome_->setParent(endoscopic_);
    welcome_->setFixedWidth(kWelcomeWidth);
    welcome_->adjustSize();
    endoscopic_->installEventFilter(this);
}

bool WorkstationWindow::eventFilter(QObject* watched, QEvent* event) {
    if (watched == endoscopic_ && event->type() == QEvent::Resize && welcome_) {
        const QSize size = welcome_->sizeHint().expandedTo(welcome_->minimumSize());
        welcome_->setGeometry(QRect(QPoint((endoscopic_->width() - kWelcomeWidth) / 2,
                                           (endoscopic_->height() - size.height()) / 2),
                                    QSize(kWelcomeWidth, size.height())));
    }
    return QMainWindow::eventFilter(watched, event);
}

void WorkstationWindow::buildLookMenu(QMenu* view) {
    view->addSeparator();
    QMenu* looks = view->addMenu(tr("Endoscopic &look"));
    lookActions_ = new QActionGroup(this);
    for (int i = 0; i < kTransferFunctionPresetCount; ++i) {
        const auto preset = static_cast<TransferFunctionPreset>(i);
        QAction* a = looks->addAction(tr(transferFunctionPresetTitle(preset)), this,
                                      [this, preset] { setTransferFunctionPreset(preset); });
        a->setCheckable(true);
        a->setData(i);
        a->setObjectName(QString("look-") + transferFunctionPresetName(preset));
        a->setShortcut(QKeySequence(Qt::CTRL + Qt::Key_1 + i));
        lookActions_->addAction(a);
    }
    buildSmoothingMenu(looks);
}

void WorkstationWindow::buildSmoothingMenu(QMenu* looks) {
    looks->addSeparator();
    smoothingActions_ = new QActionGroup(this);
    for (int i = 0; i < kWallSmoothingPresetCount; ++i) {
        const auto preset = static_cast<WallSmoothingPreset>(i);
        QAction* a = looks->addAction(tr(wallSmoothingPresetTitle(preset)), this,
                                      [this, preset] { setWallSmoothing(preset); });
        a->setCheckable(true);
        a->setData(i);
        a->setObjectName(QString("smoothing-") + wallSmoothingPresetName(preset));
        smoothingActions_->addAction(a);
    }
}

void WorkstationWindow::setWallSmoothing(WallSmoothingPreset preset) {
    smoothing_ = preset;
    QSettings().setValue(kSmoothingKey, wallSmoothingPresetName(preset));
    if (smoothingActions_)
        for (QAction* a : smoothingActions_->actions())
            a->setChecked(a->data().toInt() == static_cast<int>(preset));
    exporter_->setWallSmoothing(preset); // the composed frames and the viewers
    if (views_) {
        views_->endoscopic().setWallSmoothing(preset);
        endoscopic_->renderNow();
    }
}

void WorkstationWindow::restoreWallSmoothing() {
    setWallSmoothing(
        parseWallSmoothingPreset(QSettings().value(kSmoothingKey).toString().toStdString())
            .value_or(WallSmoothingPreset::Standard));
}

void WorkstationWindow::setTransferFunctionPreset(TransferFunctionPreset preset) {
    look_ = preset;
    QSettings().setValue(kLookKey, transferFunctionPresetName(preset));
    if (lookActions_)
        for (QAction* a : lookActions_->actions())
            a->setChecked(a->data().toInt() == static_cast<int>(preset));
    exporter_->setTransferFunctionPreset(preset); // the composed frames and the viewers
    if (views_) {
        applyTransferFunctionPreset(*views_->endoscopic().volume()->GetProperty(), preset);
        endoscopic_->renderNow();
    }
}

void WorkstationWindow::restoreTransferFunctionPreset() {
    setTransferFunctionPreset(
        parseTransferFunctionPreset(QSettings().value(kLookKey).toString().toStdString())
            .value_or(TransferFunctionPreset::ColonWall));
}

} // namespace wvc
