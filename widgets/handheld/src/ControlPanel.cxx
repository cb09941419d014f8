#include "wvc/widgets/ControlPanel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

namespace wvc {

namespace {
QToolButton* makeButton(QWidget* parent, const QString& text, const QString& tip) {
    auto* b = new QToolButton(parent);
    b->setText(text);
    b->setToolTip(tip);
    b->setAutoRaise(false);
    b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    return b;
}
} // namespace

ControlPanel::ControlPanel(QWidget* parent) : QWidget(parent) {
    play_ = makeButton(this, tr("Play"), tr("Play or pause the fly-through"));
    play_->setObjectName("play");
    direction_ = makeButton(this, tr("Fwd"), tr("Navigation direction: rectum to cecum or back"));
    direction_->setObjectName("direction");
    flip_ = makeButton(this, tr("Flip"), tr("Turn the viewing direction by 180 degrees"));
    flip_->setObjectName("flip");
    missed_ = makeButton(this, tr("Missed"),
                         tr("Look at the next region of the colon wall not seen yet"));
    missed_->setObjectName("nextMissed");
    missed_->setEnabled(false);
    size_ = new QComboBox(this);
    size_->setObjectName("size");
    size_->addItems({tr("Full"), tr("Half"), tr("Auto")});
    size_->setToolTip(tr("Frame size: full 480x576, half 240x288, or half while moving"));
    series_ = new QSpinBox(this);
    series_->setObjectName("series");
    series_->setRange(1, 30);
    series_->setValue(5);
    series_->setToolTip(tr("Frames per series request"));
    status_ = new QLabel(this);
    status_->setObjectName("status");
    status_->setText(tr("not connected"));

    auto* row = new QHBoxLayout;
    row->setContentsMargins(2, 2, 2, 0);
    row->setSpacing(2);
    for (QWidget* w : {static_cast<QWidget*>(play_), static_cast<QWidget*>(direction_),
                       static_cast<QWidget*>(flip_), static_cast<QWidget*>(size_),
                       static_cast<QWidget*>(series_), static_cast<QWidget*>(missed_)})
        row->addWidget(w);
    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(0);
    column->addLayout(row);
    column->addWidget(status_);

    connect(play_, &QToolButton::clicked, this, [this] { emit playToggled(!playing_); });
    connect(direction_, &QToolButton::clicked, this, [this] { emit directionToggled(!forward_); });
    connect(flip_, &QToolButton::clicked, this, &ControlPanel::flipClicked);
    connect(missed_, &QToolButton::clicked, this, &ControlPanel::nextMissedClicked);
    connect(size_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
            [this](int i) { emit sizeModeChanged(static_cast<SizeMode>(i)); });
    connect(series_, QOverload<int>::of(&QSpinBox::valueChanged), this,
            &ControlPanel::seriesLengthChanged);
}

void ControlPanel::setPlaying(bool playing) {
    playing_ = playing;
    play_->setText(playing ? tr("Pause") : tr("Play"));
}

void ControlPanel::setForward(bool forward) {
    forward_ = forward;
    direction_->setText(forward ? tr("Fwd") : tr("Back"));
}

void ControlPanel::setSizeMode(SizeMode mode) {
    const QSignalBlocker block(size_);
    size_->setCurrentIndex(static_cast<int>(mode));
}

void ControlPanel::setSeriesLength(int n) {
    const QSignalBlocker block(series_);
    series_->setValue(n);
}

void ControlPanel::setStatus(const QString& text) {
    status_->setText(text);
}

void ControlPanel::setMissedRegionsAvailable(bool available) {
    missed_->setEnabled(available);
}

ControlPanel::SizeMode ControlPanel::sizeMode() const {
    return static_cast<SizeMode>(size_->currentIndex());
}

int ControlPanel::seriesLength() const {
    return series_->value();
}

} // namespace wvc
