// SPDX-License-Identifier: BSD-3-Clause
// Leaflet contact: closest point, exclusion neighbourhoods, Verlet pairs and
// penalty forces.
#include "LeafletContact.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace mitral::closure
{
namespace
{
inline std::uint64_t PairKey(int triangle, int node)
{
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(triangle)) << 32) |
         static_cast<std::uint32_t>(node);
}
} // namespace

void LeafletContact::Setup(int nodeCount,
                           const std::vector<Membrane>& membranes,
                           double thickness,
                           double modulus)
{
  this->Thickness = thickness;
  this->Modulus = modulus;
  const int n = nodeCount;
  std::vector<char> leaflet(n, 0);
  std::vector<std::pair<int, int>> edges;
  for (const Membrane& mem : membranes)
  {
    for (int k = 0; k < 3; ++k)
    {
      leaflet[mem.Node[k]] = 1;
      const int a = mem.Node[k], b = mem.Node[(k + 1) % 3];
      edges.emplace_back(a, b);
      edges.emplace_back(b, a);
    }
  }
  for (int i = 0; i < n; ++i)
  {
    if (leaflet[i])
    {
      this->ContactNodes.push_back(i);
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  this->NeighbourStart.assign(n + 1, 0);
  for (const auto& e : edges)
  {
    ++this->NeighbourStart[e.first + 1];
  }
  for (int i = 0; i < n; ++i)
  {
    this->NeighbourStart[i + 1] += this->NeighbourStart[i];
  }
  this->Neighbours.resize(edges.size());
  for (std::size_t k = 0; k < edges.size(); ++k)
  {
    this->Neighbours[k] = edges[k].second; // edges are sorted by first, then second
  }
}

void LeafletContact::SetupExclusion(const std::vector<Point3>& x)
{
  // Nodes that step 0 brought together (a suture, a stitch) count as one.
  const int n = static_cast<int>(x.size());
  this->Exclusion = x;
  this->Joined.resize(n);
  for (int i = 0; i < n; ++i)
  {
    this->Joined[i] = i;
  }
  std::vector<int> order = this->ContactNodes;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return x[a].x() < x[b].x(); });
  const double tolerance = 1e-9 * (1.0 + this->Thickness);
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    for (std::size_t l = k + 1; l < order.size() && x[order[l]].x() - x[order[k]].x() <= tolerance;
         ++l)
    {
      if ((x[order[l]] - x[order[k]]).norm() <= tolerance)
      {
        const int a = order[k], b = order[l];
        const int low = std::min(this->Joined[a], this->Joined[b]);
        this->Joined[a] = this->Joined[b] = low;
      }
    }
  }
  for (int i = 0; i < n; ++i)
  {
    while (this->Joined[this->Joined[i]] != this->Joined[i])
    {
      this->Joined[i] = this->Joined[this->Joined[i]];
    }
  }
  // One ring of every joined node: the union of its members' mesh neighbours.
  std::vector<std::vector<int>> ring(n);
  for (int i : this->ContactNodes)
  {
    std::vector<int>& r = ring[this->Joined[i]];
    r.push_back(this->Joined[i]);
    for (int k = this->NeighbourStart[i]; k < this->NeighbourStart[i + 1]; ++k)
    {
      r.push_back(this->Joined[this->Neighbours[k]]);
    }
  }
  for (std::vector<int>& r : ring)
  {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
  }
  // Two rings, per node.
  this->RingStart.assign(n + 1, 0);
  this->Ring.clear();
  std::vector<int> two;
  for (int i = 0; i < n; ++i)
  {
    two.clear();
    for (int u : ring[this->Joined[i]])
    {
      two.insert(two.end(), ring[u].begin(), ring[u].end());
    }
    std::sort(two.begin(), two.end());
    two.erase(std::unique(two.begin(), two.end()), two.end());
    this->Ring.insert(this->Ring.end(), two.begin(), two.end());
    this->RingStart[i + 1] = static_cast<int>(this->Ring.size());
  }
}

double LeafletContact::LargestMoveSquared(const std::vector<Point3>& x) const
{
  double moved = 0.0;
  for (int i : this->ContactNodes)
  {
    moved = std::max(moved, (x[i] - this->BuildPositions[i]).squaredNorm());
  }
  return moved;
}

void LeafletContact::UpdatePairs(const std::vector<Membrane>& membranes,
                                 const std::vector<Point3>& x)
{
  if (!this->PairsValid || this->LargestMoveSquared(x) > 0.25 * this->Thickness * this->Thickness)
  {
    this->BuildPairs(membranes, x);
  }
}

void LeafletContact::AddForces(const std::vector<Membrane>& membranes,
                               const std::vector<Point3>& normals,
                               const std::vector<double>& nodeArea,
                               const std::vector<Point3>& x,
                               NodalForces& forces,
                               std::vector<Point3>* contactForce)
{
  const bool bounds = forces.Bounds;
  const double h = this->Thickness;
  for (ContactPair& pair : this->Pairs)
  {
    const Membrane& mem = membranes[pair.Triangle];
    const Point3& n = normals[pair.Triangle];
    const Point3& a = x[mem.Node[0]];
    const Point3& p = x[pair.Node];
    const double s = (p - a).dot(n) * pair.Side;
    // Pairs within reach of contact in the next iteration (a node moves at most
    // h / 4) already count in the masses, so that a node does not bounce in and
    // out of contact.
    if (s >= (bounds ? 1.5 * h : h))
    {
      continue;
    }
    double w[3];
    const Point3& b = x[mem.Node[1]];
    const Point3& c = x[mem.Node[2]];
    Point3 direction;
    double gap = s;
    const bool face = ClosestPointOnTriangle(p, a, b, c, w);
    if (face)
    {
      if (s < -0.5 * h)
      {
        // Half a thickness past the mid-surface: no penalty gets there (the
        // pressure would have to be dozens of times the peak). The node has
        // come round a fold, or the face turned over: it is on the other side
        // now.
        pair.Side = -pair.Side;
        continue;
      }
      direction = pair.Side * n; // over the face: the side the node came from
    }
    else
    {
      // Over an edge or a corner: away from the closest point, so that the
      // force is continuous as the node slides off the face (or around a free
      // edge).
      direction = p - (w[0] * a + w[1] * b + w[2] * c);
      gap = direction.norm();
      if (gap >= (bounds ? 1.5 * h : h) || !(gap > 0.0))
      {
        continue;
      }
      direction /= gap;
    }
    // The penalty stiffens with depth, k δ (1 + (δ / δ₀)²): linear where the pressure alone
    // presses (δ ≈ 2 % of h at the peak), bounded where chordae pinch a free edge into the
    // other leaflet with many times that force.
    const double depth = gap < h ? h - gap : 0.0;
    const double relative = depth / (PenaltyStiffeningDepth * h);
    const double k0 = this->Modulus * nodeArea[pair.Node];
    const double magnitude = k0 * depth * (1.0 + relative * relative);
    const double k = k0 * (1.0 + 3.0 * relative * relative); // d magnitude / d depth
    if (magnitude > 0.0)
    {
      const Point3 force = magnitude * direction;
      forces.R[pair.Node] += force;
      if (contactForce)
      {
        (*contactForce)[pair.Node] += force;
      }
      for (int v = 0; v < 3; ++v)
      {
        forces.R[mem.Node[v]] -= w[v] * force;
        if (contactForce)
        {
          (*contactForce)[mem.Node[v]] -= w[v] * force;
        }
      }
    }
    if (bounds)
    {
      // Penalty k g gᵀ, g = (d, −w₀ d, −w₁ d, −w₂ d), by rows; and the turning
      // of the face under the force, about force / edge length.
      double turning = 2.0 * magnitude / std::sqrt(2.0 * mem.Area);
      if (!face)
      {
        // Over an edge or a corner the direction turns as the node moves: force
        // / gap.
        turning += 2.0 * magnitude / std::max(gap, 0.1 * h);
      }
      forces.Bound[pair.Node].AddProjected(2.0 * k, direction, false);
      forces.Bound[pair.Node].AddIsotropic(turning);
      for (int v = 0; v < 3; ++v)
      {
        forces.Bound[mem.Node[v]].AddProjected(2.0 * k * w[v], direction, false);
        forces.Bound[mem.Node[v]].AddIsotropic(turning);
      }
    }
  }
}

void LeafletContact::BuildPairs(const std::vector<Membrane>& membranes,
                                const std::vector<Point3>& x)
{
  const double cutoff = 2.0 * this->Thickness;
  NodeGrid grid;
  Point3& low = grid.Low;
  low = Point3::Constant(std::numeric_limits<double>::max());
  Point3 high = -low;
  for (int i : this->ContactNodes)
  {
    low = low.cwiseMin(x[i]);
    high = high.cwiseMax(x[i]);
  }
  double cell = cutoff;
  const Point3 span = high - low;
  const double limit = 8.0 * static_cast<double>(this->ContactNodes.size()) + 1000.0;
  while ((std::floor(span.x() / cell) + 1) * (std::floor(span.y() / cell) + 1) *
           (std::floor(span.z() / cell) + 1) >
         limit)
  {
    cell *= 1.5;
  }
  grid.Cell = cell;
  const int nx = grid.Nx = static_cast<int>(span.x() / cell) + 1;
  const int ny = grid.Ny = static_cast<int>(span.y() / cell) + 1;
  const int nz = grid.Nz = static_cast<int>(span.z() / cell) + 1;
  std::vector<int>& start = grid.Start;
  start.assign(static_cast<std::size_t>(nx) * ny * nz + 1, 0);
  std::vector<int> cellIndex(this->ContactNodes.size());
  for (std::size_t k = 0; k < this->ContactNodes.size(); ++k)
  {
    const Point3& p = x[this->ContactNodes[k]];
    cellIndex[k] = (grid.CellOf(p.z(), low.z(), nz) * ny + grid.CellOf(p.y(), low.y(), ny)) * nx +
                   grid.CellOf(p.x(), low.x(), nx);
    ++start[cellIndex[k] + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c)
  {
    start[c] += start[c - 1];
  }
  std::vector<int>& members = grid.Members;
  members.resize(this->ContactNodes.size());
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < this->ContactNodes.size(); ++k)
    {
      members[fill[cellIndex[k]]++] = this->ContactNodes[k];
    }
  }

  // Each worker scans its share of the triangles; the pairs are one sorted list whatever the
  // shares.
  const int workers = this->Pool ? this->Pool->Size() : 1;
  std::vector<std::vector<ContactPair>> shares(static_cast<std::size_t>(workers));
  const auto scan = [&](int worker)
  {
    int first = 0, last = 0;
    ShareOf(static_cast<int>(membranes.size()), worker, workers, first, last);
    std::vector<ContactPair>& found = shares[static_cast<std::size_t>(worker)];
    found.reserve((this->Pairs.size() + 64) / static_cast<std::size_t>(workers));
    this->ScanTriangles(membranes, x, first, last, grid, found);
  };
  if (this->Pool)
  {
    this->Pool->Run(scan);
  }
  else
  {
    scan(0);
  }
  std::vector<ContactPair> found;
  found.reserve(this->Pairs.size() + 64);
  for (const std::vector<ContactPair>& share : shares)
  {
    found.insert(found.end(), share.begin(), share.end());
  }
  std::sort(found.begin(),
            found.end(),
            [](const ContactPair& p, const ContactPair& q)
            { return PairKey(p.Triangle, p.Node) < PairKey(q.Triangle, q.Node); });
  this->Pairs.swap(found);
  this->BuildPositions = x;
  this->PairsValid = true;
}

void LeafletContact::ScanTriangles(const std::vector<Membrane>& membranes,
                                   const std::vector<Point3>& x,
                                   int first,
                                   int last,
                                   const NodeGrid& grid,
                                   std::vector<ContactPair>& found) const
{
  const double h = this->Thickness;
  const double cutoff = 2.0 * h;
  const double exclusion2 = 4.0 * h * h;
  const Point3& low = grid.Low;
  const int nx = grid.Nx, ny = grid.Ny, nz = grid.Nz;
  const std::vector<int>& start = grid.Start;
  const std::vector<int>& members = grid.Members;
  for (int t = first; t < last; ++t)
  {
    const int* nd = membranes[t].Node;
    const Point3& a = x[nd[0]];
    const Point3& b = x[nd[1]];
    const Point3& c = x[nd[2]];
    const Point3 boxLow = a.cwiseMin(b).cwiseMin(c) - Point3::Constant(cutoff);
    const Point3 boxHigh = a.cwiseMax(b).cwiseMax(c) + Point3::Constant(cutoff);
    const int x0 = grid.CellOf(boxLow.x(), low.x(), nx), x1 = grid.CellOf(boxHigh.x(), low.x(), nx);
    const int y0 = grid.CellOf(boxLow.y(), low.y(), ny), y1 = grid.CellOf(boxHigh.y(), low.y(), ny);
    const int z0 = grid.CellOf(boxLow.z(), low.z(), nz), z1 = grid.CellOf(boxHigh.z(), low.z(), nz);
    const Point3 normal = (b - a).cross(c - a).normalized();
    for (int iz = z0; iz <= z1; ++iz)
    {
      for (int iy = y0; iy <= y1; ++iy)
      {
        const int row = (iz * ny + iy) * nx;
        for (int k = start[row + x0]; k < start[row + x1 + 1]; ++k)
        {
          const int i = members[k];
          const Point3& p = x[i];
          if ((p.array() < boxLow.array()).any() || (p.array() > boxHigh.array()).any())
          {
            continue;
          }
          bool excluded = false;
          for (int v = 0; v < 3 && !excluded; ++v)
          {
            const int corner = nd[v];
            excluded = (this->Exclusion[corner] - this->Exclusion[i]).squaredNorm() < exclusion2 ||
                       std::binary_search(this->Ring.begin() + this->RingStart[i],
                                          this->Ring.begin() + this->RingStart[i + 1],
                                          this->Joined[corner]);
          }
          if (excluded || PointTriangleDistance(p, a, b, c) >= cutoff)
          {
            continue;
          }
          ContactPair pair{ i, static_cast<int>(t), 0 };
          const std::uint64_t key = PairKey(pair.Triangle, i);
          const auto old = std::lower_bound(this->Pairs.begin(),
                                            this->Pairs.end(),
                                            key,
                                            [](const ContactPair& q, std::uint64_t value)
                                            { return PairKey(q.Triangle, q.Node) < value; });
          if (old != this->Pairs.end() && old->Triangle == pair.Triangle && old->Node == i)
          {
            pair.Side = old->Side;
          }
          else
          {
            pair.Side = (p - a).dot(normal) >= 0.0 ? 1 : -1;
          }
          found.push_back(pair);
        }
      }
    }
  }
}
} // namespace mitral::closure
