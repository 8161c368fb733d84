// SPDX-License-Identifier: BSD-3-Clause
// The box grid against testing every box: no overlapping box is ever missed, each candidate is
// listed once and in order, and far queries list few boxes.
#include "BoxGrid.h"
#include "ShellTopology.h"
#include "TestHarness.h"

#include <algorithm>
#include <random>
#include <vector>

namespace
{
using mitral::BoxGrid;
using mitral::Point3;

bool Overlap(const Point3& lowA, const Point3& highA, const Point3& lowB, const Point3& highB)
{
  return (lowA.array() <= highB.array()).all() && (lowB.array() <= highA.array()).all();
}
}

int main()
{
  // Small boxes scattered over a 40 mm valve-sized region, a few long thin ones among them.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> where(-20.0, 20.0);
  std::uniform_real_distribution<double> size(0.2, 2.0);
  std::vector<Point3> lows;
  std::vector<Point3> highs;
  for (int k = 0; k < 3000; ++k)
  {
    const Point3 low(where(random), where(random), 0.25 * where(random));
    Point3 extent(size(random), size(random), size(random));
    if (k % 500 == 0)
    {
      extent.x() = 30.0;
    }
    lows.push_back(low);
    highs.push_back(low + extent);
  }
  const BoxGrid grid(lows, highs);
  CHECK(grid.BinSize() > 0.5 && grid.BinSize() < 3.0); // about the mean largest extent
  std::vector<int> candidates;
  std::size_t listed = 0;
  for (int q = 0; q < 400; ++q)
  {
    const Point3 low(where(random), where(random), 0.25 * where(random));
    const Point3 high = low + Point3(size(random), size(random), 3.0 * size(random));
    grid.Candidates(low, high, candidates);
    CHECK(std::is_sorted(candidates.begin(), candidates.end()));
    CHECK(std::adjacent_find(candidates.begin(), candidates.end()) == candidates.end());
    listed += candidates.size();
    for (std::size_t k = 0; k < lows.size(); ++k)
    {
      if (Overlap(low, high, lows[k], highs[k]))
      {
        CHECK(std::binary_search(candidates.begin(), candidates.end(), static_cast<int>(k)));
      }
    }
  }
  CHECK(listed < 400 * 150); // a few bins' worth per query, not all 3000 boxes
  // A query outside every box's bins: only the boxes of the border bins it is clamped to.
  grid.Candidates(Point3(500, 500, 500), Point3(501, 501, 501), candidates);
  CHECK(candidates.size() < 100);
  // A reversed (empty) query lists nothing; an empty grid lists nothing.
  grid.Candidates(Point3(1, 1, 1), Point3(0, 0, 0), candidates);
  CHECK(candidates.empty());
  const BoxGrid none({}, {});
  none.Candidates(Point3(0, 0, 0), Point3(1, 1, 1), candidates);
  CHECK(candidates.empty());

  // The shell topology's linear-time edge sort gives std::sort's order.
  std::vector<std::vector<int>> faces;
  std::uniform_int_distribution<int> node(0, 999);
  for (int f = 0; f < 2000; ++f)
  {
    faces.push_back({ node(random), node(random), node(random) });
  }
  const mitral::ShellTopology topology(faces);
  const auto& edges = topology.Edges();
  CHECK(std::is_sorted(edges.begin(), edges.end()));
  std::size_t uses = 0;
  for (const auto& entry : edges)
  {
    uses += static_cast<std::size_t>(entry.second);
    CHECK(entry.first.first <= entry.first.second);
  }
  CHECK(uses == 3 * faces.size());
  return mitraltest::Finish("TestBoxGrid");
}
