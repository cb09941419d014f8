#pragma once
/// @file PhantomTestUtil.h
/// @brief Helpers for the phantom tests: voxel access, scratch folders, folder listings,
/// 6-connected component labels.

#include <vtkImageData.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace wvc::test {

/// The names in a folder, sorted.
inline std::vector<std::string> listDir(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

/// @brief Index arithmetic on a VTK image (point = origin + ijk * spacing).
struct Grid {
    int nx = 0, ny = 0, nz = 0;
    double sp[3] = {1, 1, 1}, org[3] = {0, 0, 0};

    explicit Grid(vtkImageData* image) {
        int d[3];
        image->GetDimensions(d);
        nx = d[0];
        ny = d[1];
        nz = d[2];
        image->GetSpacing(sp);
        image->GetOrigin(org);
    }
    std::size_t count() const { return static_cast<std::size_t>(nx) * ny * nz; }
    std::size_t index(int i, int j, int k) const {
        return (static_cast<std::size_t>(k) * ny + j) * nx + i;
    }
    bool contains(int i, int j, int k) const {
        return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz;
    }
    /// Nearest voxel of a point in mm; false when outside.
    bool nearest(const std::array<double, 3>& mm, int ijk[3]) const {
        const int n[3] = {nx, ny, nz};
        for (int a = 0; a < 3; ++a) {
            ijk[a] = static_cast<int>(std::lround((mm[a] - org[a]) / sp[a]));
            if (ijk[a] < 0 || ijk[a] >= n[a])
                return false;
        }
        return true;
    }
    std::array<double, 3> point(int i, int j, int k) const {
        return {org[0] + i * sp[0], org[1] + j * sp[1], org[2] + k * sp[2]};
    }
};

inline const std::int16_t* shorts(vtkImageData* image) {
    return static_cast<const std::int16_t*>(image->GetScalarPointer());
}
inline const std::uint8_t* bytes(vtkImageData* image) {
    return static_cast<const std::uint8_t*>(image->GetScalarPointer());
}

/// A fresh scratch folder under WVC_TEST_TMP (or the system temp folder).
inline std::string scratchDir(const std::string& name) {
    const char* base = std::getenv("WVC_TEST_TMP");
    std::filesystem::path dir = base ? base : std::filesystem::temp_directory_path().string();
    dir /= name + "-" + std::to_string(::getpid());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

/// 6-connected component labels (1..n) of `mask`; 0 where the mask is off.
inline std::vector<int> labelComponents(const Grid& g, const std::vector<std::uint8_t>& mask) {
    std::vector<int> label(g.count(), 0);
    std::vector<std::size_t> stack;
    int next = 0;
    for (std::size_t seed = 0; seed < g.count(); ++seed) {
        if (!mask[seed] || label[seed])
            continue;
        label[seed] = ++next;
        stack.push_back(seed);
        while (!stack.empty()) {
            const std::size_t v = stack.back();
            stack.pop_back();
            const int i = static_cast<int>(v % g.nx);
            const int j = static_cast<int>((v / g.nx) % g.ny);
            const int k = static_cast<int>(v / (static_cast<std::size_t>(g.nx) * g.ny));
            const int nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k},
                                  {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
            for (const auto& n : nb) {
                if (!g.contains(n[0], n[1], n[2]))
                    continue;
                const std::size_t w = g.index(n[0], n[1], n[2]);
                if (mask[w] && !label[w]) {
                    label[w] = next;
                    stack.push_back(w);
                }
            }
        }
    }
    return label;
}

} // namespace wvc::test
