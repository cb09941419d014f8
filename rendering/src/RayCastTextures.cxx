#include "RayCastTextures.h"

#include "CtGradientTexels.h"

#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkTextureObject.h>
#include <vtkVolumeProperty.h>
#include <vtk_glew.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace wvc {

namespace {

vtkSmartPointer<vtkTextureObject> newTexture(vtkOpenGLRenderWindow* window, bool linear) {
    auto tex = vtkSmartPointer<vtkTextureObject>::New();
    tex->SetContext(window);
    const int filter = linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest;
    tex->SetMinificationFilter(filter);
    tex->SetMagnificationFilter(filter);
    tex->SetWrapS(vtkTextureObject::ClampToEdge);
    tex->SetWrapT(vtkTextureObject::ClampToEdge);
    tex->SetWrapR(vtkTextureObject::ClampToEdge);
    return tex;
}

bool isNewer(vtkImageData* source, vtkImageData* last, const vtkTimeStamp& uploaded) {
    return source != last || source->GetMTime() > uploaded.GetMTime() ||
           (source->GetPointData()->GetScalars() &&
            source->GetPointData()->GetScalars()->GetMTime() > uploaded.GetMTime());
}

/// HU (any scalar type, first component) -> (HU + 32768) as unsigned 16 bit.
std::vector<unsigned short> ctTexels(vtkDataArray* scalars) {
    const vtkIdType n = scalars->GetNumberOfTuples();
    std::vector<unsigned short> texels(static_cast<size_t>(n));
    if (scalars->GetDataType() == VTK_SHORT && scalars->GetNumberOfComponents() == 1) {
        const short* src = static_cast<const short*>(scalars->GetVoidPointer(0));
        for (vtkIdType i = 0; i < n; ++i)
            texels[i] = static_cast<unsigned short>(int(src[i]) + 32768);
        return texels;
    }
    for (vtkIdType i = 0; i < n; ++i) {
        const double hu = std::clamp(std::round(scalars->GetComponent(i, 0)), -32768.0, 32767.0);
        texels[i] = static_cast<unsigned short>(int(hu) + 32768);
    }
    return texels;
}

/// HU of the last texel of the table's leading zero-opacity run (linear filtering between two
/// zero texels stays zero); -1e30 when the first texel is already visible.
double leadingTransparentHu(const std::vector<float>& alpha, const std::array<double, 2>& range) {
    size_t first = 0;
    while (first < alpha.size() && alpha[first] <= 0.0f)
        ++first;
    if (first == 0)
        return -1e30;
    const double perTexel = (range[1] - range[0]) / double(alpha.size() - 1);
    return range[0] + double(first - 1) * perTexel;
}

} // namespace

RayCastTextures::RayCastTextures() = default;
RayCastTextures::~RayCastTextures() = default;

bool RayCastTextures::updateCt(vtkOpenGLRenderWindow* window, vtkImageData* ct, bool withGradient) {
    vtkDataArray* scalars = ct ? ct->GetPointData()->GetScalars() : nullptr;
    if (!scalars) {
        error_ = "the input has no scalars";
        return false;
    }
    if (ct_ && !isNewer(ct, ctSource_, ctTime_) && withGradient == ctWithGradient_)
        return true;
    int dims[3];
    ct->GetDimensions(dims);
    if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2) {
        error_ = "the input volume needs at least 2 voxels along each axis";
        return false;
    }
    std::vector<unsigned short> texels = ctTexels(scalars);
    if (gradient_)
        gradient_->ReleaseGraphicsResources(window);
    gradient_ = nullptr;
    if (withGradient)
        updateGradient(window, texels, dims);
    ctWithGradient_ = withGradient;
    if (ct_)
        ct_->ReleaseGraphicsResources(window);
    ct_ = newTexture(window, true);
    ct_->SetDataType(GL_UNSIGNED_SHORT);
    ct_->SetInternalFormat(GL_R16);
    ct_->SetFormat(GL_RED);
    if (!ct_->Create3DFromRaw(dims[0], dims[1], dims[2], 1, VTK_UNSIGNED_SHORT, texels.data())) {
        error_ = "could not create the CT texture (volume too large for this GPU?)";
        ct_ = nullptr;
        return false;
    }
    scalars->GetRange(ctRange_.data(), 0);
    ctSource_ = ct;
    ctTime_.Modified();
    transferSource_ = nullptr; // the transfer range follows the CT range
    return true;
}

bool RayCastTextures::updateGradient(vtkOpenGLRenderWindow* window,
                                     const std::vector<unsigned short>& texels, const int dims[3]) {
    std::vector<std::uint32_t> packed = CtGradientTexels::compute(texels, dims);
    gradient_ = newTexture(window, true);
    gradient_->SetDataType(GL_UNSIGNED_INT_2_10_10_10_REV);
    gradient_->SetInternalFormat(GL_RGB10_A2);
    gradient_->SetFormat(GL_RGBA);
    if (!gradient_->Create3DFromRaw(dims[0], dims[1], dims[2], 4, VTK_UNSIGNED_INT,
                                    packed.data())) {
        gradient_ = nullptr; // the shader takes the six CT reads instead
        return false;
    }
    return true;
}

bool RayCastTextures::updateDistance(vtkOpenGLRenderWindow* window, vtkImageData* field,
                                     vtkImageData* ct) {
    if (!field) {
        if (distance_)
            distance_->ReleaseGraphicsResources(window);
        distance_ = nullptr;
        distanceSource_ = nullptr;
        return true;
    }
    if (distance_ && !isNewer(field, distanceSource_, distanceTime_))
        return true;
    vtkDataArray* scalars = field->GetPointData()->GetScalars();
    int dims[3], ctDims[3];
    field->GetDimensions(dims);
    ct->GetDimensions(ctDims);
    if (!scalars || scalars->GetDataType() != VTK_UNSIGNED_CHAR ||
        scalars->GetNumberOfComponents() != 1) {
        error_ = "the distance field must be one unsigned char component per voxel";
        return false;
    }
    if (!std::equal(dims, dims + 3, ctDims)) {
        error_ = "the distance field's dimensions differ from the CT's";
        return false;
    }
    if (distance_)
        distance_->ReleaseGraphicsResources(window);
    distance_ = newTexture(window, false);
    distance_->SetDataType(GL_UNSIGNED_BYTE);
    distance_->SetInternalFormat(GL_R8);
    distance_->SetFormat(GL_RED);
    if (!distance_->Create3DFromRaw(dims[0], dims[1], dims[2], 1, VTK_UNSIGNED_CHAR,
                                    scalars->GetVoidPointer(0))) {
        error_ = "could not create the distance-field texture";
        distance_ = nullptr;
        return false;
    }
    distanceSource_ = field;
    distanceTime_.Modified();
    return true;
}

bool RayCastTextures::updateTransferFunction(vtkOpenGLRenderWindow* window,
                                             vtkVolumeProperty* property) {
    vtkColorTransferFunction* color = property->GetRGBTransferFunction(0);
    vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
    const vtkMTimeType changed =
        std::max({property->GetMTime(), color->GetMTime(), opacity->GetMTime()});
    if (transfer_ && property == transferSource_ && changed <= transferTime_.GetMTime())
        return true;
    transferRange_ = ctRange_;
    if (transferRange_[1] <= transferRange_[0])
        transferRange_[1] = transferRange_[0] + 1.0;
    std::vector<float> rgb(3 * kTransferSize), alpha(kTransferSize);
    color->GetTable(transferRange_[0], transferRange_[1], kTransferSize, rgb.data());
    opacity->GetTable(transferRange_[0], transferRange_[1], kTransferSize, alpha.data());
    std::vector<float> rgba(4 * kTransferSize);
    for (int i = 0; i < kTransferSize; ++i) {
        std::copy(&rgb[3 * i], &rgb[3 * i] + 3, &rgba[4 * i]);
        rgba[4 * i + 3] = std::clamp(alpha[i], 0.0f, 1.0f);
    }
    firstVisibleHu_ = leadingTransparentHu(alpha, transferRange_);
    if (transfer_)
        transfer_->ReleaseGraphicsResources(window);
    transfer_ = newTexture(window, true);
    transfer_->SetDataType(GL_FLOAT);
    transfer_->SetInternalFormat(GL_RGBA32F);
    transfer_->SetFormat(GL_RGBA);
    if (!transfer_->Create1DFromRaw(kTransferSize, 4, VTK_FLOAT, rgba.data())) {
        error_ = "could not create the transfer-function texture";
        transfer_ = nullptr;
        return false;
    }
    transferSource_ = property;
    transferTime_.Modified();
    return true;
}

void RayCastTextures::activate() {
    for (vtkTextureObject* t : {ct_.Get(), gradient_.Get(), distance_.Get(), transfer_.Get()})
        if (t)
            t->Activate();
}

void RayCastTextures::deactivate() {
    for (vtkTextureObject* t : {ct_.Get(), gradient_.Get(), distance_.Get(), transfer_.Get()})
        if (t)
            t->Deactivate();
}

int RayCastTextures::ctUnit() const {
    return ct_ ? ct_->GetTextureUnit() : -1;
}
int RayCastTextures::gradientUnit() const {
    return gradient_ ? gradient_->GetTextureUnit() : -1;
}
int RayCastTextures::distanceUnit() const {
    return distance_ ? distance_->GetTextureUnit() : -1;
}
int RayCastTextures::transferUnit() const {
    return transfer_ ? transfer_->GetTextureUnit() : -1;
}

void RayCastTextures::release(vtkWindow* window) {
    for (vtkTextureObject* t : {ct_.Get(), gradient_.Get(), distance_.Get(), transfer_.Get()})
        if (t)
            t->ReleaseGraphicsResources(window);
    ct_ = gradient_ = distance_ = transfer_ = nullptr;
    ctSource_ = distanceSource_ = nullptr;
    transferSource_ = nullptr;
}

} // namespace wvc
