#include "wvc/workstation/PreparationProgress.h"

#include <QFileInfo>
#include <QProgressDialog>
#include <QPushButton>

namespace wvc {

namespace {
/// What each preparation stage does, in the words of the progress dialog.
QString stageText(const QString& stage) {
    if (stage == "load")
        return QObject::tr("reading the scan");
    if (stage == "segment")
        return QObject::tr("finding the colon (segmentation, electronic cleansing)");
    if (stage == "distance")
        return QObject::tr("computing the distance field");
    if (stage == "centerline")
        return QObject::tr("tracing the centerline from rectum to cecum");
    if (stage == "surface")
        return QObject::tr("building the colon surface");
    return stage;
}
} // namespace

PreparationProgress::PreparationProgress(QWidget* window) : QObject(window), window_(window) {}

PreparationProgress::~PreparationProgress() {
    close();
}

void PreparationProgress::create() {
    dialog_ = new QProgressDialog(tr("Preparing the study..."), QString(), 0, 500, window_);
    dialog_->setObjectName("preparationProgress");
    auto* cancel = new QPushButton(tr("Cancel"));
    cancel->setAutoDefault(false);
    cancel->setDefault(false);
    dialog_->setCancelButton(cancel);
    dialog_->setWindowTitle(tr("Preparing the study"));
    dialog_->setMinimumDuration(0);
    dialog_->setMinimumWidth(440);
    dialog_->setAutoReset(false); // stays up while the study is written and opened
    dialog_->setAutoClose(false);
    dialog_->setWindowModality(Qt::WindowModal);
    connect(dialog_, &QProgressDialog::canceled, this, &PreparationProgress::cancelled);
}

void PreparationProgress::update(const QString& path, const QString& stage, int index,
                                 double fraction) {
    if (!dialog_)
        create();
    const QString name = QFileInfo(path).fileName();
    const bool done = index == 5 && fraction >= 1.0;
    dialog_->setLabelText(
        done ? tr("Preparing %1\nWriting the study folder and opening it...").arg(name)
             : tr("Preparing %1\nStage %2 of 5: %3").arg(name).arg(index).arg(stageText(stage)));
    dialog_->setValue(std::max(0, index - 1) * 100 + static_cast<int>(fraction * 100.0));
}

void PreparationProgress::setText(const QString& text) {
    if (dialog_)
        dialog_->setLabelText(text);
}

void PreparationProgress::close() {
    delete dialog_;
    dialog_ = nullptr;
}

} // namespace wvc
