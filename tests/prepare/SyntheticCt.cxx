/// @file SyntheticCt.cxx
/// @brief Synthetic CT builder for tests.

#include "SyntheticCt.h"

#include <cmath>
#include <vector>

namespace wvc::test {

SyntheticCt::SyntheticCt(int x, int y, int z, double spacingMm) : nx(x), ny(y), nz(z) {
    image_ = vtkSmartPointer<vtkImageData>::New();
    image_->SetDimensions(nx, ny, nz);
    image_->SetSpacing(spacingMm, spacingMm, spacingMm);
    image_->SetOrigin(-0.5 * nx * spacingMm, -0.5 * ny * spacingMm, 0.0);
    image_->AllocateScalars(VTK_SHORT, 1);
    // Body: an elliptic cylinder along k filling most of each slice, soft tissue 40 HU.
    paint([](int, int, int) { return true; }, -1000);
    paint(
        [&](int i, int j, int) {
            const double u = (i - 0.5 * (nx - 1)) / (0.45 * nx);
            const double v = (j - 0.5 * (ny - 1)) / (0.42 * ny);
            return u * u + v * v <= 1.0;
        },
        40);
}

std::int16_t* SyntheticCt::data() const {
    return static_cast<std::int16_t*>(image_->GetScalarPointer());
}

void SyntheticCt::paint(const std::function<bool(int, int, int)>& inside, std::int16_t hu) {
    std::int16_t* p = data();
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                if (inside(i, j, k))
                    p[(std::size_t(k) * ny + j) * nx + i] = hu;
}

void SyntheticCt::blur() {
    std::int16_t* p = data();
    std::vector<std::int16_t> src(p, p + std::size_t(nx) * ny * nz);
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                int sum = 0, n = 0;
                for (int c = -1; c <= 1; ++c)
                    for (int b = -1; b <= 1; ++b)
                        for (int a = -1; a <= 1; ++a) {
                            const int x = i + a, y = j + b, z = k + c;
                            if (x < 0 || y < 0 || z < 0 || x >= nx || y >= ny || z >= nz)
                                continue;
                            sum += src[(std::size_t(z) * ny + y) * nx + x];
                            ++n;
                        }
                p[(std::size_t(k) * ny + j) * nx + i] = std::int16_t(std::lround(double(sum) / n));
            }
}

std::int16_t SyntheticCt::at(int i, int j, int k) const {
    return data()[(std::size_t(k) * ny + j) * nx + i];
}

std::uint8_t maskAt(vtkImageData* mask, int i, int j, int k) {
    return *static_cast<std::uint8_t*>(mask->GetScalarPointer(i, j, k));
}

} // namespace wvc::test
