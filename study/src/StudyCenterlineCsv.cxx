/// @file StudyCenterlineCsv.cxx
/// @brief Writing and parsing centerline.csv.

#include "StudyCenterlineCsv.h"

#include "wvc/core/Error.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace wvc {

std::string StudyCenterlineCsv::format(const std::vector<CenterlinePoint>& path,
                                       const StudyInfo& info) {
    std::string out = std::string(kHeader) + "\n";
    char line[256];
    for (const auto& p : path) {
        double xyz[3];
        for (int a = 0; a < 3; ++a)
            xyz[a] = info.originMm[a] + p.ijk[a] * info.spacingMm[a];
        std::snprintf(line, sizeof line, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", p.ijk[0], p.ijk[1],
                      p.ijk[2], xyz[0], xyz[1], xyz[2], p.radiusMm);
        out += line;
    }
    return out;
}

namespace {

/// Parses exactly seven comma-separated finite numbers; false otherwise.
bool parseRow(const std::string& line, double v[7]) {
    const char* s = line.c_str();
    for (int n = 0; n < 7; ++n) {
        char* end = nullptr;
        v[n] = std::strtod(s, &end);
        if (end == s || !std::isfinite(v[n]))
            return false;
        s = end;
        if (n < 6) {
            if (*s != ',')
                return false;
            ++s;
        }
    }
    while (*s == '\r' || *s == ' ')
        ++s;
    return *s == '\0';
}

} // namespace

std::vector<CenterlinePoint> StudyCenterlineCsv::read(const std::string& filePath,
                                                      const StudyInfo& info) {
    std::ifstream in(filePath);
    if (!in)
        throw InputError("study file centerline.csv is missing or unreadable");
    std::string line;
    std::getline(in, line);
    if (!line.empty() && line.back() == '\r')
        line.pop_back();
    if (line != kHeader)
        throw InputError(std::string("study file centerline.csv does not start with the header ") +
                         kHeader);
    std::vector<CenterlinePoint> path;
    for (int row = 2; std::getline(in, line); ++row) {
        if (line.empty() || line == "\r")
            continue;
        double v[7];
        if (!parseRow(line, v) || path.size() > 10000000)
            throw InputError("study file centerline.csv: line " + std::to_string(row) +
                             " is not seven numbers");
        CenterlinePoint p;
        p.ijk = {v[0], v[1], v[2]};
        p.xyzMm = {v[3], v[4], v[5]};
        p.radiusMm = v[6];
        path.push_back(p);
    }
    if (int(path.size()) != info.cameraCount)
        throw InputError("study file centerline.csv has " + std::to_string(path.size()) +
                         " rows, study.json says camera_count " + std::to_string(info.cameraCount));
    return path;
}

} // namespace wvc
