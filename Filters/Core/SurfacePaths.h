// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SurfacePaths.h
 * @brief Plane cuts of a triangle surface, followed from a boundary point across the surface:
 *        the paths SurfaceColumns runs its columns along, and local cross-sections for tracing
 *        a valley.
 *
 * Nodes exactly on a cutting plane count as lying above it, so every triangle the plane crosses
 * has exactly two crossed edges and a path never branches.
 */
#ifndef MitralKit_SurfacePaths_h
#define MitralKit_SurfacePaths_h

#include "Geometry.h"

#include <array>
#include <string>
#include <vector>

namespace mitral
{
/// A triangulated surface: nodes and corner ids (a triangle soup may repeat nodes).
struct TriangleSurface
{
  std::vector<Point3> Nodes;
  std::vector<std::array<int, 3>> Triangles;
};

/// The surface with exactly coincident nodes merged and zero-area triangles dropped, and its
/// edges with the triangles that share them.
class SurfaceMesh
{
public:
  /// False with a message for a corner id out of range, a non-finite node, or no triangle left.
  bool Build(const TriangleSurface& surface, std::string* error);

  const std::vector<Point3>& GetNodes() const { return this->Nodes; }
  const std::vector<std::array<int, 3>>& GetTriangles() const { return this->Triangles; }
  const std::vector<std::array<int, 3>>& GetTriangleEdges() const { return this->TriangleEdges; }
  const std::vector<std::array<int, 2>>& GetEdges() const { return this->Edges; }
  /// Edges of one triangle: the surface boundary.
  const std::vector<int>& GetBoundaryEdges() const { return this->BoundaryEdges; }
  /// Number of triangles sharing @p edge (1 on the boundary, 3 or more where surfaces join).
  int TriangleCount(int edge) const
  {
    return this->EdgeTriangleOffsets[static_cast<std::size_t>(edge) + 1] -
           this->EdgeTriangleOffsets[static_cast<std::size_t>(edge)];
  }
  /// The triangles sharing @p edge.
  const int* EdgeTriangles(int edge) const
  {
    return this->EdgeTriangleList.data() +
           this->EdgeTriangleOffsets[static_cast<std::size_t>(edge)];
  }
  /// Area-weighted centroid of the triangles.
  Point3 AreaCentroid() const;
  /// Distance from @p p to the nearest boundary edge (infinite when there is none).
  double DistanceToBoundary(const Point3& p) const;

private:
  std::vector<Point3> Nodes;
  std::vector<std::array<int, 3>> Triangles;
  std::vector<std::array<int, 3>> TriangleEdges; ///< edge k joins corners k and k + 1
  std::vector<std::array<int, 2>> Edges;
  std::vector<int> EdgeTriangleOffsets;
  std::vector<int> EdgeTriangleList;
  std::vector<int> BoundaryEdges;
};

/// How a path along a plane cut ended.
enum class ColumnEnd
{
  FreeEdge,   ///< at a boundary edge of the surface
  Junction,   ///< at an edge shared by three or more triangles
  Coaptation, ///< at the lowest point of a valley (the path rose again after it)
  Loop,       ///< the cut closed on itself
};

struct SurfacePath
{
  bool Found = false; ///< the plane crosses the surface boundary at all
  std::vector<Point3> Points;
  ColumnEnd End = ColumnEnd::FreeEdge;
};

/// A point where a cutting plane crosses an edge.
struct CutPoint
{
  Point3 Position;
  bool OnBoundary = false;
};

class PlaneCutter
{
public:
  /// Heights are measured along the unit vector @p up from @p base; a valley is a dip the path
  /// climbs out of by more than @p rise.
  PlaneCutter(const SurfaceMesh& mesh, const Point3& up, const Point3& base, double rise);

  /// The cut by the plane through @p origin with unit normal @p normal, followed from the
  /// boundary crossing nearest @p start through the triangles until a boundary edge, an edge of
  /// three or more triangles, or (when @p stopAtValley) the bottom of a valley: the first point
  /// after which the path, having gone below its start, climbs by more than the rise.
  SurfacePath Follow(const Point3& origin,
                     const Point3& normal,
                     const Point3& start,
                     bool stopAtValley);

  /// Every crossing of the plane through @p origin with unit normal @p normal within @p radius
  /// of the origin.
  std::vector<CutPoint> CutNear(const Point3& origin, const Point3& normal, double radius);

  double Height(const Point3& p) const { return this->Up.dot(p - this->Base); }

private:
  void Classify(const Point3& origin, const Point3& normal);
  bool Crosses(int edge) const;
  Point3 Crossing(int edge) const;

  const SurfaceMesh& Mesh;
  Point3 Up;
  Point3 Base;
  double Rise;
  std::vector<char> Side;
  std::vector<double> Distance;
  std::vector<int> Visited;
  int Stamp = 0;
};

/// Length of an open polyline.
double PolylineLength(const std::vector<Point3>& points);

/// Point at arc length @p s along an open polyline (clamped to its ends).
Point3 PointAtLength(const std::vector<Point3>& points, double s);

/// @p count points evenly spaced by arc length from the first point to the last (both exact).
std::vector<Point3> ResampleByLength(const std::vector<Point3>& points, int count);

/// Cuts @p path at its point nearest @p target (which becomes its last point); returns that
/// point's distance to the target.
double TruncateAt(std::vector<Point3>& path, const Point3& target);

/// A short way over the surface from @p from to @p to, where no plane cut reaches: the shortest
/// path along the edges of @p mesh between their nearest nodes (Dijkstra), straightened on the
/// surface, with @p from and @p to as its ends. Just the two points when the nodes are not
/// connected.
std::vector<Point3> ShortestSurfacePath(const SurfaceMesh& mesh,
                                        const Point3& from,
                                        const Point3& to);

/// Distance from @p p to the segment (a, b).
double SegmentDistance(const Point3& p, const Point3& a, const Point3& b);
}

#endif
