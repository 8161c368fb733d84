// SPDX-License-Identifier: BSD-3-Clause
#include "SurfacePaths.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <queue>
#include <sstream>
#include <unordered_map>

namespace mitral
{
bool SurfaceMesh::Build(const TriangleSurface& surface, std::string* error)
{
  const auto fail = [error](const std::string& message)
  {
    if (error)
    {
      *error = message;
    }
    return false;
  };
  *this = SurfaceMesh();
  const std::size_t inputNodes = surface.Nodes.size();
  std::vector<bool> used(inputNodes, false);
  for (const auto& triangle : surface.Triangles)
  {
    for (int corner : triangle)
    {
      if (corner < 0 || static_cast<std::size_t>(corner) >= inputNodes)
      {
        std::ostringstream out;
        out << "a triangle names node " << corner << " of a surface with " << inputNodes
            << " nodes";
        return fail(out.str());
      }
      used[static_cast<std::size_t>(corner)] = true;
    }
  }
  std::map<std::array<double, 3>, int> merged;
  std::vector<int> nodeId(inputNodes, -1);
  for (std::size_t k = 0; k < inputNodes; ++k)
  {
    if (!used[k])
    {
      continue;
    }
    const Point3& p = surface.Nodes[k];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
    {
      std::ostringstream out;
      out << "surface node " << k << " is not finite (" << p.x() << ", " << p.y() << ", " << p.z()
          << ")";
      return fail(out.str());
    }
    const auto inserted = merged.emplace(std::array<double, 3>{ p.x(), p.y(), p.z() },
                                         static_cast<int>(this->Nodes.size()));
    if (inserted.second)
    {
      this->Nodes.push_back(p);
    }
    nodeId[k] = inserted.first->second;
  }

  std::unordered_map<std::uint64_t, int> edgeIndex;
  for (const auto& triangle : surface.Triangles)
  {
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k)
    {
      t[k] = nodeId[static_cast<std::size_t>(triangle[k])];
    }
    const Point3& a = this->Nodes[static_cast<std::size_t>(t[0])];
    const Point3& b = this->Nodes[static_cast<std::size_t>(t[1])];
    const Point3& c = this->Nodes[static_cast<std::size_t>(t[2])];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || (b - a).cross(c - a).norm() == 0.0)
    {
      continue; // no area: nothing to cut
    }
    std::array<int, 3> edges{};
    for (int k = 0; k < 3; ++k)
    {
      const int p = std::min(t[k], t[(k + 1) % 3]);
      const int q = std::max(t[k], t[(k + 1) % 3]);
      const std::uint64_t key =
        (static_cast<std::uint64_t>(p) << 32) | static_cast<std::uint32_t>(q);
      const auto inserted = edgeIndex.emplace(key, static_cast<int>(this->Edges.size()));
      if (inserted.second)
      {
        this->Edges.push_back({ p, q });
      }
      edges[k] = inserted.first->second;
    }
    this->Triangles.push_back(t);
    this->TriangleEdges.push_back(edges);
  }
  if (this->Triangles.empty())
  {
    return fail("the surface has no triangles with a non-zero area");
  }

  this->EdgeTriangleOffsets.assign(this->Edges.size() + 1, 0);
  for (const auto& edges : this->TriangleEdges)
  {
    for (int e : edges)
    {
      ++this->EdgeTriangleOffsets[static_cast<std::size_t>(e) + 1];
    }
  }
  for (std::size_t e = 0; e < this->Edges.size(); ++e)
  {
    this->EdgeTriangleOffsets[e + 1] += this->EdgeTriangleOffsets[e];
  }
  this->EdgeTriangleList.resize(static_cast<std::size_t>(this->EdgeTriangleOffsets.back()));
  std::vector<int> next(this->EdgeTriangleOffsets.begin(), this->EdgeTriangleOffsets.end() - 1);
  for (std::size_t t = 0; t < this->TriangleEdges.size(); ++t)
  {
    for (int e : this->TriangleEdges[t])
    {
      this->EdgeTriangleList[static_cast<std::size_t>(next[static_cast<std::size_t>(e)]++)] =
        static_cast<int>(t);
    }
  }
  for (std::size_t e = 0; e < this->Edges.size(); ++e)
  {
    if (this->TriangleCount(static_cast<int>(e)) == 1)
    {
      this->BoundaryEdges.push_back(static_cast<int>(e));
    }
  }
  return true;
}

Point3 SurfaceMesh::AreaCentroid() const
{
  Point3 sum = Point3::Zero();
  double area = 0.0;
  for (const auto& t : this->Triangles)
  {
    const Point3& a = this->Nodes[static_cast<std::size_t>(t[0])];
    const Point3& b = this->Nodes[static_cast<std::size_t>(t[1])];
    const Point3& c = this->Nodes[static_cast<std::size_t>(t[2])];
    const double piece = 0.5 * (b - a).cross(c - a).norm();
    sum += piece * (a + b + c) / 3.0;
    area += piece;
  }
  return sum / area;
}

double SurfaceMesh::DistanceToBoundary(const Point3& p) const
{
  double nearest = std::numeric_limits<double>::infinity();
  for (int e : this->BoundaryEdges)
  {
    const auto& edge = this->Edges[static_cast<std::size_t>(e)];
    nearest = std::min(nearest,
                       SegmentDistance(p,
                                       this->Nodes[static_cast<std::size_t>(edge[0])],
                                       this->Nodes[static_cast<std::size_t>(edge[1])]));
  }
  return nearest;
}

PlaneCutter::PlaneCutter(const SurfaceMesh& mesh, const Point3& up, const Point3& base, double rise)
  : Mesh(mesh)
  , Up(up)
  , Base(base)
  , Rise(rise)
  , Side(mesh.GetNodes().size())
  , Distance(mesh.GetNodes().size())
  , Visited(mesh.GetTriangles().size(), 0)
{
}

void PlaneCutter::Classify(const Point3& origin, const Point3& normal)
{
  const std::vector<Point3>& nodes = this->Mesh.GetNodes();
  for (std::size_t v = 0; v < nodes.size(); ++v)
  {
    this->Distance[v] = normal.dot(nodes[v] - origin);
    this->Side[v] = this->Distance[v] >= 0.0;
  }
}

bool PlaneCutter::Crosses(int edge) const
{
  const auto& e = this->Mesh.GetEdges()[static_cast<std::size_t>(edge)];
  return this->Side[static_cast<std::size_t>(e[0])] != this->Side[static_cast<std::size_t>(e[1])];
}

Point3 PlaneCutter::Crossing(int edge) const
{
  const auto& e = this->Mesh.GetEdges()[static_cast<std::size_t>(edge)];
  const double da = this->Distance[static_cast<std::size_t>(e[0])];
  const double db = this->Distance[static_cast<std::size_t>(e[1])];
  const Point3& a = this->Mesh.GetNodes()[static_cast<std::size_t>(e[0])];
  const Point3& b = this->Mesh.GetNodes()[static_cast<std::size_t>(e[1])];
  return a + (da / (da - db)) * (b - a);
}

SurfacePath PlaneCutter::Follow(const Point3& origin,
                                const Point3& normal,
                                const Point3& start,
                                bool stopAtValley)
{
  this->Classify(origin, normal);
  SurfacePath path;
  int edge = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (int e : this->Mesh.GetBoundaryEdges())
  {
    if (this->Crosses(e))
    {
      const double d = (this->Crossing(e) - start).squaredNorm();
      if (d < nearest)
      {
        nearest = d;
        edge = e;
      }
    }
  }
  if (edge < 0)
  {
    return path;
  }
  path.Found = true;
  ++this->Stamp;
  int triangle = this->Mesh.EdgeTriangles(edge)[0];
  path.Points.push_back(this->Crossing(edge));
  double lowest = this->Height(path.Points.front());
  std::size_t lowestIndex = 0;
  path.End = ColumnEnd::Loop;
  while (this->Visited[static_cast<std::size_t>(triangle)] != this->Stamp)
  {
    this->Visited[static_cast<std::size_t>(triangle)] = this->Stamp;
    int next = -1;
    for (int e : this->Mesh.GetTriangleEdges()[static_cast<std::size_t>(triangle)])
    {
      if (e != edge && this->Crosses(e))
      {
        next = e;
      }
    }
    if (next < 0)
    {
      break; // a crossed triangle always has a second crossed edge; kept as a guard
    }
    edge = next;
    path.Points.push_back(this->Crossing(edge));
    const double h = this->Height(path.Points.back());
    if (h < lowest)
    {
      lowest = h;
      lowestIndex = path.Points.size() - 1;
    }
    else if (stopAtValley && lowestIndex > 0 && h > lowest + this->Rise)
    {
      path.Points.resize(lowestIndex + 1);
      path.End = ColumnEnd::Coaptation;
      return path;
    }
    const int count = this->Mesh.TriangleCount(edge);
    if (count != 2)
    {
      path.End = count == 1 ? ColumnEnd::FreeEdge : ColumnEnd::Junction;
      return path;
    }
    const int* pair = this->Mesh.EdgeTriangles(edge);
    triangle = pair[0] == triangle ? pair[1] : pair[0];
  }
  return path;
}

std::vector<CutPoint> PlaneCutter::CutNear(const Point3& origin,
                                           const Point3& normal,
                                           double radius)
{
  this->Classify(origin, normal);
  std::vector<CutPoint> points;
  const auto& edges = this->Mesh.GetEdges();
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    if (this->Crosses(static_cast<int>(e)))
    {
      const Point3 p = this->Crossing(static_cast<int>(e));
      if ((p - origin).norm() <= radius)
      {
        points.push_back({ p, this->Mesh.TriangleCount(static_cast<int>(e)) == 1 });
      }
    }
  }
  return points;
}

double PolylineLength(const std::vector<Point3>& points)
{
  double length = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k)
  {
    length += (points[k] - points[k - 1]).norm();
  }
  return length;
}

Point3 PointAtLength(const std::vector<Point3>& points, double s)
{
  for (std::size_t k = 1; k < points.size(); ++k)
  {
    const double piece = (points[k] - points[k - 1]).norm();
    if (s <= piece && piece > 0.0)
    {
      return points[k - 1] + (std::max(s, 0.0) / piece) * (points[k] - points[k - 1]);
    }
    s -= piece;
  }
  return points.back();
}

std::vector<Point3> ResampleByLength(const std::vector<Point3>& points, int count)
{
  const double length = PolylineLength(points);
  std::vector<Point3> samples;
  samples.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k)
  {
    samples.push_back(k + 1 == count ? points.back()
                                     : PointAtLength(points, length * k / (count - 1)));
  }
  return samples;
}

double TruncateAt(std::vector<Point3>& path, const Point3& target)
{
  double best = (path.front() - target).norm();
  std::size_t bestSegment = 0;
  Point3 bestPoint = path.front();
  for (std::size_t k = 1; k < path.size(); ++k)
  {
    const Point3 ab = path[k] - path[k - 1];
    const double length2 = ab.squaredNorm();
    const double t =
      length2 > 0.0 ? std::clamp((target - path[k - 1]).dot(ab) / length2, 0.0, 1.0) : 0.0;
    const Point3 p = path[k - 1] + t * ab;
    const double d = (p - target).norm();
    if (d < best)
    {
      best = d;
      bestSegment = k;
      bestPoint = p;
    }
  }
  path.resize(bestSegment + 1);
  path.back() = bestPoint;
  return best;
}

namespace
{
/// Sweeps that straighten a shortest edge path over the surface.
constexpr int StraighteningSweeps = 10;

/// The node of @p nodes nearest @p p.
int NearestNode(const std::vector<Point3>& nodes, const Point3& p)
{
  std::size_t best = 0;
  for (std::size_t k = 1; k < nodes.size(); ++k)
  {
    if ((nodes[k] - p).squaredNorm() < (nodes[best] - p).squaredNorm())
    {
      best = k;
    }
  }
  return static_cast<int>(best);
}

/// Dijkstra over the mesh edges: the nodes from @p source to @p sink (empty when they are not
/// connected).
std::vector<int> EdgeRoute(const SurfaceMesh& mesh, int source, int sink)
{
  const std::vector<Point3>& nodes = mesh.GetNodes();
  std::vector<std::vector<int>> neighbours(nodes.size());
  for (const std::array<int, 2>& edge : mesh.GetEdges())
  {
    neighbours[static_cast<std::size_t>(edge[0])].push_back(edge[1]);
    neighbours[static_cast<std::size_t>(edge[1])].push_back(edge[0]);
  }
  std::vector<double> distance(nodes.size(), std::numeric_limits<double>::infinity());
  std::vector<int> previous(nodes.size(), -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  distance[static_cast<std::size_t>(source)] = 0.0;
  queue.push({ 0.0, source });
  while (!queue.empty())
  {
    const auto [d, n] = queue.top();
    queue.pop();
    if (n == sink)
    {
      break;
    }
    if (d > distance[static_cast<std::size_t>(n)])
    {
      continue;
    }
    for (int m : neighbours[static_cast<std::size_t>(n)])
    {
      const double through =
        d + (nodes[static_cast<std::size_t>(m)] - nodes[static_cast<std::size_t>(n)]).norm();
      if (through < distance[static_cast<std::size_t>(m)])
      {
        distance[static_cast<std::size_t>(m)] = through;
        previous[static_cast<std::size_t>(m)] = n;
        queue.push({ through, m });
      }
    }
  }
  std::vector<int> route;
  if (source != sink && previous[static_cast<std::size_t>(sink)] < 0)
  {
    return route;
  }
  for (int n = sink; n >= 0; n = previous[static_cast<std::size_t>(n)])
  {
    route.push_back(n);
  }
  std::reverse(route.begin(), route.end());
  return route;
}

/// The point of the triangles @p near of @p mesh nearest @p p.
Point3 ProjectOnto(const SurfaceMesh& mesh, const std::vector<int>& near, const Point3& p)
{
  const std::vector<Point3>& nodes = mesh.GetNodes();
  Point3 best = p;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (int t : near)
  {
    const std::array<int, 3>& corners = mesh.GetTriangles()[static_cast<std::size_t>(t)];
    const Point3& a = nodes[static_cast<std::size_t>(corners[0])];
    const Point3& b = nodes[static_cast<std::size_t>(corners[1])];
    const Point3& c = nodes[static_cast<std::size_t>(corners[2])];
    double w[3];
    ClosestPointOnTriangle(p, a, b, c, w);
    const Point3 x = w[0] * a + w[1] * b + w[2] * c;
    if ((x - p).squaredNorm() < bestDistance)
    {
      bestDistance = (x - p).squaredNorm();
      best = x;
    }
  }
  return best;
}
}

std::vector<Point3> ShortestSurfacePath(const SurfaceMesh& mesh,
                                        const Point3& from,
                                        const Point3& to)
{
  const std::vector<Point3>& nodes = mesh.GetNodes();
  if (nodes.empty())
  {
    return { from, to };
  }
  const std::vector<int> route = EdgeRoute(mesh, NearestNode(nodes, from), NearestNode(nodes, to));
  if (route.empty())
  {
    return { from, to };
  }
  std::vector<Point3> path{ from };
  for (int n : route)
  {
    path.push_back(nodes[static_cast<std::size_t>(n)]);
  }
  path.push_back(to);
  // Straighten it: each sweep moves every inner point halfway to its neighbours' midpoint and
  // back onto the surface (the triangles within three of the path's longest steps of it).
  double step = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k)
  {
    step = std::max(step, (path[k] - path[k - 1]).norm());
  }
  std::vector<int> near;
  for (std::size_t t = 0; t < mesh.GetTriangles().size(); ++t)
  {
    const Point3& corner = nodes[static_cast<std::size_t>(mesh.GetTriangles()[t][0])];
    for (const Point3& q : path)
    {
      if ((corner - q).norm() < 3.0 * step)
      {
        near.push_back(static_cast<int>(t));
        break;
      }
    }
  }
  for (int sweep = 0; sweep < StraighteningSweeps && path.size() > 2; ++sweep)
  {
    std::vector<Point3> next = path;
    for (std::size_t k = 1; k + 1 < path.size(); ++k)
    {
      next[k] = ProjectOnto(mesh, near, 0.5 * path[k] + 0.25 * (path[k - 1] + path[k + 1]));
    }
    path = std::move(next);
  }
  return path;
}

double SegmentDistance(const Point3& p, const Point3& a, const Point3& b)
{
  const Point3 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}
}
