// SPDX-License-Identifier: BSD-3-Clause
#include "SuturePairing.h"

#include "MeshQuality.h"

#include "ChordaeTopology.h"
#include "ShellTopology.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace mitral
{
namespace
{

using Edge = ShellTopology::Edge;
Edge Key(int a, int b)
{
  return ShellTopology::Key(a, b);
}

std::vector<double> ArcLengths(const std::vector<int>& ids, const std::vector<Point3>& nodes)
{
  std::vector<double> s(ids.size(), 0.0);
  for (std::size_t k = 1; k < ids.size(); ++k)
  {
    s[k] = s[k - 1] +
           (nodes[static_cast<std::size_t>(ids[k])] - nodes[static_cast<std::size_t>(ids[k - 1])])
             .norm();
  }
  const double total = s.back();
  for (double& v : s)
  {
    v = total > 0.0 ? v / total : 0.0;
  }
  return s;
}

Point3 MeanOf(const std::vector<int>& ids, const std::vector<Point3>& nodes)
{
  Point3 sum = Point3::Zero();
  for (int id : ids)
  {
    sum += nodes[static_cast<std::size_t>(id)];
  }
  return sum / static_cast<double>(std::max<std::size_t>(ids.size(), 1));
}

/// Orders a side so that it starts at its free-edge end (or, failing that, its lower end).
void StartAtFreeEdge(std::vector<int>& side,
                     const std::vector<Point3>& nodes,
                     const std::vector<char>& isFreeEdge,
                     const SutureFrame& frame)
{
  auto isFree = [&](int id)
  { return id < static_cast<int>(isFreeEdge.size()) && isFreeEdge[static_cast<std::size_t>(id)]; };
  const bool frontFree = isFree(side.front());
  const bool backFree = isFree(side.back());
  bool reverse = backFree && !frontFree;
  if (frontFree == backFree)
  {
    reverse = nodes[static_cast<std::size_t>(side.back())].dot(frame.Axis) <
              nodes[static_cast<std::size_t>(side.front())].dot(frame.Axis);
  }
  if (reverse)
  {
    std::reverse(side.begin(), side.end());
  }
}

/// The smallest corner angle (degrees) of @p triangles; 0 for none.
double WorstAngle(const std::vector<std::vector<int>>& triangles, const std::vector<Point3>& nodes)
{
  double worst = triangles.empty() ? 0.0 : 180.0;
  for (const std::vector<int>& triangle : triangles)
  {
    const Point3 corners[3] = { nodes[static_cast<std::size_t>(triangle[0])],
                                nodes[static_cast<std::size_t>(triangle[1])],
                                nodes[static_cast<std::size_t>(triangle[2])] };
    worst = std::min(worst, MinimumAngleDegrees(corners, 3));
  }
  return worst;
}

/// Inserts node @p id between consecutive corners a → b of the kept face holding edge (a, b).
void SplitKeptFace(SurfaceCut& cut, int a, int b, int id)
{
  for (std::size_t f = 0; f < cut.Kept.size(); ++f)
  {
    std::vector<int>& ring = cut.Kept[f].Nodes;
    for (std::size_t k = 0; k < ring.size(); ++k)
    {
      const int p = ring[k];
      const int q = ring[(k + 1) % ring.size()];
      if (Key(p, q) == Key(a, b))
      {
        std::vector<int> polygon = ring;
        polygon.insert(polygon.begin() + static_cast<std::ptrdiff_t>(k + 1), id);
        const int parent = cut.Kept[f].Parent;
        // Two candidate splits: a fan from the new node (valid on the convex faces a clip
        // leaves, and never the three collinear corners a, new node, b as one triangle), and
        // the ear-cut triangulation; the one whose worst triangle has the larger angle wins.
        std::vector<std::vector<int>> triangles;
        const std::size_t corners = polygon.size();
        for (std::size_t j = 1; j + 1 < corners; ++j)
        {
          triangles.push_back(
            { id, polygon[(k + 1 + j) % corners], polygon[(k + 2 + j) % corners] });
        }
        const std::vector<std::vector<int>> ears = TriangulatePolygon(polygon, cut.Nodes);
        if (WorstAngle(ears, cut.Nodes) > WorstAngle(triangles, cut.Nodes))
        {
          triangles = ears;
        }
        cut.Kept[f] = { parent, false, triangles.front() };
        for (std::size_t t = 1; t < triangles.size(); ++t)
        {
          cut.Kept.push_back({ parent, false, triangles[t] });
        }
        return;
      }
    }
  }
}

int InsertOnEdge(SurfaceCut& cut, int a, int b, double t)
{
  const int id = static_cast<int>(cut.Nodes.size());
  cut.Nodes.push_back(
    cut.Nodes[static_cast<std::size_t>(a)] +
    t * (cut.Nodes[static_cast<std::size_t>(b)] - cut.Nodes[static_cast<std::size_t>(a)]));
  cut.OnPlane.push_back(cut.OnPlane[static_cast<std::size_t>(a)] &
                        cut.OnPlane[static_cast<std::size_t>(b)]);
  cut.NewNodes.push_back({ a, b, t });
  SplitKeptFace(cut, a, b, id);
  return id;
}
}

double PolylineLength(const std::vector<int>& ids, const std::vector<Point3>& nodes)
{
  double length = 0.0;
  for (std::size_t k = 1; k < ids.size(); ++k)
  {
    length +=
      (nodes[static_cast<std::size_t>(ids[k])] - nodes[static_cast<std::size_t>(ids[k - 1])])
        .norm();
  }
  return length;
}

std::vector<std::vector<int>> FindCutChains(const std::vector<CutFace>& kept,
                                            const std::vector<unsigned>& onPlane)
{
  ShellTopology topology;
  for (const CutFace& face : kept)
  {
    topology.AddFace(face.Nodes.data(), face.Nodes.size());
  }
  topology.Finish();
  std::vector<Edge> cutEdges;
  for (const Edge& e : topology.BoundaryEdges())
  {
    if (onPlane[static_cast<std::size_t>(e.first)] & onPlane[static_cast<std::size_t>(e.second)])
    {
      cutEdges.push_back(e); // a boundary edge along a cutting plane
    }
  }
  return ShellTopology::Chains(cutEdges);
}

bool MakeSutureSides(const std::vector<std::vector<int>>& chains,
                     const std::vector<Point3>& nodes,
                     const std::vector<char>& isFreeEdge,
                     const SutureFrame& frame,
                     SutureSides& sides,
                     std::string* why)
{
  auto fail = [&](const std::string& message)
  {
    if (why)
    {
      *why = message;
    }
    return false;
  };
  std::vector<int> a;
  std::vector<int> b;
  if (chains.empty())
  {
    return fail("the cut leaves no edge to suture");
  }
  for (const auto& chain : chains)
  {
    if (chain.size() > 2 && chain.front() == chain.back())
    {
      return fail("the cut leaves a hole inside the leaflet (a closed cut edge), which cannot be "
                  "sutured edge to edge");
    }
  }
  if (chains.size() == 1)
  {
    // A wedge or notch: split at the node farthest from the line joining the two ends.
    const std::vector<int>& chain = chains.front();
    const Point3 p = nodes[static_cast<std::size_t>(chain.front())];
    const Point3 q = nodes[static_cast<std::size_t>(chain.back())];
    const Point3 d = (q - p).normalized();
    std::size_t apex = chain.size() / 2;
    double farthest = -1.0;
    for (std::size_t k = 1; k + 1 < chain.size(); ++k)
    {
      const Point3 r = nodes[static_cast<std::size_t>(chain[k])] - p;
      const double distance = (r - r.dot(d) * d).norm();
      if (distance > farthest)
      {
        farthest = distance;
        apex = k;
      }
    }
    a.assign(chain.begin(), chain.begin() + static_cast<std::ptrdiff_t>(apex) + 1);
    b.assign(chain.rbegin(), chain.rend() - static_cast<std::ptrdiff_t>(apex));
  }
  else if (chains.size() == 2)
  {
    a = chains[0];
    b = chains[1];
    StartAtFreeEdge(a, nodes, isFreeEdge, frame);
    StartAtFreeEdge(b, nodes, isFreeEdge, frame);
  }
  else
  {
    return fail("the cut leaves " + std::to_string(chains.size()) +
                " separate cut edges; a suture pairs exactly two sides");
  }
  if (a.size() < 2 || b.size() < 2)
  {
    return fail("the cut edge is a single element edge; a suture needs two sides of at least one "
                "edge each");
  }
  // Angles are measured from the removed region's own direction, so no world axis enters.
  Point3 zero = frame.RegionCentre - frame.Centre;
  zero -= zero.dot(frame.Axis) * frame.Axis;
  if (zero.norm() <= 1e-12)
  {
    zero = frame.Axis.unitOrthogonal();
  }
  const double region = AngleAbout(frame.RegionCentre, frame.Centre, frame.Axis, zero);
  auto offset = [&](const std::vector<int>& side)
  {
    double delta = AngleAbout(MeanOf(side, nodes), frame.Centre, frame.Axis, zero) - region;
    return WrapRadians(delta);
  };
  if (offset(a) > offset(b))
  {
    std::swap(a, b);
  }
  sides.Side1 = std::move(a);
  sides.Side2 = std::move(b);
  return true;
}

void EqualizeSutureSides(SutureSides& sides, SurfaceCut& cut)
{
  std::vector<int>& longer = sides.Side1.size() >= sides.Side2.size() ? sides.Side1 : sides.Side2;
  std::vector<int>& shorter = &longer == &sides.Side1 ? sides.Side2 : sides.Side1;
  const std::size_t n = longer.size();
  const std::size_t m = shorter.size();
  if (n == m || m < 2)
  {
    return;
  }
  const std::vector<double> sl = ArcLengths(longer, cut.Nodes);
  const std::vector<double> ss = ArcLengths(shorter, cut.Nodes);
  // Monotone matching of every shorter-side node to a distinct longer-side node, ends fixed,
  // minimising the total difference in normalised arc length.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> cost(m, std::vector<double>(n, inf));
  std::vector<std::vector<std::size_t>> from(m, std::vector<std::size_t>(n, 0));
  cost[0][0] = 0.0;
  for (std::size_t j = 1; j < m; ++j)
  {
    double best = inf;
    std::size_t arg = 0;
    for (std::size_t i = j; i + (m - j) <= n; ++i)
    {
      if (cost[j - 1][i - 1] < best)
      {
        best = cost[j - 1][i - 1];
        arg = i - 1;
      }
      if (j == m - 1 && i != n - 1)
      {
        continue;
      }
      cost[j][i] = best + std::fabs(sl[i] - ss[j]);
      from[j][i] = arg;
    }
  }
  std::vector<std::size_t> match(m);
  match[m - 1] = n - 1;
  for (std::size_t j = m - 1; j > 0; --j)
  {
    match[j - 1] = from[j][match[j]];
  }
  // Insert a node on the shorter side for every unmatched node of the longer side.
  std::vector<int> equalized;
  for (std::size_t j = 0; j + 1 < m; ++j)
  {
    equalized.push_back(shorter[j]);
    const std::size_t i0 = match[j];
    const std::size_t i1 = match[j + 1];
    int start = shorter[j];
    double consumed = 0.0;
    for (std::size_t i = i0 + 1; i < i1; ++i)
    {
      const double span = sl[i1] - sl[i0];
      const double t = span > 0.0 ? (sl[i] - sl[i0]) / span : double(i - i0) / double(i1 - i0);
      const double local = (t - consumed) / (1.0 - consumed);
      start = InsertOnEdge(cut, start, shorter[j + 1], local);
      consumed = t;
      equalized.push_back(start);
    }
  }
  equalized.push_back(shorter.back());
  shorter.swap(equalized);
}

void AlignSutureSides(SutureSides& sides, SurfaceCut& cut)
{
  const std::vector<int> a = sides.Side1;
  const std::vector<int> b = sides.Side2;
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  if (n < 2 || m < 2)
  {
    return;
  }
  const std::vector<double> fa = ArcLengths(a, cut.Nodes);
  const std::vector<double> fb = ArcLengths(b, cut.Nodes);
  // A fifth of the mean spacing: a pair whose arc lengths differ by 0.4 of it or more is cheaper
  // split into two nodes with new partners (on the valve family, half the spacing left pairs
  // half a node apart and the sutured edge beside them stretched by 1.3).
  const double gap = 0.1 * (1.0 / static_cast<double>(n - 1) + 1.0 / static_cast<double>(m - 1));
  // cost[i][j]: the best alignment of a[0..i] and b[0..j] with a[i] paired to b[j]; a move
  // leaves a node of one side unpaired (gap) or pairs the next two (their difference).
  enum Move : unsigned char
  {
    Pair,
    SkipA,
    SkipB
  };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> cost(n, std::vector<double>(m, inf));
  std::vector<std::vector<Move>> move(n, std::vector<Move>(m, Pair));
  cost[0][0] = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = 0; j < m; ++j)
    {
      if (i == 0 && j == 0)
      {
        continue;
      }
      double best = inf;
      Move chosen = Pair;
      if (i > 0 && j > 0 && cost[i - 1][j - 1] + std::fabs(fa[i] - fb[j]) < best)
      {
        best = cost[i - 1][j - 1] + std::fabs(fa[i] - fb[j]);
        chosen = Pair;
      }
      // The ends are paired with each other, never left unpaired.
      if (i > 0 && i + 1 < n && cost[i - 1][j] + gap < best)
      {
        best = cost[i - 1][j] + gap;
        chosen = SkipA;
      }
      if (j > 0 && j + 1 < m && cost[i][j - 1] + gap < best)
      {
        best = cost[i][j - 1] + gap;
        chosen = SkipB;
      }
      cost[i][j] = best;
      move[i][j] = chosen;
    }
  }
  // The moves from the free edge on.
  std::vector<Move> path;
  for (std::size_t i = n - 1, j = m - 1; i > 0 || j > 0;)
  {
    const Move step = move[i][j];
    path.push_back(step);
    i -= step == SkipB ? 0 : 1;
    j -= step == SkipA ? 0 : 1;
  }
  std::reverse(path.begin(), path.end());
  // Between two pairs, each unpaired node gets a partner on the other side's edge that spans its
  // arc length, the nodes of both sides taken in arc-length order.
  struct Cursor
  {
    const std::vector<int>* Ids;
    const std::vector<double>* F;
    std::size_t At = 0;    ///< the side's last node passed
    int Start = -1;        ///< the last node on the edge At → At + 1 (At's, or one inserted)
    double Consumed = 0.0; ///< its share of that edge
    void Pass(std::size_t k)
    {
      this->At = k;
      this->Start = (*this->Ids)[k];
      this->Consumed = 0.0;
    }
    /// A new node on the edge At → At + 1 at arc length @p f, after the ones already there.
    int Insert(SurfaceCut& surface, double f)
    {
      const double from = (*this->F)[this->At], to = (*this->F)[this->At + 1];
      const double lo = this->Consumed + 0.05 * (1.0 - this->Consumed);
      const double hi = this->Consumed + 0.95 * (1.0 - this->Consumed);
      const double t = std::min(std::max(to > from ? (f - from) / (to - from) : 0.5, lo), hi);
      this->Start = InsertOnEdge(surface,
                                 this->Start,
                                 (*this->Ids)[this->At + 1],
                                 (t - this->Consumed) / (1.0 - this->Consumed));
      this->Consumed = t;
      return this->Start;
    }
  };
  Cursor onA{ &a, &fa }, onB{ &b, &fb };
  onA.Pass(0);
  onB.Pass(0);
  std::vector<int> side1 = { a[0] };
  std::vector<int> side2 = { b[0] };
  std::size_t i = 0, j = 0;
  std::vector<std::pair<double, int>> run; // (arc length, +k: a[k] unpaired, -k: b[k] unpaired)
  for (const Move step : path)
  {
    if (step == SkipA)
    {
      ++i;
      run.emplace_back(fa[i], static_cast<int>(i));
      continue;
    }
    if (step == SkipB)
    {
      ++j;
      run.emplace_back(fb[j], -static_cast<int>(j));
      continue;
    }
    std::stable_sort(run.begin(),
                     run.end(),
                     [](const std::pair<double, int>& x, const std::pair<double, int>& y)
                     { return x.first < y.first; });
    for (const std::pair<double, int>& node : run)
    {
      if (node.second > 0)
      {
        const auto k = static_cast<std::size_t>(node.second);
        side2.push_back(onB.Insert(cut, node.first));
        side1.push_back(a[k]);
        onA.Pass(k);
      }
      else
      {
        const auto k = static_cast<std::size_t>(-node.second);
        side1.push_back(onA.Insert(cut, node.first));
        side2.push_back(b[k]);
        onB.Pass(k);
      }
    }
    run.clear();
    ++i;
    ++j;
    side1.push_back(a[i]);
    side2.push_back(b[j]);
    onA.Pass(i);
    onB.Pass(j);
  }
  sides.Side1.swap(side1);
  sides.Side2.swap(side2);
}
}
