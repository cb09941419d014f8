#pragma once
/// @file SecondaryCaptureGenerator.h
/// @brief Private: vtk-dicom's Secondary Capture generator, made to pass dciodvfy: no Pixel
/// Aspect Ratio of 1:1 (the standard forbids sending that value), and the Type 2C Laterality
/// of the General Series sent empty (the colon is no paired structure); the instance number
/// and series UID of the source meta data kept (vtk-dicom numbers each write's files from 1
/// and gives each write a series of its own).

#include <vtkDICOMSCGenerator.h>

namespace wvc {

/// @brief vtkDICOMSCGenerator with the two corrections above.
class SecondaryCaptureGenerator : public vtkDICOMSCGenerator {
public:
    static SecondaryCaptureGenerator* New();
    vtkTypeMacro(SecondaryCaptureGenerator, vtkDICOMSCGenerator);

protected:
    SecondaryCaptureGenerator() = default;
    ~SecondaryCaptureGenerator() override = default;
    bool GenerateSCInstance(vtkInformation* info) override;

private:
    SecondaryCaptureGenerator(const SecondaryCaptureGenerator&) = delete;
    void operator=(const SecondaryCaptureGenerator&) = delete;
};

} // namespace wvc
