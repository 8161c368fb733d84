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
  std::vector<std::array<Point3, 3>> corners;
  corners.reserve(triangles.size());
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * triangles.size());
  for (const std::array<int, 3>& t : triangles)
  {
    corners.push_back({ points[t[0]], points[t[1]], points[t[2]] });
    for (int k = 0; k < 3; ++k)
    {
      edges.emplace_back(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  const TriangleGrid grid(std::move(corners));
  int crossing = 0;
  for (const auto& [p, q] : edges)
  {
    auto touches = [&, p = p, q = q](int f)
    {
      const std::array<int, 3>& t = triangles[f];
      return t[0] == p || t[1] == p || t[2] == p || t[0] == q || t[1] == q || t[2] == q;
    };
    // SegmentCrossesTriangle's own margin: touching is not crossing.
    crossing += grid.FirstCrossed(points[p], points[q], 1e-6, touches) >= 0 ? 1 : 0;
  }
  return crossing;
}
}
