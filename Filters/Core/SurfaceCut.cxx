// SPDX-License-Identifier: BSD-3-Clause
#include "SurfaceCut.h"

#include "MeshQuality.h"
#include "ShellTopology.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace mitral
{
namespace
{
constexpr double DegreesToRadians = Pi / 180.0;
/// A node within this fraction of the surface's longest edge from a plane lies on it.
constexpr double OnPlaneFraction = 1e-9;

using Edge = ShellTopology::Edge;
Edge Key(int a, int b)
{
  return ShellTopology::Key(a, b);
}

/// The working state of one cut.
class Cutter
{
public:
  Cutter(const std::vector<Point3>& nodes,
         const std::vector<HalfSpace>& region,
         double snapFraction,
         double onPlaneTolerance)
    : Region(region)
    , SnapFraction(snapFraction)
    , OnPlaneTolerance(onPlaneTolerance)
  {
    this->Result.Nodes = nodes;
    this->Result.InputNodeCount = static_cast<int>(nodes.size());
    this->Result.OnPlane.assign(nodes.size(), 0u);
  }

  int Sign(int node, std::size_t plane) const
  {
    if (this->Result.OnPlane[static_cast<std::size_t>(node)] & (1u << plane))
    {
      return 0;
    }
    const double g = this->Region[plane].Value(this->Result.Nodes[static_cast<std::size_t>(node)]);
    return g > 0.0 ? 1 : (g < 0.0 ? -1 : 0);
  }

  void MarkBoundary(const std::vector<std::vector<int>>& polygons)
  {
    this->BoundaryNode.assign(this->Result.Nodes.size(), 0);
    for (const Edge& edge : ShellTopology(polygons).BoundaryEdges())
    {
      this->BoundaryEdges.insert(edge);
      this->BoundaryNode[static_cast<std::size_t>(edge.first)] = 1;
      this->BoundaryNode[static_cast<std::size_t>(edge.second)] = 1;
    }
  }

  /// Marks the input nodes of @p polygons that lie on plane @p plane, within the tolerance, and
  /// not outside any other plane of the region (on the region's face of that plane) as on it:
  /// no edge is split at them, they stay with the kept side and bound its cut edge. They are
  /// not moved. Later planes treat them as they treat snapped nodes.
  void MarkNodesOnPlane(const std::vector<std::vector<int>>& polygons, std::size_t plane)
  {
    const unsigned bit = 1u << plane;
    for (const auto& polygon : polygons)
    {
      for (int id : polygon)
      {
        const auto p = static_cast<std::size_t>(id);
        if (id >= this->Result.InputNodeCount || (this->Result.OnPlane[p] & bit))
        {
          continue;
        }
        const Point3& x = this->Result.Nodes[p];
        bool onFace = std::fabs(this->Region[plane].Value(x)) <= this->OnPlaneTolerance;
        for (std::size_t other = 0; onFace && other < this->Region.size(); ++other)
        {
          onFace = other == plane || this->Region[other].Value(x) >= -this->OnPlaneTolerance;
        }
        if (onFace)
        {
          this->Result.OnPlane[p] |= bit;
        }
      }
    }
  }

  /// Moves nodes that a plane passes very near onto it, along the crossing edge.
  void Snap(const std::vector<std::vector<int>>& polygons, std::size_t plane)
  {
    for (const auto& polygon : polygons)
    {
      for (std::size_t k = 0; k < polygon.size(); ++k)
      {
        const int a = polygon[k];
        const int b = polygon[(k + 1) % polygon.size()];
        if (a >= this->Result.InputNodeCount || b >= this->Result.InputNodeCount)
        {
          continue; // only input nodes move; new nodes already lie on a plane
        }
        const int sa = this->Sign(a, plane);
        const int sb = this->Sign(b, plane);
        if (sa * sb >= 0)
        {
          continue;
        }
        const Point3& pa = this->Result.Nodes[static_cast<std::size_t>(a)];
        const Point3& pb = this->Result.Nodes[static_cast<std::size_t>(b)];
        const double ga = this->Region[plane].Value(pa);
        const double gb = this->Region[plane].Value(pb);
        const double t = ga / (ga - gb);
        const bool alongBoundary = this->BoundaryEdges.count(Key(a, b)) > 0;
        if (t < this->SnapFraction &&
            (alongBoundary || !this->BoundaryNode[static_cast<std::size_t>(a)]))
        {
          this->MoveOntoPlane(a, pa + t * (pb - pa), plane);
        }
        else if (t > 1.0 - this->SnapFraction &&
                 (alongBoundary || !this->BoundaryNode[static_cast<std::size_t>(b)]))
        {
          this->MoveOntoPlane(b, pa + t * (pb - pa), plane);
        }
      }
    }
  }

  /// Splits @p polygon by plane @p plane into its outside (kept) and inside (candidate) parts.
  void Split(const std::vector<int>& polygon,
             std::size_t plane,
             std::vector<int>& outside,
             std::vector<int>& inside)
  {
    outside.clear();
    inside.clear();
    const std::size_t n = polygon.size();
    for (std::size_t k = 0; k < n; ++k)
    {
      const int a = polygon[k];
      const int b = polygon[(k + 1) % n];
      const int sa = this->Sign(a, plane);
      const int sb = this->Sign(b, plane);
      if (sa <= 0)
      {
        outside.push_back(a);
      }
      if (sa >= 0)
      {
        inside.push_back(a);
      }
      if (sa * sb < 0)
      {
        const int m = this->EdgeNode(a, b, plane);
        outside.push_back(m);
        inside.push_back(m);
      }
    }
  }

  SurfaceCut Result;
  std::map<Edge, int> SplitAt;

private:
  void MoveOntoPlane(int node, const Point3& position, std::size_t plane)
  {
    this->Result.Nodes[static_cast<std::size_t>(node)] = position;
    this->Result.OnPlane[static_cast<std::size_t>(node)] |= 1u << plane;
    this->Result.SnappedNodes.push_back(node);
  }

  int EdgeNode(int a, int b, std::size_t plane)
  {
    const Edge key = Key(a, b);
    auto found = this->SplitAt.find(key);
    if (found != this->SplitAt.end())
    {
      return found->second;
    }
    const Point3& pa = this->Result.Nodes[static_cast<std::size_t>(key.first)];
    const Point3& pb = this->Result.Nodes[static_cast<std::size_t>(key.second)];
    const double ga = this->Region[plane].Value(pa);
    const double gb = this->Region[plane].Value(pb);
    const double t = ga / (ga - gb);
    const int id = static_cast<int>(this->Result.Nodes.size());
    this->Result.Nodes.push_back(pa + t * (pb - pa));
    this->Result.OnPlane.push_back(1u << plane);
    this->Result.NewNodes.push_back({ key.first, key.second, t });
    this->SplitAt[key] = id;
    if (this->BoundaryEdges.count(key))
    {
      this->BoundaryEdges.insert(Key(key.first, id));
      this->BoundaryEdges.insert(Key(id, key.second));
    }
    this->BoundaryNode.push_back(this->BoundaryEdges.count(key) ? 1 : 0);
    return id;
  }

  const std::vector<HalfSpace>& Region;
  double SnapFraction;
  double OnPlaneTolerance;
  std::set<Edge> BoundaryEdges;
  std::vector<char> BoundaryNode;
};

/// Replaces every edge that was split later by its pieces (recursively).
void ExpandEdges(const std::map<Edge, int>& splitAt, std::vector<int>& polygon)
{
  if (splitAt.empty())
  {
    return;
  }
  std::vector<int> expanded;
  std::vector<Edge> stack;
  for (std::size_t k = 0; k < polygon.size(); ++k)
  {
    const int a = polygon[k];
    const int b = polygon[(k + 1) % polygon.size()];
    // Depth-first walk of a → b, emitting every node but the last.
    stack.assign(1, Edge(a, b));
    while (!stack.empty())
    {
      const Edge e = stack.back();
      stack.pop_back();
      auto found = splitAt.find(Key(e.first, e.second));
      if (found == splitAt.end())
      {
        expanded.push_back(e.first);
      }
      else
      {
        stack.emplace_back(found->second, e.second);
        stack.emplace_back(e.first, found->second);
      }
    }
  }
  polygon.swap(expanded);
}

double Area2(const std::vector<Point3>& nodes, int a, int b, int c)
{
  return (nodes[static_cast<std::size_t>(b)] - nodes[static_cast<std::size_t>(a)])
    .cross(nodes[static_cast<std::size_t>(c)] - nodes[static_cast<std::size_t>(a)])
    .norm();
}

void Emit(const std::vector<int>& polygon,
          int parent,
          bool original,
          const std::vector<Point3>& nodes,
          std::vector<CutFace>& faces)
{
  if (original)
  {
    faces.push_back({ parent, true, polygon });
    return;
  }
  for (auto& triangle : TriangulatePolygon(polygon, nodes))
  {
    faces.push_back({ parent, false, std::move(triangle) });
  }
}
}

Eigen::Matrix3d BoxRotationMatrix(const Point3& rotationDegrees)
{
  const Eigen::AngleAxisd rx(rotationDegrees.x() * DegreesToRadians, Point3::UnitX());
  const Eigen::AngleAxisd ry(rotationDegrees.y() * DegreesToRadians, Point3::UnitY());
  const Eigen::AngleAxisd rz(rotationDegrees.z() * DegreesToRadians, Point3::UnitZ());
  return (rz * rx * ry).toRotationMatrix();
}

std::vector<HalfSpace> BoxRegion(const Point3& centre,
                                 const Point3& size,
                                 const Point3& rotationDegrees)
{
  const Eigen::Matrix3d rotation = BoxRotationMatrix(rotationDegrees);
  std::vector<HalfSpace> region;
  for (int axis = 0; axis < 3; ++axis)
  {
    const Point3 u = rotation.col(axis);
    const double half = 0.5 * size[axis];
    region.push_back({ centre - half * u, u });
    region.push_back({ centre + half * u, -u });
  }
  return region;
}

std::vector<std::vector<int>> TriangulatePolygon(const std::vector<int>& corners,
                                                 const std::vector<Point3>& nodes)
{
  std::vector<int> ring;
  for (int id : corners)
  {
    if (ring.empty() || ring.back() != id)
    {
      ring.push_back(id);
    }
  }
  while (ring.size() > 1 && ring.front() == ring.back())
  {
    ring.pop_back();
  }
  std::vector<std::vector<int>> triangles;
  // A corner on the line of its two neighbours (a cut point on an edge) must stay a corner of
  // triangles with area: on the convex faces a clip leaves, the fan from it does that, while
  // ear cutting could leave it and its neighbours as the last, flat triangle.
  const auto flat = [&](std::size_t k) {
    const std::size_t n = ring.size();
    const int a = ring[(k + n - 1) % n], b = ring[k], c = ring[(k + 1) % n];
    const double scale = std::max(
      { (nodes[static_cast<std::size_t>(a)] - nodes[static_cast<std::size_t>(b)]).squaredNorm(),
        (nodes[static_cast<std::size_t>(c)] - nodes[static_cast<std::size_t>(b)]).squaredNorm(),
        1e-300 });
    return Area2(nodes, a, b, c) <= 1e-12 * scale;
  };
  for (std::size_t k = 0; ring.size() > 3 && k < ring.size(); ++k)
  {
    if (!flat(k))
    {
      continue;
    }
    const std::size_t n = ring.size();
    bool fanHasArea = true;
    std::vector<std::vector<int>> fan;
    for (std::size_t j = 1; j + 1 < n; ++j)
    {
      fan.push_back({ ring[k], ring[(k + j) % n], ring[(k + j + 1) % n] });
      const std::vector<int>& t = fan.back();
      const double scale = std::max(
        { (nodes[static_cast<std::size_t>(t[1])] - nodes[static_cast<std::size_t>(t[0])]).squaredNorm(),
          (nodes[static_cast<std::size_t>(t[2])] - nodes[static_cast<std::size_t>(t[0])]).squaredNorm(),
          1e-300 });
      fanHasArea = fanHasArea && Area2(nodes, t[0], t[1], t[2]) > 1e-12 * scale;
    }
    if (fanHasArea)
    {
      return fan;
    }
  }
  while (ring.size() > 3)
  {
    const std::size_t n = ring.size();
    // Drop corners that lie on the line of their neighbours: they only add zero-area ears,
    // but keep them as corners of a neighbouring ear so no hanging node remains.
    std::size_t best = n;
    double bestAngle = -1.0;
    for (std::size_t k = 0; k < n; ++k)
    {
      const int a = ring[(k + n - 1) % n];
      const int b = ring[k];
      const int c = ring[(k + 1) % n];
      const double scale = std::max(
        { (nodes[static_cast<std::size_t>(a)] - nodes[static_cast<std::size_t>(b)]).squaredNorm(),
          (nodes[static_cast<std::size_t>(c)] - nodes[static_cast<std::size_t>(b)]).squaredNorm(),
          1e-300 });
      if (Area2(nodes, a, b, c) <= 1e-12 * scale)
      {
        continue;
      }
      const Point3 corners3[3] = { nodes[static_cast<std::size_t>(a)],
                                   nodes[static_cast<std::size_t>(b)],
                                   nodes[static_cast<std::size_t>(c)] };
      const double angle = MinimumAngleDegrees(corners3, 3);
      if (angle > bestAngle)
      {
        bestAngle = angle;
        best = k;
      }
    }
    if (best == n)
    {
      return triangles; // every corner degenerate: nothing left with area
    }
    triangles.push_back({ ring[(best + n - 1) % n], ring[best], ring[(best + 1) % n] });
    ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(best));
  }
  if (ring.size() == 3 && Area2(nodes, ring[0], ring[1], ring[2]) > 0.0)
  {
    triangles.push_back(ring);
  }
  return triangles;
}

bool OverlapsRegion(const std::vector<int>& polygon,
                    const std::vector<Point3>& nodes,
                    const std::vector<HalfSpace>& region)
{
  std::vector<Point3> ring;
  for (int id : polygon)
  {
    ring.push_back(nodes[static_cast<std::size_t>(id)]);
  }
  std::vector<Point3> clipped;
  for (const HalfSpace& h : region)
  {
    clipped.clear();
    for (std::size_t k = 0; k < ring.size(); ++k)
    {
      const Point3& a = ring[k];
      const Point3& b = ring[(k + 1) % ring.size()];
      const double ga = h.Value(a);
      const double gb = h.Value(b);
      if (ga >= 0.0)
      {
        clipped.push_back(a);
      }
      if ((ga > 0.0 && gb < 0.0) || (ga < 0.0 && gb > 0.0))
      {
        clipped.push_back(a + (ga / (ga - gb)) * (b - a));
      }
    }
    ring.swap(clipped);
    if (ring.size() < 3)
    {
      return false;
    }
  }
  Point3 twiceArea = Point3::Zero();
  for (std::size_t k = 1; k + 1 < ring.size(); ++k)
  {
    twiceArea += (ring[k] - ring[0]).cross(ring[k + 1] - ring[0]);
  }
  return twiceArea.norm() > 1e-12;
}

SurfaceCut CutSurface(const std::vector<Point3>& nodes,
                      const std::vector<int>& offsets,
                      const std::vector<int>& connectivity,
                      const std::vector<HalfSpace>& region,
                      double snapFraction,
                      const std::vector<char>& removable)
{
  struct Piece
  {
    int Parent;
    bool Original;
    std::vector<int> Nodes;
  };
  std::vector<Piece> candidates;
  std::vector<std::vector<int>> input;
  for (std::size_t e = 0; e + 1 < offsets.size(); ++e)
  {
    std::vector<int> polygon(connectivity.begin() + offsets[e],
                             connectivity.begin() + offsets[e + 1]);
    input.push_back(polygon);
  }
  double longestEdge = 0.0;
  for (const std::vector<int>& polygon : input)
  {
    for (std::size_t k = 0; k < polygon.size(); ++k)
    {
      const Point3& a = nodes[static_cast<std::size_t>(polygon[k])];
      const Point3& b = nodes[static_cast<std::size_t>(polygon[(k + 1) % polygon.size()])];
      const double length = (b - a).norm();
      longestEdge = std::isfinite(length) ? std::max(longestEdge, length) : longestEdge;
    }
  }
  Cutter cutter(nodes, region, snapFraction, OnPlaneFraction * longestEdge);
  cutter.MarkBoundary(input);
  // Only elements that overlap the region are cut; the planes' lines elsewhere leave no trace.
  std::vector<Piece> kept;
  for (std::size_t e = 0; e < input.size(); ++e)
  {
    Piece piece{ static_cast<int>(e), true, input[e] };
    const bool mayGo = removable.empty() || (e < removable.size() && removable[e]);
    (mayGo && OverlapsRegion(input[e], nodes, region) ? candidates : kept)
      .push_back(std::move(piece));
  }
  std::vector<int> outside;
  std::vector<int> inside;
  std::vector<std::vector<int>> polygons;
  for (std::size_t plane = 0; plane < region.size(); ++plane)
  {
    polygons.clear();
    for (const Piece& piece : candidates)
    {
      polygons.push_back(piece.Nodes);
    }
    cutter.MarkNodesOnPlane(polygons, plane);
    cutter.Snap(polygons, plane);
    std::vector<Piece> next;
    for (Piece& piece : candidates)
    {
      bool anyOutside = false;
      bool anyInside = false;
      for (int id : piece.Nodes)
      {
        const int s = cutter.Sign(id, plane);
        anyOutside |= s < 0;
        anyInside |= s > 0;
      }
      if (!anyInside && anyOutside)
      {
        kept.push_back(std::move(piece));
      }
      else if (!anyOutside)
      {
        next.push_back(std::move(piece)); // inside or lying on the plane
      }
      else
      {
        cutter.Split(piece.Nodes, plane, outside, inside);
        kept.push_back({ piece.Parent, false, outside });
        next.push_back({ piece.Parent, false, inside });
      }
    }
    candidates.swap(next);
  }
  SurfaceCut& result = cutter.Result;
  for (std::vector<Piece>* pieces : { &kept, &candidates })
  {
    std::vector<CutFace>& faces = pieces == &kept ? result.Kept : result.Removed;
    for (Piece& piece : *pieces)
    {
      const std::size_t corners = piece.Nodes.size();
      ExpandEdges(cutter.SplitAt, piece.Nodes);
      Emit(piece.Nodes,
           piece.Parent,
           piece.Original && piece.Nodes.size() == corners,
           result.Nodes,
           faces);
    }
  }
  return result;
}
}
