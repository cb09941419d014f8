#include "RenderCleansing.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>

#include <algorithm>

namespace wvc {

namespace {

bool sameGrid(vtkImageData* a, vtkImageData* b) {
    int da[3], db[3];
    a->GetDimensions(da);
    b->GetDimensions(db);
    return std::equal(da, da + 3, db);
}

} // namespace

vtkSmartPointer<vtkImageData> RenderCleansing::displayCt(const Study& study) {
    vtkImageData* ct = study.ct;
    vtkImageData* lumen = study.lumen;
    if (!ct || !lumen || !sameGrid(ct, lumen) || ct->GetScalarType() != VTK_SHORT ||
        lumen->GetScalarType() != VTK_UNSIGNED_CHAR || ct->GetNumberOfScalarComponents() != 1 ||
        lumen->GetNumberOfScalarComponents() != 1)
        return study.ct;
    const vtkIdType n = ct->GetNumberOfPoints();
    const short* hu = static_cast<const short*>(ct->GetScalarPointer());
    const unsigned char* inLumen = static_cast<const unsigned char*>(lumen->GetScalarPointer());
    vtkIdType fluid = 0;
    for (vtkIdType i = 0; i < n; ++i)
        fluid += inLumen[i] && hu[i] > kLumenEdgeHu;
    if (fluid == 0)
        return study.ct;
    auto cleansed = vtkSmartPointer<vtkImageData>::New();
    cleansed->DeepCopy(ct);
    short* out = static_cast<short*>(cleansed->GetScalarPointer());
    for (vtkIdType i = 0; i < n; ++i)
        if (inLumen[i] && out[i] > kLumenEdgeHu)
            out[i] = kAirHu;
    return cleansed;
}

} // namespace wvc
