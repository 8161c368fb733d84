// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ValveMeasures.h
 * @brief The measures a valve modeler reports, computed from any mesh of the chain.
 *
 * Annulus, in the valve frame (conventions.md; SlicerHeart ValveQuantification's definitions):
 * perimeter (its boundary edges); AnteroposteriorDiameter from the anterior annulus midpoint
 * (θ = 0) to the opposite posterior point (θ = 180°); CommissuralDiameter between the annulus
 * points at the two commissures; SphericityIndex = AP ÷ the annulus's largest transverse extent
 * (along the frame's y); CommissureAngle1/2; annular height (saddle: spread of the heights above
 * the annulus plane) and projected area (the annulus polygon, ordered by angle, projected on the
 * plane). All of them move rigidly with the valve. Leaflets: free-edge perimeter, areas in
 * total, per leaflet and per Carpentier segment, element count, minimum angle and maximum aspect
 * ratio. Chordae: chords are the chains of truss elements of one chordae set between nodes
 * where they do not simply continue; count and min / mean / max length. Resection: the length
 * of each cut edge. Rows whose sets are absent are left out.
 */
#ifndef MitralKit_ValveMeasures_h
#define MitralKit_ValveMeasures_h

#include "FEModel.h"

#include <string>
#include <vector>

namespace mitral
{
struct ValveMeasure
{
  std::string Name;
  double Value = 0.0;
  std::string Unit;
};

std::vector<ValveMeasure> MeasureValve(const FEModel& model);

/// The model's landmarks: its own when it carries them, else derived from the annulus nodes
/// @p annulusSet, the ANTERIOR elements and the FREE_EDGE nodes.
ValveLandmarks LandmarksOfModel(const FEModel& model, const std::vector<int>& annulusSet);

/// The value of measure @p name, or NaN when it is not in @p measures.
double FindMeasure(const std::vector<ValveMeasure>& measures, const std::string& name);
}

#endif
