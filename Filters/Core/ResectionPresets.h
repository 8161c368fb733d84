// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ResectionPresets.h
 * @brief Where a surgeon puts a resection on a named Carpentier segment, in the valve frame.
 *
 * The segment's arc comes from the landmarks (each leaflet's arc between the commissures, in
 * thirds; SegmentArcDegrees), so the placement moves rigidly with the valve and follows
 * asymmetric commissures. Let θm be the middle of the arc, e_r the radial direction at θm in
 * the annulus plane and e_t = z × e_r.
 * - Quadrangular: the strip of tissue between two planes parallel to the radial half-plane at
 *   θm, Width apart, on the segment's side of the valve axis: the classic rectangular
 *   resection of a prolapsing scallop, from the free edge to the annulus.
 * - Triangular: a wedge whose apex lies on the leaflet a quarter of the way from the annulus
 *   to the free edge along θm, and whose base is Width wide across the free edge; each plane
 *   contains the line from the apex to one end of the base and the leaflet's normal there.
 *   Given the leaflet's nodes, the apex is the node nearest that point: both planes then pass
 *   through a node, and the cut leaves no sliver where they meet.
 * Width 0 asks for the default: half the segment's annulus arc length (for P2 of a 30 mm
 * annulus about 8 mm, the usual width of a quadrangular resection of P2).
 */
#ifndef MitralKit_ResectionPresets_h
#define MitralKit_ResectionPresets_h

#include "SurfaceCut.h"
#include "ValveFrame.h"

#include <string>
#include <vector>

namespace mitral
{
enum class ResectionShape
{
  Quadrangular,
  Triangular,
};

/// First and last valve-frame angle (degrees, the first in [0, 360), the last possibly above
/// 360) of @p segment's arc.
std::pair<double, double> SegmentArcDegrees(const ValveLandmarks& landmarks, Segment segment);

struct SegmentResection
{
  std::vector<HalfSpace> Region; ///< removed where every half-space says so
  double MiddleDegrees = 0.0;    ///< θm
  double Width = 0.0;            ///< mm, as used
};

/// Places a resection of @p shape on @p segment of the leaflet whose annulus nodes are
/// @p annulus and free-edge nodes @p freeEdge (any order), @p width mm wide (0: the default);
/// @p leafletNodes (may be empty) place a wedge's apex on a node.
/// False, with @p error naming the problem, when either node list is empty or width < 0.
bool PlaceSegmentResection(const ValveLandmarks& landmarks,
                           const std::vector<Point3>& annulus,
                           const std::vector<Point3>& freeEdge,
                           Segment segment,
                           ResectionShape shape,
                           double width,
                           SegmentResection& placed,
                           std::string* error,
                           const std::vector<Point3>& leafletNodes = {});
}

#endif
