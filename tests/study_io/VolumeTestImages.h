#pragma once
/// @file VolumeTestImages.h
/// @brief Small synthetic CT-like images for the study_io tests.

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

namespace wvc::test {

/// Value of the synthetic pattern at voxel (i, j, k): unique enough to catch any flip or
/// transposition, air (-1000) present, range -1000..499.
inline double patternHu(int i, int j, int k) {
    return -1000.0 + (i * 7 + j * 13 + k * 29) % 1500;
}

/// A `nx` x `ny` x `nz` image of `vtkType` filled with patternHu(), origin and spacing set.
inline vtkSmartPointer<vtkImageData> patternImage(int nx, int ny, int nz, int vtkType,
                                                  const double origin[3], const double spacing[3]) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(nx, ny, nz);
    image->SetOrigin(origin[0], origin[1], origin[2]);
    image->SetSpacing(spacing[0], spacing[1], spacing[2]);
    image->AllocateScalars(vtkType, 1);
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                image->SetScalarComponentFromDouble(i, j, k, 0, patternHu(i, j, k));
    return image;
}

} // namespace wvc::test
