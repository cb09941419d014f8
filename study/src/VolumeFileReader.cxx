#include "VolumeFileReader.h"

#include "NiftiHeaderCheck.h"
#include "VolumeChecks.h"
#include "VolumeFileHeader.h"
#include "VtkXmlFileCheck.h"

#include "wvc/core/Error.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkImageData.h>
#include <vtkImageReader2.h>
#include <vtkInformation.h>
#include <vtkMatrix3x3.h>
#include <vtkMetaImageReader.h>
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkNrrdReader.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkXMLImageDataReader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>

namespace wvc {
namespace {

bool endsWith(const std::string& text, const std::string& suffix) {
    return text.size() >= suffix.size() &&
           text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string fileName(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

void relayReaderProgress(vtkObject*, unsigned long, void* clientData, void* callData) {
    const auto* progress = static_cast<const Progress*>(clientData);
    (*progress)("load", 0.1 + 0.7 * (callData ? *static_cast<double*>(callData) : 0.0));
}

/// Voxel-index-to-RAS matrix (3x4, row major) of a NIfTI header: sform, else qform, else
/// the pixdim scaling ("method 1" of the NIfTI standard).
std::array<double, 12> niftiIndexToRas(vtkNIFTIImageHeader* h) {
    std::array<double, 12> m{};
    if (h->GetSFormCode() > 0) {
        h->GetSRowX(&m[0]);
        h->GetSRowY(&m[4]);
        h->GetSRowZ(&m[8]);
        return m;
    }
    const double dx = h->GetPixDim(1), dy = h->GetPixDim(2), dz = h->GetPixDim(3);
    if (h->GetQFormCode() <= 0) {
        m[0] = dx;
        m[5] = dy;
        m[10] = dz;
        return m;
    }
    const double b = h->GetQuaternB(), c = h->GetQuaternC(), d = h->GetQuaternD();
    const double a = std::sqrt(std::max(0.0, 1.0 - (b * b + c * c + d * d)));
    const double qfac = h->GetPixDim(0) < 0.0 ? -1.0 : 1.0;
    const double r[3][3] = {
        {a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)},
        {2 * (b * c + a * d), a * a + c * c - b * b - d * d, 2 * (c * d - a * b)},
        {2 * (b * d - a * c), 2 * (c * d + a * b), a * a + d * d - b * b - c * c}};
    const double scale[3] = {dx, dy, dz * qfac};
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col)
            m[row * 4 + col] = r[row][col] * scale[col];
    m[3] = h->GetQOffsetX();
    m[7] = h->GetQOffsetY();
    m[11] = h->GetQOffsetZ();
    return m;
}

} // namespace

bool VolumeFileReader::formatOf(const std::string& path, Format* format) {
    std::string lower = path;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char ch) { return char(std::tolower(ch)); });
    if (endsWith(lower, ".nii") || endsWith(lower, ".nii.gz"))
        *format = Format::Nifti;
    else if (endsWith(lower, ".mha") || endsWith(lower, ".mhd"))
        *format = Format::MetaImage;
    else if (endsWith(lower, ".nrrd") || endsWith(lower, ".nhdr"))
        *format = Format::Nrrd;
    else if (endsWith(lower, ".vti"))
        *format = Format::Vti;
    else
        return false;
    return true;
}

VolumeFileReader::VolumeFileReader(const std::string& path, Format format,
                                   VolumeReaderMessages& messages)
    : path_(path), format_(format), messages_(messages) {
    static const char* const names[] = {"NIfTI", "MetaImage", "NRRD", "VTK image"};
    name_ = std::string(names[int(format)]) + " file " + path;
}

vtkSmartPointer<vtkAlgorithm> VolumeFileReader::makeReader() const {
    switch (format_) {
    case Format::Nifti: {
        auto reader = vtkSmartPointer<vtkNIFTIImageReader>::New();
        reader->SetFileName(path_.c_str());
        return reader;
    }
    case Format::MetaImage: {
        auto reader = vtkSmartPointer<vtkMetaImageReader>::New();
        reader->SetFileName(path_.c_str());
        return reader;
    }
    case Format::Nrrd: {
        auto reader = vtkSmartPointer<vtkNrrdReader>::New();
        reader->SetFileName(path_.c_str());
        return reader;
    }
    case Format::Vti:
        break;
    }
    auto reader = vtkSmartPointer<vtkXMLImageDataReader>::New();
    reader->SetFileName(path_.c_str());
    // A piece narrower than the image is read a row at a time, not as whole slices: VTK 9.1's
    // whole-slice copy (vtkXMLStructuredDataReader::ReadSubExtent) loses its iterators, and with
    // them the whole output volume, when a slice's data is short (checkVtkXmlFile's notes).
    reader->SetWholeSlices(0);
    return reader;
}

void VolumeFileReader::failOnErrors(vtkAlgorithm* reader, const std::string& doing) {
    const unsigned long code = reader->GetErrorCode();
    if (!messages_.hasErrors() && code == vtkErrorCode::NoError)
        return;
    const std::string why = messages_.hasErrors() ? messages_.firstError()
                                                  : VolumeReaderMessages::describeErrorCode(code);
    throw InputError("cannot " + doing + " " + name_ + ": " + why);
}

vtkImageData* VolumeFileReader::runReader(vtkAlgorithm* reader, const VolumeFileHeader* header,
                                          const Progress& progress) {
    messages_.watch(reader);
    reader->UpdateInformation();
    failOnErrors(reader, "read");
    vtkInformation* info = reader->GetOutputInformation(0);
    int extent[6] = {0, -1, 0, -1, 0, -1};
    if (info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
        info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
    const std::array<int, 3> dims{extent[1] - extent[0] + 1, extent[3] - extent[2] + 1,
                                  extent[5] - extent[4] + 1};
    checkSingleComponent(vtkImageData::GetNumberOfScalarComponents(info), name_);
    const int typeSize = vtkDataArray::GetDataTypeSize(vtkImageData::GetScalarType(info));
    checkVolumeSize(dims, std::max(typeSize, 1) + 2, name_); // stored values + int16 copy
    if (header)
        header->checkDataComplete(dims, typeSize, name_);
    progress.check();
    vtkNew<vtkCallbackCommand> observer;
    observer->SetCallback(relayReaderProgress);
    observer->SetClientData(const_cast<Progress*>(&progress));
    const unsigned long tag = reader->AddObserver(vtkCommand::ProgressEvent, observer);
    reader->Update();
    reader->RemoveObserver(tag);
    failOnErrors(reader, "read");
    progress.check();
    auto* image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
    int got[3] = {0, 0, 0};
    if (image)
        image->GetDimensions(got);
    if (!image || !image->GetPointData()->GetScalars() || got[0] != dims[0] || got[1] != dims[1] ||
        got[2] != dims[2])
        throw InputError(name_ + " holds no complete image data (truncated or malformed)");
    checkSingleComponent(image->GetNumberOfScalarComponents(), name_);
    return image;
}

LoadedVolume VolumeFileReader::read(const Progress& progress) {
    progress("load", 0.0);
    vtkSmartPointer<vtkAlgorithm> reader = makeReader();
    std::unique_ptr<VolumeFileHeader> header;
    if (format_ == Format::MetaImage || format_ == Format::Nrrd)
        header = std::make_unique<VolumeFileHeader>(path_, format_ == Format::MetaImage);
    if (format_ == Format::Nrrd) // before VTK's reader sees it
        header->checkNrrdStructure(name_);
    if (format_ == Format::MetaImage)
        header->checkMetaImageStructure(name_);
    if (format_ == Format::Nifti)
        checkNiftiHeader(path_, name_);
    if (format_ == Format::Vti)
        checkVtkXmlFile(path_, name_);
    vtkImageData* image = runReader(reader, header.get(), progress);
    int dims[3];
    image->GetDimensions(dims);
    checkEnoughSlices({dims[0], dims[1], dims[2]}, name_);
    HuRescale rescale;
    auto* nifti = vtkNIFTIImageReader::SafeDownCast(reader);
    if (nifti && nifti->GetRescaleSlope() != 0.0 && std::isfinite(nifti->GetRescaleSlope()) &&
        std::isfinite(nifti->GetRescaleIntercept()))
        rescale = {nifti->GetRescaleSlope(), nifti->GetRescaleIntercept()};
    HuConversionStats stats;
    LoadedVolume volume;
    volume.ct = toHounsfieldInt16(image, {rescale}, &stats);
    checkLooksLikeHounsfield(stats, name_);
    volume.description = name_.substr(0, name_.find(" file ")) + " file " + fileName(path_);
    if (stats.nonFiniteVoxels > 0)
        volume.notes.push_back(std::to_string(stats.nonFiniteVoxels) +
                               " voxel(s) without a finite value set to -1024 HU");
    if (nifti) {
        applyNiftiGeometry(nifti, volume);
    } else if (header) {
        if (header->hasAxes())
            volume.axesLps = header->axesLps();
        if (header->hasOrigin())
            volume.ct->SetOrigin(header->originLps().data());
    } else if (vtkMatrix3x3* direction = image->GetDirectionMatrix()) {
        for (int axis = 0; axis < 3; ++axis)
            for (int row = 0; row < 3; ++row)
                volume.axesLps[axis * 3 + row] = direction->GetElement(row, axis);
    }
    progress("load", 1.0);
    return volume;
}

void VolumeFileReader::applyNiftiGeometry(vtkNIFTIImageReader* reader, LoadedVolume& volume) {
    vtkNIFTIImageHeader* header = reader->GetNIFTIHeader();
    if (reader->GetQFac() < 0.0) // VTK stored the slices last-first; restore the file order
        reverseSlicesInPlace(volume.ct);
    if (header->GetDim(4) > 1)
        volume.notes.push_back("read the first of " + std::to_string(header->GetDim(4)) +
                               " volumes in the file");
    double spacing[3];
    for (int a = 0; a < 3; ++a) {
        spacing[a] = std::abs(header->GetPixDim(a + 1));
        if (!(spacing[a] > 0.0) || !std::isfinite(spacing[a]))
            throw InputError(name_ + " has an invalid voxel size (pixdim)");
    }
    const std::array<double, 12> m = niftiIndexToRas(header);
    const double rasToLps[3] = {-1.0, -1.0, 1.0};
    double origin[3];
    for (int row = 0; row < 3; ++row) {
        origin[row] = rasToLps[row] * m[row * 4 + 3];
        for (int axis = 0; axis < 3; ++axis) {
            double length = 0.0;
            for (int r = 0; r < 3; ++r)
                length += m[r * 4 + axis] * m[r * 4 + axis];
            length = std::sqrt(length);
            volume.axesLps[axis * 3 + row] =
                length > 0.0 ? rasToLps[row] * m[row * 4 + axis] / length : (row == axis);
        }
    }
    volume.ct->SetOrigin(origin);
    volume.ct->SetSpacing(spacing);
}

} // namespace wvc
