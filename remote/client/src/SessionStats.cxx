/// @file SessionStats.cxx
#include "wvc/client/SessionStats.h"

#include <nlohmann/json.hpp>

#include <numeric>

namespace wvc {

double SessionStats::meanWaitS() const {
    if (seriesWaitS.empty())
        return 0.0;
    return std::accumulate(seriesWaitS.begin(), seriesWaitS.end(), 0.0) / seriesWaitS.size();
}

std::string SessionStats::toJson() const {
    nlohmann::json j;
    const double shown = framesShown ? double(framesShown) : 1.0;
    j["frames_received"] = framesReceived;
    j["frames_shown"] = framesShown;
    j["frames_dropped"] = framesDropped;
    j["frame_indices"] = shownIndices;
    j["camera_indices"] = shownCameras;
    j["bytes_image"] = bytesImage;
    j["bytes_vector"] = bytesVector;
    j["elapsed_s"] = elapsedS;
    j["fps"] = fps();
    j["mean_wait_s"] = meanWaitS();
    j["series_wait_s"] = seriesWaitS;
    j["full_frames"] = fullFrames;
    j["half_frames"] = halfFrames;
    j["codec_frames"] = codecFrames;
    j["mean_decode_ms"] = decodeMsTotal / shown;
    j["mean_server_render_ms"] = serverRenderMsTotal / shown;
    j["mean_server_compose_ms"] = serverComposeMsTotal / shown;
    j["mean_server_encode_ms"] = serverEncodeMsTotal / shown;
    return j.dump(2);
}

} // namespace wvc
