#include "wvc/report/SecondaryCaptureExport.h"

#include "SecondaryCaptureGenerator.h"

#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"

#include <vtkDICOMMetaData.h>
#include <vtkDICOMUtilities.h>
#include <vtkDICOMWriter.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace wvc {

namespace fs = std::filesystem;

namespace {

/// RGB pixels, first row at the top in memory (written file-native: top row first).
vtkSmartPointer<vtkImageData> toVtk(const RgbImage& image) {
    auto data = vtkSmartPointer<vtkImageData>::New();
    data->SetDimensions(image.width, image.height, 1);
    data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    std::memcpy(data->GetScalarPointer(), image.pixels.data(), image.pixels.size());
    return data;
}

/// The patient, study and series attributes every image of the export shares.
vtkSmartPointer<vtkDICOMMetaData> seriesMeta(const ReportData& report,
                                             const std::string& seriesUid) {
    const DicomSource& d = report.identity.ids;
    auto meta = vtkSmartPointer<vtkDICOMMetaData>::New();
    meta->Set(DC::PatientName, d.patientName);
    meta->Set(DC::PatientID, d.patientId);
    meta->Set(DC::PatientBirthDate, d.patientBirthDate);
    meta->Set(DC::PatientSex, d.patientSex);
    meta->Set(DC::StudyInstanceUID, d.studyInstanceUid);
    meta->Set(DC::StudyID, d.studyId);
    meta->Set(DC::StudyDate, d.studyDate);
    meta->Set(DC::StudyTime, d.studyTime);
    meta->Set(DC::StudyDescription, d.studyDescription);
    meta->Set(DC::AccessionNumber, d.accessionNumber);
    meta->Set(DC::ReferringPhysicianName, d.referringPhysician);
    if (!d.institutionName.empty())
        meta->Set(DC::InstitutionName, d.institutionName);
    meta->Set(DC::SeriesInstanceUID, seriesUid);
    meta->Set(DC::SeriesNumber, SecondaryCaptureExport::kSeriesNumber);
    meta->Set(DC::SeriesDescription, SecondaryCaptureExport::kSeriesDescription);
    meta->Set(DC::Modality, "OT");
    meta->Set(DC::ConversionType, "WSD"); // workstation
    meta->Set(DC::Manufacturer, "wvc");
    return meta;
}

void writeImage(const RgbImage& image, vtkDICOMMetaData* shared, int instance,
                const std::string& comment, const std::string& path) {
    auto meta = vtkSmartPointer<vtkDICOMMetaData>::New();
    meta->DeepCopy(shared);
    meta->Set(DC::InstanceNumber, instance);
    meta->Set(DC::ImageComments, comment);
    meta->Set(DC::SOPInstanceUID, vtkDICOMUtilities::GenerateUID(DC::SOPInstanceUID));
    vtkNew<SecondaryCaptureGenerator> generator;
    vtkNew<vtkDICOMWriter> writer;
    writer->SetInputData(toVtk(image));
    writer->SetMetaData(meta);
    writer->SetGenerator(generator);
    writer->SetMemoryRowOrderToFileNative();
    writer->SetSeriesDescription(SecondaryCaptureExport::kSeriesDescription);
    writer->SetImageType("DERIVED\\SECONDARY");
    writer->SetFileName(path.c_str());
    writer->Write();
    if (writer->GetErrorCode() != 0 || !fs::is_regular_file(path))
        throw IoError("cannot write the DICOM image " + path + " (VTK error code " +
                      std::to_string(writer->GetErrorCode()) + ")");
}

} // namespace

std::vector<std::string> SecondaryCaptureExport::write(const ReportData& report,
                                                       const std::string& dir) {
    fs::path target = fs::path(dir).lexically_normal();
    if (target.filename().empty())
        target = target.parent_path();
    std::error_code ec;
    if (target.has_parent_path())
        fs::create_directories(target.parent_path(), ec);
    const fs::path tmp(temporaryPathBeside(target.string()));
    if (!fs::create_directory(tmp, ec))
        throw IoError("cannot create " + tmp.string() + ": " + ec.message());
    std::vector<std::string> names;
    try {
        const vtkSmartPointer<vtkDICOMMetaData> shared =
            seriesMeta(report, vtkDICOMUtilities::GenerateUID(DC::SeriesInstanceUID));
        int instance = 0;
        for (std::size_t i = 0; i < report.findings.size(); ++i)
            for (const auto& [view, image] : report.images.at(i).all()) {
                char name[32];
                std::snprintf(name, sizeof name, "SC%04d.dcm", ++instance);
                writeImage(*image, shared, instance,
                           "wvc finding " + std::to_string(report.findings[i].id) + ": " + view,
                           (tmp / name).string());
                names.push_back(name);
            }
        fs::remove_all(target, ec);
        fs::rename(tmp, target, ec);
        if (ec)
            throw IoError("cannot rename " + tmp.string() + " to " + target.string() + ": " +
                          ec.message());
    } catch (...) {
        fs::remove_all(tmp, ec);
        throw;
    }
    std::vector<std::string> paths;
    for (const std::string& name : names)
        paths.push_back((target / name).string());
    return paths;
}

} // namespace wvc
