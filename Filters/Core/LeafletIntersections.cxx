// SPDX-License-Identifier: BSD-3-Clause
// Leaflet edges that pass through another part of the leaflet mesh.
#include "LeafletIntersections.h"

#include "BoxGrid.h"

#include <algorithm>
#include <utility>

namespace mitral
{
int CountCrossingEdges(const std::vector<std::array<int, 3>>& triangles,
                       const std::vector<Point3>& points)
{
  if (triangles.empty())
  {
    return 0;
  }
  std::vector<Point3> lows, highs;
  lows.reserve(triangles.size());
  highs.reserve(triangles.size());
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * triangles.size());
  for (const std::array<int, 3>& t : triangles)
  {
    const Point3 &a = points[t[0]], &b = points[t[1]], &c = points[t[2]];
    lows.push_back(a.cwiseMin(b).cwiseMin(c));
    highs.push_back(a.cwiseMax(b).cwiseMax(c));
    for (int k = 0; k < 3; ++k)
    {
      edges.emplace_back(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  const BoxGrid grid(lows, highs);
  std::vector<int> near;
  int crossing = 0;
  for (const auto& [p, q] : edges)
  {
    const Point3 &a = points[p], &b = points[q];
    const Point3 low = a.cwiseMin(b), high = a.cwiseMax(b);
    grid.Candidates(low, high, near);
    for (int f : near)
    {
      const std::array<int, 3>& t = triangles[f];
      if (t[0] == p || t[1] == p || t[2] == p || t[0] == q || t[1] == q || t[2] == q ||
          (high.array() < lows[f].array()).any() || (low.array() > highs[f].array()).any())
      {
        continue;
      }
      if (SegmentCrossesTriangle(a, b, points[t[0]], points[t[1]], points[t[2]]))
      {
        ++crossing;
        break;
      }
    }
  }
  return crossing;
}
}
