#pragma once
/// @file GasRegionClassifier.h
/// @brief Private to LumenSegmenter: which gas regions inside the body are colon, lung,
/// stomach or too small to matter.

#include "LumenComponents.h"

#include "wvc/study/LumenSegmenter.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace wvc {

/// @brief What a gas region inside the body is taken for.
enum class GasRegionKind : std::uint8_t {
    Colon,   ///< kept
    Lung,    ///< lung-like density, big or at the superior end
    Stomach, ///< large and round, under the left diaphragm
    Small,   ///< under the size floor
    Minor    ///< small beside the largest and not tube-like (small-bowel gas)
};

/// @brief Classifies the gas regions (LumenSegmenter's rules, documented there).
///
/// The stomach: a region of at least stomachMinMl that is round (its bounding box at least
/// 45 mm every way and filled to a third or more, where a stretch of colon is a thin,
/// bent tube) whose centre lies on the patient's left of the body's centre and whose top
/// reaches up to within stomachBelowLungMm of the left lung's lowest point (or higher):
/// the fundus under the left hemidiaphragm. Without a left lung in the scan the rule is
/// not applied. The largest region that is left is the colon's reference for the others.
class GasRegionClassifier {
public:
    /// @brief The scan's geometry the rules need.
    struct Context {
        const std::vector<std::int16_t>* smoothHu = nullptr;
        LumenGrid grid;
        std::array<double, 3> spacing{};
        std::array<double, 9> axesLps{};
        int superiorFace = 5;                  ///< face index of the superior end
        std::array<int, 3> bodyLo{}, bodyHi{}; ///< the body's bounding box (voxels)
    };

    GasRegionClassifier(const Context& context, const LumenSegmenter::Options& options)
        : c_(context), o_(options) {}

    /// One kind per component of `comps`; appends notes and counts to `stats`.
    std::vector<GasRegionKind> classify(const LumenComponents& comps, LumenStats& stats) const;

private:
    std::vector<int> darkestQuartile(const LumenComponents& comps,
                                     const std::vector<char>& want) const;
    std::array<double, 3> lps(const std::array<double, 3>& index) const;
    std::array<double, 3> centreLps(const LumenComponents::Component& c) const;
    double topLps(const LumenComponents::Component& c) const;
    double bottomLps(const LumenComponents::Component& c) const;
    bool stomachLike(const LumenComponents::Component& c, double leftLungBottom) const;
    double ml(double voxels) const;

    Context c_;
    LumenSegmenter::Options o_;
};

} // namespace wvc
