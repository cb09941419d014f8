#include "SecondaryCaptureGenerator.h"

#include <vtkDICOMMetaData.h>
#include <vtkObjectFactory.h>

namespace wvc {

vtkStandardNewMacro(SecondaryCaptureGenerator);

bool SecondaryCaptureGenerator::GenerateSCInstance(vtkInformation* info) {
    if (!vtkDICOMSCGenerator::GenerateSCInstance(info))
        return false;
    vtkDICOMMetaData* meta = MetaData;
    const vtkDICOMValue& ratio = meta->Get(DC::PixelAspectRatio);
    if (ratio.IsValid() && ratio.GetNumberOfValues() == 2 && ratio.GetInt(0) == ratio.GetInt(1))
        meta->Erase(DC::PixelAspectRatio);
    // The generator numbers the instances of one write from 1; each export image is a write.
    // The series of the export is one, made by the caller (it spans several writes).
    for (const vtkDICOMTag tag :
         {vtkDICOMTag(DC::InstanceNumber), vtkDICOMTag(DC::SeriesInstanceUID)})
        if (SourceMetaData && SourceMetaData->Get(tag).IsValid())
            meta->Set(tag, SourceMetaData->Get(tag));
    if (!meta->Get(DC::Laterality).IsValid())
        meta->Set(DC::Laterality, "");
    return true;
}

} // namespace wvc
