// SPDX-License-Identifier: BSD-3-Clause
// The scallop clefts on a flat strip of 11 x 5 cells (two triangles each, columns 0-3 P1, 4-7
// P2, 8-10 P3, row 0 the annulus, row 5 the free edge) with a chord on a cleft's free-edge
// node: which nodes are copied, which elements take the copies, the new free boundary, the
// shared apex, the lengths, and every refusal.
#include "ScallopClefts.h"
#include "ShellTopology.h"
#include "TestHarness.h"

#include <algorithm>
#include <string>

namespace
{
constexpr int Columns = 12; // node columns
constexpr int Rows = 6;     // node rows: 0 annulus .. 5 free edge

int Node(int j, int i)
{
  return j * Rows + i;
}

/// The strip; @p scallopOf gives each cell column's scallop (1-3, or 0).
mitral::CleftMesh Strip(int (*scallopOf)(int column, int row))
{
  mitral::CleftMesh mesh;
  for (int j = 0; j < Columns; ++j)
  {
    for (int i = 0; i < Rows; ++i)
    {
      mesh.Nodes.emplace_back(j, -i, 0.0);
      mesh.FreeEdge.push_back(i == Rows - 1 ? 1 : 0);
    }
  }
  for (int j = 0; j + 1 < Columns; ++j)
  {
    for (int i = 0; i + 1 < Rows; ++i)
    {
      const int s = scallopOf(j, i);
      mesh.Elements.push_back({ Node(j, i), Node(j + 1, i), Node(j + 1, i + 1) });
      mesh.Elements.push_back({ Node(j, i), Node(j + 1, i + 1), Node(j, i + 1) });
      for (int k = 0; k < 2; ++k)
      {
        mesh.Shell.push_back(1);
        mesh.PosteriorScallop.push_back(s);
      }
    }
  }
  // A chord from the free-edge node of the P1 | P2 boundary to a tip off the strip.
  mesh.Nodes.emplace_back(4.0, -5.0, -20.0);
  mesh.FreeEdge.push_back(0);
  mesh.Elements.push_back({ Node(4, Rows - 1), static_cast<int>(mesh.Nodes.size()) - 1 });
  mesh.Shell.push_back(0);
  mesh.PosteriorScallop.push_back(0);
  return mesh;
}

int ByColumn(int j, int)
{
  return j < 4 ? 1 : (j < 8 ? 2 : 3);
}

/// Edges used by exactly one shell element.
int BoundaryEdges(const std::vector<std::vector<int>>& elements, const std::vector<char>& shell)
{
  std::vector<std::vector<int>> faces;
  for (std::size_t e = 0; e < elements.size(); ++e)
  {
    if (shell[e])
    {
      faces.push_back(elements[e]);
    }
  }
  return static_cast<int>(mitral::ShellTopology(faces).BoundaryEdges().size());
}

bool Uses(const std::vector<int>& element, int node)
{
  return std::find(element.begin(), element.end(), node) != element.end();
}
}

int main()
{
  const mitral::CleftMesh mesh = Strip(ByColumn);
  const int nodeCount = static_cast<int>(mesh.Nodes.size());
  mitral::CleftResult cut;
  std::string error;
  CHECK(mitral::CutScallopClefts(mesh, 0.5, cut, &error));
  CHECK(error.empty());
  // H = 5 edges, k = round(2.5) = 3: rows 5, 4, 3 of columns 4 and 8 are copied; row 2 is the apex.
  CHECK(cut.CleftCount == 2);
  CHECK(cut.Source.size() == 6u);
  const std::vector<int> expected = { Node(4, 5), Node(4, 4), Node(4, 3),
                                      Node(8, 5), Node(8, 4), Node(8, 3) };
  CHECK(cut.Source == expected);
  CHECK(cut.CleftNode.size() == static_cast<std::size_t>(nodeCount) + 6u);
  CHECK(cut.CleftNode[static_cast<std::size_t>(Node(4, 2))] == 1);
  CHECK(cut.CleftNode[static_cast<std::size_t>(Node(4, 1))] == 0);
  CHECK(cut.CleftNode[static_cast<std::size_t>(Node(5, 5))] == 0);
  CHECK(cut.Length.size() == 2u && cut.LeafletHeight.size() == 2u);
  for (std::size_t k = 0; k < cut.Length.size(); ++k)
  {
    CHECK_NEAR(cut.Length[k], 3.0, 1e-12);
    CHECK_NEAR(cut.LeafletHeight[k], 5.0, 1e-12);
  }
  // P2's elements take the copies, P1's and P3's and the chord keep the originals, and the
  // apex stays shared.
  bool p1KeepsOriginal = false, p2TakesCopy = false, apexShared[2] = { false, false };
  for (std::size_t e = 0; e < mesh.Elements.size(); ++e)
  {
    const std::vector<int>& after = cut.Elements[e];
    if (!mesh.Shell[e])
    {
      CHECK(after == mesh.Elements[e]);
      continue;
    }
    const int s = mesh.PosteriorScallop[e];
    for (std::size_t c = 0; c < 6; ++c)
    {
      const int original = expected[c], copy = nodeCount + static_cast<int>(c);
      CHECK(!(s == 2 && Uses(after, original)));
      CHECK(!(s != 2 && Uses(after, copy)));
      p1KeepsOriginal = p1KeepsOriginal || (s == 1 && Uses(after, original));
      p2TakesCopy = p2TakesCopy || (s == 2 && Uses(after, copy));
    }
    if (Uses(after, Node(4, 2)))
    {
      apexShared[s == 2 ? 1 : 0] = true;
    }
  }
  CHECK(p1KeepsOriginal && p2TakesCopy && apexShared[0] && apexShared[1]);
  // Each cleft opens 2 × 3 new boundary edges: 32 around the strip before, 44 after.
  CHECK(BoundaryEdges(mesh.Elements, mesh.Shell) == 32);
  CHECK(BoundaryEdges(cut.Elements, mesh.Shell) == 44);
  // Depths round to at least one and at most H - 1 edges.
  CHECK(mitral::CutScallopClefts(mesh, 0.05, cut, &error) && cut.Source.size() == 2u);
  CHECK(mitral::CutScallopClefts(mesh, 0.95, cut, &error) && cut.Source.size() == 8u);

  // Refusals, each naming the problem.
  CHECK(!mitral::CutScallopClefts(mesh, 0.0, cut, &error) &&
        error.find("depth 0") != std::string::npos);
  CHECK(!mitral::CutScallopClefts(mesh, 1.0, cut, &error) &&
        error.find("(0, 1)") != std::string::npos);
  mitral::CleftMesh noEdge = mesh;
  std::fill(noEdge.FreeEdge.begin(), noEdge.FreeEdge.end(), 0);
  CHECK(!mitral::CutScallopClefts(noEdge, 0.5, cut, &error) &&
        error.find("NSET_FREE_EDGE") != std::string::npos);
  const mitral::CleftMesh noP3 = Strip([](int j, int) { return j < 4 ? 1 : 2; });
  CHECK(!mitral::CutScallopClefts(noP3, 0.5, cut, &error) && error.find("P3") != std::string::npos);
  // A staircase boundary: P1 | P2 runs between columns 4 and 5 in rows 3-4, two nodes at one
  // distance from the free edge.
  const mitral::CleftMesh stair = Strip(
    [](int j, int i) { return j < 4 || (j == 4 && (i == 3 || i == 4)) ? 1 : (j < 8 ? 2 : 3); });
  CHECK(!mitral::CutScallopClefts(stair, 0.5, cut, &error) &&
        error.find("not a line of mesh edges") != std::string::npos);
  std::cout << "last refusal: " << error << "\n";
  return mitraltest::Finish("TestScallopClefts");
}
