#pragma once
/// @file ControlPanel.h
/// @brief The handheld's user control panel (paper Fig. 3b): play/pause, navigation direction,
/// flip view, frame size, series length, next missed region, and a one-line status.

#include <QWidget>

class QComboBox;
class QLabel;
class QSpinBox;
class QToolButton;

namespace wvc {

/// @brief Buttons in the paper's order, left to right: play/pause, navigation direction, flip
/// viewing direction; then frame size (full/half/auto), series length and "next missed region"
/// (enabled where the server keeps a reading). Emits what the user asked; the controller
/// decides and reflects the outcome back through the setters.
class ControlPanel : public QWidget {
    Q_OBJECT
public:
    enum class SizeMode { Full = 0, Half = 1, Auto = 2 };
    explicit ControlPanel(QWidget* parent = nullptr);

    void setPlaying(bool playing);
    void setForward(bool forward);
    void setSizeMode(SizeMode mode);
    void setSeriesLength(int n);
    void setStatus(const QString& text);
    /// Enables "next missed region" (the server keeps a reading of its study).
    void setMissedRegionsAvailable(bool available);
    bool isPlaying() const { return playing_; }
    bool isForward() const { return forward_; }
    SizeMode sizeMode() const;
    int seriesLength() const;

signals:
    void playToggled(bool play);
    void directionToggled(bool forward);
    void flipClicked();
    void sizeModeChanged(wvc::ControlPanel::SizeMode mode);
    void seriesLengthChanged(int n);
    void nextMissedClicked();

private:
    QToolButton* play_;
    QToolButton* direction_;
    QToolButton* flip_;
    QToolButton* missed_;
    QComboBox* size_;
    QSpinBox* series_;
    QLabel* status_;
    bool playing_ = false;
    bool forward_ = true;
};

} // namespace wvc
