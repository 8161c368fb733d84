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

/// The landmarks of a valve mesh from its sets, the one rule for VTK data (LandmarksOf) and FE
/// models (LandmarksOfModel). With @p carried (the frame and commissure angles the mesh carries)
/// those, the commissure points and the anterior midpoint then found on the annulus; else derived
/// by LandmarksFromMesh from the ANNULUS nodes @p annulus (ids into @p nodes, in that order),
/// which of them an ANTERIOR element uses (@p onAnterior, one flag per node, may be empty) and the
/// centroid of the FREE_EDGE nodes @p freeEdge as the ventricular side.
ValveLandmarks LandmarksOfSets(const std::vector<Point3>& nodes,
                               const std::vector<int>& annulus,
                               const std::vector<char>& onAnterior,
                               const std::vector<int>& freeEdge,
                               const ValveLandmarks* carried = nullptr);

/// The model's landmarks: its own when it carries them, else LandmarksOfSets from the annulus
/// nodes @p annulusSet, the ANTERIOR elements and the FREE_EDGE nodes.
ValveLandmarks LandmarksOfModel(const FEModel& model, const std::vector<int>& annulusSet);

/// The value of measure @p name, or NaN when it is not in @p measures.
double FindMeasure(const std::vector<ValveMeasure>& measures, const std::string& name);
}

#endif
