#pragma once
/// @file RegionSurfaces.h
/// @brief Private to OverviewScene: what preparation left out (dropped regions) and the
/// centerline's bridges across non-lumen, as actors beside the colon surface.

#include "wvc/study/Study.h"

#include <vtkActor.h>
#include <vtkSmartPointer.h>

namespace wvc {

/// @brief Builds the overview's correction actors from Study::regions and StudyInfo.
class RegionSurfaces {
public:
    /// The dropped regions' boundary (orange, half transparent); null when none.
    static vtkSmartPointer<vtkActor> dropped(const Study& study);
    /// The bridges as thick red lines; null when none.
    static vtkSmartPointer<vtkActor> bridges(const Study& study);
};

} // namespace wvc
