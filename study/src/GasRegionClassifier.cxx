/// @file GasRegionClassifier.cxx
/// @brief Lung by density, stomach by shape and place, colon by size and shape.

#include "GasRegionClassifier.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace wvc {

namespace {

constexpr double kStomachMinExtentMm = 45.0; ///< round: this wide every way...
constexpr double kStomachMinFill = 0.3;      ///< ... and filling its box this much

std::string formatGasMl(double ml) {
    std::ostringstream s;
    s.precision(ml < 10 ? 2 : 0);
    s << std::fixed << ml << " mL";
    return s.str();
}

} // namespace

double GasRegionClassifier::ml(double voxels) const {
    return voxels * c_.spacing[0] * c_.spacing[1] * c_.spacing[2] / 1000.0;
}

std::array<double, 3> GasRegionClassifier::lps(const std::array<double, 3>& index) const {
    std::array<double, 3> out{};
    for (int a = 0; a < 3; ++a)
        for (int k = 0; k < 3; ++k)
            out[size_t(k)] +=
                c_.axesLps[size_t(3 * a + k)] * index[size_t(a)] * c_.spacing[size_t(a)];
    return out;
}

std::array<double, 3> GasRegionClassifier::centreLps(const LumenComponents::Component& c) const {
    return lps({0.5 * (c.lo[0] + c.hi[0]), 0.5 * (c.lo[1] + c.hi[1]), 0.5 * (c.lo[2] + c.hi[2])});
}

double GasRegionClassifier::topLps(const LumenComponents::Component& c) const {
    double top = -std::numeric_limits<double>::infinity();
    for (int corner = 0; corner < 8; ++corner) {
        const std::array<double, 3> p{double(corner & 1 ? c.hi[0] : c.lo[0]),
                                      double(corner & 2 ? c.hi[1] : c.lo[1]),
                                      double(corner & 4 ? c.hi[2] : c.lo[2])};
        top = std::max(top, lps(p)[2]);
    }
    return top;
}

double GasRegionClassifier::bottomLps(const LumenComponents::Component& c) const {
    double bottom = std::numeric_limits<double>::infinity();
    for (int corner = 0; corner < 8; ++corner) {
        const std::array<double, 3> p{double(corner & 1 ? c.hi[0] : c.lo[0]),
                                      double(corner & 2 ? c.hi[1] : c.lo[1]),
                                      double(corner & 4 ? c.hi[2] : c.lo[2])};
        bottom = std::min(bottom, lps(p)[2]);
    }
    return bottom;
}

std::vector<int> GasRegionClassifier::darkestQuartile(const LumenComponents& comps,
                                                      const std::vector<char>& want) const {
    // Histogram of smoothed HU in 5 HU bins from -1100 to the gas threshold, wanted regions only.
    constexpr int kLow = -1100, kBin = 5;
    const int bins = std::max(1, int(o_.gasHu - kLow) / kBin + 1);
    const auto& cs = comps.components();
    std::vector<int> slot(cs.size(), -1);
    int big = 0;
    for (std::size_t c = 0; c < cs.size(); ++c)
        if (want[c])
            slot[c] = big++;
    std::vector<long long> hist(std::size_t(big) * bins, 0);
    for (std::size_t r = 0; r < comps.runs().size(); ++r) {
        const int s = slot[size_t(comps.componentOfRun(r))];
        if (s < 0)
            continue;
        const auto& run = comps.runs()[r];
        const std::int16_t* row = &(*c_.smoothHu)[c_.grid.index(0, run.j, run.k)];
        for (int i = run.i0; i < run.i1; ++i)
            ++hist[std::size_t(s) * bins + std::clamp((row[i] - kLow) / kBin, 0, bins - 1)];
    }
    std::vector<int> p25(cs.size(), kLow);
    for (std::size_t c = 0; c < cs.size(); ++c) {
        if (slot[c] < 0)
            continue;
        long long seen = 0;
        int b = 0;
        for (; b < bins && seen * 4 < cs[c].voxels; ++b)
            seen += hist[std::size_t(slot[c]) * bins + b];
        p25[c] = kLow + std::max(0, b - 1) * kBin;
    }
    return p25;
}

bool GasRegionClassifier::stomachLike(const LumenComponents::Component& c,
                                      double leftLungBottom) const {
    if (!std::isfinite(leftLungBottom) || ml(double(c.voxels)) < o_.stomachMinMl)
        return false;
    double box = 1.0;
    for (int a = 0; a < 3; ++a) {
        const double extent = (c.hi[a] - c.lo[a] + 1) * c_.spacing[size_t(a)];
        if (extent < kStomachMinExtentMm)
            return false;
        box *= extent;
    }
    const double fill = ml(double(c.voxels)) * 1000.0 / box;
    const std::array<double, 3> bodyCentre =
        lps({0.5 * (c_.bodyLo[0] + c_.bodyHi[0]), 0.5 * (c_.bodyLo[1] + c_.bodyHi[1]),
             0.5 * (c_.bodyLo[2] + c_.bodyHi[2])});
    const bool left = centreLps(c)[0] > bodyCentre[0];
    return fill >= kStomachMinFill && left && topLps(c) >= leftLungBottom - o_.stomachBelowLungMm;
}

std::vector<GasRegionKind> GasRegionClassifier::classify(const LumenComponents& comps,
                                                         LumenStats& stats) const {
    const auto& cs = comps.components();
    std::vector<GasRegionKind> kind(cs.size(), GasRegionKind::Minor);
    // Lung candidates: big regions, and any region at the superior end (lung bases in a crop).
    std::vector<char> lung(cs.size(), 0);
    for (std::size_t c = 0; c < cs.size(); ++c)
        lung[c] =
            ml(double(cs[c].voxels)) >= o_.lungMinMl || cs[c].touches[size_t(c_.superiorFace)];
    const std::vector<int> p25 = darkestQuartile(comps, lung);
    const std::array<double, 3> bodyCentre =
        lps({0.5 * (c_.bodyLo[0] + c_.bodyHi[0]), 0.5 * (c_.bodyLo[1] + c_.bodyHi[1]),
             0.5 * (c_.bodyLo[2] + c_.bodyHi[2])});
    double leftLungBottom = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < cs.size(); ++c) {
        if (!lung[c] || p25[c] <= o_.lungP25Hu)
            continue;
        kind[c] = GasRegionKind::Lung;
        ++stats.lungComponents;
        if (centreLps(cs[c])[0] > bodyCentre[0])
            leftLungBottom = std::min(leftLungBottom, bottomLps(cs[c]));
    }
    long long largest = 0;
    for (std::size_t c = 0; c < cs.size(); ++c) {
        if (kind[c] == GasRegionKind::Lung)
            continue;
        if (stomachLike(cs[c], leftLungBottom)) {
            kind[c] = GasRegionKind::Stomach;
            ++stats.stomachComponents;
            stats.notes.push_back("dropped a gas region as the stomach (" +
                                  formatGasMl(ml(double(cs[c].voxels))) +
                                  ", round, under the left diaphragm)");
            continue;
        }
        largest = std::max(largest, cs[c].voxels);
    }
    for (std::size_t c = 0; c < cs.size(); ++c) {
        if (kind[c] == GasRegionKind::Lung || kind[c] == GasRegionKind::Stomach)
            continue;
        if (ml(double(cs[c].voxels)) < o_.minComponentMl) {
            kind[c] = GasRegionKind::Small;
            continue;
        }
        double diag2 = 0;
        for (int a = 0; a < 3; ++a)
            diag2 += std::pow((cs[c].hi[a] - cs[c].lo[a] + 1) * c_.spacing[size_t(a)], 2);
        const double eqDiameter = std::cbrt(6.0 * ml(double(cs[c].voxels)) * 1000.0 / M_PI);
        const double share = double(cs[c].voxels) / double(std::max(1LL, largest));
        const bool tube = std::sqrt(diag2) >= o_.minElongation * eqDiameter;
        if (share >= o_.keepFraction || (share >= o_.elongatedFraction && tube)) {
            kind[c] = GasRegionKind::Colon;
            ++stats.componentsKept;
        }
    }
    std::ostringstream note;
    note << "kept " << stats.componentsKept << " of " << cs.size()
         << " gas regions inside the body (largest " << formatGasMl(ml(double(largest)))
         << "; rule: >= " << o_.keepFraction * 100
         << "% of the largest, or >= " << o_.elongatedFraction * 100
         << "% and tube-like, and >= " << formatGasMl(o_.minComponentMl) << ")";
    stats.notes.push_back(note.str());
    if (stats.lungComponents)
        stats.notes.push_back("dropped " + std::to_string(stats.lungComponents) +
                              " lung region(s) (lung-like density)");
    return kind;
}

} // namespace wvc
