#pragma once
/// @file Study.h
/// @brief A prepared study in memory: what preparation produces and what rendering and the
/// server consume. On disk it is the study folder (StudyFolder.h).

#include "wvc/core/CenterlineStops.h"

#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace wvc {

/// @brief One camera position on the centerline (one row of centerline.csv).
struct CenterlinePoint {
    std::array<double, 3> ijk{};   ///< voxel indices (float), file voxel order
    std::array<double, 3> xyzMm{}; ///< origin + ijk * spacing
    double radiusMm = 0.0;         ///< distance to the lumen wall there
};

/// @brief A region preparation decided on: a gas region or a tagged-fluid pool, kept as
/// colon lumen or dropped, and why (study.json "regions"; its voxels in regions.vti).
struct StudyRegion {
    int id = 0;                       ///< label in regions.vti (1..65535)
    std::string kind;                 ///< "colon gas", "lung", "stomach", "small-bowel gas", ...
    bool kept = false;                ///< in the prepared lumen
    double volumeMl = 0;              ///< its volume
    std::array<double, 3> centreMm{}; ///< a voxel of it near its centre (mm, grid world)
};

/// @brief A join of the path across something that is not lumen (study.json "bridges").
struct StudyBridge {
    double lengthMm = 0;
    std::string crossed;                    ///< "58 mm soft tissue, 13 mm fat"
    std::array<double, 3> fromMm{}, toMm{}; ///< its ends
};

/// @brief The DICOM identifiers of the series a study was prepared from (study.json "dicom"),
/// kept so that what wvc exports (reports, Secondary Capture images) joins the same patient
/// and study in PACS. Every field as the source's header holds it, trimmed; all empty when
/// the study was not prepared from DICOM.
struct DicomSource {
    std::string patientName;         ///< (0010,0010)
    std::string patientId;           ///< (0010,0020)
    std::string patientBirthDate;    ///< (0010,0030)
    std::string patientSex;          ///< (0010,0040)
    std::string studyInstanceUid;    ///< (0020,000D)
    std::string studyId;             ///< (0020,0010)
    std::string studyDate;           ///< (0008,0020)
    std::string studyTime;           ///< (0008,0030)
    std::string studyDescription;    ///< (0008,1030)
    std::string accessionNumber;     ///< (0008,0050)
    std::string referringPhysician;  ///< (0008,0090)
    std::string seriesInstanceUid;   ///< (0020,000E) of the CT series read
    std::string seriesNumber;        ///< (0020,0011)
    std::string frameOfReferenceUid; ///< (0020,0052)
    std::string institutionName;     ///< (0008,0080)
    /// True when the study came from DICOM (it has a Study Instance UID).
    bool present() const { return !studyInstanceUid.empty(); }
    bool operator==(const DicomSource& o) const;
};

/// @brief Scalar facts of a study, mirrored in study.json.
struct StudyInfo {
    std::array<int, 3> dims{};
    std::array<double, 3> spacingMm{};
    std::array<double, 3> originMm{};
    /// Unit vectors of the i, j, k axes in patient LPS coordinates (x to the patient's left,
    /// y posterior, z superior), i axis first. Identity for an axial scan stored head-up.
    /// Anatomy-aware steps (rectum end, dependent side for fluid) use it; geometry does not.
    std::array<double, 9> axesLps{1, 0, 0, 0, 1, 0, 0, 0, 1};
    double centerlineLengthMm = 0.0;
    int cameraCount = 0;
    long long lumenVoxels = 0;
    int segments = 0; ///< colon pieces joined into the centerline
    /// Fraction of the lumen within the local radius plus 5 mm of some camera position.
    double pathLumenCoverage = 0.0;
    std::map<std::string, double> timingsS; ///< load, segment, distance, centerline, surface
    std::string source;                     ///< the input the study was prepared from
    std::vector<std::string> notes;         ///< what preparation decided (study.json "notes")
    std::vector<StudyRegion> regions;       ///< kept and dropped regions, by id
    std::vector<StudyBridge> bridges;       ///< joins across non-lumen, rectum first
    DicomSource dicom;                      ///< the source's identifiers (study.json "dicom")
};

/// @brief A prepared study. All volumes share one grid (the input's): world = origin +
/// index * spacing, no direction matrix.
struct Study {
    vtkSmartPointer<vtkImageData> ct;        ///< VTK_SHORT, Hounsfield units
    vtkSmartPointer<vtkImageData> lumen;     ///< VTK_UNSIGNED_CHAR, 1 = colon lumen
    vtkSmartPointer<vtkImageData> distance;  ///< VTK_UNSIGNED_CHAR, voxels to the wall, 0 outside
    vtkSmartPointer<vtkPolyData> surface;    ///< colon.vtp, lumen boundary triangles, mm
    vtkSmartPointer<vtkPolyData> centerline; ///< centerline.vtp, one polyline, mm
    std::vector<CenterlinePoint> path;       ///< camera positions, rectum first
    /// VTK_UNSIGNED_SHORT region ids (StudyInfo::regions), 0 elsewhere; null in old studies.
    vtkSmartPointer<vtkImageData> regions;
    /// The lumen as preparation made it, before the radiologist's corrections (null when
    /// none were applied: then it is `lumen`).
    vtkSmartPointer<vtkImageData> preparedLumen;
    StudyInfo info;
};

/// Per camera: inside the lumen (radius above zero). The cameras of a straight bridge across
/// a collapsed segment, or of a corner the smoothed path cuts through the wall, are not.
inline std::vector<bool> camerasInsideLumen(const Study& study) {
    std::vector<bool> inside;
    inside.reserve(study.path.size());
    for (const CenterlinePoint& p : study.path)
        inside.push_back(p.radiusMm > 0.0);
    return inside;
}

/// The fly-through's stops: the cameras inside the lumen; playing and stepping pass over
/// the others.
inline CenterlineStops centerlineStops(const Study& study) {
    return CenterlineStops(camerasInsideLumen(study));
}

} // namespace wvc
