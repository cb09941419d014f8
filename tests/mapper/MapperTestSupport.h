#pragma once
/// @file MapperTestSupport.h
/// @brief Off-screen rendering, image read-back, image comparison and PNG files for the
/// mapper tests.

#include <vtkCommand.h>
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>
#include <vector>

class vtkObject;
class vtkRenderer;

namespace wvc::test {

/// @brief An RGB image read back from a render window, top row first.
struct RgbFrame {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb;
    const std::uint8_t* at(int x, int y) const { return &rgb[3 * (size_t(y) * width + x)]; }
};

/// @brief An off-screen render window holding one renderer.
class OffscreenView {
public:
    OffscreenView(vtkRenderer* renderer, int width, int height);
    ~OffscreenView();
    RgbFrame render();
    void resize(int width, int height);
    vtkRenderWindow* window() const { return window_; }

private:
    vtkSmartPointer<vtkRenderWindow> window_;
};

/// Mean over R, G, B of each channel's PSNR (dB, MAX 255); 99 dB for identical images.
double psnrRgb(const RgbFrame& a, const RgbFrame& b);
/// Mean absolute difference over all channels (0..255).
double meanAbsDiff(const RgbFrame& a, const RgbFrame& b);
/// Pixels brighter than `threshold` in any channel (the volume hit something there).
std::vector<bool> hitMask(const RgbFrame& f, int threshold = 8);
/// Fraction of pixels on which two masks agree.
double maskAgreement(const std::vector<bool>& a, const std::vector<bool>& b);

void writePng(const std::string& path, const RgbFrame& f);
/// Empty frame (width 0) when the file is missing or unreadable.
RgbFrame readPng(const std::string& path);

/// A unique scratch folder under WVC_TEST_TMP (or /tmp).
std::string scratchDir(const std::string& name);

/// @brief Counts vtkErrorMacro reports of the objects it observes.
class ErrorCounter : public vtkCommand {
public:
    static ErrorCounter* New() { return new ErrorCounter; }
    void Execute(vtkObject*, unsigned long, void* text) override;
    void watch(vtkObject* object);
    int count = 0;
    std::string last;
};

} // namespace wvc::test
