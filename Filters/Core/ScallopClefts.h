// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ScallopClefts.h
 * @brief The indentations between the posterior leaflet's scallops, cut into the mesh as slits
 * from the free edge toward the annulus, so that a scallop whose chordae give way can flail on
 * its own.
 *
 * The posterior leaflet's two indentations separate P1, P2 and P3; they are normal anatomy,
 * "allow the leaflet to fully open during diastole" (Carpentier), and are supplied by their own
 * cleft chordae (McCarthy, Heart 2015;101:1262). In myxomatous disease, cleft-like indentations
 * reach at least half the depth of the adjacent leaflet in about a third of patients (Mantovani
 * et al., Heart Valve Society 2014, 3-D TEE of 49 valves before repair). A mesh whose posterior
 * leaflet is one continuous sheet holds a scallop by its neighbours' free edge: its chordae cut,
 * it still cannot rise far above the annulus.
 *
 * Method. A cleft lies on the boundary between two segments' shell elements (P1 | P2 and P2 | P3,
 * the Carpentier element sets): the nodes both touch. Their hop distance d from the free edge
 * (breadth first over the shell elements' edges, from the FREE_EDGE nodes) orders them from the
 * free edge (d = 0) to the annulus (the largest d on the line, H). With depth fraction f, the nodes
 * with d < k, k = round(f H), are split: each gets a coincident copy, which the elements of the
 * middle scallop (P2) take in its place; the node at d = k, the cleft's apex, stays shared. The
 * split nodes must form a path of mesh edges from a free-edge node (one node per distance);
 * otherwise the boundary is not a line of the mesh and nothing is cut. Line elements (chordae)
 * keep the original nodes: on the side of P1 and P3.
 */
#ifndef MitralKit_ScallopClefts_h
#define MitralKit_ScallopClefts_h

#include "Geometry.h"

#include <string>
#include <vector>

namespace mitral
{
/// The mesh as the clefts read it: every element's nodes, whether it is a shell (a leaflet
/// triangle or quad; others, e.g. chordae lines, are left as they are) and which of P1, P2, P3
/// it belongs to (0 for none, 1–3).
struct CleftMesh
{
  std::vector<Point3> Nodes;
  std::vector<std::vector<int>> Elements;
  std::vector<char> Shell;           ///< per element
  std::vector<int> PosteriorScallop; ///< per element: 0, or 1, 2, 3 for P1, P2, P3
  std::vector<char> FreeEdge;        ///< per node
};

struct CleftResult
{
  /// Per added node (ids follow the input's), the node it copies.
  std::vector<int> Source;
  /// Every element, the middle scallop's with the copies in place of the split nodes.
  std::vector<std::vector<int>> Elements;
  /// Per output node: on a cleft (either side, and the apex).
  std::vector<char> CleftNode;
  int CleftCount = 0;
  /// Per cleft (P1 | P2, then P2 | P3): its length along the boundary from the free edge to
  /// the apex, and the leaflet's there, from the free edge to the annulus (mm).
  std::vector<double> Length;
  std::vector<double> LeafletHeight;
};

/// Cuts the clefts between P1 | P2 and P2 | P3 to @p depth (a fraction of the leaflet height
/// along each boundary, in (0, 1)). Returns false with a message naming the problem when the
/// depth is out of range, the mesh has no FREE_EDGE node or no elements in P1, P2 or P3, or a
/// boundary is not a path of mesh edges from the free edge.
bool CutScallopClefts(const CleftMesh& mesh, double depth, CleftResult& result, std::string* error);
}

#endif
