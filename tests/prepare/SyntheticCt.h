#pragma once
/// @file SyntheticCt.h
/// @brief Small synthetic CT volumes for the preparation unit tests.

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <cstdint>
#include <functional>

namespace wvc::test {

/// @brief Builds a CT (VTK_SHORT HU) voxel by voxel: air outside an elliptic body of soft
/// tissue, then painted regions, then a box blur for partial volume.
class SyntheticCt {
public:
    SyntheticCt(int nx, int ny, int nz, double spacingMm);
    /// Sets every voxel where inside(i, j, k) to hu.
    void paint(const std::function<bool(int, int, int)>& inside, std::int16_t hu);
    /// 3x3x3 box blur (partial volume at edges).
    void blur();
    std::int16_t at(int i, int j, int k) const;
    vtkSmartPointer<vtkImageData> image() const { return image_; }
    int nx, ny, nz;

private:
    std::int16_t* data() const;
    vtkSmartPointer<vtkImageData> image_;
};

/// The voxel value of a uint8 mask.
std::uint8_t maskAt(vtkImageData* mask, int i, int j, int k);

} // namespace wvc::test
