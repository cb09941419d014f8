/// @file StudyRegions.cxx
/// @brief Region lookups, kept flags from the lumen, bridges from joins.

#include "wvc/study/StudyRegions.h"

#include <cmath>
#include <cstdint>

namespace wvc {

int StudyRegions::idAt(const Study& study, const std::array<int, 3>& ijk) {
    if (!study.regions || study.regions->GetScalarType() != VTK_UNSIGNED_SHORT)
        return 0;
    int dims[3];
    study.regions->GetDimensions(dims);
    for (int a = 0; a < 3; ++a)
        if (ijk[size_t(a)] < 0 || ijk[size_t(a)] >= dims[a])
            return 0;
    const auto* ids = static_cast<const std::uint16_t*>(study.regions->GetScalarPointer());
    return ids[(std::size_t(ijk[2]) * dims[1] + ijk[1]) * dims[0] + ijk[0]];
}

int StudyRegions::idAtMm(const Study& study, const std::array<double, 3>& xyzMm) {
    std::array<int, 3> ijk{};
    for (int a = 0; a < 3; ++a)
        ijk[size_t(a)] = int(std::lround((xyzMm[size_t(a)] - study.info.originMm[size_t(a)]) /
                                         study.info.spacingMm[size_t(a)]));
    return idAt(study, ijk);
}

const StudyRegion* StudyRegions::find(const StudyInfo& info, int id) {
    for (const StudyRegion& r : info.regions)
        if (r.id == id)
            return &r;
    return nullptr;
}

void StudyRegions::updateKept(Study& study) {
    if (!study.regions || !study.lumen || study.info.regions.empty())
        return;
    const auto* ids = static_cast<const std::uint16_t*>(study.regions->GetScalarPointer());
    const auto* lumen = static_cast<const std::uint8_t*>(study.lumen->GetScalarPointer());
    const vtkIdType n = study.regions->GetNumberOfPoints();
    std::vector<long long> total(study.info.regions.size() + 1, 0), in(total.size(), 0);
    for (vtkIdType v = 0; v < n; ++v) {
        const std::uint16_t id = ids[v];
        if (!id || id >= total.size())
            continue;
        ++total[id];
        in[id] += lumen[v] != 0;
    }
    for (StudyRegion& r : study.info.regions)
        if (r.id > 0 && std::size_t(r.id) < total.size() && total[size_t(r.id)] > 0)
            r.kept = 2 * in[size_t(r.id)] >= total[size_t(r.id)];
}

std::vector<StudyBridge> StudyRegions::bridgesOf(const std::vector<CenterlineJoin>& joins,
                                                 const StudyInfo& grid) {
    const auto toMm = [&](const std::array<double, 3>& ijk) {
        std::array<double, 3> mm{};
        for (int a = 0; a < 3; ++a)
            mm[size_t(a)] = grid.originMm[size_t(a)] + ijk[size_t(a)] * grid.spacingMm[size_t(a)];
        return mm;
    };
    std::vector<StudyBridge> bridges;
    for (const CenterlineJoin& join : joins) {
        if (join.ijk.empty())
            continue;
        StudyBridge b;
        b.lengthMm = join.lengthMm;
        b.crossed = join.summary;
        b.fromMm = toMm(join.ijk.front());
        b.toMm = toMm(join.ijk.back());
        bridges.push_back(b);
    }
    return bridges;
}

} // namespace wvc
