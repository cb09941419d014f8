#pragma once
/// @file StudyFolder.h
/// @brief The study folder on disk: what wvc-prepare writes and every other tool reads.

#include "wvc/study/Study.h"

#include <string>

namespace wvc {

/// @brief Reads and writes a prepared study folder.
///
/// Files (exactly these): `study.json` (format "wvc-study", version 1, grid, counts, timings,
/// axes, source, notes), `ct.vti` (int16 HU), `lumen.vti` (uint8 0/1), `distance.vti` (uint8),
/// `colon.vtp` (surface), `centerline.vtp` (one polyline, point data "radius_mm"),
/// `centerline.csv` (header `i,j,k,x_mm,y_mm,z_mm,radius_mm`, rectum first); optionally
/// `regions.vti` (uint16 region ids of study.json "regions") and `lumen_prepared.vti` (the
/// lumen before the radiologist's corrections, present once corrections were applied). Volumes are
/// zlib-compressed binary appended VTK XML on the input's grid. Every file is written to a
/// temporary beside it and renamed into place; study.json goes last (and an old one is removed
/// first), so a folder with a study.json always holds a complete study.
class StudyFolder {
public:
    static constexpr int kVersion = 1;

    /// Writes `study` into `dir` (created if missing; existing study files are replaced).
    /// Throws IoError when the folder or a file cannot be written, InputError when the study
    /// is incomplete (a missing volume, volumes on different grids).
    static void write(const std::string& dir, const Study& study);
    /// After the radiologist's corrections: replaces the files they change (lumen, distance
    /// field, surface, centerline, the prepared lumen, study.json) and leaves ct.vti and
    /// regions.vti as they are. Same guarantees as write().
    static void writeCorrected(const std::string& dir, const Study& study);

    /// Reads and validates a study folder: every file present and readable, format and
    /// version, the volumes' dimensions and scalar types, the grid of study.json, the CSV
    /// header and rows. Throws InputError with one sentence naming the file and the fault.
    static Study read(const std::string& dir);

    /// Only study.json and centerline.csv (info and path; no volumes, no meshes): for tools
    /// that place findings along the centerline. Throws InputError as read() does.
    static Study readSummary(const std::string& dir);

    /// True when `dir` holds a study.json of this format and version and every other study
    /// file is present (a cheap check; read() validates the content).
    static bool exists(const std::string& dir);
};

} // namespace wvc
