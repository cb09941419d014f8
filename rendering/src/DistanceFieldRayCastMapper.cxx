#include "wvc/rendering/DistanceFieldRayCastMapper.h"

#include "CtGradientTexels.h"
#include "RayCastGeometry.h"
#include "RayCastTextures.h"
#include "raycast_fs.h"
#include "raycast_vs.h"

#include <vtkImageData.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtk_glew.h>

#include <glm/gtc/type_ptr.hpp>

#include <string>

namespace wvc {

vtkStandardNewMacro(DistanceFieldRayCastMapper);

DistanceFieldRayCastMapper::DistanceFieldRayCastMapper()
    : textures_(std::make_unique<RayCastTextures>()) {}

DistanceFieldRayCastMapper::~DistanceFieldRayCastMapper() {
    delete quad_; // its resource callback frees the GL objects if the context is still alive
    quad_ = nullptr;
    if (DistanceField)
        DistanceField->UnRegister(this);
}

void DistanceFieldRayCastMapper::SetDistanceField(vtkImageData* field) {
    if (field == DistanceField)
        return;
    if (DistanceField)
        DistanceField->UnRegister(this);
    DistanceField = field;
    if (DistanceField)
        DistanceField->Register(this);
    Modified();
}

vtkImageData* DistanceFieldRayCastMapper::GetDistanceField() const {
    return DistanceField;
}

void DistanceFieldRayCastMapper::PrintSelf(ostream& os, vtkIndent indent) {
    Superclass::PrintSelf(os, indent);
    os << indent << "Skipping: " << (Skipping ? "on" : "off") << "\n";
    os << indent << "GradientTexture: " << (GradientTexture ? "on" : "off") << "\n";
    os << indent << "StepFraction: " << StepFraction << "\n";
    os << indent << "DistanceField: " << static_cast<void*>(DistanceField) << "\n";
}

void DistanceFieldRayCastMapper::ReleaseGraphicsResources(vtkWindow* window) {
    textures_->release(window);
    if (quad_)
        quad_->ReleaseGraphicsResources(window);
    delete quad_;
    quad_ = nullptr;
    quadWindow_ = nullptr;
    programFailed_ = false;
}

bool DistanceFieldRayCastMapper::updateTextures(vtkOpenGLRenderWindow* window, vtkImageData* ct,
                                                vtkVolume* volume) {
    vtkVolumeProperty* property = volume->GetProperty();
    if (!property) {
        vtkErrorMacro("the volume has no property");
        return false;
    }
    bool ok = textures_->updateCt(window, ct, GradientTexture) &&
              textures_->updateTransferFunction(window, property);
    if (!ok) {
        vtkErrorMacro("cannot render: " << textures_->error());
        return false;
    }
    if (!textures_->updateDistance(window, DistanceField, ct)) {
        vtkErrorMacro("distance field ignored (no skipping): " << textures_->error());
        textures_->updateDistance(window, nullptr, ct);
    }
    return true;
}

bool DistanceFieldRayCastMapper::readyProgram(vtkOpenGLRenderWindow* window) {
    if (programFailed_)
        return false;
    vtkOpenGLShaderCache* cache = window->GetShaderCache();
    if (quad_ && quadHasGradient_ != textures_->hasGradient()) {
        quad_->ReleaseGraphicsResources(window);
        delete quad_;
        quad_ = nullptr;
    }
    if (!quad_) {
        // The gradient source is chosen at compile time: a uniform branch costs llvmpipe both.
        quadHasGradient_ = textures_->hasGradient();
        std::string fragment = raycast_fs;
        const std::string marker = "//WVC::Gradient::Dec";
        const size_t at = fragment.find(marker);
        if (at != std::string::npos && quadHasGradient_)
            fragment.replace(at, marker.size(), "#define GRADIENT_TEXTURE");
        // Compile through the cache first: the quad helper assumes a working program.
        vtkShaderProgram* program = cache->ReadyShaderProgram(raycast_vs, fragment.c_str(), "");
        if (!program || !program->GetCompiled()) {
            vtkErrorMacro("the ray-casting shaders failed to compile or link"
                          << (program ? ": " + program->GetError() : std::string()));
            programFailed_ = true;
            return false;
        }
        quad_ = new vtkOpenGLQuadHelper(window, raycast_vs, fragment.c_str(), "");
        quadWindow_ = window;
    }
    if (!quad_->Program || !cache->ReadyShaderProgram(quad_->Program)) {
        vtkErrorMacro("the ray-casting shader program is not usable");
        programFailed_ = true;
        return false;
    }
    return true;
}

void DistanceFieldRayCastMapper::setUniforms(vtkRenderer* renderer, vtkVolume* volume,
                                             vtkImageData* ct) {
    int width = 1, height = 1, x = 0, y = 0;
    renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
    const double aspect = height > 0 ? double(width) / double(height) : 1.0;
    const RayCastGeometry g = RayCastGeometry::compute(renderer->GetActiveCamera(), aspect,
                                                       volume->GetMatrix(), ct, StepFraction);
    vtkShaderProgram* p = quad_->Program;
    glm::mat4 m = glm::mat4(g.ndcToWorld);
    p->SetUniformMatrix4x4("u_ndcToWorld", glm::value_ptr(m));
    m = glm::mat4(g.worldToNdc);
    p->SetUniformMatrix4x4("u_worldToNdc", glm::value_ptr(m));
    m = glm::mat4(g.worldToIndex);
    p->SetUniformMatrix4x4("u_worldToIndex", glm::value_ptr(m));
    glm::mat3 m3 = glm::mat3(g.indexGradientToWorld);
    p->SetUniformMatrix3x3("u_indexGradToWorld", glm::value_ptr(m3));
    m3 = glm::mat3(g.indexToWorld);
    p->SetUniformMatrix3x3("u_indexToWorld", glm::value_ptr(m3));
    const float dims[3] = {float(g.dims.x), float(g.dims.y), float(g.dims.z)};
    p->SetUniform3f("u_dims", dims);
    p->SetUniformf("u_step", float(g.stepMm));
    p->SetUniformf("u_gradientUnit", float(CtGradientTexels::kUnitHu));
    p->SetUniformf("u_gradientZero", float(CtGradientTexels::kZeroLevel));
    const bool skip = Skipping && textures_->hasDistance();
    p->SetUniformi("u_skipping", skip ? 1 : 0);
    p->SetUniformf("u_skipUnit", float(g.minSpacingMm));
    p->SetUniformf("u_skipMargin", float(g.skipMarginMm));
    p->SetUniformi("u_maxIterations", g.maxIterations);

    vtkVolumeProperty* property = volume->GetProperty();
    p->SetUniformf("u_opacityUnit",
                   float(std::max(1e-6, property->GetScalarOpacityUnitDistance(0))));
    const auto range = textures_->transferRange();
    const float tfRange[2] = {float(range[0]), float(range[1])};
    p->SetUniform2f("u_tfRange", tfRange);
    p->SetUniformf("u_tfSize", float(RayCastTextures::kTransferSize));
    p->SetUniformf("u_firstVisibleHu", float(textures_->firstVisibleHu()));
    const bool shade = property->GetShade(0) != 0;
    p->SetUniformf("u_ambient", shade ? float(property->GetAmbient(0)) : 1.0f);
    p->SetUniformf("u_diffuse", shade ? float(property->GetDiffuse(0)) : 0.0f);
    p->SetUniformf("u_specular", shade ? float(property->GetSpecular(0)) : 0.0f);
    p->SetUniformf("u_specularPower", float(property->GetSpecularPower(0)));
}

void DistanceFieldRayCastMapper::drawQuad(vtkOpenGLRenderWindow* window) {
    vtkOpenGLState* state = window->GetState();
    vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable cull(state, GL_CULL_FACE);
    vtkOpenGLState::ScopedglDepthMask depthMask(state);
    vtkOpenGLState::ScopedglDepthFunc depthFunc(state);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglDepthFunc(GL_LEQUAL);
    state->vtkglDisable(GL_CULL_FACE);
    state->vtkglEnable(GL_BLEND);
    state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

    textures_->activate();
    vtkShaderProgram* p = quad_->Program;
    p->SetUniformi("u_ct", textures_->ctUnit());
    p->SetUniformi("u_gradient",
                   textures_->hasGradient() ? textures_->gradientUnit() : textures_->ctUnit());
    // Without a distance field the sampler still needs a 3D texture unit; it is never read.
    const int distanceUnit =
        textures_->hasDistance() ? textures_->distanceUnit() : textures_->ctUnit();
    p->SetUniformi("u_distance", distanceUnit);
    p->SetUniformi("u_tf", textures_->transferUnit());
    quad_->Render();
    textures_->deactivate();
}

void DistanceFieldRayCastMapper::Render(vtkRenderer* renderer, vtkVolume* volume) {
    auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
    if (!window) {
        vtkErrorMacro("needs an OpenGL render window");
        return;
    }
    if (GetInputAlgorithm())
        GetInputAlgorithm()->Update();
    vtkImageData* ct = vtkImageData::SafeDownCast(GetInput());
    if (!ct) {
        vtkErrorMacro("the input must be a vtkImageData");
        return;
    }
    if (quadWindow_ && quadWindow_ != window)
        ReleaseGraphicsResources(quadWindow_);
    if (!updateTextures(window, ct, volume) || !readyProgram(window))
        return;
    setUniforms(renderer, volume, ct);
    drawQuad(window);
}

} // namespace wvc
