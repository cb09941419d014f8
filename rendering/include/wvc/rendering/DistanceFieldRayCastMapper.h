#pragma once
/// @file DistanceFieldRayCastMapper.h
/// @brief The endoscopic view's GPU ray caster with distance-field empty-space skipping
/// (paper section 6).

#include <vtkVolumeMapper.h>

#include <memory>

class vtkImageData;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkVolume;
class vtkWindow;

namespace wvc {

class RayCastTextures;

/// @brief A vtkVolumeMapper that ray casts its input CT (VTK_SHORT HU) in one full-viewport
/// pass with its own GLSL, four textures (CT, its central differences, distance field, transfer
/// function from the volume property) and distance-field skipping through the colon lumen.
///
/// Rays start at the camera's near plane and are clipped to the volume box (prop matrix,
/// origin and spacing honoured). Where the distance field (SetDistanceField: VTK_UNSIGNED_CHAR
/// on the CT's grid, voxels to the wall in units of the smallest spacing, rounded down) says
/// the wall is far, a ray jumps ahead by a whole number of steps that keeps every skipped
/// sample half a voxel diagonal away from the wall voxels, so it never jumps through a wall or fold
/// and every skipped sample is transparent where the lumen holds air (see RayCastGeometry.cxx).
/// Elsewhere it samples, classifies, shades (central differences, headlight Phong with the
/// property's ambient/diffuse/specular) and composites front to back until opacity 0.99; each
/// run of visible samples starts one step past where the CT crosses into visibility (found
/// between two grid samples), so the sample grid leaves no rings on the wall. The depth
/// of the first opaque sample (accumulated opacity >= 0.5) is written to the depth buffer (paper
/// Eq. 3), so opaque geometry in the same renderer is hidden behind the colon wall.
/// Composite blending only; the property's first component only.
class DistanceFieldRayCastMapper : public vtkVolumeMapper {
public:
    static DistanceFieldRayCastMapper* New();
    vtkTypeMacro(DistanceFieldRayCastMapper, vtkVolumeMapper);
    void PrintSelf(ostream& os, vtkIndent indent) override;

    /// The distance field of the input (null: no skipping). Re-uploaded when it changes.
    void SetDistanceField(vtkImageData* field);
    vtkImageData* GetDistanceField() const;

    /// Empty-space skipping on (default) or off; everything else stays identical.
    vtkSetMacro(Skipping, bool);
    vtkGetMacro(Skipping, bool);
    vtkBooleanMacro(Skipping, bool);

    /// Shading gradients from a precomputed texture of the CT's central differences (default:
    /// one texture read per shaded sample instead of six, same gradient up to 2 HU; 4 bytes
    /// per voxel of GPU memory) or differenced on the fly. Where the texture does not fit, on
    /// the fly regardless.
    vtkSetMacro(GradientTexture, bool);
    vtkGetMacro(GradientTexture, bool);
    vtkBooleanMacro(GradientTexture, bool);

    /// Sample distance as a fraction of the smallest voxel edge (default 0.5).
    vtkSetClampMacro(StepFraction, double, 0.05, 2.0);
    vtkGetMacro(StepFraction, double);

    void Render(vtkRenderer* renderer, vtkVolume* volume) override;
    void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
    DistanceFieldRayCastMapper();
    ~DistanceFieldRayCastMapper() override;

private:
    DistanceFieldRayCastMapper(const DistanceFieldRayCastMapper&) = delete;
    void operator=(const DistanceFieldRayCastMapper&) = delete;

    /// Uploads what changed; false (after vtkErrorMacro) when nothing can be drawn.
    bool updateTextures(vtkOpenGLRenderWindow* window, vtkImageData* ct, vtkVolume* volume);
    /// Builds the shader program on first use; false (after vtkErrorMacro) on compile errors.
    bool readyProgram(vtkOpenGLRenderWindow* window);
    void setUniforms(vtkRenderer* renderer, vtkVolume* volume, vtkImageData* ct);
    void drawQuad(vtkOpenGLRenderWindow* window);

    bool Skipping = true;
    bool GradientTexture = true;
    double StepFraction = 0.5;
    vtkImageData* DistanceField = nullptr; // reference counted by hand (vtkSetObject style)
    std::unique_ptr<RayCastTextures> textures_;
    vtkOpenGLQuadHelper* quad_ = nullptr;
    vtkOpenGLRenderWindow* quadWindow_ = nullptr; // the context quad_ belongs to
    bool quadHasGradient_ = false;                // quad_'s program reads the gradient texture
    bool programFailed_ = false;
};

} // namespace wvc
