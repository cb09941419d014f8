#include "wvc/rendering/RgbImagePng.h"

#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>
#include <filesystem>

namespace wvc {

void RgbImagePng::write(const std::string& path, const RgbImage& image) {
    if (image.empty())
        throw IoError("cannot write an empty image to " + path);
    vtkNew<vtkImageData> data;
    data->SetDimensions(image.width, image.height, 1);
    data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    auto* dst = static_cast<std::uint8_t*>(data->GetScalarPointer());
    const size_t rowBytes = static_cast<size_t>(image.width) * 3;
    for (int y = 0; y < image.height; ++y) // VTK rows run bottom-up
        std::memcpy(dst + y * rowBytes, image.row(image.height - 1 - y), rowBytes);
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(data);
    writer->WriteToMemoryOn();
    writer->Write();
    vtkUnsignedCharArray* bytes = writer->GetResult();
    if (!bytes || bytes->GetNumberOfValues() == 0)
        throw IoError("PNG encoding failed for " + path);
    writeFileAtomically(path, bytes->GetPointer(0),
                        static_cast<size_t>(bytes->GetNumberOfValues()));
}

RgbImage RgbImagePng::read(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw IoError("cannot read " + path + ": no such file");
    vtkNew<vtkPNGReader> reader;
    if (!reader->CanReadFile(path.c_str()))
        throw InputError(path + " is not a PNG file");
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkImageData* data = reader->GetOutput();
    int dims[3];
    data->GetDimensions(dims);
    const int comps = data->GetNumberOfScalarComponents();
    if (dims[0] <= 0 || dims[1] <= 0 || comps < 1 || data->GetScalarType() != VTK_UNSIGNED_CHAR)
        throw InputError(path + ": unsupported PNG (need 8-bit samples)");
    RgbImage out(dims[0], dims[1]);
    const auto* src = static_cast<const std::uint8_t*>(data->GetScalarPointer());
    for (int y = 0; y < dims[1]; ++y) {
        const std::uint8_t* s = src + static_cast<size_t>(y) * dims[0] * comps;
        std::uint8_t* d = out.row(dims[1] - 1 - y);
        for (int x = 0; x < dims[0]; ++x)
            for (int c = 0; c < 3; ++c)
                d[x * 3 + c] = s[x * comps + (comps >= 3 ? c : 0)];
    }
    return out;
}

} // namespace wvc
