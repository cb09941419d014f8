#pragma once
/// @file StudyCenterlineCsv.h
/// @brief Private: centerline.csv of the study folder.

#include "wvc/study/Study.h"

#include <string>
#include <vector>

namespace wvc {

/// @brief centerline.csv: header `i,j,k,x_mm,y_mm,z_mm,radius_mm`, one camera position per
/// row, rectum first; x,y,z = origin + ijk * spacing.
class StudyCenterlineCsv {
public:
    static constexpr const char* kHeader = "i,j,k,x_mm,y_mm,z_mm,radius_mm";
    /// The file's text for `path`; x,y,z are recomputed from ijk and the grid of `info`.
    static std::string format(const std::vector<CenterlinePoint>& path, const StudyInfo& info);
    /// Parses and checks the file (header, 7 finite numbers a row, row count equal to
    /// info.cameraCount). Throws InputError naming the line.
    static std::vector<CenterlinePoint> read(const std::string& filePath, const StudyInfo& info);
};

} // namespace wvc
