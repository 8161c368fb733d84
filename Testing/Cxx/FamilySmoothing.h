// SPDX-License-Identifier: BSD-3-Clause
// The Smoothing a user ends with on a family member by following PointCloudToLeaflet's advice.
#ifndef MitralKit_FamilySmoothing_h
#define MitralKit_FamilySmoothing_h

#include "FilterTestUtilities.h"
#include "ValveFamily.h"
#include "vtkPointCloudToLeaflet.h"

namespace mitraltest
{
/// Meshes @p cloud as traced (Smoothing 0) and returns FamilyNoisySmoothing when the filter then
/// asks for smoothing (a fold, or tracing noise above a tenth of the point spacing), else 0, as a
/// user who reads the warnings would.
inline double AdvisedSmoothing(vtkPolyData* cloud, int columns)
{
  vtkNew<MessageCatcher> catcher;
  vtkNew<vtkPointCloudToLeaflet> traced;
  catcher->Watch(traced);
  traced->SetInputData(cloud);
  traced->SetCircumferentialPoints(columns);
  traced->Update();
  return catcher->WarningHas("set Smoothing") ? FamilyNoisySmoothing : 0.0;
}
}

#endif
