#include "MapperTestSupport.h"

#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace wvc::test {

OffscreenView::OffscreenView(vtkRenderer* renderer, int width, int height) {
    window_ = vtkSmartPointer<vtkRenderWindow>::New();
    window_->SetOffScreenRendering(1);
    window_->SetMultiSamples(0);
    window_->SetSize(width, height);
    window_->AddRenderer(renderer);
}

OffscreenView::~OffscreenView() {
    window_->Finalize();
}

void OffscreenView::resize(int width, int height) {
    window_->SetSize(width, height);
}

RgbFrame OffscreenView::render() {
    window_->Render();
    const int* size = window_->GetSize();
    RgbFrame f;
    f.width = size[0];
    f.height = size[1];
    auto pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
    window_->GetPixelData(0, 0, f.width - 1, f.height - 1, 0, pixels);
    f.rgb.resize(size_t(3) * f.width * f.height);
    for (int y = 0; y < f.height; ++y) // OpenGL rows run bottom up
        std::copy_n(pixels->GetPointer(3 * size_t(f.height - 1 - y) * f.width), 3 * f.width,
                    &f.rgb[3 * size_t(y) * f.width]);
    return f;
}

double psnrRgb(const RgbFrame& a, const RgbFrame& b) {
    if (a.rgb.size() != b.rgb.size() || a.rgb.empty())
        return 0.0;
    double sum = 0.0;
    for (int c = 0; c < 3; ++c) {
        double mse = 0.0;
        for (size_t i = c; i < a.rgb.size(); i += 3)
            mse += std::pow(double(a.rgb[i]) - double(b.rgb[i]), 2.0);
        mse /= double(a.rgb.size() / 3);
        sum += mse > 0.0 ? std::min(99.0, 10.0 * std::log10(255.0 * 255.0 / mse)) : 99.0;
    }
    return sum / 3.0;
}

double meanAbsDiff(const RgbFrame& a, const RgbFrame& b) {
    if (a.rgb.size() != b.rgb.size() || a.rgb.empty())
        return 255.0;
    double sum = 0.0;
    for (size_t i = 0; i < a.rgb.size(); ++i)
        sum += std::abs(double(a.rgb[i]) - double(b.rgb[i]));
    return sum / double(a.rgb.size());
}

std::vector<bool> hitMask(const RgbFrame& f, int threshold) {
    std::vector<bool> mask(size_t(f.width) * f.height);
    for (size_t p = 0; p < mask.size(); ++p)
        mask[p] = std::max({f.rgb[3 * p], f.rgb[3 * p + 1], f.rgb[3 * p + 2]}) > threshold;
    return mask;
}

double maskAgreement(const std::vector<bool>& a, const std::vector<bool>& b) {
    if (a.size() != b.size() || a.empty())
        return 0.0;
    size_t same = 0;
    for (size_t i = 0; i < a.size(); ++i)
        same += a[i] == b[i];
    return double(same) / double(a.size());
}

void writePng(const std::string& path, const RgbFrame& f) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(f.width, f.height, 1);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    auto* dst = static_cast<unsigned char*>(image->GetScalarPointer());
    for (int y = 0; y < f.height; ++y) // VTK images run bottom up
        std::copy_n(&f.rgb[3 * size_t(f.height - 1 - y) * f.width], 3 * f.width,
                    dst + 3 * size_t(y) * f.width);
    const std::string tmp = path + ".tmp.png";
    auto writer = vtkSmartPointer<vtkPNGWriter>::New();
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(image);
    writer->Write();
    std::filesystem::rename(tmp, path);
}

RgbFrame readPng(const std::string& path) {
    RgbFrame f;
    if (!std::filesystem::exists(path))
        return f;
    auto reader = vtkSmartPointer<vtkPNGReader>::New();
    if (!reader->CanReadFile(path.c_str()))
        return f;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    int dims[3];
    image->GetDimensions(dims);
    if (image->GetNumberOfScalarComponents() < 3)
        return f;
    f.width = dims[0];
    f.height = dims[1];
    f.rgb.resize(size_t(3) * f.width * f.height);
    const int comps = image->GetNumberOfScalarComponents();
    auto* src = static_cast<unsigned char*>(image->GetScalarPointer());
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x)
            for (int c = 0; c < 3; ++c)
                f.rgb[3 * (size_t(y) * f.width + x) + c] =
                    src[comps * (size_t(f.height - 1 - y) * f.width + x) + c];
    return f;
}

std::string scratchDir(const std::string& name) {
    const char* root = std::getenv("WVC_TEST_TMP");
    std::filesystem::path dir =
        std::filesystem::path(root ? root : "/tmp") / (name + "-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir.string();
}

void ErrorCounter::Execute(vtkObject*, unsigned long, void* text) {
    ++count;
    last = text ? static_cast<const char*>(text) : "";
}

void ErrorCounter::watch(vtkObject* object) {
    object->AddObserver(vtkCommand::ErrorEvent, this);
}

} // namespace wvc::test
