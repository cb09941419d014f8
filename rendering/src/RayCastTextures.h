#pragma once
/// @file RayCastTextures.h
/// @brief The four textures of the distance-field ray caster (private to wvc_rendering).

#include <vtkSmartPointer.h>
#include <vtkTimeStamp.h>

#include <array>
#include <string>
#include <vector>

class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkVolumeProperty;
class vtkWindow;

namespace wvc {

/// @brief Owns and uploads the CT, CT-gradient, distance-field and transfer-function textures;
/// each is re-uploaded only when its source changed (new object or newer modification time).
///
/// CT: R16, (HU + 32768) / 65535, linear filtering. CT gradient: RGB10_A2 central differences
/// (CtGradientTexels), linear filtering, made with the CT where it fits. Distance field: R8,
/// nearest filtering. Transfer function: 1D RGBA32F, kTransferSize texels over the CT's scalar
/// range.
class RayCastTextures {
public:
    static constexpr int kTransferSize = 4096;

    RayCastTextures();
    ~RayCastTextures();
    RayCastTextures(const RayCastTextures&) = delete;
    RayCastTextures& operator=(const RayCastTextures&) = delete;

    /// Each update returns false and fills error() when the source cannot be used.
    /// `withGradient`: also make the gradient texture (re-uploads when this changes).
    bool updateCt(vtkOpenGLRenderWindow* window, vtkImageData* ct, bool withGradient);
    /// `field` may be null (no skipping); it must share the CT's dimensions.
    bool updateDistance(vtkOpenGLRenderWindow* window, vtkImageData* field, vtkImageData* ct);
    bool updateTransferFunction(vtkOpenGLRenderWindow* window, vtkVolumeProperty* property);

    bool hasDistance() const { return distance_ != nullptr; }
    /// False where the gradient texture did not fit (the shader then differences the CT).
    bool hasGradient() const { return gradient_ != nullptr; }
    std::array<double, 2> transferRange() const { return transferRange_; }
    /// The highest HU of the transfer function's leading run of zero opacity: every sample
    /// at or below it classifies as fully transparent.
    double firstVisibleHu() const { return firstVisibleHu_; }
    const std::string& error() const { return error_; }

    /// Binds all textures to texture units; unit() gives each one's unit while active.
    void activate();
    void deactivate();
    int ctUnit() const;
    int gradientUnit() const;
    int distanceUnit() const;
    int transferUnit() const;

    void release(vtkWindow* window);

private:
    /// False (and no gradient texture) where it cannot be created; not an error.
    bool updateGradient(vtkOpenGLRenderWindow* window, const std::vector<unsigned short>& texels,
                        const int dims[3]);

    vtkSmartPointer<vtkTextureObject> ct_;
    vtkSmartPointer<vtkTextureObject> gradient_;
    vtkSmartPointer<vtkTextureObject> distance_;
    vtkSmartPointer<vtkTextureObject> transfer_;
    // What was uploaded last (pointer identity + modification time).
    vtkImageData* ctSource_ = nullptr;
    bool ctWithGradient_ = false;
    vtkImageData* distanceSource_ = nullptr;
    vtkVolumeProperty* transferSource_ = nullptr;
    vtkTimeStamp ctTime_, distanceTime_, transferTime_;
    std::array<double, 2> transferRange_{{-1024.0, 3071.0}};
    std::array<double, 2> ctRange_{{-1024.0, 3071.0}};
    double firstVisibleHu_ = -1e30;
    std::string error_;
};

} // namespace wvc
