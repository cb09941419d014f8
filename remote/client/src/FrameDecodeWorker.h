#pragma once
/// @file FrameDecodeWorker.h
/// @brief Private: the object living on the decode thread, with its codec objects.

#include "wvc/client/DecodedFrame.h"
#include "wvc/codecs/ImageCodec.h"

#include <QObject>

#include <array>
#include <memory>

namespace wvc {

/// @brief Decodes Frame messages; keeps one codec object per codec id. Used on one thread.
class FrameDecodeWorker : public QObject {
public:
    DecodedFrame decode(const protocol::Frame& frame);

private:
    std::array<std::unique_ptr<ImageCodec>, kCodecCount> codecs_;
};

} // namespace wvc
