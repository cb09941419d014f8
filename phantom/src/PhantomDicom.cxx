// writePhantomDicom: the phantom CT as a DICOM CT series, one file per axial slice.
#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"
#include "wvc/phantom/Phantom.h"

#include <vtkDICOMCTGenerator.h>
#include <vtkDICOMMetaData.h>
#include <vtkDICOMParser.h>
#include <vtkDICOMUtilities.h>
#include <vtkDICOMWriter.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace wvc {

namespace fs = std::filesystem;

namespace {

constexpr double kInterceptHu = -1024.0; ///< stored value 0 is -1024 HU, as most scanners do

/// The CT as stored values (HU - intercept, unsigned 16 bit) on a grid at the origin; the
/// placement goes into the patient matrix.
vtkSmartPointer<vtkImageData> storedValues(vtkImageData* ct) {
    auto stored = vtkSmartPointer<vtkImageData>::New();
    stored->SetDimensions(ct->GetDimensions());
    stored->SetSpacing(ct->GetSpacing());
    stored->SetOrigin(0.0, 0.0, 0.0);
    stored->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
    const auto* hu = static_cast<const std::int16_t*>(ct->GetScalarPointer());
    auto* out = static_cast<std::uint16_t*>(stored->GetScalarPointer());
    const vtkIdType n = ct->GetNumberOfPoints();
    for (vtkIdType i = 0; i < n; ++i) {
        const int v = std::clamp(int(hu[i]), -1024, 3071);
        out[i] = static_cast<std::uint16_t>(v - int(kInterceptHu));
    }
    return stored;
}

/// The patient and study tags a second series of the same examination shares with the first.
const DC::EnumType kSharedPatientStudyTags[] = {DC::PatientName,
                                                DC::PatientID,
                                                DC::PatientBirthDate,
                                                DC::PatientSex,
                                                DC::StudyInstanceUID,
                                                DC::StudyDate,
                                                DC::StudyTime,
                                                DC::StudyID,
                                                DC::AccessionNumber,
                                                DC::StudyDescription,
                                                DC::ReferringPhysicianName};

/// The header (no pixel data) of `path`, or of the first DICOM file in it when it is a folder.
vtkSmartPointer<vtkDICOMMetaData> readStudyHeader(const std::string& path) {
    std::vector<fs::path> candidates;
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
        for (const auto& entry : fs::directory_iterator(path, ec))
            if (entry.is_regular_file(ec))
                candidates.push_back(entry.path());
        std::sort(candidates.begin(), candidates.end());
    } else {
        candidates.emplace_back(path);
    }
    for (const fs::path& file : candidates) {
        auto meta = vtkSmartPointer<vtkDICOMMetaData>::New();
        vtkNew<vtkDICOMParser> parser;
        parser->SetFileName(file.string().c_str());
        parser->SetMetaData(meta);
        parser->Update();
        if (parser->GetErrorCode() == 0 && !meta->Get(DC::StudyInstanceUID).AsString().empty())
            return meta;
    }
    throw InputError("no DICOM file with a Study Instance UID in " + path +
                     " (the study the phantom series should join)");
}

/// Patient and study of a new examination, or of the one `sameStudyAs` belongs to; the series
/// number follows that study's series.
void setPatientAndStudy(vtkDICOMMetaData* meta, const PhantomTruth& truth,
                        const PhantomDicomOptions& options) {
    if (options.sameStudyAs.empty()) {
        meta->Set(DC::PatientName, "WVC^PHANTOM");
        meta->Set(DC::PatientID, "WVC-PHANTOM-" + std::to_string(truth.seed));
        meta->Set(DC::PatientSex, "O");
        const std::string now = vtkDICOMUtilities::GenerateDateTime(nullptr); // YYYYMMDDHHMMSS..
        meta->Set(DC::StudyDate, now.substr(0, 8));
        meta->Set(DC::StudyTime, now.substr(8, 6));
        meta->Set(DC::StudyDescription, "CT colonography (synthetic phantom)");
        meta->Set(DC::SeriesNumber, 1);
        return;
    }
    vtkSmartPointer<vtkDICOMMetaData> first = readStudyHeader(options.sameStudyAs);
    for (DC::EnumType tag : kSharedPatientStudyTags)
        if (first->Has(tag))
            meta->Set(tag, first->Get(tag));
    meta->Set(DC::SeriesNumber, first->Get(DC::SeriesNumber).AsInt() + 1);
}

vtkSmartPointer<vtkDICOMMetaData> seriesMetaData(const PhantomTruth& truth,
                                                 const PhantomDicomOptions& options) {
    auto meta = vtkSmartPointer<vtkDICOMMetaData>::New();
    setPatientAndStudy(meta, truth, options);
    meta->Set(DC::PatientPosition, "HFS"); // head first supine: +y (posterior) is dependent
    meta->Set(DC::BodyPartExamined, "COLON");
    meta->Set(DC::SeriesDescription,
              "wvc phantom " + truth.size + " seed " + std::to_string(truth.seed));
    meta->Set(DC::Manufacturer, "wvc");
    meta->Set(DC::KVP, "120");
    meta->Set(DC::ConvolutionKernel, "STANDARD");
    return meta;
}

void writeSeries(const Phantom& phantom, const std::string& folder,
                 const PhantomDicomOptions& options) {
    vtkImageData* ct = phantom.ct;
    double origin[3];
    ct->GetOrigin(origin);
    vtkNew<vtkMatrix4x4> placement; // identity axes: i -> L, j -> P, k -> S (Phantom.h)
    for (int r = 0; r < 3; ++r)
        placement->SetElement(r, 3, origin[r]);
    vtkNew<vtkDICOMCTGenerator> generator;
    vtkNew<vtkDICOMWriter> writer;
    writer->SetInputData(storedValues(ct));
    writer->SetMetaData(seriesMetaData(phantom.truth, options));
    writer->SetGenerator(generator);
    writer->SetPatientMatrix(placement);
    writer->SetMemoryRowOrderToFileNative(); // row j = 0 is the first row of each file
    writer->SetFileSliceOrderToSame();       // file k + 1 holds slice k (inferior first)
    writer->SetRescaleSlope(1.0);
    writer->SetRescaleIntercept(kInterceptHu);
    writer->SetSeriesDescription(
        ("wvc phantom " + phantom.truth.size + " seed " + std::to_string(phantom.truth.seed))
            .c_str());
    writer->SetImageType("ORIGINAL\\PRIMARY\\AXIAL");
    writer->SetFilePrefix(folder.c_str());
    writer->SetFilePattern("%s/CT%04d.dcm");
    writer->Write();
    if (writer->GetErrorCode() != 0)
        throw IoError("cannot write the DICOM series into " + folder + " (VTK error code " +
                      std::to_string(writer->GetErrorCode()) + ")");
}

} // namespace

void writePhantomDicom(const Phantom& phantom, const std::string& folder,
                       const PhantomDicomOptions& options) {
    if (!phantom.ct || phantom.ct->GetScalarType() != VTK_SHORT)
        throw InputError("writePhantomDicom needs a phantom CT in int16 HU");
    fs::path target = fs::path(folder).lexically_normal();
    if (target.filename().empty()) // "DIR/"
        target = target.parent_path();
    std::error_code ec;
    if (fs::exists(target, ec) && !(fs::is_directory(target, ec) && fs::is_empty(target, ec)))
        throw IoError("cannot write the DICOM series: " + folder +
                      " exists and is not an empty folder");
    const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
    if (!fs::is_directory(parent, ec))
        throw IoError("cannot write the DICOM series: folder " + parent.string() +
                      " does not exist");
    // Into a fresh folder beside the target, renamed onto it once every slice is written.
    const fs::path tmp(temporaryPathBeside(target.string()));
    if (!fs::create_directory(tmp, ec))
        throw IoError("cannot create " + tmp.string() + ": " + ec.message());
    try {
        writeSeries(phantom, tmp.string(), options);
        if (fs::exists(target, ec))
            fs::remove(target, ec); // the empty folder it replaces
        fs::rename(tmp, target, ec);
        if (ec)
            throw IoError("cannot rename " + tmp.string() + " to " + folder + ": " + ec.message());
    } catch (...) {
        fs::remove_all(tmp, ec);
        throw;
    }
}

} // namespace wvc
