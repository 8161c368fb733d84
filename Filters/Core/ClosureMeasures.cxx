// SPDX-License-Identifier: BSD-3-Clause
#include "ClosureMeasures.h"
#include "AnnulusHeight.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>

namespace mitral
{
namespace
{
constexpr double Infinity = std::numeric_limits<double>::infinity();
using Index = std::size_t;

/// Leaflets told apart by the element sets; "other" holds shells in neither set.
constexpr int AnteriorGroup = 0;
constexpr int PosteriorGroup = 1;
constexpr int OtherGroup = 2;
constexpr int GroupCount = 3;

/// Irrational offsets that keep the raster and the bins off the round coordinates a generated
/// mesh has, so that a sample never sits exactly on an element edge or a node.
constexpr double RasterPhaseU = 0.3819660112501051; // 2 − golden ratio
constexpr double RasterPhaseV = 0.4142135623730950; // √2 − 1
constexpr double BinPhase = 0.3819660112501051;

/// The corners of element @p e when it is a well-formed element (offsets and ids in range).
bool ElementCorners(const FEModel& model, int e, int corners[4], int& count)
{
  const Index ue = static_cast<Index>(e);
  if (e < 0 || ue >= model.Kinds.size() || model.Offsets.size() != model.Kinds.size() + 1)
  {
    return false;
  }
  const int begin = model.Offsets[ue];
  const int end = model.Offsets[ue + 1];
  count = end - begin;
  if (begin < 0 || end > static_cast<int>(model.Connectivity.size()) ||
      count != NodesPerElement(model.Kinds[ue]))
  {
    return false;
  }
  for (int k = 0; k < count; ++k)
  {
    corners[k] = model.Connectivity[static_cast<Index>(begin + k)];
    if (corners[k] < 0 || corners[k] >= model.GetNumberOfNodes())
    {
      return false;
    }
  }
  return true;
}

/// The leaflet shells as triangles, with the mesh graph along their edges.
struct Shells
{
  std::vector<std::array<int, 3>> Triangles;
  std::vector<int> TriangleGroup;
  std::vector<char> ValidShell; ///< per element: a leaflet shell with valid, finite corners
  std::vector<char> OnLeaflet;  ///< per node
  std::vector<int> NodeGroup;   ///< per node; the lowest group of its shells, -1 off the leaflets
  std::vector<int> EdgeOffsets; ///< per node, into EdgeTargets and EdgeLengths
  std::vector<int> EdgeTargets;
  std::vector<double> EdgeLengths;
  std::vector<double> LongestEdge; ///< per node
  double MeanEdge = 0.0;
  std::array<int, GroupCount> GroupTriangles{ { 0, 0, 0 } };
};

Shells CollectShells(const FEModel& model)
{
  Shells shells;
  const Index nodes = model.Nodes.size();
  const int elements = model.GetNumberOfElements();
  shells.ValidShell.assign(static_cast<Index>(elements), 0);
  shells.OnLeaflet.assign(nodes, 0);
  shells.NodeGroup.assign(nodes, GroupCount);
  shells.LongestEdge.assign(nodes, 0.0);
  std::vector<int> elementGroup(static_cast<Index>(elements), OtherGroup);
  for (const auto& [name, group] :
       { std::make_pair("POSTERIOR", PosteriorGroup), std::make_pair("ANTERIOR", AnteriorGroup) })
  {
    if (const std::vector<int>* set = FEModel::FindSet(model.ElementSets, name))
    {
      for (int e : *set)
      {
        if (e >= 0 && e < elements)
        {
          elementGroup[static_cast<Index>(e)] = group;
        }
      }
    }
  }
  std::vector<std::pair<int, int>> edges;
  for (int e = 0; e < elements; ++e)
  {
    int c[4];
    int count = 0;
    if (!IsLeafletKind(model.Kinds[static_cast<Index>(e)]) || !ElementCorners(model, e, c, count))
    {
      continue;
    }
    bool finite = true;
    for (int k = 0; k < count; ++k)
    {
      finite = finite && model.Nodes[static_cast<Index>(c[k])].allFinite();
    }
    if (!finite)
    {
      continue;
    }
    shells.ValidShell[static_cast<Index>(e)] = 1;
    const int group = elementGroup[static_cast<Index>(e)];
    shells.Triangles.push_back({ { c[0], c[1], c[2] } });
    shells.TriangleGroup.push_back(group);
    ++shells.GroupTriangles[static_cast<Index>(group)];
    if (count == 4)
    {
      shells.Triangles.push_back({ { c[0], c[2], c[3] } });
      shells.TriangleGroup.push_back(group);
      ++shells.GroupTriangles[static_cast<Index>(group)];
      edges.emplace_back(std::min(c[0], c[2]), std::max(c[0], c[2]));
      edges.emplace_back(std::min(c[1], c[3]), std::max(c[1], c[3]));
    }
    for (int k = 0; k < count; ++k)
    {
      const int a = c[k];
      const int b = c[(k + 1) % count];
      edges.emplace_back(std::min(a, b), std::max(a, b));
      shells.OnLeaflet[static_cast<Index>(a)] = 1;
      int& nodeGroup = shells.NodeGroup[static_cast<Index>(a)];
      nodeGroup = std::min(nodeGroup, group);
    }
  }
  for (int& group : shells.NodeGroup)
  {
    group = group == GroupCount ? -1 : group;
  }
  // Each node's neighbours, both ways, then each node's list sorted and made unique.
  std::vector<int> rawOffsets(nodes + 1, 0);
  for (const auto& [a, b] : edges)
  {
    if (a != b)
    {
      ++rawOffsets[static_cast<Index>(a) + 1];
      ++rawOffsets[static_cast<Index>(b) + 1];
    }
  }
  for (Index n = 0; n < nodes; ++n)
  {
    rawOffsets[n + 1] += rawOffsets[n];
  }
  std::vector<int> raw(static_cast<Index>(rawOffsets[nodes]));
  {
    std::vector<int> fill(rawOffsets.begin(), rawOffsets.end() - 1);
    for (const auto& [a, b] : edges)
    {
      if (a != b)
      {
        raw[static_cast<Index>(fill[static_cast<Index>(a)]++)] = b;
        raw[static_cast<Index>(fill[static_cast<Index>(b)]++)] = a;
      }
    }
  }
  shells.EdgeOffsets.assign(nodes + 1, 0);
  shells.EdgeTargets.reserve(raw.size() / 2 + 1);
  shells.EdgeLengths.reserve(raw.size() / 2 + 1);
  double total = 0.0;
  long counted = 0;
  for (Index n = 0; n < nodes; ++n)
  {
    const auto first = raw.begin() + rawOffsets[n];
    const auto last = raw.begin() + rawOffsets[n + 1];
    std::sort(first, last);
    const auto unique = std::unique(first, last);
    for (auto it = first; it != unique; ++it)
    {
      const double length = (model.Nodes[n] - model.Nodes[static_cast<Index>(*it)]).norm();
      shells.EdgeTargets.push_back(*it);
      shells.EdgeLengths.push_back(length);
      shells.LongestEdge[n] = std::max(shells.LongestEdge[n], length);
      if (static_cast<Index>(*it) > n)
      {
        total += length;
        ++counted;
      }
    }
    shells.EdgeOffsets[n + 1] = static_cast<int>(shells.EdgeTargets.size());
  }
  shells.MeanEdge = counted > 0 ? total / static_cast<double>(counted) : 0.0;
  return shells;
}

/// Graph distances along the mesh edges: grown from one node out to a radius only as far as a
/// question needs (the stamp marks the nodes reached), or from many nodes over the whole mesh.
class MeshDistances
{
public:
  explicit MeshDistances(const Shells& shells)
    : Mesh(shells)
  {
    const Index nodes = shells.OnLeaflet.size();
    this->Distance.assign(nodes, Infinity);
    this->Stamp.assign(nodes, -1);
  }

  /// Starts growing from @p source out to @p radius, marking the nodes reached with @p stamp.
  void Start(int source, double radius, int stamp)
  {
    this->Heap.clear();
    this->Radius = radius;
    this->Current = stamp;
    this->Reach(source, 0.0);
  }

  /// Grows until every node within @p distance of the source (at most the radius) is reached.
  void GrowTo(double distance)
  {
    while (!this->Heap.empty() && this->Heap.front().first <= distance && this->Step())
    {
    }
  }

  /// Whether one of @p nodes has been reached (it lies within the radius of the source).
  bool AnyReached(const std::array<int, 3>& nodes) const
  {
    return this->Stamp[static_cast<Index>(nodes[0])] == this->Current ||
           this->Stamp[static_cast<Index>(nodes[1])] == this->Current ||
           this->Stamp[static_cast<Index>(nodes[2])] == this->Current;
  }

  /// Whether one of @p nodes lies within the radius of the source, growing as far as needed.
  bool AnyWithin(const std::array<int, 3>& nodes)
  {
    for (;;)
    {
      for (int node : nodes)
      {
        // A node is reached at a distance within the radius: its final distance is no more.
        if (this->Stamp[static_cast<Index>(node)] == this->Current)
        {
          return true;
        }
      }
      if (!this->Step())
      {
        return false;
      }
    }
  }

  /// Distances from the nearest of @p sources, infinite where none is connected.
  std::vector<double> FromSources(const std::vector<int>& sources)
  {
    this->Heap.clear();
    this->Radius = Infinity;
    this->Current = std::numeric_limits<int>::max();
    for (int s : sources)
    {
      this->Reach(s, 0.0);
    }
    while (this->Step())
    {
    }
    std::vector<double> result(this->Distance.size(), Infinity);
    for (Index n = 0; n < result.size(); ++n)
    {
      if (this->Stamp[n] == this->Current)
      {
        result[n] = this->Distance[n];
      }
    }
    return result;
  }

private:
  void Reach(int node, double distance)
  {
    const Index n = static_cast<Index>(node);
    if (this->Stamp[n] != this->Current || distance < this->Distance[n])
    {
      this->Stamp[n] = this->Current;
      this->Distance[n] = distance;
      this->Heap.emplace_back(distance, node);
      std::push_heap(this->Heap.begin(), this->Heap.end(), std::greater<>());
    }
  }

  /// Settles the nearest node not yet settled; false when none is left within the radius.
  bool Step()
  {
    while (!this->Heap.empty())
    {
      std::pop_heap(this->Heap.begin(), this->Heap.end(), std::greater<>());
      const auto [distance, node] = this->Heap.back();
      this->Heap.pop_back();
      if (distance > this->Distance[static_cast<Index>(node)])
      {
        continue; // superseded
      }
      for (int k = this->Mesh.EdgeOffsets[static_cast<Index>(node)];
           k < this->Mesh.EdgeOffsets[static_cast<Index>(node) + 1];
           ++k)
      {
        const double next = distance + this->Mesh.EdgeLengths[static_cast<Index>(k)];
        if (next <= this->Radius)
        {
          this->Reach(this->Mesh.EdgeTargets[static_cast<Index>(k)], next);
        }
      }
      return true;
    }
    return false;
  }

  const Shells& Mesh;
  std::vector<double> Distance;
  std::vector<int> Stamp;
  std::vector<std::pair<double, int>> Heap;
  double Radius = 0.0;
  int Current = -1;
};

/// A uniform grid of buckets holding the triangles: each in the bucket of its centroid, with
/// its radius about it, except the few much larger than the rest, which go into every bucket
/// their bounding box overlaps (and are met once per query through a stamp).
class TriangleBuckets
{
public:
  TriangleBuckets(const std::vector<Point3>& x, const std::vector<std::array<int, 3>>& triangles, double search)
    : Search(search)
  {
    const Index count = triangles.size();
    std::vector<Point3> centres(count), lows(count), highs(count);
    std::vector<double> radii(count);
    double sum = 0.0;
    Point3 lo = Point3::Constant(Infinity);
    Point3 hi = Point3::Constant(-Infinity);
    for (Index t = 0; t < count; ++t)
    {
      const Point3& a = x[static_cast<Index>(triangles[t][0])];
      const Point3& b = x[static_cast<Index>(triangles[t][1])];
      const Point3& c = x[static_cast<Index>(triangles[t][2])];
      centres[t] = (a + b + c) / 3.0;
      radii[t] = std::sqrt(std::max({ (a - centres[t]).squaredNorm(), (b - centres[t]).squaredNorm(),
                                      (c - centres[t]).squaredNorm() }));
      lows[t] = a.cwiseMin(b).cwiseMin(c);
      highs[t] = a.cwiseMax(b).cwiseMax(c);
      lo = lo.cwiseMin(lows[t]);
      hi = hi.cwiseMax(highs[t]);
      sum += radii[t];
    }
    this->Reach = 0.0;
    const double large = count > 0 ? 2.0 * sum / static_cast<double>(count) : 0.0;
    for (Index t = 0; t < count; ++t)
    {
      if (radii[t] <= large)
      {
        this->Reach = std::max(this->Reach, radii[t]);
      }
    }
    this->Origin = lo;
    // Buckets of about the query's half-width; at most about eight per triangle.
    const double budget = 8.0 * static_cast<double>(count) + 4096.0;
    this->Cell = std::max(search + this->Reach, 1e-9 * (1.0 + (hi - lo).norm()));
    for (int attempt = 0; attempt < 64; ++attempt)
    {
      double cells = 1.0;
      for (int a = 0; a < 3; ++a)
      {
        cells *= std::floor((hi[a] - lo[a]) / this->Cell) + 1.0;
      }
      if (cells <= budget)
      {
        break;
      }
      this->Cell *= std::max(1.01, std::cbrt(cells / budget));
    }
    for (int a = 0; a < 3; ++a)
    {
      this->Size[a] = static_cast<int>(std::floor((hi[a] - lo[a]) / this->Cell)) + 1;
    }
    const Index buckets =
      static_cast<Index>(this->Size[0]) * static_cast<Index>(this->Size[1]) * static_cast<Index>(this->Size[2]);
    std::vector<int> offsets(buckets + 1, 0);
    for (int pass = 0; pass < 2; ++pass)
    {
      std::vector<int> fill;
      if (pass == 1)
      {
        for (Index b = 0; b < buckets; ++b)
        {
          offsets[b + 1] += offsets[b];
        }
        this->Items.resize(static_cast<Index>(offsets[buckets]));
        fill.assign(offsets.begin(), offsets.end() - 1);
      }
      for (Index t = 0; t < count; ++t)
      {
        const bool big = radii[t] > large;
        int from[3];
        int to[3];
        this->Range(big ? lows[t] : centres[t], big ? highs[t] : centres[t], from, to);
        for (int k = from[2]; k <= to[2]; ++k)
        {
          for (int j = from[1]; j <= to[1]; ++j)
          {
            for (int i = from[0]; i <= to[0]; ++i)
            {
              const Index b = this->Bucket(i, j, k);
              if (pass == 0)
              {
                ++offsets[b + 1];
              }
              else
              {
                this->Items[static_cast<Index>(fill[b]++)] = { centres[t], radii[t], static_cast<int>(t), big };
              }
            }
          }
        }
      }
    }
    this->Offsets = std::move(offsets);
    this->Stamp.assign(count, -1);
  }

  /// Calls @p visit(t) once for every triangle t that may lie within the search distance of
  /// @p p; @p query must differ from call to call.
  template <class Visit>
  void Near(const Point3& p, int query, Visit&& visit)
  {
    const Point3 reach = Point3::Constant(this->Search + this->Reach);
    int from[3];
    int to[3];
    this->Range(p - reach, p + reach, from, to);
    for (int k = from[2]; k <= to[2]; ++k)
    {
      for (int j = from[1]; j <= to[1]; ++j)
      {
        const Index row = this->Bucket(0, j, k);
        const Item* item = this->Items.data() + this->Offsets[row + static_cast<Index>(from[0])];
        const Item* end = this->Items.data() + this->Offsets[row + static_cast<Index>(to[0]) + 1];
        for (; item != end; ++item)
        {
          const double within = this->Search + item->Radius;
          if ((item->Centre - p).squaredNorm() > within * within)
          {
            continue;
          }
          if (item->Big)
          {
            int& stamp = this->Stamp[static_cast<Index>(item->Triangle)];
            if (stamp == query)
            {
              continue;
            }
            stamp = query;
          }
          visit(item->Triangle);
        }
      }
    }
  }

private:
  struct Item
  {
    Point3 Centre;
    double Radius;
    int Triangle;
    bool Big;
  };

  void Range(const Point3& lo, const Point3& hi, int from[3], int to[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      const double f = std::floor((lo[a] - this->Origin[a]) / this->Cell);
      const double t = std::floor((hi[a] - this->Origin[a]) / this->Cell);
      from[a] = static_cast<int>(std::clamp(f, 0.0, static_cast<double>(this->Size[a] - 1)));
      to[a] = static_cast<int>(std::clamp(t, 0.0, static_cast<double>(this->Size[a] - 1)));
    }
  }

  Index Bucket(int i, int j, int k) const
  {
    return (static_cast<Index>(k) * static_cast<Index>(this->Size[1]) + static_cast<Index>(j)) *
             static_cast<Index>(this->Size[0]) +
           static_cast<Index>(i);
  }

  double Search = 0.0;
  double Reach = 0.0; ///< the largest radius of the triangles filed by their centroid
  Point3 Origin = Point3::Zero();
  double Cell = 1.0;
  int Size[3] = { 1, 1, 1 };
  std::vector<int> Offsets;
  std::vector<Item> Items;
  std::vector<int> Stamp;
};

double PointSegmentDistance(const Point3& p, const Point3& a, const Point3& b)
{
  const Point3 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

/// PointTriangleDistance, safe for a degenerate (collinear) triangle.
double SafeTriangleDistance(const Point3& p, const Point3& a, const Point3& b, const Point3& c)
{
  const double twiceArea = (b - a).cross(c - a).norm();
  const double scale = (b - a).squaredNorm() + (c - a).squaredNorm() + (c - b).squaredNorm();
  if (twiceArea > 1e-12 * scale)
  {
    return PointTriangleDistance(p, a, b, c);
  }
  return std::min({ PointSegmentDistance(p, a, b),
                    PointSegmentDistance(p, b, c),
                    PointSegmentDistance(p, c, a) });
}

/// Fraction of a triangle's area where the linear interpolant of corner values @p f is <= 0.
double NonPositiveFraction(const std::array<double, 3>& f)
{
  const int below = (f[0] <= 0.0) + (f[1] <= 0.0) + (f[2] <= 0.0);
  if (below == 3)
  {
    return 1.0;
  }
  if (below == 0)
  {
    return 0.0;
  }
  // The corner on its own side of the zero level, and the corner triangle it cuts off.
  const bool loneBelow = below == 1;
  int lone = 0;
  for (int k = 0; k < 3; ++k)
  {
    if ((f[static_cast<Index>(k)] <= 0.0) == loneBelow)
    {
      lone = k;
    }
  }
  const double v = f[static_cast<Index>(lone)];
  const double a = f[static_cast<Index>((lone + 1) % 3)];
  const double b = f[static_cast<Index>((lone + 2) % 3)];
  const double corner = (v / (v - a)) * (v / (v - b));
  return loneBelow ? corner : 1.0 - corner;
}

/// The reference plane of the measures: the least-squares plane of the annulus, oriented by the
/// landmarks; rows of Axes are the in-plane x, y and the axis (toward the atrium).
struct ClosurePlane
{
  Point3 Centre = Point3::Zero();
  Eigen::Matrix3d Axes = Eigen::Matrix3d::Identity();
  Point3 ToPlane(const Point3& p) const { return this->Axes * (p - this->Centre); }
};

ClosurePlane MakeClosurePlane(const std::vector<Point3>& annulus, const ValveFrame& frame)
{
  Point3 z0 = frame.Z();
  Point3 x0 = frame.X();
  if (!z0.allFinite() || z0.norm() < 0.5)
  {
    z0 = FitPlane(annulus).second;
  }
  if (!x0.allFinite())
  {
    x0 = Point3::UnitX();
  }
  // The annulus loop ordered by angle about the landmarks' axis through the nodes' mean.
  Point3 mean = Point3::Zero();
  for (const Point3& p : annulus)
  {
    mean += p / static_cast<double>(annulus.size());
  }
  Point3 e1 = x0 - x0.dot(z0) * z0;
  if (e1.norm() < 1e-9)
  {
    e1 = z0.unitOrthogonal();
  }
  e1.normalize();
  const Point3 e2 = z0.cross(e1);
  std::vector<std::pair<double, Index>> order;
  for (Index k = 0; k < annulus.size(); ++k)
  {
    const Point3 d = annulus[k] - mean;
    order.emplace_back(std::atan2(d.dot(e2), d.dot(e1)), k);
  }
  std::sort(order.begin(), order.end());
  std::vector<Point3> loop;
  for (const auto& entry : order)
  {
    loop.push_back(annulus[entry.second]);
  }
  auto [centre, normal] = FitPlaneToLoop(loop);
  if (!centre.allFinite() || !normal.allFinite() || normal.norm() < 0.5)
  {
    centre = mean;
    normal = z0;
  }
  normal.normalize();
  if (normal.dot(z0) < 0.0)
  {
    normal = -normal;
  }
  Point3 x = x0 - x0.dot(normal) * normal;
  if (x.norm() < 1e-9)
  {
    x = normal.unitOrthogonal();
  }
  x.normalize();
  ClosurePlane plane;
  plane.Centre = centre;
  plane.Axes.row(0) = x.transpose();
  plane.Axes.row(1) = normal.cross(x).transpose();
  plane.Axes.row(2) = normal.transpose();
  return plane;
}

using Point2 = Eigen::Vector2d;

double Cross2(const Point2& a, const Point2& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

double PointSegmentDistance2(const Point2& p, const Point2& a, const Point2& b)
{
  const Point2 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).squaredNorm();
}

struct ProjectedVolumes
{
  double Orifice = 0.0;
  double OrificeLateral = 0.0; ///< the part of Orifice on the anterolateral side of the split
  double OrificeMedial = 0.0;
  double Tenting = 0.0;
  double Billow = 0.0;
};

/// An edge-to-edge stitch's split of the orifice: pixel centres q with (q − Centre)·Lateral > 0
/// are on the anterolateral side.
struct OrificeSplit
{
  bool Active = false;
  Point2 Centre = Point2::Zero();
  Point2 Lateral = Point2::UnitY();
};

/// The raster measures seen along the axis; @p plane holds each node's plane coordinates. Each
/// leaflet's projection is dilated by @p touching / 2, so that two leaflets whose mid-surfaces
/// lie within @p touching of each other leave no orifice between them. The raster is swept in
/// strips of rows, so that its buffers stay small whatever its size.
ProjectedVolumes Rasterize(const std::vector<Point3>& plane,
                           const Shells& shells,
                           const std::vector<Point2>& annulus,
                           double touching,
                           double spacing,
                           const OrificeSplit& split = OrificeSplit())
{
  ProjectedVolumes result;
  Point2 lo = Point2::Constant(Infinity);
  Point2 hi = Point2::Constant(-Infinity);
  for (const Point2& p : annulus)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  for (Index n = 0; n < plane.size(); ++n)
  {
    if (shells.OnLeaflet[n])
    {
      lo = lo.cwiseMin(plane[n].head<2>());
      hi = hi.cwiseMax(plane[n].head<2>());
    }
  }
  if (!lo.allFinite() || !hi.allFinite())
  {
    return result;
  }
  double h = std::isfinite(spacing) && spacing > 0.0 ? spacing : DefaultClosureRasterSpacing;
  const double half = 0.5 * touching;
  Point2 origin;
  int columns = 0;
  int rows = 0;
  for (int attempt = 0; attempt < 64; ++attempt)
  {
    const Point2 pad(half + (2.0 + RasterPhaseU) * h, half + (2.0 + RasterPhaseV) * h);
    origin = lo - pad;
    const Point2 extent = hi + pad - origin;
    const double nu = std::ceil(extent.x() / h);
    const double nv = std::ceil(extent.y() / h);
    if (nu * nv <= static_cast<double>(MaximumClosurePixels))
    {
      columns = static_cast<int>(nu);
      rows = static_cast<int>(nv);
      break;
    }
    h *= std::max(1.001, 1.001 * std::sqrt(nu * nv / static_cast<double>(MaximumClosurePixels)));
  }
  if (columns <= 0 || rows <= 0)
  {
    return result;
  }
  const double reach = half + 0.5 * h;   // farther from a leaflet, a pixel is not covered at all
  const double covered = half - 0.5 * h; // nearer than this, it is wholly covered
  auto firstIndex = [&](double coordinate, double start, int count)
  { return std::clamp(static_cast<int>(std::ceil((coordinate - start) / h - 0.5)), 0, count); };
  auto lastIndex = [&](double coordinate, double start, int count)
  { return std::clamp(static_cast<int>(std::floor((coordinate - start) / h - 0.5)), -1, count - 1); };

  // Triangles seen face-on, with their barycentric coordinates as linear functions of the pixel
  // centre, and each leaflet's outline edges. The outline of the union of a leaflet's projected
  // triangles lies on edges of one triangle of the leaflet (or of three or more), edges where
  // the surface folds over as seen along the axis (both triangles on one side of the edge) and
  // edges of triangles seen edge-on.
  struct Face
  {
    Index Triangle;
    double A0, Ax, Ay, B0, Bx, By;
    int I0, I1, J0, J1;
  };
  struct Outline
  {
    Index Group;
    Point2 A, B;
    int I0, I1, J0, J1;
  };
  struct EdgeUse
  {
    int Count = 0;
    signed char Side = 0;
    bool Folded = false;
  };
  std::vector<Face> faces;
  faces.reserve(shells.Triangles.size());
  std::array<std::vector<EdgeUse>, GroupCount> uses;
  int groups = 0;
  for (Index g = 0; g < static_cast<Index>(GroupCount); ++g)
  {
    if (shells.GroupTriangles[g] > 0)
    {
      uses[g].resize(shells.EdgeTargets.size());
      ++groups;
    }
  }
  auto slotOf = [&](int a, int b)
  {
    for (int k = shells.EdgeOffsets[static_cast<Index>(a)]; k < shells.EdgeOffsets[static_cast<Index>(a) + 1]; ++k)
    {
      if (shells.EdgeTargets[static_cast<Index>(k)] == b)
      {
        return static_cast<Index>(k);
      }
    }
    return shells.EdgeTargets.size(); // not an edge: cannot happen
  };
  for (Index t = 0; t < shells.Triangles.size(); ++t)
  {
    const std::array<int, 3>& tri = shells.Triangles[t];
    const Point3& A = plane[static_cast<Index>(tri[0])];
    const Point3& B = plane[static_cast<Index>(tri[1])];
    const Point3& C = plane[static_cast<Index>(tri[2])];
    const Point2 a = A.head<2>(), b = B.head<2>(), c = C.head<2>();
    const double twiceArea = Cross2(b - a, c - a);
    const double twiceSurface = (B - A).cross(C - A).norm();
    const bool faceOn = twiceSurface > 0.0 && std::fabs(twiceArea) > 1e-9 * twiceSurface;
    const Index g = static_cast<Index>(shells.TriangleGroup[t]);
    for (int k = 0; k < 3; ++k)
    {
      const int u = tri[static_cast<Index>(k)];
      const int v = tri[static_cast<Index>((k + 1) % 3)];
      const int w = tri[static_cast<Index>((k + 2) % 3)];
      const int first = std::min(u, v), second = std::max(u, v);
      const Index slot = slotOf(first, second);
      if (slot >= uses[g].size())
      {
        continue;
      }
      const Point2 p = plane[static_cast<Index>(first)].head<2>();
      const Point2 q = plane[static_cast<Index>(second)].head<2>();
      const double cross = Cross2(q - p, plane[static_cast<Index>(w)].head<2>() - p);
      const signed char side = !faceOn ? 0 : (cross > 0.0 ? 1 : -1);
      EdgeUse& use = uses[g][slot];
      if (++use.Count == 1)
      {
        use.Side = side;
      }
      else
      {
        use.Folded = use.Folded || side == 0 || use.Side == 0 || side == use.Side;
      }
    }
    if (faceOn)
    {
      Face face;
      face.Triangle = t;
      face.Ax = -(c - b).y() / twiceArea;
      face.Ay = (c - b).x() / twiceArea;
      face.A0 = -(face.Ax * b.x() + face.Ay * b.y());
      face.Bx = -(a - c).y() / twiceArea;
      face.By = (a - c).x() / twiceArea;
      face.B0 = -(face.Bx * c.x() + face.By * c.y());
      const Point2 tlo = a.cwiseMin(b).cwiseMin(c);
      const Point2 thi = a.cwiseMax(b).cwiseMax(c);
      face.I0 = firstIndex(tlo.x(), origin.x(), columns);
      face.I1 = lastIndex(thi.x(), origin.x(), columns);
      face.J0 = firstIndex(tlo.y(), origin.y(), rows);
      face.J1 = lastIndex(thi.y(), origin.y(), rows);
      if (face.I0 <= face.I1 && face.J0 <= face.J1)
      {
        faces.push_back(face);
      }
    }
  }
  std::vector<Outline> outlines;
  for (Index g = 0; g < static_cast<Index>(GroupCount); ++g)
  {
    for (Index from = 0; !uses[g].empty() && from < plane.size(); ++from)
    {
      for (int k = shells.EdgeOffsets[from]; k < shells.EdgeOffsets[from + 1]; ++k)
      {
        const EdgeUse& use = uses[g][static_cast<Index>(k)];
        if (use.Count == 0 || (use.Count == 2 && !use.Folded))
        {
          continue;
        }
        Outline edge;
        edge.Group = g;
        edge.A = plane[from].head<2>();
        edge.B = plane[static_cast<Index>(shells.EdgeTargets[static_cast<Index>(k)])].head<2>();
        const Point2 elo = edge.A.cwiseMin(edge.B);
        const Point2 ehi = edge.A.cwiseMax(edge.B);
        edge.I0 = firstIndex(elo.x() - reach, origin.x(), columns);
        edge.I1 = lastIndex(ehi.x() + reach, origin.x(), columns);
        edge.J0 = firstIndex(elo.y() - reach, origin.y(), rows);
        edge.J1 = lastIndex(ehi.y() + reach, origin.y(), rows);
        if (edge.I0 <= edge.I1 && edge.J0 <= edge.J1)
        {
          outlines.push_back(edge);
        }
      }
    }
  }

  // Strips of rows, each with the faces and outline edges that reach it.
  const int stripRows = std::clamp(8192 / columns, 1, rows);
  const Index strips = static_cast<Index>((rows + stripRows - 1) / stripRows);
  auto binned = [&](const auto& items, std::vector<int>& offsets, std::vector<Index>& members)
  {
    offsets.assign(strips + 1, 0);
    for (int pass = 0; pass < 2; ++pass)
    {
      std::vector<int> fill;
      if (pass == 1)
      {
        for (Index s = 0; s < strips; ++s)
        {
          offsets[s + 1] += offsets[s];
        }
        members.resize(static_cast<Index>(offsets[strips]));
        fill.assign(offsets.begin(), offsets.end() - 1);
      }
      for (Index k = 0; k < items.size(); ++k)
      {
        for (int s = items[k].J0 / stripRows; s <= items[k].J1 / stripRows; ++s)
        {
          if (pass == 0)
          {
            ++offsets[static_cast<Index>(s) + 1];
          }
          else
          {
            members[static_cast<Index>(fill[static_cast<Index>(s)]++)] = k;
          }
        }
      }
    }
  };
  std::vector<int> faceOffsets, outlineOffsets;
  std::vector<Index> faceMembers, outlineMembers;
  binned(faces, faceOffsets, faceMembers);
  binned(outlines, outlineOffsets, outlineMembers);

  const Index stripPixels = static_cast<Index>(stripRows) * static_cast<Index>(columns);
  std::vector<double> inside(stripPixels), top(stripPixels);
  std::array<std::vector<double>, GroupCount> distance;
  for (Index g = 0; g < static_cast<Index>(GroupCount); ++g)
  {
    if (!uses[g].empty())
    {
      distance[g].resize(stripPixels);
    }
  }
  std::vector<double> crossings;
  double orifice = 0.0;
  double lateral = 0.0;
  double tenting = 0.0;
  double billow = 0.0;
  for (Index s = 0; s < strips; ++s)
  {
    const int r0 = static_cast<int>(s) * stripRows;
    const int r1 = std::min(rows, r0 + stripRows) - 1;
    const Index count = static_cast<Index>(r1 - r0 + 1) * static_cast<Index>(columns);
    auto at = [&](int i, int j)
    { return static_cast<Index>(j - r0) * static_cast<Index>(columns) + static_cast<Index>(i); };
    std::fill(inside.begin(), inside.begin() + static_cast<std::ptrdiff_t>(count), 0.0);
    std::fill(top.begin(), top.begin() + static_cast<std::ptrdiff_t>(count), -Infinity);
    for (std::vector<double>& near : distance)
    {
      if (!near.empty())
      {
        std::fill(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(count), Infinity);
      }
    }

    // Inside the annulus: scan lines, then anti-aliased by the distance d to the nearest
    // boundary edge, 1/2 + d/h inside and 1/2 - d/h outside (the scan line's verdict read from
    // the side of 1/2 the value lies on).
    for (int j = r0; j <= r1; ++j)
    {
      const double v = origin.y() + (j + 0.5) * h;
      crossings.clear();
      for (Index k = 0; k < annulus.size(); ++k)
      {
        const Point2& a = annulus[k];
        const Point2& b = annulus[(k + 1) % annulus.size()];
        if ((a.y() <= v) != (b.y() <= v))
        {
          crossings.push_back(a.x() + (v - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
        }
      }
      std::sort(crossings.begin(), crossings.end());
      for (Index k = 0; k + 1 < crossings.size(); k += 2)
      {
        const int to = firstIndex(crossings[k + 1], origin.x(), columns);
        for (int i = firstIndex(crossings[k], origin.x(), columns); i < to; ++i)
        {
          inside[at(i, j)] = 1.0;
        }
      }
    }
    for (Index k = 0; k < annulus.size(); ++k)
    {
      const Point2& a = annulus[k];
      const Point2& b = annulus[(k + 1) % annulus.size()];
      const Point2 elo = a.cwiseMin(b);
      const Point2 ehi = a.cwiseMax(b);
      const int j0 = std::max(r0, firstIndex(elo.y() - 0.5 * h, origin.y(), rows));
      const int j1 = std::min(r1, lastIndex(ehi.y() + 0.5 * h, origin.y(), rows));
      const int i0 = firstIndex(elo.x() - 0.5 * h, origin.x(), columns);
      const int i1 = lastIndex(ehi.x() + 0.5 * h, origin.x(), columns);
      for (int j = j0; j <= j1; ++j)
      {
        const double y = origin.y() + (j + 0.5) * h;
        for (int i = i0; i <= i1; ++i)
        {
          double& in = inside[at(i, j)];
          const Point2 q(origin.x() + (i + 0.5) * h, y);
          const double d = std::sqrt(PointSegmentDistance2(q, a, b)) / h;
          in = in > 0.5 ? std::min(in, 0.5 + d) : (in < 0.5 ? std::max(in, 0.5 - d) : in);
        }
      }
    }

    // Pixel centres inside a leaflet's triangles, and the highest surface over them.
    for (int m = faceOffsets[s]; m < faceOffsets[s + 1]; ++m)
    {
      const Face& face = faces[faceMembers[static_cast<Index>(m)]];
      const std::array<int, 3>& tri = shells.Triangles[face.Triangle];
      const double za = plane[static_cast<Index>(tri[0])].z();
      const double zb = plane[static_cast<Index>(tri[1])].z();
      const double zc = plane[static_cast<Index>(tri[2])].z();
      std::vector<double>& near = distance[static_cast<Index>(shells.TriangleGroup[face.Triangle])];
      for (int j = std::max(r0, face.J0); j <= std::min(r1, face.J1); ++j)
      {
        const double y = origin.y() + (j + 0.5) * h;
        // The row's span inside the triangle: each barycentric coordinate c0 + cx x >= 0.
        double from = origin.x() - h;
        double to = origin.x() + (columns + 1.0) * h;
        const std::array<std::pair<double, double>, 3> bounds{ {
          { face.A0 + face.Ay * y, face.Ax },
          { face.B0 + face.By * y, face.Bx },
          { 1.0 - face.A0 - face.B0 - (face.Ay + face.By) * y, -(face.Ax + face.Bx) },
        } };
        for (const auto& [c0, cx] : bounds)
        {
          if (cx > 0.0)
          {
            from = std::max(from, -c0 / cx);
          }
          else if (cx < 0.0)
          {
            to = std::min(to, -c0 / cx);
          }
          else if (c0 < 0.0)
          {
            to = from - h;
          }
        }
        if (!(from <= to))
        {
          continue;
        }
        const int i0 = std::max(face.I0, firstIndex(from, origin.x(), columns));
        const int i1 = std::min(face.I1, lastIndex(to, origin.x(), columns));
        for (int i = i0; i <= i1; ++i)
        {
          const double x = origin.x() + (i + 0.5) * h;
          const double la = face.A0 + face.Ax * x + face.Ay * y;
          const double lb = face.B0 + face.Bx * x + face.By * y;
          const double lc = 1.0 - la - lb;
          if (la >= 0.0 && lb >= 0.0 && lc >= 0.0)
          {
            const Index p = at(i, j);
            near[p] = 0.0;
            top[p] = std::max(top[p], la * za + lb * zb + lc * zc);
          }
        }
      }
    }
    // The others: the distance to the leaflet's outline, where it matters.
    for (int m = outlineOffsets[s]; m < outlineOffsets[s + 1]; ++m)
    {
      const Outline& edge = outlines[outlineMembers[static_cast<Index>(m)]];
      std::vector<double>& near = distance[edge.Group];
      for (int j = std::max(r0, edge.J0); j <= std::min(r1, edge.J1); ++j)
      {
        const double y = origin.y() + (j + 0.5) * h;
        for (int i = edge.I0; i <= edge.I1; ++i)
        {
          double& d = near[at(i, j)];
          if (d > covered)
          {
            const Point2 q(origin.x() + (i + 0.5) * h, y);
            d = std::min(d, std::sqrt(PointSegmentDistance2(q, edge.A, edge.B)));
          }
        }
      }
    }

    for (Index p = 0; p < count; ++p)
    {
      const double in = std::clamp(inside[p], 0.0, 1.0);
      if (in > 0.0)
      {
        // Fréchet's bound: exact where two leaflets' edges face each other inside the pixel.
        double open = 1.0 - static_cast<double>(groups);
        for (const std::vector<double>& near : distance)
        {
          if (!near.empty())
          {
            open += std::clamp((near[p] - half) / h + 0.5, 0.0, 1.0);
          }
        }
        const double uncovered = in * std::max(0.0, open);
        orifice += uncovered;
        if (split.Active && uncovered > 0.0)
        {
          const Index width = static_cast<Index>(columns);
          const Point2 q(origin.x() + (static_cast<double>(p % width) + 0.5) * h,
                         origin.y() + (r0 + static_cast<double>(p / width) + 0.5) * h);
          lateral += (q - split.Centre).dot(split.Lateral) > 0.0 ? uncovered : 0.0;
        }
      }
      if (top[p] > -Infinity)
      {
        tenting += in * std::max(0.0, -top[p]);
        billow += std::max(0.0, top[p]);
      }
    }
  }
  result.Orifice = orifice * h * h;
  result.OrificeLateral = lateral * h * h;
  result.OrificeMedial = (orifice - lateral) * h * h;
  result.Tenting = tenting * h * h;
  result.Billow = billow * h * h;
  return result;
}

/// The set's ids that are valid node ids, each once, in their order.
std::vector<int> ValidNodeIds(const FEModel& model, const char* name)
{
  std::vector<int> ids;
  const std::vector<int>* set = FEModel::FindSet(model.NodeSets, name);
  if (!set)
  {
    return ids;
  }
  std::vector<char> seen(model.Nodes.size(), 0);
  for (int id : *set)
  {
    if (id >= 0 && id < model.GetNumberOfNodes() && !seen[static_cast<Index>(id)] &&
        model.Nodes[static_cast<Index>(id)].allFinite())
    {
      seen[static_cast<Index>(id)] = 1;
      ids.push_back(id);
    }
  }
  return ids;
}

/// LandmarksOfModel, fed only sets it can read safely.
ValveLandmarks SafeLandmarks(const FEModel& model, const std::vector<int>& annulus)
{
  if (model.HasLandmarks)
  {
    return model.Landmarks;
  }
  bool clean = true;
  const std::vector<int>* anterior = FEModel::FindSet(model.ElementSets, "ANTERIOR");
  std::vector<int> goodAnterior;
  if (anterior)
  {
    for (int e : *anterior)
    {
      int c[4];
      int count = 0;
      if (ElementCorners(model, e, c, count))
      {
        goodAnterior.push_back(e);
      }
      else
      {
        clean = false;
      }
    }
  }
  const std::vector<int>* freeEdge = FEModel::FindSet(model.NodeSets, "FREE_EDGE");
  const std::vector<int> goodFreeEdge = ValidNodeIds(model, "FREE_EDGE");
  clean = clean && (!freeEdge || goodFreeEdge.size() == freeEdge->size());
  if (clean)
  {
    return LandmarksOfModel(model, annulus);
  }
  FEModel copy;
  copy.Nodes = model.Nodes;
  copy.Kinds = model.Kinds;
  copy.Offsets = model.Offsets;
  copy.Connectivity = model.Connectivity;
  if (anterior)
  {
    copy.ElementSets.push_back({ "ANTERIOR", goodAnterior });
  }
  if (freeEdge)
  {
    copy.NodeSets.push_back({ "FREE_EDGE", goodFreeEdge });
  }
  return LandmarksOfModel(copy, annulus);
}

ClosureMap ContactOf(const FEModel& deformed, const Shells& shells, double thickness, double tolerance)
{
  ClosureMap map;
  const Index nodes = deformed.Nodes.size();
  map.ContactGap.assign(nodes, Infinity);
  map.Coapted.assign(nodes, 0);
  if (!std::isfinite(thickness) || thickness <= 0.0)
  {
    return map;
  }
  map.Thickness = thickness;
  map.Tolerance = CoaptationTolerance(thickness, tolerance);
  const double search = 2.0 * thickness + map.Tolerance;
  map.SearchDistance = search;
  if (shells.Triangles.empty())
  {
    return map;
  }
  const std::vector<Point3>& x = deformed.Nodes;
  TriangleBuckets buckets(x, shells.Triangles, search);
  MeshDistances around(shells);
  std::vector<int> candidates;
  for (int n = 0; n < static_cast<int>(nodes); ++n)
  {
    if (!shells.OnLeaflet[static_cast<Index>(n)])
    {
      continue;
    }
    const Point3& p = x[static_cast<Index>(n)];
    candidates.clear();
    buckets.Near(p, n, [&](int t)
    {
      const std::array<int, 3>& tri = shells.Triangles[static_cast<Index>(t)];
      if (tri[0] != n && tri[1] != n && tri[2] != n)
      {
        candidates.push_back(t);
      }
    });
    if (candidates.empty())
    {
      continue;
    }
    // The node's neighbourhood along the mesh: its triangles do not oppose the node. Grown at
    // once to the search distance (which settles most of the candidates), then only as far as
    // the remaining candidates ask; the result does not depend on their order.
    around.Start(n, 1.5 * (search + shells.LongestEdge[static_cast<Index>(n)]), n);
    around.GrowTo(search);
    double nearest = Infinity;
    for (int t : candidates)
    {
      const std::array<int, 3>& tri = shells.Triangles[static_cast<Index>(t)];
      if (around.AnyReached(tri))
      {
        continue;
      }
      const double d = SafeTriangleDistance(p, x[static_cast<Index>(tri[0])], x[static_cast<Index>(tri[1])],
                                            x[static_cast<Index>(tri[2])]);
      if (d <= search && d < nearest && !around.AnyWithin(tri))
      {
        nearest = d;
      }
    }
    if (nearest < Infinity)
    {
      map.ContactGap[static_cast<Index>(n)] = nearest - thickness;
      map.Coapted[static_cast<Index>(n)] = nearest - thickness <= map.Tolerance ? 1 : 0;
    }
  }
  return map;
}

std::vector<ValveMeasure> MeasureWith(const FEModel& deformed,
                                      const Shells& shells,
                                      const ClosureMap& map,
                                      double rasterSpacing)
{
  std::vector<ValveMeasure> rows;
  const Index nodes = deformed.Nodes.size();
  const double thickness = map.Thickness;
  if (map.ContactGap.size() != nodes || map.Coapted.size() != nodes ||
      !std::isfinite(thickness) || thickness <= 0.0)
  {
    return rows;
  }
  const double tolerance = CoaptationTolerance(thickness, map.Tolerance);
  const std::vector<int> annulusIds = ValidNodeIds(deformed, "ANNULUS");
  if (shells.Triangles.empty() || annulusIds.size() < 3)
  {
    return rows;
  }
  std::vector<Point3> annulus;
  for (int id : annulusIds)
  {
    annulus.push_back(deformed.Nodes[static_cast<Index>(id)]);
  }
  const ValveLandmarks landmarks = SafeLandmarks(deformed, annulusIds);
  const ClosurePlane plane = MakeClosurePlane(annulus, landmarks.Frame);
  std::vector<Point3> local(nodes, Point3::Zero());
  for (Index n = 0; n < nodes; ++n)
  {
    if (shells.OnLeaflet[n])
    {
      local[n] = plane.ToPlane(deformed.Nodes[n]);
    }
  }

  // Coaptation area: the sub-element region within the tolerance, both sides halved.
  const double gapCap = std::max(map.SearchDistance - thickness, tolerance + thickness);
  double area = 0.0;
  for (const std::array<int, 3>& tri : shells.Triangles)
  {
    std::array<double, 3> f{};
    for (int k = 0; k < 3; ++k)
    {
      const double gap = map.ContactGap[static_cast<Index>(tri[static_cast<Index>(k)])];
      f[static_cast<Index>(k)] = (std::isnan(gap) ? gapCap : std::min(gap, gapCap)) - tolerance;
    }
    const double fraction = NonPositiveFraction(f);
    if (fraction > 0.0)
    {
      const Point3& a = deformed.Nodes[static_cast<Index>(tri[0])];
      const Point3& b = deformed.Nodes[static_cast<Index>(tri[1])];
      const Point3& c = deformed.Nodes[static_cast<Index>(tri[2])];
      area += 0.5 * fraction * 0.5 * (b - a).cross(c - a).norm();
    }
  }
  rows.push_back({ "CoaptationArea", area, "mm2" });

  // The coaptation line: coapted nodes binned along the intercommissural direction.
  const double t1 = landmarks.CommissureAngles[0] / DegreesPerRadian;
  const double t2 = landmarks.CommissureAngles[1] / DegreesPerRadian;
  Point2 along(std::cos(t1) - std::cos(t2), std::sin(t1) - std::sin(t2));
  if (!along.allFinite() || along.norm() < 1e-9)
  {
    along = Point2::UnitY();
  }
  along.normalize();
  const Point2 across(-along.y(), along.x());
  std::vector<int> sources = ValidNodeIds(deformed, "FREE_EDGE");
  sources.erase(std::remove_if(sources.begin(), sources.end(),
                               [&](int id) { return !shells.OnLeaflet[static_cast<Index>(id)]; }),
                sources.end());
  if (sources.empty())
  {
    for (int id : annulusIds)
    {
      if (shells.OnLeaflet[static_cast<Index>(id)])
      {
        sources.push_back(id);
      }
    }
  }
  MeshDistances graph(shells);
  const std::vector<double> fromEdge = graph.FromSources(sources);
  struct Coapted
  {
    double S, W, Z, Edge;
    int Group;
  };
  std::vector<Coapted> coapted;
  for (Index n = 0; n < nodes; ++n)
  {
    if (map.Coapted[n] && shells.OnLeaflet[n])
    {
      const Point2 q = local[n].head<2>();
      coapted.push_back({ along.dot(q), across.dot(q), local[n].z(), fromEdge[n],
                          std::max(0, shells.NodeGroup[n]) });
    }
  }
  double lineLength = 0.0;
  std::vector<double> heights;
  if (!coapted.empty())
  {
    double sMin = Infinity;
    double sMax = -Infinity;
    for (const Coapted& c : coapted)
    {
      sMin = std::min(sMin, c.S);
      sMax = std::max(sMax, c.S);
    }
    double width = 2.0 * shells.MeanEdge;
    if (!std::isfinite(width) || width <= 0.0)
    {
      width = 1.0;
    }
    width = std::max(width, (sMax - sMin) / 4096.0);
    const double first = sMin - BinPhase * width;
    const Index binCount = static_cast<Index>(std::floor((sMax - first) / width)) + 1;
    struct Bin
    {
      std::array<int, GroupCount> Count{};
      std::array<double, GroupCount> SumS{}, SumW{};
      std::array<double, GroupCount> EdgeMin{ { Infinity, Infinity, Infinity } };
      std::array<double, GroupCount> EdgeMax{ { -Infinity, -Infinity, -Infinity } };
      double Lo = Infinity, Hi = -Infinity;
    };
    std::vector<Bin> bins(binCount);
    for (const Coapted& c : coapted)
    {
      const Index k = std::min(binCount - 1, static_cast<Index>(std::max(0.0, std::floor((c.S - first) / width))));
      Bin& bin = bins[k];
      const Index g = static_cast<Index>(c.Group);
      ++bin.Count[g];
      bin.SumS[g] += c.S;
      bin.SumW[g] += c.W;
      if (std::isfinite(c.Edge))
      {
        bin.EdgeMin[g] = std::min(bin.EdgeMin[g], c.Edge);
        bin.EdgeMax[g] = std::max(bin.EdgeMax[g], c.Edge);
      }
      bin.Lo = std::min(bin.Lo, c.S);
      bin.Hi = std::max(bin.Hi, c.S);
    }
    bool inRun = false;
    Point2 previous = Point2::Zero();
    double lastHi = 0.0;
    for (Index k = 0; k < binCount; ++k)
    {
      const Bin& bin = bins[k];
      Point2 point = Point2::Zero();
      int present = 0;
      double height = 0.0;
      int measured = 0;
      for (Index g = 0; g < static_cast<Index>(GroupCount); ++g)
      {
        if (bin.Count[g] > 0)
        {
          point += Point2(bin.SumS[g], bin.SumW[g]) / static_cast<double>(bin.Count[g]);
          ++present;
          if (bin.EdgeMax[g] >= bin.EdgeMin[g])
          {
            height += bin.EdgeMax[g] - bin.EdgeMin[g];
            ++measured;
          }
        }
      }
      if (present == 0)
      {
        if (inRun)
        {
          lineLength += std::fabs(lastHi - previous.x()); // to the run's last node
        }
        inRun = false;
        continue;
      }
      point /= static_cast<double>(present);
      if (measured > 0)
      {
        heights.push_back(height / measured);
      }
      if (!inRun)
      {
        previous = Point2(bin.Lo, point.y()); // from the run's first node
      }
      lineLength += (point - previous).norm();
      previous = point;
      lastHi = bin.Hi;
      inRun = true;
    }
    if (inRun)
    {
      lineLength += std::fabs(lastHi - previous.x());
    }
  }
  rows.push_back({ "CoaptationLength", lineLength, "mm" });
  if (!heights.empty())
  {
    double sum = 0.0;
    for (double value : heights)
    {
      sum += value;
    }
    rows.push_back({ "CoaptationHeightMin", *std::min_element(heights.begin(), heights.end()), "mm" });
    rows.push_back({ "CoaptationHeightMean", sum / static_cast<double>(heights.size()), "mm" });
    rows.push_back({ "CoaptationHeightMax", *std::max_element(heights.begin(), heights.end()), "mm" });
  }

  // Seen along the axis. The annulus loop in plane coordinates, ordered by angle: the outline
  // of the raster and the reference of the heights below.
  std::vector<std::pair<double, Point3>> ordered;
  for (int id : annulusIds)
  {
    const Point3 q = plane.ToPlane(deformed.Nodes[static_cast<Index>(id)]);
    ordered.emplace_back(std::atan2(q.y(), q.x()), q);
  }
  std::sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Point3> loop;
  std::vector<Point2> polygon;
  for (const auto& entry : ordered)
  {
    loop.push_back(entry.second);
    polygon.push_back(entry.second.head<2>());
  }
  // An edge-to-edge stitch splits the orifice by the line through the stitch nodes' centre
  // across the intercommissural direction.
  OrificeSplit split;
  const std::vector<int> stitchA = ValidNodeIds(deformed, "STITCH_ANTERIOR");
  const std::vector<int> stitchP = ValidNodeIds(deformed, "STITCH_POSTERIOR");
  if (!stitchA.empty() && !stitchP.empty())
  {
    Point2 centre = Point2::Zero();
    for (const std::vector<int>* ids : { &stitchA, &stitchP })
    {
      for (int id : *ids)
      {
        centre += plane.ToPlane(deformed.Nodes[static_cast<Index>(id)]).head<2>();
      }
    }
    split.Active = true;
    split.Centre = centre / static_cast<double>(stitchA.size() + stitchP.size());
    split.Lateral = along;
  }
  // Leaflets within the coaptation tolerance of touching are coapted (MapContact), and so close
  // the orifice between them.
  const ProjectedVolumes seen =
    Rasterize(local, shells, polygon, thickness + tolerance, rasterSpacing, split);
  rows.push_back({ "RegurgitantOrificeArea", seen.Orifice, "mm2" });
  if (split.Active)
  {
    rows.push_back({ "OrificeAreaLateral", seen.OrificeLateral, "mm2" });
    rows.push_back({ "OrificeAreaMedial", seen.OrificeMedial, "mm2" });
  }
  if (!coapted.empty())
  {
    double lowest = Infinity;
    for (const Coapted& c : coapted)
    {
      lowest = std::min(lowest, c.Z);
    }
    rows.push_back({ "TentingHeight", -lowest, "mm" });
  }
  rows.push_back({ "TentingVolume", seen.Tenting, "mm3" });
  // Heights of leaflet points above the annulus as long-axis views take them: in the slice
  // through the point across the intercommissural line, above the annulus chord joining the
  // slice's anterior and posterior hinges (AnnulusHeight.h), so that neither the saddle's horns
  // nor its low commissures read as billow or prolapse. Once per leaflet node.
  const AnnulusHeight annulusHeight(loop, across);
  std::vector<double> above(nodes, -Infinity);
  double highest = 0.0;
  for (Index n = 0; n < nodes; ++n)
  {
    if (shells.OnLeaflet[n])
    {
      above[n] = annulusHeight.Above(local[n]);
      highest = std::max(highest, above[n]);
    }
  }
  rows.push_back({ "BillowHeight", highest, "mm" });
  rows.push_back({ "BillowVolume", seen.Billow, "mm3" });
  // The free edge's highest node on the same reference: Carpentier's prolapse, the free edge
  // overriding the orifice, as against a body that billows with its edge below.
  double edge = -Infinity;
  for (int id : ValidNodeIds(deformed, "FREE_EDGE"))
  {
    edge = std::max(edge, above[static_cast<Index>(id)]); // -infinity off the leaflets
  }
  if (edge > -Infinity)
  {
    rows.push_back({ "FreeEdgeHeight", edge, "mm" });
  }

  for (int s = 0; s < SegmentCount; ++s)
  {
    const char* name = SegmentName(static_cast<Segment>(s));
    const std::vector<int>* set = FEModel::FindSet(deformed.ElementSets, name);
    if (!set)
    {
      continue;
    }
    double top = -Infinity;
    for (int e : *set)
    {
      int c[4];
      int count = 0;
      if (e < 0 || e >= deformed.GetNumberOfElements() || !shells.ValidShell[static_cast<Index>(e)] ||
          !ElementCorners(deformed, e, c, count))
      {
        continue;
      }
      for (int k = 0; k < count; ++k)
      {
        top = std::max(top, above[static_cast<Index>(c[k])]); // a valid shell's corners are on it
      }
    }
    if (top > -Infinity)
    {
      rows.push_back({ std::string("ProlapseHeight") + name, top, "mm" });
    }
  }
  return rows;
}
}

double CoaptationTolerance(double thickness, double tolerance)
{
  return std::isfinite(tolerance) && tolerance >= 0.0
           ? tolerance
           : DefaultCoaptationToleranceFraction * thickness;
}

ClosureMap MapContact(const FEModel& deformed, double thickness, double tolerance)
{
  return ContactOf(deformed, CollectShells(deformed), thickness, tolerance);
}

std::vector<ValveMeasure> MeasureClosure(const FEModel& deformed,
                                         double thickness,
                                         double tolerance,
                                         double rasterSpacing)
{
  if (!std::isfinite(thickness) || thickness <= 0.0)
  {
    return {};
  }
  const Shells shells = CollectShells(deformed);
  return MeasureWith(deformed, shells, ContactOf(deformed, shells, thickness, tolerance), rasterSpacing);
}

std::vector<ValveMeasure> MeasureClosure(const FEModel& deformed,
                                         const ClosureMap& map,
                                         double rasterSpacing)
{
  return MeasureWith(deformed, CollectShells(deformed), map, rasterSpacing);
}
}
