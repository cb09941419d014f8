#include "MaskBytes.h"

#include "wvc/core/Error.h"

#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <string>

namespace wvc {

const std::uint8_t* maskBytes(vtkImageData* mask, std::vector<std::uint8_t>& copy,
                              const char* who) {
    vtkDataArray* scalars = mask->GetPointData() ? mask->GetPointData()->GetScalars() : nullptr;
    if (!scalars || scalars->GetNumberOfComponents() != 1)
        throw InputError(std::string(who) +
                         ": the lumen mask has no single-component voxel values");
    if (auto* bytes = vtkUnsignedCharArray::SafeDownCast(scalars))
        return bytes->GetPointer(0);
    copy.resize(static_cast<size_t>(scalars->GetNumberOfTuples()));
    for (vtkIdType v = 0; v < scalars->GetNumberOfTuples(); ++v)
        copy[static_cast<size_t>(v)] = scalars->GetTuple1(v) != 0 ? 1 : 0;
    return copy.data();
}

} // namespace wvc
