#include "DicomSourceTags.h"

#include <vtkDICOMMetaData.h>
#include <vtkDICOMTag.h>
#include <vtkDICOMValue.h>

namespace wvc {

namespace {
std::string trimmed(const vtkDICOMValue& value) {
    const std::string text = value.IsValid() ? value.AsString() : std::string();
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos)
        return {};
    return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}
} // namespace

bool DicomSource::operator==(const DicomSource& o) const {
    return patientName == o.patientName && patientId == o.patientId &&
           patientBirthDate == o.patientBirthDate && patientSex == o.patientSex &&
           studyInstanceUid == o.studyInstanceUid && studyId == o.studyId &&
           studyDate == o.studyDate && studyTime == o.studyTime &&
           studyDescription == o.studyDescription && accessionNumber == o.accessionNumber &&
           referringPhysician == o.referringPhysician && seriesInstanceUid == o.seriesInstanceUid &&
           seriesNumber == o.seriesNumber && frameOfReferenceUid == o.frameOfReferenceUid &&
           institutionName == o.institutionName;
}

DicomSource readDicomSource(vtkDICOMMetaData* meta) {
    DicomSource s;
    if (!meta)
        return s;
    s.patientName = trimmed(meta->Get(DC::PatientName));
    s.patientId = trimmed(meta->Get(DC::PatientID));
    s.patientBirthDate = trimmed(meta->Get(DC::PatientBirthDate));
    s.patientSex = trimmed(meta->Get(DC::PatientSex));
    s.studyInstanceUid = trimmed(meta->Get(DC::StudyInstanceUID));
    s.studyId = trimmed(meta->Get(DC::StudyID));
    s.studyDate = trimmed(meta->Get(DC::StudyDate));
    s.studyTime = trimmed(meta->Get(DC::StudyTime));
    s.studyDescription = trimmed(meta->Get(DC::StudyDescription));
    s.accessionNumber = trimmed(meta->Get(DC::AccessionNumber));
    s.referringPhysician = trimmed(meta->Get(DC::ReferringPhysicianName));
    s.seriesInstanceUid = trimmed(meta->Get(DC::SeriesInstanceUID));
    s.seriesNumber = trimmed(meta->Get(DC::SeriesNumber));
    s.frameOfReferenceUid = trimmed(meta->Get(DC::FrameOfReferenceUID));
    s.institutionName = trimmed(meta->Get(DC::InstitutionName));
    return s;
}

} // namespace wvc
