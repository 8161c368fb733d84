// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SuturePairing.h
 * @brief The two edges of a resection and the node pairs the surgeon sutures together.
 *
 * The cut edges are the boundary edges of the kept surface that lie along a cutting plane. They
 * form one chain (a wedge: free edge → apex → free edge) or two (a quadrangular cut: each from
 * the free edge to the annulus). Each side is ordered from the free edge; nodes are inserted on
 * a side's own boundary edges (splitting the element there) so that both sides have one node
 * per pair, and the nodes are paired in order: a resection aligns the sides by arc length
 * (AlignSutureSides, nodes inserted into either side), the edge-to-edge stitch inserts into the
 * shorter side only (EqualizeSutureSides).
 */
#ifndef MitralKit_SuturePairing_h
#define MitralKit_SuturePairing_h

#include "SurfaceCut.h"

#include <string>
#include <vector>

namespace mitral
{
/// Boundary chains of @p kept whose consecutive nodes share a cutting plane. Each chain is an
/// ordered node list; a closed one (a hole) repeats its first node at the end.
std::vector<std::vector<int>> FindCutChains(const std::vector<CutFace>& kept,
                                            const std::vector<unsigned>& onPlane);

struct SutureSides
{
  std::vector<int> Side1; ///< clockwise side (smaller θ), from the free edge
  std::vector<int> Side2; ///< counter-clockwise side, from the free edge
};

/// The valve's frame for naming the sides: annulus centre, axis (+z) and the removed region's
/// centre.
struct SutureFrame
{
  Point3 Centre;
  Point3 Axis;
  Point3 RegionCentre;
};

/// Turns the chains into two ordered sides. Returns false with the reason when there is no
/// pair of sides to suture (no chain, a hole, or more than two chains).
bool MakeSutureSides(const std::vector<std::vector<int>>& chains,
                     const std::vector<Point3>& nodes,
                     const std::vector<char>& isFreeEdge,
                     const SutureFrame& frame,
                     SutureSides& sides,
                     std::string* why);

/// Gives both sides the same node count (inserting nodes into the shorter side and splitting the
/// kept element on each edge used) so that Side1[i] is sutured to Side2[i].
void EqualizeSutureSides(SutureSides& sides, SurfaceCut& cut);

/// Pairs the two sides of a resection by arc length, inserting nodes into either side where the
/// other has a node that nothing near it matches, so that Side1[i] is sutured to Side2[i].
/// The sides are aligned as two sequences of normalised arc lengths (0 at the free edge, 1 at the
/// other end), ends paired: a pair costs the difference of its two arc lengths, a node left
/// unpaired (to get a new partner at its arc length on the other side) a fifth of the sides'
/// mean spacing, so two nodes stay paired while their arc lengths differ by less than 0.4 of it.
/// Sides whose nodes already correspond pair as they are, in order; where one side runs a node
/// ahead of the other over a stretch (equal counts, the cut planes crossing the mesh rows at
/// different places), pairing in order would pull every node of the stretch onto the other side's
/// next one: on the valve family's P2 resections that stretched the sutured cut edges by up to 2.2
/// times.
void AlignSutureSides(SutureSides& sides, SurfaceCut& cut);

/// Length of an open polyline of node ids.
double PolylineLength(const std::vector<int>& ids, const std::vector<Point3>& nodes);
}

#endif
