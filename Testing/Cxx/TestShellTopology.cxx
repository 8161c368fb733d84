// SPDX-License-Identifier: BSD-3-Clause
// The shell-topology unit on grids whose boundary, pieces and chains are known by hand.
#include "ShellTopology.h"
#include "TestHarness.h"

#include <cmath>
#include <vector>

namespace
{
using mitral::Point3;
using mitral::ShellTopology;

/// A columns × rows grid of unit quads in the plane z = 0, node (i, j) = j·(columns+1) + i.
std::vector<std::vector<int>> Grid(int columns, int rows, int first = 0)
{
  std::vector<std::vector<int>> faces;
  const int stride = columns + 1;
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < columns; ++i)
    {
      const int a = first + j * stride + i;
      faces.push_back({ a, a + 1, a + 1 + stride, a + stride });
    }
  }
  return faces;
}

std::vector<Point3> GridNodes(int columns, int rows, double dx = 0.0)
{
  std::vector<Point3> nodes;
  for (int j = 0; j <= rows; ++j)
  {
    for (int i = 0; i <= columns; ++i)
    {
      nodes.emplace_back(i + dx, j, 0.0);
    }
  }
  return nodes;
}
}

int main()
{
  // A 3 × 2 grid: 12 nodes, 17 edges, 10 on the boundary, perimeter 10.
  const std::vector<std::vector<int>> grid = Grid(3, 2);
  const std::vector<Point3> nodes = GridNodes(3, 2);
  const ShellTopology topology(grid);
  CHECK(topology.Edges().size() == 17u);
  CHECK(topology.BoundaryEdges().size() == 10u);
  CHECK_NEAR(ShellTopology::Length(topology.BoundaryEdges(), nodes), 10.0, 1e-12);
  CHECK(topology.Uses(5, 6) == 2); // interior edge
  CHECK(topology.Uses(1, 0) == 1); // boundary edge, either order
  CHECK(topology.Uses(0, 5) == 0); // a diagonal is no edge
  CHECK(topology.IsBoundary(3, 7));
  CHECK(!topology.IsBoundary(1, 5));
  CHECK(topology.UsedNodes().size() == 12u);
  CHECK(topology.CountPieces(12) == 1);

  // The bottom row as a node set: its boundary length is the bottom side, 3.
  const auto bottom = topology.BoundaryEdgesWithin([](int id) { return id <= 3; });
  CHECK(bottom.size() == 3u);
  CHECK_NEAR(ShellTopology::Length(bottom, nodes), 3.0, 1e-12);

  // The same faces in compressed form, the middle column of faces left out: two pieces.
  std::vector<int> offsets{ 0 };
  std::vector<int> connectivity;
  for (const auto& face : grid)
  {
    connectivity.insert(connectivity.end(), face.begin(), face.end());
    offsets.push_back(static_cast<int>(connectivity.size()));
  }
  const ShellTopology split(offsets, connectivity, [](int face) { return face % 3 != 1; });
  int pieces = 0;
  const std::vector<int> piece = split.Pieces(12, &pieces);
  CHECK(pieces == 2);
  CHECK(piece[0] == 0 && piece[4] == 0 && piece[8] == 0);
  CHECK(piece[2] == 1 && piece[7] == 1 && piece[11] == 1);
  CHECK(piece[1] == 0 && piece[5] == 0); // the left strip's right side
  CHECK(split.BoundaryEdges().size() == 12u);

  // The whole grid's boundary is one closed chain of 10 edges that starts and ends at node 0.
  const auto loop = ShellTopology::Chains(topology.BoundaryEdges());
  CHECK(loop.size() == 1u);
  CHECK(loop.front().size() == 11u);
  CHECK(loop.front().front() == 0 && loop.front().back() == 0);

  // The bottom row's boundary is one open chain from node 0 to node 3, in order.
  const auto open = ShellTopology::Chains(bottom);
  CHECK(open.size() == 1u);
  CHECK((open.front() == std::vector<int>{ 0, 1, 2, 3 }));

  // Two strips touching at one node (a bow tie): the boundary branches there into two closed
  // loops; every edge lands in exactly one chain.
  std::vector<std::vector<int>> bowTie{ { 0, 1, 2 }, { 2, 3, 4 } };
  const ShellTopology tie(bowTie);
  CHECK(tie.CountPieces(5) == 1);
  const auto tieChains = ShellTopology::Chains(tie.BoundaryEdges());
  std::size_t edges = 0;
  for (const auto& chain : tieChains)
  {
    edges += chain.size() - 1;
  }
  CHECK(edges == 6u);

  // Faces added one at a time, in two batches, count the same as all at once.
  ShellTopology incremental;
  for (std::size_t f = 0; f < 3; ++f)
  {
    incremental.AddFace(grid[f].data(), grid[f].size());
  }
  incremental.Finish();
  for (std::size_t f = 3; f < grid.size(); ++f)
  {
    incremental.AddFace(grid[f].data(), grid[f].size());
  }
  incremental.Finish();
  CHECK(incremental.Edges() == topology.Edges());

  // Chordae groups as the resection finds them: trusses reduced to their joining nodes are faces
  // of two corners, one corner (a truss from a leaflet node to a tip) or none (skipped). Nodes
  // 1-2-3 form one group through two trusses, 5 stands alone, 4 and 6-7 are used by no face.
  ShellTopology groups;
  const std::vector<std::vector<int>> trusses{ { 1, 2 }, { 2, 3 }, { 5 }, {}, { 7, 7 } };
  for (const std::vector<int>& truss : trusses)
  {
    groups.AddFace(truss.data(), truss.size());
  }
  groups.Finish();
  int groupCount = 0;
  const std::vector<int> group = groups.Pieces(8, &groupCount);
  CHECK(groupCount == 3);
  CHECK(group[1] == group[2] && group[2] == group[3] && group[1] != group[5]);
  CHECK(group[7] >= 0 && group[7] != group[5] && group[7] != group[1]);
  CHECK(group[0] == -1 && group[4] == -1 && group[6] == -1);

  // Distances along the edges of a 3 × 2 grid of unit quads from its bottom-left corner: the
  // grid's edges are axis-parallel, so the distance is |i| + |j|; from two sources, the nearer.
  const ShellTopology small(Grid(3, 2));
  const std::vector<Point3> gridNodes = GridNodes(3, 2);
  const std::vector<double> fromCorner = small.DistancesFrom({ 0 }, gridNodes);
  CHECK(fromCorner.size() == gridNodes.size());
  for (int j = 0; j <= 2; ++j)
  {
    for (int i = 0; i <= 3; ++i)
    {
      CHECK_NEAR(fromCorner[j * 4 + i], i + j, 1e-12);
    }
  }
  const std::vector<double> fromBoth = small.DistancesFrom({ 0, 11 }, gridNodes);
  CHECK_NEAR(fromBoth[11], 0.0, 1e-12);
  CHECK_NEAR(fromBoth[3], 2.0, 1e-12); // (3, 0): 2 from (3, 2), 3 from (0, 0)
  // A node no face uses, or a source out of range: infinite, no crash.
  std::vector<Point3> extra = gridNodes;
  extra.emplace_back(9.0, 9.0, 0.0);
  const std::vector<double> withLoose = small.DistancesFrom({ 0, 12, 99, -1 }, extra);
  CHECK(std::isinf(withLoose[12]) && withLoose[5] == 2.0);
  return mitraltest::Finish("TestShellTopology");
}
