#pragma once
/// @file DistractorPainter.h
/// @brief Paints the hard cases' distractors (stomach, contrast-filled small-bowel loops,
/// rectal catheter, CT table) into axial slices of the phantom, with their labels.

#include "ColonAnatomy.h"
#include "VolumeGrid.h"

#include <cstdint>

namespace wvc {

/// @brief Slice painter of the distractors. Organs go in before the colon (the colon's wall
/// and fat are painted over them only where they would overlap, which placement avoids);
/// the catheter goes in after it, since it lies inside the rectum.
class DistractorPainter {
public:
    DistractorPainter(const ColonAnatomy& anatomy, const VolumeGrid& grid);
    /// Stomach, small-bowel loops and table into slice k (`labels`: PhantomDistractor).
    void paintBeforeColon(int k, std::int16_t* ct, std::uint8_t* labels);
    /// The catheter into slice k; the true lumen is cleared where the catheter lies.
    void paintAfterColon(int k, std::int16_t* ct, std::uint8_t* lumen, std::uint8_t* labels);
    /// Volume of the stomach's gas painted so far (mL).
    double stomachGasMl() const;

    // Tissue values (HU) of the distractors.
    static constexpr std::int16_t kOrganWall = 45; ///< not the body's 40, which the colon's
                                                   ///< pericolic fat replaces
    static constexpr std::int16_t kOralContrast = 450;
    static constexpr std::int16_t kStomachContents = 400;
    static constexpr std::int16_t kCatheterWall = 300;
    static constexpr std::int16_t kTable = 200;

private:
    void paintStomach(int k, std::int16_t* ct, std::uint8_t* labels);
    void paintLoop(const BowelLoopSpec& loop, int k, std::int16_t* ct, std::uint8_t* labels);
    void paintTable(std::int16_t* ct, std::uint8_t* labels);

    const ColonAnatomy& anatomy_;
    VolumeGrid grid_;
    long long stomachGasVoxels_ = 0;
};

} // namespace wvc
