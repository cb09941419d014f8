#pragma once
/// @file Phantom.h
/// @brief Synthetic CT colonography phantoms with ground truth, their files, and the
/// voxelization of a real colon surface into a phantom CT.
///
/// Geometry convention (all phantoms): the CT grid axes are the patient LPS axes, so
/// `x_mm = origin + i * spacing` with i -> patient left (+x), j -> posterior (+y),
/// k -> superior (+z), and no rotation. The patient lies supine: gravity points to +y, so
/// tagged fluid pools on the +y (dependent) side of the colon.
///
/// NIfTI files written here carry that geometry as a qform (qform_code 1) and an identical
/// sform (sform_code 2), both in NIfTI's RAS world: the RAS matrix is
/// `diag(-sx, -sy, sz)` with offset `(-ox, -oy, oz)`. A reader that maps NIfTI RAS to LPS
/// (`LPS = diag(-1, -1, 1) * RAS`) therefore gets back the LPS origin `(ox, oy, oz)`, the
/// spacing and identity axes. vtkNIFTIImageReader returns an image with origin 0 and the
/// spacing from pixdim; its GetQFormMatrix() then holds `diag(-1, -1, 1)` and the RAS
/// offset above (it maps `index * spacing` to RAS).

#include "wvc/core/Progress.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

class vtkPolyData;

namespace wvc {

/// @brief Grid size of a synthetic phantom; all three cover the same field of view.
enum class PhantomSize {
    Full,   ///< 512x512x361 at (0.7, 0.7, 1.0) mm, the paper's scan
    Medium, ///< 256x256x180 at (1.4, 1.4, 2.0) mm
    Small   ///< 128x128x90 at (2.8, 2.8, 4.0) mm
};

/// "full", "medium" or "small".
const char* phantomSizeName(PhantomSize size);
/// Parses "full", "medium" or "small"; throws InputError otherwise.
PhantomSize parsePhantomSize(const std::string& name);

/// @brief What to generate. The same options always give the same phantom (same CT bytes).
struct PhantomOptions {
    PhantomSize size = PhantomSize::Medium;
    std::uint32_t seed = 1;
};

/// @brief A polyp of known size: a soft-tissue sphere sitting on the colon wall.
struct PhantomPolyp {
    std::string segment;               ///< anatomical segment, e.g. "sigmoid"
    std::array<double, 3> centerMm{};  ///< sphere center (LPS mm)
    std::array<double, 3> centerIjk{}; ///< the same in voxel indices
    double diameterMm = 0;
};

/// @brief An air-filled small-bowel pocket (a distractor, not part of the colon).
struct PhantomGasPocket {
    std::array<double, 3> centerMm{};
    double radiusMm = 0;
};

/// @brief A run of the centerline that belongs to one anatomical segment.
struct PhantomSegment {
    std::string name;   ///< rectum, sigmoid, descending, splenic flexure, transverse, ...
    int firstIndex = 0; ///< first centerline sample of the run
    int lastIndex = 0;  ///< last centerline sample of the run (inclusive)
};

/// @brief A pool of contrast-tagged fluid in the dependent part of the colon.
struct PhantomFluidPool {
    std::string segment;
    int firstIndex = 0; ///< centerline samples the pool spans
    int lastIndex = 0;
    double fillFraction = 0; ///< fraction of the cross-section filled at the pool's middle
};

/// @brief Ground truth of a phantom.
struct PhantomTruth {
    std::array<int, 3> dims{};
    std::array<double, 3> spacingMm{};
    std::array<double, 3> originMm{};
    /// The colon's path, rectum first, dense (0.5 mm steps); empty for voxelized surfaces.
    std::vector<std::array<double, 3>> centerlineMm, centerlineIjk;
    std::vector<double> radiiMm; ///< tube radius at each centerline sample
    std::vector<PhantomPolyp> polyps;
    long long lumenVoxels = 0; ///< true lumen voxels, tagged fluid included
    /// uint8 0/1 on the CT grid: the colon lumen (air and tagged fluid, not folds or polyps).
    vtkSmartPointer<vtkImageData> trueLumen;
    // Added beside the agreed fields (may be empty for voxelized surfaces):
    std::vector<PhantomSegment> segments;
    std::vector<PhantomFluidPool> fluidPools;
    std::vector<PhantomGasPocket> smallBowelPockets;
    std::string size; ///< "full", "medium", "small" or "voxelized"
    std::uint32_t seed = 0;
};

/// @brief A phantom CT and its ground truth. `ct` is VTK_SHORT HU with origin and spacing set and
/// identity LPS axes (see the file comment).
struct Phantom {
    vtkSmartPointer<vtkImageData> ct;
    PhantomTruth truth;
};

/// Grid (dims, spacing, origin) of a phantom size; origin puts the volume center at 0.
void phantomGrid(PhantomSize size, std::array<int, 3>& dims, std::array<double, 3>& spacingMm,
                 std::array<double, 3>& originMm);

/// Builds the synthetic abdominal CT colonography phantom for `options`: body with fat rim
/// and soft tissue, spine, lung bases, small-bowel gas pockets, and a colon from rectum to
/// cecum with haustral folds, polyps, tagged fluid pools, partial-volume blur (Gaussian,
/// sigma 0.6 voxel of the grid) and noise (Gaussian, sigma 18 HU), clamped to [-1024, 3071].
/// Deterministic for a seed. Reports progress, honours cancellation (CancelledError).
Phantom generatePhantom(const PhantomOptions& options, const Progress& progress = {});

/// Writes ct to `ctPath` (.nii.gz or .nii), `<stem>.truth.json` and `<stem>.lumen.nii.gz`
/// beside it, all atomically. stem = ctPath without .nii/.nii.gz. Throws InputError for
/// another extension, IoError when a file cannot be written.
void writePhantom(const Phantom& phantom, const std::string& ctPath);

/// @brief Choices for writePhantomDicom.
struct PhantomDicomOptions {
    /// A DICOM file, or a folder holding one, whose patient and study the new series joins
    /// (a second series of the same examination, as supine and prone are): its patient
    /// (name, ID, birth date, sex) and study (Study Instance UID, date, time, ID, accession
    /// number, description) are copied, and the series number is one more than its own.
    /// Empty: a new patient WVC^PHANTOM and a new study dated now, series number 1.
    std::string sameStudyAs;
};

/// Writes the phantom CT as a DICOM CT series into `folder`, one file per axial slice
/// (`CT0001.dcm` = the most inferior): modality CT, identity orientation (1\0\0\0\1\0), image
/// positions and spacing of the CT grid, stored values HU + 1024 with rescale slope 1 and
/// intercept -1024, patient WVC^PHANTOM (or the patient of options.sameStudyAs), a new
/// Series Instance UID. Written into a temporary folder beside `folder` and renamed onto it at
/// the end. Throws IoError when `folder` exists and is not empty, or a file cannot be written;
/// InputError when options.sameStudyAs holds no readable DICOM file.
void writePhantomDicom(const Phantom& phantom, const std::string& folder,
                       const PhantomDicomOptions& options = {});
/// Reads a `<stem>.truth.json` written by writePhantom, and the lumen mask it references
/// (beside it). Throws IoError / InputError.
PhantomTruth readPhantomTruth(const std::string& truthJsonPath);

/// The truth JSON path that writePhantom writes beside `ctPath`.
std::string phantomTruthPath(const std::string& ctPath);

/// CT phantom from a closed colon surface (mm): air inside the surface, soft tissue (40 HU)
/// outside within a body box 20 mm larger than the surface's bounds, 10 mm of air beyond
/// it, light blur (sigma 0.5 voxel) and noise (sigma 10 HU, fixed seed). Grid
/// spacing `spacingMm` (isotropic), raised where needed so that no axis exceeds 256 voxels.
/// Open surfaces get their holes filled first. Same Phantom struct; truth.centerline empty,
/// truth.trueLumen = inside the surface. Throws InputError for an empty or unusable surface.
Phantom voxelizeColonSurface(vtkPolyData* colonSurfaceMm, double spacingMm,
                             const Progress& progress = {});

} // namespace wvc
