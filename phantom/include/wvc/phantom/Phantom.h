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

#include <vtkPolyData.h>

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

/// @brief The hard cases seen on real scans, each off by default (the default phantom of a
/// seed is unchanged). Any combination may be asked for.
struct PhantomHardCases {
    bool submerged = false;      ///< >= 150 mm of the descending colon filled with tagged fluid
    bool kissing = false;        ///< the sigmoid's two limbs lie against each other over >= 20 mm
    bool stomach = false;        ///< a large stomach gas bubble under the left diaphragm
    bool oralContrast = false;   ///< contrast-filled small-bowel loops lying against the colon
    bool collapsed = false;      ///< a 40 mm collapsed segment (no lumen) of the colon; with
                                 ///< `submerged`, one at each end of the submerged stretch
    bool tangledSigmoid = false; ///< a redundant sigmoid whose loops pile up in the pelvis
    bool rectalTube = false;     ///< a rectal catheter with an air-filled balloon in the rectum
    bool table = false;          ///< the CT table under the patient, with air inside it
    /// Whether any hard case is on.
    bool any() const {
        return submerged || kissing || stomach || oralContrast || collapsed || tangledSigmoid ||
               rectalTube || table;
    }
    /// Every hard case on.
    static PhantomHardCases all() { return {true, true, true, true, true, true, true, true}; }
};

/// @brief Artefacts of real acquisitions, each off (0) by default. The phantom of a seed with
/// any of them keeps the same anatomy, geometry (field of view, origin, in-plane grid) and true
/// centerline as the phantom of that seed without them. Their reference is the noiseless
/// thin-slice phantom of that seed (`noiseless` with no artefact: wvc-phantom --noise 0);
/// wvc-phantom sets `noiseless` with any artefact option, so that a volume is its reference
/// plus exactly the artefacts asked for. Applied in this order: slices, noise, quantization.
struct PhantomScanArtefacts {
    /// Low-dose noise: Gaussian noise of this standard deviation (HU), spatially correlated
    /// (white noise smoothed by a Gaussian of 0.6 voxel along each axis, then scaled to exactly
    /// this deviation), added to the whole volume before clamping to [-1024, 3071].
    double noiseHu = 0;
    /// Thick slices: slices this many mm thick, one every this many mm (the z spacing becomes
    /// it; the slice count follows from the same z extent), each the thin-slice volume
    /// weighted so that the slice sensitivity profile (the thin phantom's own z blur and a
    /// Gaussian on top) has this full width at half maximum.
    /// The true lumen is resampled the same way (>= 0.5), the distractor labels take the
    /// nearest thin slice. Must be at least the thin z spacing.
    double sliceMm = 0;
    /// 8-bit export: values rounded to the nearest multiple of this many HU above -1024.
    double quantizeHu = 0;
    /// Without the 18 HU white voxel noise every phantom has otherwise (wave 1's), so that
    /// the volume before these artefacts is noiseless.
    bool noiseless = false;
    bool any() const { return noiseHu > 0 || sliceMm > 0 || quantizeHu > 0; }
};

/// @brief What to generate. The same options always give the same phantom (same CT bytes).
struct PhantomOptions {
    PhantomSize size = PhantomSize::Medium;
    std::uint32_t seed = 1;
    PhantomHardCases hard;
    PhantomScanArtefacts artefacts;
};

/// @brief Labels of the distractor mask (PhantomTruth::distractors): what is not colon lumen
/// but a segmentation could take for it.
enum class PhantomDistractor : std::uint8_t {
    None = 0,
    Stomach = 1,            ///< stomach gas and its contents
    SmallBowelGas = 2,      ///< small-bowel gas pockets
    SmallBowelContrast = 3, ///< contrast-filled small-bowel loops
    RectalTube = 4,         ///< the rectal catheter (wall and its air channel)
    Table = 5               ///< the CT table and the air inside it
};

/// @brief A stretch of the true centerline (sample indices, inclusive) with a property.
struct PhantomPathRange {
    int firstIndex = 0;
    int lastIndex = 0;
    double lengthMm = 0;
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
    // The hard cases (PhantomHardCases), empty when off:
    PhantomHardCases hard;
    /// uint8 PhantomDistractor labels on the CT grid (null when no distractor is painted).
    vtkSmartPointer<vtkImageData> distractors;
    std::vector<PhantomPathRange> submergedRanges; ///< whole cross-section tagged fluid
    std::vector<PhantomPathRange> collapsedRanges; ///< no lumen (walls touching)
    /// Where two stretches of the colon lie against each other: the first stretch of each
    /// contact, with the length over which the walls touch.
    std::vector<PhantomPathRange> contactRanges;
    double stomachGasMl = 0; ///< volume of the stomach gas bubble
    /// The scan artefacts asked for (truth.json `scan_artefacts`, absent when none).
    PhantomScanArtefacts artefacts;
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
/// Deterministic for a seed. Then options.artefacts (PhantomScanArtefacts), if any; throws
/// InputError when sliceMm is below the grid's z spacing. Reports progress, honours
/// cancellation (CancelledError).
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
/// The same with another limit on the voxels per axis (the spacing is raised past it).
Phantom voxelizeColonSurface(vtkPolyData* colonSurfaceMm, double spacingMm, int maxDim,
                             const Progress& progress = {});
/// Reads a colon surface (VTK legacy polydata .vtk, or XML .vtp) in mm. Throws InputError
/// when the file is missing, unreadable or holds no polygons.
vtkSmartPointer<vtkPolyData> readColonSurface(const std::string& path);
/// Reads an expert path beside a colon model ({"points": [[x, y, z], ...]}, mm, the
/// surface's coordinates, rectum first). Throws IoError / InputError.
std::vector<std::array<double, 3>> readColonPath(const std::string& path);

} // namespace wvc
