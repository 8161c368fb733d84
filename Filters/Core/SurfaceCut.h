// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SurfaceCut.h
 * @brief Removes a convex region (an intersection of half-spaces) from a shell surface by
 *        cutting *through* its elements, so the new edges are straight (Gade 2014, §3.4).
 *
 * The region is clipped plane by plane: at step k every still-candidate polygon splits into its
 * part outside half-space k (kept for good) and its part inside (still a candidate); what is left
 * after the last plane is the removed tissue. New nodes are shared across the cut, and an edge
 * split after its neighbour was already kept is split there too, so the result is conforming.
 * A cut passing within `snapFraction` of an edge's length from a node moves that node onto the
 * plane along the edge (along a boundary edge for boundary nodes) instead of creating a sliver.
 * A node that already lies on a plane (within 1e-9 of the surface's longest edge) and on the
 * region's face of it stays where it is and is marked as on that plane: it is kept, bounds the
 * cut edge, and no edge is split at it.
 */
#ifndef MitralKit_SurfaceCut_h
#define MitralKit_SurfaceCut_h

#include "CubicSpline.h"

#include <string>
#include <vector>

namespace mitral
{
/// The removed side of a plane: Normal · (x − Origin) > 0. Normal is a unit vector.
struct HalfSpace
{
  Point3 Origin;
  Point3 Normal;
  double Value(const Point3& x) const { return this->Normal.dot(x - this->Origin); }
};

/// Half-spaces whose intersection is the oriented box of @p size centred on @p centre, rotated by
/// @p rotationDegrees about its centre as ParaView's box widget does: R = Rz · Rx · Ry.
std::vector<HalfSpace> BoxRegion(const Point3& centre,
                                 const Point3& size,
                                 const Point3& rotationDegrees);

/// Rotation matrix of BoxRegion (columns are the box axes).
Eigen::Matrix3d BoxRotationMatrix(const Point3& rotationDegrees);

/// A shell element of the cut surface: its input element and its corner node ids.
struct CutFace
{
  int Parent = -1;
  bool Original = false; ///< untouched by the cut: same corners as the input element
  std::vector<int> Nodes;
};

/// Where a node made by the cut lies: fraction T along the edge from node A to node B.
struct EdgePoint
{
  int A = -1;
  int B = -1;
  double T = 0.0;
};

struct SurfaceCut
{
  std::vector<Point3> Nodes;       ///< input nodes (snapped ones moved), then new nodes
  std::vector<EdgePoint> NewNodes; ///< origin of node InputNodeCount + k
  std::vector<unsigned> OnPlane;   ///< per node, bit k: the node lies on plane k
  std::vector<int> SnappedNodes;   ///< input nodes moved onto a plane
  std::vector<CutFace> Kept;       ///< triangles and untouched input elements
  std::vector<CutFace> Removed;    ///< triangles and untouched input elements
  int InputNodeCount = 0;
};

/// Cuts the surface given by @p offsets / @p connectivity (polygons over @p nodes). Only
/// elements that overlap the region, and for which @p removable (one value per element; empty:
/// every element) is non-zero, are cut; the others are kept whole, with the new nodes on their
/// edges inserted so that the mesh stays conforming.
SurfaceCut CutSurface(const std::vector<Point3>& nodes,
                      const std::vector<int>& offsets,
                      const std::vector<int>& connectivity,
                      const std::vector<HalfSpace>& region,
                      double snapFraction,
                      const std::vector<char>& removable = {});

/// True when the part of @p polygon (corner ids into @p nodes) inside every half-space of
/// @p region has a positive area.
bool OverlapsRegion(const std::vector<int>& polygon,
                    const std::vector<Point3>& nodes,
                    const std::vector<HalfSpace>& region);

/// Splits a convex (possibly with collinear corners) polygon into triangles, each time cutting
/// off the corner whose triangle has the largest smallest angle; degenerate corners are dropped.
std::vector<std::vector<int>> TriangulatePolygon(const std::vector<int>& corners,
                                                 const std::vector<Point3>& nodes);
}

#endif
