#pragma once
/// @file SessionStats.h
/// @brief What a viewer session measured: frames and bytes received, frames shown, frame
/// rate and the wait before the first frame of each series (paper Figs. 9-11, Table 2).

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace wvc {

/// @brief Counters and timings of one session; RemoteSession fills it in.
struct SessionStats {
    std::size_t framesReceived = 0;
    std::size_t framesShown = 0;
    std::size_t framesDropped = 0;           ///< received but dropped on pause
    std::vector<std::uint32_t> shownIndices; ///< frame indices in the order shown
    std::vector<std::int32_t> shownCameras;  ///< camera index of each shown frame
    std::uint64_t bytesImage = 0;            ///< image payload bytes received
    std::uint64_t bytesVector = 0;           ///< vector payload bytes received
    double elapsedS = 0.0;           ///< from the session being ready to the last frame shown
    std::vector<double> seriesWaitS; ///< per play series: request sent -> first frame shown
    double decodeMsTotal = 0.0;
    double serverRenderMsTotal = 0.0, serverComposeMsTotal = 0.0, serverEncodeMsTotal = 0.0;
    std::size_t fullFrames = 0, halfFrames = 0;     ///< shown frames by size
    std::map<std::string, std::size_t> codecFrames; ///< shown frames by codec wire name

    double fps() const { return elapsedS > 0 ? framesShown / elapsedS : 0.0; }
    double meanWaitS() const;
    /// JSON object with at least frames_received, frame_indices, bytes_image, bytes_vector,
    /// elapsed_s, fps, mean_wait_s.
    std::string toJson() const;
};

} // namespace wvc
