#pragma once
/// @file ScanArtefacts.h
/// @brief Thick slices, low-dose noise and 8-bit quantization on a generated phantom
/// (private to wvc_phantom).

#include "wvc/phantom/Phantom.h"

namespace wvc {

/// @brief Applies PhantomScanArtefacts to a finished phantom, keeping its anatomy and the
/// truth's millimetre geometry (the truth's grid fields and voxel indices follow the new grid).
class ScanArtefacts {
public:
    /// `thinSigmaMm`: the z blur the thin phantom already has (its partial-volume blur).
    /// Throws InputError when artefacts.sliceMm is below the phantom's z spacing.
    static void apply(Phantom& phantom, const PhantomScanArtefacts& artefacts, std::uint32_t seed,
                      double thinSigmaMm);
    /// Thick slices of `sliceMm` (see PhantomScanArtefacts::sliceMm): the thin slices weighted
    /// with a Gaussian that, with the thin volume's own z blur `thinSigmaMm`, makes a slice
    /// profile of full width at half maximum `sliceMm`.
    static void thickSlices(Phantom& phantom, double sliceMm, double thinSigmaMm);
    /// Correlated noise of standard deviation `sigmaHu` from `seed`.
    static void correlatedNoise(vtkImageData* ct, double sigmaHu, std::uint32_t seed);
    /// Rounds to multiples of `stepHu` above -1024.
    static void quantize(vtkImageData* ct, double stepHu);
};

} // namespace wvc
