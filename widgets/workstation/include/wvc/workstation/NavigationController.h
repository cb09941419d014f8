#pragma once
/// @file NavigationController.h
/// @brief The workstation's one navigation state, shared by every view, with play/pause.

#include "wvc/core/NavigationState.h"

#include <QObject>

class QTimer;

namespace wvc {

/// @brief Owns the NavigationState the workstation's views show and changes it on user
/// request: play/pause at a speed, step, jump, direction, flip, look-around and zoom.
/// Every change emits stateChanged once.
class NavigationController : public QObject {
    Q_OBJECT
public:
    explicit NavigationController(QObject* parent = nullptr);

    /// Resets to the rectum end of a path with `cameraCount` positions (0 = no study), all
    /// of them stops.
    void reset(int cameraCount);
    /// Resets to the rectum end; playing and stepping move between `stops` (over the cameras
    /// on bridges across collapsed segments), the slider's jumpTo reaches every camera.
    void reset(const CenterlineStops& stops);
    const NavigationState& state() const { return state_; }
    int cameraCount() const { return stops_.cameraCount(); }
    bool isPlaying() const;
    double speed() const { return framesPerSecond_; }

public slots:
    void setState(const wvc::NavigationState& state);
    void setPlaying(bool playing);
    void togglePlaying() { setPlaying(!isPlaying()); }
    void setSpeed(double framesPerSecond);
    /// Moves `steps` stops in the viewing direction (negative: against it), up to the ends.
    void step(int steps);
    void jumpTo(int cameraIndex);
    void setForward(bool forward);
    void toggleDirection() { setForward(state_.direction < 0); }
    void flip();
    void rotate(float dx, float dy, int viewSide, bool overview);
    void zoom(float dy, int viewSide, bool overview);
    void resetView();

signals:
    void stateChanged(const wvc::NavigationState& state);
    void playingChanged(bool playing);
    /// A play or step went over `cameras` positions that are not stops (a collapsed segment).
    void passedOver(int cameras);

private:
    void advance();
    void commit(const NavigationState& next);

    NavigationState state_;
    CenterlineStops stops_;
    double framesPerSecond_ = 5.0;
    QTimer* timer_;
};

} // namespace wvc
