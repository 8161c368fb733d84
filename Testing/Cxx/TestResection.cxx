// SPDX-License-Identifier: BSD-3-Clause
// mitral::Resect, the resection core vtkResectionClip calls: on a flat leaflet whose figures are
// known by hand (a wedge from the free edge and a full-height strip, with chordae), moved
// rigidly, on the outcomes without a cut, on the region builders, and on the analytic valve.
#include "DeckTestModels.h"
#include "FlatLeafletGrid.h"
#include "Resection.h"
#include "TestHarness.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <set>

using mitral::Point3;

namespace
{
using flatleaflet::Columns;
using flatleaflet::NodeId;
using flatleaflet::Rows;

/// A flat leaflet in the plane y = 0: 12 × 6 unit quads, annulus on top (z = 0), free edge at
/// z = -6. Each free-edge node carries a chord of two trusses (free edge → middle → tip; tip 1
/// for x ≤ 6, tip 2 beyond); one more group of three trusses joins the free-edge nodes x = 2
/// and x = 5 through a branch node to tip 1. The frame axis is +z through (6, 20, 0), so the
/// leaflet lies on the valve's −y side, its x growing clockwise seen from the atrium.
mitral::ResectionInput FlatLeaflet()
{
  mitral::ResectionInput mesh = flatleaflet::Shell();
  auto addNode = [&mesh](const Point3& x)
  {
    mesh.Nodes.push_back(x);
    for (std::vector<double>* set : { &mesh.Annulus, &mesh.FreeEdge })
    {
      set->push_back(0.0);
    }
    return static_cast<int>(mesh.Nodes.size()) - 1;
  };
  auto addTruss = [&mesh](int a, int b)
  {
    mesh.OtherConnectivity.push_back(a);
    mesh.OtherConnectivity.push_back(b);
    mesh.OtherOffsets.push_back(static_cast<int>(mesh.OtherConnectivity.size()));
  };
  const int tip1 = addNode({ 3.0, -4.0, -12.0 });
  const int tip2 = addNode({ 9.0, -4.0, -12.0 });
  mesh.Papillary1.assign(mesh.Nodes.size(), 0.0);
  mesh.Papillary2.assign(mesh.Nodes.size(), 0.0);
  for (int c = 0; c < Columns; ++c)
  {
    const int middle = addNode({ double(c), -2.0, -8.0 });
    addTruss(NodeId(c, Rows - 1), middle);
    addTruss(middle, c <= 6 ? tip1 : tip2);
  }
  const int branch = addNode({ 3.5, -2.0, -8.0 });
  addTruss(NodeId(2, Rows - 1), branch);
  addTruss(NodeId(5, Rows - 1), branch);
  addTruss(branch, tip1);
  mesh.Papillary1.resize(mesh.Nodes.size(), 0.0);
  mesh.Papillary2.resize(mesh.Nodes.size(), 0.0);
  mesh.Papillary1[static_cast<std::size_t>(tip1)] = 1.0;
  mesh.Papillary2[static_cast<std::size_t>(tip2)] = 1.0;
  return mesh;
}

/// The wedge |x − 6.5| < (−1.5 − z) / 2: apex (6.5, 0, −1.5) inside an element, base
/// x = 4.25 ... 8.75 on the free edge; a triangle 4.5 mm wide and 4.5 mm high, 10.125 mm². Its
/// planes cross the element edges a quarter or a half along them, beyond a snap fraction of 0.2.
std::vector<mitral::HalfSpace> Wedge()
{
  std::vector<mitral::HalfSpace> region;
  std::string error;
  CHECK(mitral::MakeWedgeResectionRegion(
    { 6.5, 0, -1.5 }, { -1, 0, -0.5 }, { 6.5, 0, -1.5 }, { 1, 0, -0.5 }, region, &error));
  CHECK(error.empty() && region.size() == 2);
  return region;
}

/// The strip 4.5 < x < 7.5 over the whole height: 18 mm², the leaflet falls in two.
std::vector<mitral::HalfSpace> Strip()
{
  std::vector<mitral::HalfSpace> region;
  CHECK(mitral::MakeBoxResectionRegion({ 6, 0, -3 }, { 3, 2, 10 }, { 0, 0, 0 }, region, nullptr));
  CHECK(region.size() == 6);
  return region;
}

mitral::ResectionResult Run(const mitral::ResectionInput& mesh,
                            const std::vector<mitral::HalfSpace>& region,
                            std::vector<double>* progress = nullptr)
{
  mitral::ResectionOptions options;
  options.Region = region;
  options.SnapFraction = 0.2;
  if (progress)
  {
    options.Progress = [progress](double fraction) { progress->push_back(fraction); };
  }
  return mitral::Resect(mesh, options);
}

void TestWedge()
{
  const mitral::ResectionInput mesh = FlatLeaflet();
  std::vector<double> progress;
  const mitral::ResectionResult r = Run(mesh, Wedge(), &progress);
  CHECK(r.Outcome == mitral::ResectionOutcome::Resected);
  CHECK(progress == std::vector<double>({ 0.5, 0.7 }));
  const mitral::ResectionMeasures& m = r.Measures;
  std::cout << "wedge: removed " << m.RemovedArea << " mm2, kept " << m.LeafletArea
            << " mm2, annulus " << m.AnnulusPerimeter << " mm, free edge " << m.FreeEdgePerimeter
            << " mm, cut edges " << m.CutEdge1Length << " / " << m.CutEdge2Length << " mm, "
            << m.SuturePairCount << " pairs, " << m.SnappedNodeCount << " snapped, "
            << r.PrunedChordaeGroups << " chordae groups (" << r.PrunedElements
            << " trusses) pruned, " << r.Pieces << " piece(s), min angle " << m.Quality.MinimumAngle
            << " deg\n";
  CHECK_NEAR(m.RemovedArea, 10.125, 1e-12);
  CHECK_NEAR(m.LeafletArea, 72.0 - 10.125, 1e-12);
  CHECK_NEAR(m.AnnulusPerimeter, 12.0, 1e-12);
  CHECK_NEAR(m.FreeEdgePerimeter, 4.25 + 3.25, 1e-12); // x = 0 ... 4.25 and 8.75 ... 12
  CHECK(r.Pieces == 1);
  // On each side the crossings of the rows z = −6 ... −2 and of the columns x = 5, 6 (7, 8):
  // 7 nodes. The apex, made where the second plane crosses the first one's cut, is marked on the
  // second plane only, so the cut edge breaks there into two chains, the apex on the second
  // plane's (the left) side; the right side gets one node inserted to pair with it.
  CHECK(r.CutChains.size() == 2 && r.CutChains[0].size() + r.CutChains[1].size() == 15);
  CHECK(r.Paired && r.NoPairReason.empty());
  CHECK(m.SuturePairCount == 8 && r.Sides.Side1.size() == 8 && r.Sides.Side2.size() == 8);
  CHECK_NEAR(m.CutEdge1Length, std::sqrt(2.25 * 2.25 + 4.5 * 4.5), 1e-12); // to the apex
  CHECK_NEAR(m.CutEdge2Length, std::sqrt(2.0 * 2.0 + 4.0 * 4.0), 1e-12);   // to (6.75, −2)
  const std::vector<Point3>& x = r.Cut.Nodes;
  // Side 1 is the clockwise side (smaller x here), both from the free edge to the apex.
  auto at = [&x](int id) { return x[static_cast<std::size_t>(id)]; };
  CHECK((at(r.Sides.Side1.front()) - Point3(4.25, 0, -6)).norm() < 1e-12);
  CHECK((at(r.Sides.Side2.front()) - Point3(8.75, 0, -6)).norm() < 1e-12);
  CHECK((at(r.Sides.Side1[2]) - Point3(5, 0, -4.5)).norm() < 1e-12);
  CHECK((at(r.Sides.Side1.back()) - Point3(6.5, 0, -1.5)).norm() < 1e-12);
  CHECK((at(r.Sides.Side2.back()) - Point3(6.75, 0, -2)).norm() < 1e-12);
  // Each pair meets at its midpoint: (4.25, 0, −6) moves 2.25 mm along +x, the apex halfway
  // to (6.75, 0, −2).
  const Point3 u = r.SutureDisplacement[static_cast<std::size_t>(r.Sides.Side1.front())];
  CHECK((u - Point3(2.25, 0, 0)).norm() < 1e-12);
  const auto apex = static_cast<std::size_t>(r.Sides.Side1.back());
  CHECK((r.SutureDisplacement[apex] - Point3(0.125, 0, -0.25)).norm() < 1e-12);
  CHECK(r.CutEdge1[apex] && !r.CutEdge2[apex]);
  long onSides = 0;
  for (std::size_t p = 0; p < x.size(); ++p)
  {
    onSides += r.CutEdge1[p] + r.CutEdge2[p];
    if (!r.CutEdge1[p] && !r.CutEdge2[p])
    {
      CHECK(r.SutureDisplacement[p].norm() == 0.0);
    }
  }
  CHECK(onSides == 16);
  CHECK(m.SnappedNodeCount == 0);
  // Sets carried onto the new nodes: the two on the free edge are members, no other is.
  CHECK(r.Annulus.size() == x.size() && r.FreeEdge.size() == x.size());
  int newOnFreeEdge = 0;
  for (std::size_t p = static_cast<std::size_t>(r.Cut.InputNodeCount); p < x.size(); ++p)
  {
    CHECK(r.Annulus[p] == 0.0 || std::fabs(x[p].z()) < 1e-12);
    newOnFreeEdge += r.FreeEdge[p] != 0.0;
  }
  CHECK(newOnFreeEdge == 2);
  // Chordae: the chords of x = 5 ... 8 lost their insertion, and the branched group lost its
  // x = 5 attachment (its x = 2 one survives, the group goes all the same): 5 groups, 11 trusses.
  CHECK(r.PrunedChordaeGroups == 5 && r.PrunedElements == 11);
  const int trusses = static_cast<int>(mesh.OtherOffsets.size()) - 1;
  CHECK(static_cast<int>(r.KeptOtherElements.size()) == trusses - 11);
  std::set<int> kept(r.KeptOtherElements.begin(), r.KeptOtherElements.end());
  for (int c : { 5, 6, 7, 8 })
  {
    CHECK(!kept.count(2 * c) && !kept.count(2 * c + 1));
    CHECK(!r.KeptNode[static_cast<std::size_t>(Columns * Rows + 2 + c)]); // its middle node
  }
  for (int c : { 0, 4, 9, 12 })
  {
    CHECK(kept.count(2 * c) && kept.count(2 * c + 1));
  }
  for (int e : { 26, 27, 28 })
  {
    CHECK(!kept.count(e)); // the branched group
  }
  CHECK(r.KeptNode[static_cast<std::size_t>(Columns * Rows)] == 1); // tip 1 stays
  CHECK(m.Quality.MinimumAngle > 5.0 && m.Quality.MinimumAngle < 45.0);
}

void TestStrip()
{
  const mitral::ResectionResult r = Run(FlatLeaflet(), Strip());
  CHECK(r.Outcome == mitral::ResectionOutcome::Resected);
  const mitral::ResectionMeasures& m = r.Measures;
  std::cout << "strip: removed " << m.RemovedArea << " mm2, kept " << m.LeafletArea
            << " mm2, annulus " << m.AnnulusPerimeter << " mm, free edge " << m.FreeEdgePerimeter
            << " mm, " << m.SuturePairCount << " pairs, " << r.PrunedChordaeGroups
            << " chordae groups pruned, " << r.Pieces << " pieces\n";
  CHECK_NEAR(m.RemovedArea, 18.0, 1e-12);
  CHECK_NEAR(m.LeafletArea, 54.0, 1e-12);
  CHECK_NEAR(m.AnnulusPerimeter, 9.0, 1e-12); // the new annulus nodes carry the set
  CHECK_NEAR(m.FreeEdgePerimeter, 9.0, 1e-12);
  CHECK(r.Pieces == 2);
  CHECK(r.CutChains.size() == 2 && r.Paired);
  CHECK(m.SuturePairCount == 7);
  CHECK_NEAR(m.CutEdge1Length, 6.0, 1e-12);
  CHECK_NEAR(m.CutEdge2Length, 6.0, 1e-12);
  const std::vector<Point3>& x = r.Cut.Nodes;
  for (std::size_t k = 0; k < r.Sides.Side1.size(); ++k)
  {
    const Point3 a = x[static_cast<std::size_t>(r.Sides.Side1[k])];
    const Point3 b = x[static_cast<std::size_t>(r.Sides.Side2[k])];
    CHECK((a - Point3(4.5, 0, -6.0 + double(k))).norm() < 1e-12); // from the free edge up
    CHECK((b - Point3(7.5, 0, -6.0 + double(k))).norm() < 1e-12);
    CHECK((r.SutureDisplacement[static_cast<std::size_t>(r.Sides.Side1[k])] - Point3(1.5, 0, 0))
            .norm() < 1e-12);
  }
  CHECK(r.Annulus[static_cast<std::size_t>(r.Sides.Side1.back())] == 1.0);
  CHECK(r.FreeEdge[static_cast<std::size_t>(r.Sides.Side1.front())] == 1.0);
  CHECK(r.PrunedChordaeGroups == 4 && r.PrunedElements == 9);
}

/// The same resection, the leaflet, its chordae, its frame and the wedge moved rigidly: the same
/// figures and the same pairs.
void TestRigidMotion()
{
  const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(0.7, Point3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const Point3 shift(-31.0, 12.5, 140.0);
  auto move = [&](const Point3& p) { return Point3(rotation * p + shift); };
  mitral::ResectionInput moved = FlatLeaflet();
  for (Point3& p : moved.Nodes)
  {
    p = move(p);
  }
  moved.FrameOrigin = move(moved.FrameOrigin);
  moved.FrameAxis = rotation * moved.FrameAxis;
  std::vector<mitral::HalfSpace> region = Wedge();
  for (mitral::HalfSpace& h : region)
  {
    h.Origin = move(h.Origin);
    h.Normal = rotation * h.Normal;
  }
  const mitral::ResectionResult a = Run(FlatLeaflet(), Wedge());
  const mitral::ResectionResult b = Run(moved, region);
  CHECK(b.Outcome == mitral::ResectionOutcome::Resected);
  CHECK_NEAR(b.Measures.RemovedArea, a.Measures.RemovedArea, 1e-9);
  CHECK_NEAR(b.Measures.FreeEdgePerimeter, a.Measures.FreeEdgePerimeter, 1e-9);
  CHECK_NEAR(b.Measures.CutEdge1Length, a.Measures.CutEdge1Length, 1e-9);
  CHECK(b.Sides.Side1 == a.Sides.Side1 && b.Sides.Side2 == a.Sides.Side2);
  CHECK(b.KeptOtherElements == a.KeptOtherElements);
  CHECK((b.SutureDisplacement[static_cast<std::size_t>(a.Sides.Side1.front())] -
         rotation * a.SutureDisplacement[static_cast<std::size_t>(a.Sides.Side1.front())])
          .norm() < 1e-9);
}

void TestOutcomes()
{
  std::vector<mitral::HalfSpace> far;
  CHECK(mitral::MakeBoxResectionRegion({ 100, 0, 0 }, { 1, 1, 1 }, { 0, 0, 0 }, far, nullptr));
  CHECK(Run(FlatLeaflet(), far).Outcome == mitral::ResectionOutcome::NothingRemoved);
  std::vector<mitral::HalfSpace> all;
  CHECK(mitral::MakeBoxResectionRegion({ 6, 0, -3 }, { 40, 40, 40 }, { 0, 0, 0 }, all, nullptr));
  CHECK(Run(FlatLeaflet(), all).Outcome == mitral::ResectionOutcome::EverythingRemoved);
  mitral::ResectionInput chordaeOnly = FlatLeaflet();
  chordaeOnly.ShellOffsets = { 0 };
  chordaeOnly.ShellConnectivity.clear();
  CHECK(Run(chordaeOnly, Wedge()).Outcome == mitral::ResectionOutcome::NoShells);
  // Without the frame the sides are named about the fitted annulus plane; the annulus is one
  // straight row here, so its plane is any plane through it: the pairs stay the same.
  mitral::ResectionInput noFrame = FlatLeaflet();
  noFrame.HasFrame = false;
  const mitral::ResectionResult r = Run(noFrame, Wedge());
  CHECK(r.Paired && r.Measures.SuturePairCount == 8);
}

void TestRegions()
{
  std::vector<mitral::HalfSpace> region;
  std::string error;
  CHECK(!mitral::MakeBoxResectionRegion({ 0, 0, 0 }, { 10, 0, 10 }, { 0, 0, 0 }, region, &error));
  CHECK(region.empty());
  CHECK(error ==
        "the resection box is degenerate: BoxSize is (10, 0, 10) mm; every edge must be > 0");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(!mitral::MakeBoxResectionRegion({ 0, nan, 0 }, { 1, 1, 1 }, { 0, 0, 0 }, region, &error));
  CHECK(error == "BoxCenter, BoxSize and BoxRotation must be finite numbers");
  CHECK(!mitral::MakeWedgeResectionRegion(
    { 0, 0, 0 }, { 0, 1, 0 }, { 1, 0, 0 }, { 0, -2, 0 }, region, &error));
  CHECK(error.find("parallel or coincident") != std::string::npos);
  CHECK(!mitral::MakeWedgeResectionRegion(
    { 0, 0, 0 }, { 0, 1, 0 }, { 1, 0, 0 }, { 0, 0, 0 }, region, &error));
  CHECK(error == "Plane2Normal is the zero vector");
  CHECK(mitral::MakeWedgeResectionRegion(
    { 0, 0, 0 }, { 0, 3, 0 }, { 1, 0, 0 }, { 4, 0, 0 }, region, &error));
  CHECK(region.size() == 2 && std::fabs(region[0].Normal.norm() - 1.0) < 1e-15);
  // The value of a new node: a set member only where both ends are; other values interpolate.
  const mitral::EdgePoint quarter{ 0, 1, 0.25 };
  CHECK(mitral::ValueAtCutNode(quarter, 1.0, 0.0, true) == 0.0);
  CHECK(mitral::ValueAtCutNode(quarter, 1.0, 1.0, true) == 1.0);
  CHECK_NEAR(mitral::ValueAtCutNode(quarter, 2.0, 6.0, false), 3.0, 1e-15);
}

/// A P2 quadrangular resection of the analytic valve with its chordae (DeckTestModels): one
/// piece, equal sides, areas that add up, and whole chordae groups pruned.
void TestAnalyticValve()
{
  const mitral::FEModel model = mitraltest::ValveLike(false);
  mitral::ResectionInput mesh;
  mesh.Nodes = model.Nodes;
  for (int e = 0; e < model.GetNumberOfElements(); ++e)
  {
    const bool shell = mitral::IsLeafletKind(model.Kinds[static_cast<std::size_t>(e)]);
    std::vector<int>& connectivity = shell ? mesh.ShellConnectivity : mesh.OtherConnectivity;
    for (int k = model.Offsets[static_cast<std::size_t>(e)];
         k < model.Offsets[static_cast<std::size_t>(e) + 1];
         ++k)
    {
      connectivity.push_back(model.Connectivity[static_cast<std::size_t>(k)]);
    }
    (shell ? mesh.ShellOffsets : mesh.OtherOffsets)
      .push_back(static_cast<int>(connectivity.size()));
  }
  auto set = [&](const char* name)
  {
    std::vector<double> values(model.Nodes.size(), 0.0);
    for (int id : *mitral::FEModel::FindSet(model.NodeSets, name))
    {
      values[static_cast<std::size_t>(id)] = 1.0;
    }
    return values;
  };
  mesh.Annulus = set("ANNULUS");
  mesh.FreeEdge = set("FREE_EDGE");
  mesh.Papillary1 = set("PAPILLARY_1");
  mesh.Papillary2 = set("PAPILLARY_2");
  std::vector<mitral::HalfSpace> region;
  CHECK(
    mitral::MakeBoxResectionRegion({ -12, 0, -3 }, { 14, 8, 32 }, { 0, 0, 0 }, region, nullptr));
  const mitral::ResectionResult r = Run(mesh, region);
  CHECK(r.Outcome == mitral::ResectionOutcome::Resected);
  const mitral::ResectionMeasures& m = r.Measures;
  double total = 0.0;
  for (int e = 0; e < static_cast<int>(mesh.ShellOffsets.size()) - 1; ++e)
  {
    std::vector<Point3> corners;
    for (int k = mesh.ShellOffsets[static_cast<std::size_t>(e)];
         k < mesh.ShellOffsets[static_cast<std::size_t>(e) + 1];
         ++k)
    {
      corners.push_back(mesh.Nodes[static_cast<std::size_t>(mesh.ShellConnectivity[k])]);
    }
    total += mitral::PolygonArea(corners.data(), static_cast<int>(corners.size()));
  }
  std::cout << "analytic valve P2 box: removed " << m.RemovedArea << " of " << total << " mm2, "
            << m.SuturePairCount << " pairs, cut edges " << m.CutEdge1Length << " / "
            << m.CutEdge2Length << " mm, " << r.PrunedChordaeGroups << " chordae groups ("
            << r.PrunedElements << " trusses) pruned, " << r.Pieces << " piece(s), annulus "
            << m.AnnulusPerimeter << " mm, free edge " << m.FreeEdgePerimeter << " mm\n";
  CHECK(r.Pieces == 1 && r.Paired);
  CHECK(m.SuturePairCount >= 10 && r.Sides.Side1.size() == r.Sides.Side2.size());
  // Snapping moves nodes within their elements' plane only approximately: the areas add up to
  // a part in 10^4.
  CHECK_NEAR(m.RemovedArea + m.LeafletArea, total, 1e-4 * total);
  CHECK(m.RemovedArea > 0.05 * total && m.RemovedArea < 0.2 * total);
  // Both sides reach from the free edge to the annulus.
  for (const std::vector<int>* side : { &r.Sides.Side1, &r.Sides.Side2 })
  {
    CHECK(r.FreeEdge[static_cast<std::size_t>(side->front())] != 0.0);
    CHECK(r.Annulus[static_cast<std::size_t>(side->back())] != 0.0);
  }
  // Chordae: 6 trusses a chord; every kept truss on kept nodes; no kept truss shares an interior
  // chord node with a pruned one (groups go whole).
  CHECK(r.PrunedChordaeGroups > 0 && r.PrunedElements % 6 == 0);
  const int trusses = static_cast<int>(mesh.OtherOffsets.size()) - 1;
  CHECK(static_cast<int>(r.KeptOtherElements.size()) + r.PrunedElements == trusses);
  std::vector<char> leaflet(mesh.Nodes.size(), 0);
  for (int id : mesh.ShellConnectivity)
  {
    leaflet[static_cast<std::size_t>(id)] = 1;
  }
  std::vector<char> keptTruss(static_cast<std::size_t>(trusses), 0);
  std::vector<char> onKept(mesh.Nodes.size(), 0);
  for (int e : r.KeptOtherElements)
  {
    keptTruss[static_cast<std::size_t>(e)] = 1;
    for (int k = 2 * e; k < 2 * e + 2; ++k)
    {
      const auto id = static_cast<std::size_t>(mesh.OtherConnectivity[static_cast<std::size_t>(k)]);
      CHECK(r.KeptNode[id]);
      onKept[id] = 1;
    }
  }
  long shared = 0;
  for (int e = 0; e < trusses; ++e)
  {
    for (int k = 2 * e; !keptTruss[static_cast<std::size_t>(e)] && k < 2 * e + 2; ++k)
    {
      const auto id = static_cast<std::size_t>(mesh.OtherConnectivity[static_cast<std::size_t>(k)]);
      shared +=
        onKept[id] && !leaflet[id] && mesh.Papillary1[id] == 0.0 && mesh.Papillary2[id] == 0.0;
    }
  }
  CHECK(shared == 0);
}
}

/// Two sides of a cut from the free edge (z = 0) to z = 6, each with 7 nodes, but side 2 runs a
/// node ahead from z = 0.4 to 4: paired in order, four pairs join nodes a whole millimetre
/// apart; aligned, side 1 gets a node at z = 0.4 and side 2 one at z = 5, and every one of the 8
/// pairs joins two nodes at the same height.
void TestAlignedSides()
{
  const std::vector<double> z1 = { 0, 1, 2, 3, 4, 5, 6 };
  const std::vector<double> z2 = { 0, 0.4, 1, 2, 3, 4, 6 };
  mitral::SurfaceCut cut;
  mitral::SutureSides sides;
  for (int side = 0; side < 2; ++side)
  {
    const std::vector<double>& z = side == 0 ? z1 : z2;
    const double x = side == 0 ? 0.0 : 2.0;
    const double outside = side == 0 ? -1.0 : 3.0;
    std::vector<int>& ids = side == 0 ? sides.Side1 : sides.Side2;
    const int first = static_cast<int>(cut.Nodes.size());
    for (const double h : z)
    {
      ids.push_back(static_cast<int>(cut.Nodes.size()));
      cut.Nodes.emplace_back(x, 0.0, -h);
      cut.Nodes.emplace_back(outside, 0.0, -h);
    }
    for (int k = 0; k + 1 < static_cast<int>(z.size()); ++k)
    {
      const int a = first + 2 * k, b = a + 2;
      cut.Kept.push_back({ k, true, { a, b, a + 1 } });
      cut.Kept.push_back({ k, true, { b, b + 1, a + 1 } });
    }
  }
  cut.InputNodeCount = static_cast<int>(cut.Nodes.size());
  cut.OnPlane.assign(cut.Nodes.size(), 1u);
  mitral::SurfaceCut inOrder = cut;
  mitral::SutureSides same = sides;
  mitral::EqualizeSutureSides(same, inOrder); // equal counts: paired in order
  double worstInOrder = 0.0;
  for (std::size_t k = 0; k < same.Side1.size(); ++k)
  {
    worstInOrder = std::max(worstInOrder,
                            std::fabs(inOrder.Nodes[same.Side1[k]].z() - inOrder.Nodes[same.Side2[k]].z()));
  }
  mitral::AlignSutureSides(sides, cut);
  CHECK(sides.Side1.size() == 8 && sides.Side2.size() == 8);
  double worst = 0.0;
  for (std::size_t k = 0; k < sides.Side1.size() && k < sides.Side2.size(); ++k)
  {
    worst = std::max(worst,
                     std::fabs(cut.Nodes[sides.Side1[k]].z() - cut.Nodes[sides.Side2[k]].z()));
  }
  std::cout << "aligned sides: " << sides.Side1.size() << " pairs, worst height difference "
            << worst << " mm (in order: " << same.Side1.size() << " pairs, " << worstInOrder
            << " mm)\n";
  CHECK(worst < 1e-12);
  CHECK_NEAR(worstInOrder, 1.0, 1e-12);
  // The two new nodes, each on its own side's edge, split the faces there.
  CHECK(cut.Nodes.size() == 30 && cut.NewNodes.size() == 2 && cut.Kept.size() == 26);
  CHECK_NEAR(cut.Nodes[sides.Side1[1]].z(), -0.4, 1e-12);
  CHECK_NEAR(cut.Nodes[sides.Side2[6]].z(), -5.0, 1e-12);
  // Sides that already correspond keep their pairs, in order, and get no node.
  mitral::SutureSides plain;
  plain.Side1 = { 0, 2, 4, 6, 8, 10, 12 };
  plain.Side2 = plain.Side1;
  mitral::AlignSutureSides(plain, cut);
  CHECK(plain.Side1.size() == 7 && cut.Nodes.size() == 30);
}

int main()
{
  TestWedge();
  TestAlignedSides();
  TestStrip();
  TestRigidMotion();
  TestOutcomes();
  TestRegions();
  TestAnalyticValve();
  return mitraltest::Finish("TestResection");
}
