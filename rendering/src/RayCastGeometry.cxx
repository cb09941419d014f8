#include "RayCastGeometry.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace wvc {

namespace {

/// VTK's row-major matrix (acting on column vectors) as a glm matrix with the same action.
glm::dmat4 toGlm(vtkMatrix4x4* m) {
    glm::dmat4 g(1.0);
    if (!m)
        return g;
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col)
            g[col][row] = m->GetElement(row, col);
    return g;
}

} // namespace

RayCastGeometry RayCastGeometry::compute(vtkCamera* camera, double aspect, vtkMatrix4x4* propMatrix,
                                         vtkImageData* image, double stepFraction) {
    RayCastGeometry g;
    g.worldToNdc = toGlm(camera->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0));
    g.ndcToWorld = glm::inverse(g.worldToNdc);

    const double* origin = image->GetOrigin();
    const double* spacing = image->GetSpacing();
    int dims[3];
    image->GetDimensions(dims);
    g.dims = glm::dvec3(dims[0], dims[1], dims[2]);
    // index -> model: origin + index * spacing; model -> world: the prop matrix.
    glm::dmat4 indexToModel(1.0);
    for (int a = 0; a < 3; ++a) {
        indexToModel[a][a] = spacing[a];
        indexToModel[3][a] = origin[a];
    }
    const glm::dmat4 indexToWorld = toGlm(propMatrix) * indexToModel;
    g.worldToIndex = glm::inverse(indexToWorld);
    g.indexGradientToWorld = glm::transpose(glm::dmat3(g.worldToIndex));
    g.indexToWorld = glm::dmat3(indexToWorld);

    double edges[3], diagonalSq = 0.0;
    for (int a = 0; a < 3; ++a) {
        edges[a] = glm::length(glm::dvec3(indexToWorld[a]));
        diagonalSq += edges[a] * edges[a];
    }
    g.minSpacingMm = std::max(1e-6, std::min({edges[0], edges[1], edges[2]}));
    g.stepMm = std::max(1e-6, stepFraction) * g.minSpacingMm;
    // The shader's wall distance at a sample p is the distance stored at p's nearest voxel v
    // less |p - v|, a lower bound of p's distance to every non-lumen voxel centre. A jump
    // stops half a voxel diagonal (h) short of it, so every skipped sample stays at least h
    // from every non-lumen voxel centre: it never lies in a wall or fold voxel, and the
    // trilinear weight of wall voxels on it stays below about 0.3 (at most 0.134 for one
    // voxel, 0.29 for a flat wall face), so between air (-1000 HU) and soft tissue it
    // interpolates to below -690 HU: transparent for a transfer function that is transparent
    // below -600 HU (ColonTransferFunction).
    g.skipMarginMm = 0.5 * std::sqrt(diagonalSq) + 1e-3 * g.minSpacingMm;
    double boxDiagonalSq = 0.0;
    for (int a = 0; a < 3; ++a)
        boxDiagonalSq += std::pow((dims[a] - 1) * edges[a], 2.0);
    g.maxIterations = static_cast<int>(std::ceil(std::sqrt(boxDiagonalSq) / g.stepMm)) + 4;
    return g;
}

} // namespace wvc
