// SPDX-License-Identifier: BSD-3-Clause
// Inputs the fuzz target (Testing/Fuzz) found to break the core, reduced to plain calls. The
// fuzz inputs themselves are kept in Testing/Fuzz/corpus/regression_*.
#include "AnalyticValve.h"
#include "FrdResults.h"
#include "LeafletBuilder.h"
#include "SurfaceCut.h"
#include "SuturePairing.h"
#include "TestHarness.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace
{
using mitral::Point3;

bool UsedByKept(const mitral::SurfaceCut& cut, int id)
{
  for (const mitral::CutFace& face : cut.Kept)
  {
    if (std::find(face.Nodes.begin(), face.Nodes.end(), id) != face.Nodes.end())
    {
      return true;
    }
  }
  return false;
}

/// A node inserted into the shorter suture side on an edge of a sliver face (its corners on one
/// line): the triangulation of the split face found no ear and returned nothing, and
/// SplitKeptFace took front() of the empty list. Found with a 15 x 2 leaflet and a box cut.
void TestSplitSliverFace()
{
  mitral::SurfaceCut cut;
  cut.Nodes = { { 0, 0, 0 }, { 0, 1, 0 }, { 0, 2, 0 }, { 1, 0, 0 }, { 1, 2, 0 }, { 1, 3, 0 } };
  cut.InputNodeCount = 6;
  cut.OnPlane.assign(cut.Nodes.size(), 1u);
  cut.Kept.push_back({ 0, false, { 3, 4, 5 } }); // x = 1 for all three corners: no area
  cut.Kept.push_back({ 1, false, { 0, 1, 3 } });
  mitral::SutureSides sides;
  sides.Side1 = { 0, 1, 2 };
  sides.Side2 = { 3, 4 };
  mitral::EqualizeSutureSides(sides, cut);
  CHECK(sides.Side1.size() == 3);
  CHECK(sides.Side2.size() == 3);
  CHECK(cut.Nodes.size() == 7);
  if (sides.Side2.size() == 3)
  {
    const int inserted = sides.Side2[1];
    CHECK(inserted == 6);
    CHECK(UsedByKept(cut, inserted));
    CHECK_NEAR((cut.Nodes[6] - Point3(1, 1, 0)).norm(), 0.0, 1e-12);
  }
  for (const mitral::CutFace& face : cut.Kept)
  {
    CHECK(face.Nodes.size() == 3);
    CHECK(std::set<int>(face.Nodes.begin(), face.Nodes.end()).size() == face.Nodes.size());
  }
  // The sliver's edge 3 -> 4 is gone: it was split at the new node.
  for (const mitral::CutFace& face : cut.Kept)
  {
    for (std::size_t k = 0; k < face.Nodes.size(); ++k)
    {
      const int a = face.Nodes[k];
      const int b = face.Nodes[(k + 1) % face.Nodes.size()];
      CHECK(!(std::min(a, b) == 3 && std::max(a, b) == 4));
    }
  }
}

/// A cut whose whole edge is one element edge: the wedge split gave sides of 2 and 1 nodes, so
/// EqualizeSutureSides could not equalize them and callers indexing Side2[k] for every k of
/// Side1 read past its end. MakeSutureSides now refuses such a cut.
void TestSingleEdgeCut()
{
  const std::vector<Point3> nodes = { { 0, 0, 0 }, { 1, 0, 0 } };
  const std::vector<char> isFreeEdge = { 1, 0 };
  const mitral::SutureFrame frame{ Point3::Zero(), Point3::UnitZ(), Point3(1, 1, 0) };
  mitral::SutureSides sides;
  std::string why;
  CHECK(!mitral::MakeSutureSides({ { 0, 1 } }, nodes, isFreeEdge, frame, sides, &why));
  CHECK(!why.empty());

  // A wedge of two edges still pairs: free edge -> apex -> free edge.
  const std::vector<Point3> wedge = { { -1, 0, 0 }, { 0, -1, 0 }, { 1, 0, 0 } };
  why.clear();
  CHECK(mitral::MakeSutureSides({ { 0, 1, 2 } }, wedge, { 1, 0, 1 }, frame, sides, &why));
  CHECK(sides.Side1.size() == 2 && sides.Side2.size() == 2);
}

/// Kept faces whose cut boundary branches (a fin of three triangles on one edge): the node-by-
/// node walk returned node 4 as a chain of one node and lost its two edges.
void TestBranchingCutChains()
{
  std::vector<mitral::CutFace> kept;
  kept.push_back({ 0, false, { 0, 1, 2 } });
  kept.push_back({ 1, false, { 0, 2, 3 } });
  kept.push_back({ 2, false, { 0, 4, 2 } });
  const std::vector<unsigned> onPlane(5, 1u);
  const std::vector<std::vector<int>> chains = mitral::FindCutChains(kept, onPlane);
  std::multiset<std::pair<int, int>> edges;
  for (const std::vector<int>& chain : chains)
  {
    CHECK(chain.size() >= 2);
    for (std::size_t k = 0; k + 1 < chain.size(); ++k)
    {
      edges.insert({ std::min(chain[k], chain[k + 1]), std::max(chain[k], chain[k + 1]) });
    }
  }
  // The boundary edges used once, each in exactly one chain: 0-1, 1-2, 2-3, 0-3, 0-4, 2-4.
  const std::multiset<std::pair<int, int>> expected = { { 0, 1 }, { 1, 2 }, { 2, 3 },
                                                        { 0, 3 }, { 0, 4 }, { 2, 4 } };
  CHECK(edges == expected);
}

/// ReadFrd on @p text; false when it threw instead of returning.
bool ReadFrdText(const std::string& text, bool& ok, std::string& error)
{
  std::istringstream in(text);
  mitral::FrdResults results;
  try
  {
    ok = mitral::ReadFrd(in, results, &error);
  }
  catch (const std::exception& exception)
  {
    std::cerr << "ReadFrd threw: " << exception.what() << "\n";
    return false;
  }
  return true;
}

/// Result-block header lines (-4 name, -5 component) shorter than the column they name: the
/// reader took substr past the end of the line and threw std::out_of_range.
void TestShortFrdLines()
{
  const std::string nodes =
    "    2C                             1                                     1\n"
    " -1         1 0.00000E+00 0.00000E+00 0.00000E+00\n"
    " -3\n";
  const std::string header =
    "  100CL  101 1.000000000           1                     0    1           1\n";
  for (const char* line : { "-4\n", " -4\n", " -5\n", "-5  D\n" })
  {
    bool ok = false;
    std::string error;
    CHECK(ReadFrdText(nodes + header + line + " -3\n", ok, error));
    CHECK(ok || !error.empty());
  }
}

/// An id field holding a number beyond int (12 digits in an I10 field run together with the
/// next): converting it to int was undefined behaviour. Now the record is unreadable.
void TestOutOfRangeFrdId()
{
  bool ok = true;
  std::string error;
  CHECK(ReadFrdText("    2C                             1                                     1\n"
                    " -199999999999 0.00000E+00 0.00000E+00 0.00000E+00\n"
                    " -3\n",
                    ok,
                    error));
  CHECK(!ok);
  CHECK(error.find("line 2") != std::string::npos);
  CHECK(error.find("unreadable node record") != std::string::npos);
}
}

/// A grid much coarser than the cloud (3 node columns for 36 traced ones): some traced columns
/// had no node column within one interval, and the trace residual came out infinite.
void TestCoarseGridResidual()
{
  mitral::PointCloud cloud;
  CHECK(mitral::MakePointCloud(mitraltest::AnalyticValve().Cloud(36, 10), 36, cloud, nullptr));
  for (const int around : { 3, 5, 7 })
  {
    mitral::LeafletParameters parameters;
    parameters.CircumferentialResolution = around;
    parameters.RadialResolution = 2;
    mitral::Leaflet leaflet;
    std::string error;
    CHECK(mitral::BuildLeaflet(cloud, parameters, leaflet, &error));
    CHECK(std::isfinite(leaflet.TraceResidual) && leaflet.TraceResidual > 0.0);
  }
}

int main()
{
  TestCoarseGridResidual();
  TestSplitSliverFace();
  TestSingleEdgeCut();
  TestBranchingCutChains();
  TestShortFrdLines();
  TestOutOfRangeFrdId();
  return mitraltest::Finish("TestFuzzRegressions");
}
