// SPDX-License-Identifier: BSD-3-Clause
#ifndef MitralKit_SutureLineFollowing_h
#define MitralKit_SutureLineFollowing_h

#include "Geometry.h"

#include <utility>
#include <vector>

namespace mitral
{
/**
 * The suture line of a resection follows an annuloplasty ring placed after it.
 *
 * The suture holds each cut-edge node where it brought it, and the ring then moves the annulus
 * (the sutured cut ends with it) several millimetres. Held there, the first suture-line node
 * below the annulus leaves the element between it and the moved annulus to take the whole
 * shortening: in the closed P2 resection with a ring, a Green–Lagrange strain of 0.8. The tissue
 * between the annulus and the free edge would carry the ring's pull down the line, less and
 * less toward the free edge, which the chordae hold.
 *
 * So each side of the cut, a chain of nodes, moves beyond the suture by w D. D is the ring's own
 * motion at the annulus node nearest the chain's upper end (the end nearer the annulus: a
 * quadrangular cut's annulus end, a triangular one's apex). w falls linearly with the arc length
 * s along the chain from that end, w = w0 (1 − s / S) over the chain's length S, from
 * w0 = d_f / (d_a + d_f) at the upper end (d_a, d_f its distances to the nearest annulus and
 * free-edge nodes: 1 on the annulus). The sutured sides are the same sequence of points (the
 * pairing gives both sides equal counts), so partners share one motion and the suture line
 * stays closed; along it the motion changes by |D| / S per millimetre, a few per cent.
 */

/// The node set of the suture-line nodes the ring moves (NSET_ANNULUS_SUTURE_LINE in VTK data).
/// Its name starts with the ring's set prefix (RepairMotionKinds), so the ring's deck step, and
/// ValveClosure, drive its nodes with AnnulusDisplacement (there: the suture's motion and the
/// share above).
constexpr const char* RingSutureLineSet = "ANNULUS_SUTURE_LINE";

struct SutureLineInput
{
  /// Every node where the repairs before the ring (suture, plication) leave it.
  std::vector<Point3> Nodes;
  std::vector<int> AnnulusNodes;
  /// Per annulus node, the ring's own motion (zero where the ring does not cover it).
  std::vector<Point3> RingMotion;
  std::vector<int> FreeEdgeNodes;
  /// The sides of the cut, each a chain of node ids in order (either direction).
  std::vector<std::vector<int>> Sides;
};

/// (node, motion beyond the suture) of every chain node not on the annulus whose motion is not
/// zero; empty when the annulus or the free edge has no node.
std::vector<std::pair<int, Point3>> SutureLineShares(const SutureLineInput& line);
}

#endif
