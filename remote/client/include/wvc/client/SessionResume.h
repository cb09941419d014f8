#pragma once
/// @file SessionResume.h
/// @brief What a viewer takes over to a new connection after losing one: the camera on
/// screen, the navigation direction, the flip, and the settings the server last confirmed
/// (main view, frame size, series length, codec and quality).

#include "wvc/client/DecodedFrame.h"
#include "wvc/client/ViewerSettings.h"
#include "wvc/protocol/Messages.h"

namespace wvc {

class RemoteSession;

/// @brief Records a session's state as it goes, and restores it on a new session.
///
/// The look-around of a drag is not restored: the protocol has no command that sets it, and
/// the frame after reconnecting looks along the centerline again.
class SessionResume {
public:
    /// Every CommandDone: the server's settings and navigation state after the command.
    void record(const protocol::CommandDone& done);
    /// Every frame shown: the camera the user sees (it leads the last CommandDone while a
    /// series plays).
    void record(const DecodedFrame& frame);
    /// Nothing recorded yet (a first connection).
    bool empty() const { return !haveDone_ && cameraIndex_ < 0; }
    void clear();

    /// `base` with what the Hello should ask for: main view, size mode, series length, codec.
    ViewerSettings helloSettings(ViewerSettings base) const;
    /// After the new session is ready: direction, the camera (a step, one still frame) and
    /// the flip (one more still). Sends a refresh when nothing was recorded.
    void apply(RemoteSession& session) const;

    int cameraIndex() const { return cameraIndex_; }
    int direction() const { return direction_; }
    bool flipped() const { return flipped_; }
    const protocol::CommandDone& lastDone() const { return done_; }

private:
    protocol::CommandDone done_;
    bool haveDone_ = false;
    int cameraIndex_ = -1;
    int direction_ = 1;
    bool flipped_ = false;
};

} // namespace wvc
