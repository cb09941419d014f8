#pragma once
/// @file CorrectionsCacheState.h
/// @brief Private to CorrectionsApplier: the contents of a CorrectionsCache.

#include "wvc/corrections/CorrectionsCache.h"
#include "wvc/study/CenterlineCache.h"
#include "wvc/study/DistanceField.h"

#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <mutex>
#include <vector>

namespace wvc {

/// @brief The lumen the cache is of, its fields and surface, and the piece routes.
struct CorrectionsCache::State {
    std::mutex turn;                      ///< one re-run or warm-up at a time
    vtkSmartPointer<vtkImageData> lumen;  ///< the lumen the fields and surface are of
    DistanceField::Fields fields;         ///< its exact distances (bytes and mm)
    vtkSmartPointer<vtkPolyData> surface; ///< its surface
    CenterlineCache centerline;           ///< piece routes of the last centerline
    /// @brief The last lumen edited from a prepared one, and what it was edited with: the
    /// same regions and growth from the same prepared lumen give the same lumen.
    struct LumenEdit {
        vtkSmartPointer<vtkImageData> from, lumen;
        std::vector<int> include, exclude;
        int growVoxels = 0;
        double boundaryHu = 0, gasHu = 0;
        long long added = 0, removed = 0; ///< what the edit added and took away
    } edit;
};

} // namespace wvc
