// SPDX-License-Identifier: BSD-3-Clause
// mitral::CutSurface when the cutting planes pass exactly through nodes: on a flat grid of unit
// quads, a strip whose planes run along two node columns and a wedge whose planes run along two
// node diagonals. The nodes on a plane are kept and marked as on it, no edge is split at them
// (no zero-length new node), and they bound the cut edge that the suture pairs are made from;
// the same within the tolerance once the grid and the planes are moved rigidly.
#include "FlatLeafletGrid.h"
#include "Resection.h"
#include "ShellTopology.h"
#include "SuturePairing.h"
#include "TestHarness.h"

#include <cmath>
#include <iostream>

using mitral::Point3;

namespace
{
using flatleaflet::Columns;
using flatleaflet::NodeId;
using flatleaflet::Rows;

/// The wedge between the diagonals x − z = 8 and x + z = 4 below their meeting node (6, 0, −2):
/// it removes x − z > 8 and x + z < 4, a triangle 8 mm wide on the free edge, 4 mm high, 16 mm².
/// Each plane runs through five nodes.
std::vector<mitral::HalfSpace> DiagonalWedge()
{
  std::vector<mitral::HalfSpace> region;
  std::string error;
  CHECK(mitral::MakeWedgeResectionRegion(
    { 6, 0, -2 }, { 1, 0, -1 }, { 6, 0, -2 }, { -1, 0, -1 }, region, &error));
  CHECK(region.size() == 2);
  return region;
}

/// The strip 4 < x < 8 over the whole height: its side planes run along node columns 4 and 8.
std::vector<mitral::HalfSpace> ColumnStrip()
{
  std::vector<mitral::HalfSpace> region;
  CHECK(mitral::MakeBoxResectionRegion({ 6, 0, -3 }, { 4, 2, 10 }, { 0, 0, 0 }, region, nullptr));
  return region;
}

mitral::ResectionResult Run(const mitral::ResectionInput& mesh,
                            const std::vector<mitral::HalfSpace>& region,
                            double snapFraction)
{
  mitral::ResectionOptions options;
  options.Region = region;
  options.SnapFraction = snapFraction;
  return mitral::Resect(mesh, options);
}

double KeptArea(const mitral::SurfaceCut& cut, const std::vector<mitral::CutFace>& faces)
{
  double area = 0.0;
  for (const mitral::CutFace& face : faces)
  {
    std::vector<Point3> corners;
    for (int id : face.Nodes)
    {
      corners.push_back(cut.Nodes[static_cast<std::size_t>(id)]);
    }
    area += mitral::PolygonArea(corners.data(), static_cast<int>(corners.size()));
  }
  return area;
}

/// The wedge along the diagonals, with or without snapping (nothing to snap: no edge is crossed
/// between its nodes), on the grid as given or moved by @p move.
void CheckDiagonalWedge(double snapFraction, const Eigen::Isometry3d& move)
{
  mitral::ResectionInput mesh = flatleaflet::Shell();
  for (Point3& p : mesh.Nodes)
  {
    p = move * p;
  }
  mesh.FrameOrigin = move * mesh.FrameOrigin;
  mesh.FrameAxis = move.linear() * mesh.FrameAxis;
  std::vector<mitral::HalfSpace> region = DiagonalWedge();
  for (mitral::HalfSpace& h : region)
  {
    h.Origin = move * h.Origin;
    h.Normal = move.linear() * h.Normal;
  }
  const mitral::SurfaceCut cut =
    mitral::CutSurface(mesh.Nodes, mesh.ShellOffsets, mesh.ShellConnectivity, region, snapFraction);
  const mitral::ResectionResult r = Run(mesh, region, snapFraction);
  CHECK(r.Outcome == mitral::ResectionOutcome::Resected);
  const mitral::ResectionMeasures& m = r.Measures;
  std::cout << "diagonal wedge (snap " << snapFraction << "): " << cut.NewNodes.size()
            << " new nodes, removed " << m.RemovedArea << " mm2, " << r.CutChains.size()
            << " cut chain(s), " << m.SuturePairCount << " pairs, cut edges " << m.CutEdge1Length
            << " / " << m.CutEdge2Length << " mm\n";
  // The planes cross no edge between nodes: nothing new, nothing moved.
  CHECK(cut.NewNodes.empty() && cut.SnappedNodes.empty() && m.SnappedNodeCount == 0);
  CHECK(cut.Nodes.size() == mesh.Nodes.size());
  for (std::size_t p = 0; p < mesh.Nodes.size(); ++p)
  {
    CHECK(cut.Nodes[p] == mesh.Nodes[p]);
  }
  // The nodes of each diagonal, and only they, lie on its plane; the apex on both.
  for (int c = 0; c < Columns; ++c)
  {
    for (int r0 = 0; r0 < Rows; ++r0)
    {
      const unsigned expected =
        (c + r0 == 8 && r0 >= 2 ? 1u : 0u) | (c - r0 == 4 && r0 >= 2 ? 2u : 0u);
      CHECK(cut.OnPlane[static_cast<std::size_t>(NodeId(c, r0))] == expected);
    }
  }
  CHECK_NEAR(m.RemovedArea, 16.0, 1e-9);
  CHECK_NEAR(m.LeafletArea, 72.0 - 16.0, 1e-9);
  CHECK_NEAR(KeptArea(cut, cut.Kept), 56.0, 1e-9);
  CHECK_NEAR(m.FreeEdgePerimeter, 2.0 + 2.0, 1e-9); // x = 0 ... 2 and 10 ... 12
  // The cut edge: both diagonals, one chain through the apex node; the suture pairs their nodes
  // across the wedge's axis x = 6, from the free edge up (the apex ends both sides).
  CHECK(r.CutChains.size() == 1 && r.CutChains[0].size() == 9);
  CHECK(r.Paired && r.NoPairReason.empty());
  CHECK(r.Sides.Side1.size() == 5 && r.Sides.Side2.size() == 5 && m.SuturePairCount == 5);
  CHECK(r.Sides.Side1.back() == NodeId(6, 2) && r.Sides.Side2.back() == NodeId(6, 2));
  CHECK_NEAR(m.CutEdge1Length, 4.0 * std::sqrt(2.0), 1e-9);
  CHECK_NEAR(m.CutEdge2Length, 4.0 * std::sqrt(2.0), 1e-9);
  const Eigen::Isometry3d back = move.inverse();
  for (std::size_t k = 0; k < 4 && k < r.Sides.Side1.size() && k < r.Sides.Side2.size(); ++k)
  {
    const Point3 a = back * r.Cut.Nodes[static_cast<std::size_t>(r.Sides.Side1[k])];
    const Point3 b = back * r.Cut.Nodes[static_cast<std::size_t>(r.Sides.Side2[k])];
    CHECK(std::fabs(a.z() - b.z()) < 1e-9 && std::fabs(a.x() + b.x() - 12.0) < 1e-9);
    CHECK(std::fabs(a.z() - (-6.0 + double(k))) < 1e-9);
  }
}

void TestDiagonalWedge()
{
  CheckDiagonalWedge(0.0, Eigen::Isometry3d::Identity());
  CheckDiagonalWedge(0.2, Eigen::Isometry3d::Identity());
  Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
  move.rotate(Eigen::AngleAxisd(0.7, Point3(0.3, -0.5, 0.8).normalized()));
  move.pretranslate(Point3(-31.0, 12.5, 140.0));
  CheckDiagonalWedge(0.0, move);
}

void TestColumnStrip()
{
  const mitral::ResectionInput mesh = flatleaflet::Shell();
  const mitral::ResectionResult r = Run(mesh, ColumnStrip(), 0.0);
  CHECK(r.Outcome == mitral::ResectionOutcome::Resected);
  const mitral::SurfaceCut& cut = r.Cut;
  const mitral::ResectionMeasures& m = r.Measures;
  std::cout << "column strip: " << cut.NewNodes.size() << " new nodes, removed " << m.RemovedArea
            << " mm2, " << m.SuturePairCount << " pairs, " << r.Pieces << " pieces\n";
  // Whole quads go or stay; the columns x = 4 and x = 8 stay, on the cut.
  CHECK(cut.NewNodes.empty());
  CHECK(cut.Kept.size() == 48 && cut.Removed.size() == 24);
  for (const mitral::CutFace& face : cut.Kept)
  {
    CHECK(face.Original && face.Nodes.size() == 4);
  }
  for (int r0 = 0; r0 < Rows; ++r0)
  {
    CHECK(cut.OnPlane[static_cast<std::size_t>(NodeId(4, r0))] == 1u);
    CHECK(cut.OnPlane[static_cast<std::size_t>(NodeId(8, r0))] == 2u);
    CHECK(r.KeptNode[static_cast<std::size_t>(NodeId(4, r0))] &&
          r.KeptNode[static_cast<std::size_t>(NodeId(8, r0))]);
    CHECK(!r.KeptNode[static_cast<std::size_t>(NodeId(6, r0))]);
  }
  CHECK_NEAR(m.RemovedArea, 24.0, 1e-12);
  CHECK(r.Pieces == 2 && r.CutChains.size() == 2 && r.Paired);
  CHECK(m.SuturePairCount == 7);
  CHECK_NEAR(m.CutEdge1Length, 6.0, 1e-12);
  CHECK_NEAR(m.CutEdge2Length, 6.0, 1e-12);
  for (std::size_t k = 0; k < r.Sides.Side1.size(); ++k)
  {
    CHECK(r.Sides.Side1[k] == NodeId(4, Rows - 1 - static_cast<int>(k)));
    CHECK(r.Sides.Side2[k] == NodeId(8, Rows - 1 - static_cast<int>(k)));
    CHECK(
      (r.SutureDisplacement[static_cast<std::size_t>(r.Sides.Side1[k])] - Point3(2, 0, 0)).norm() <
      1e-12);
  }
}

/// A node 1e-12 mm off a plane counts as on it; one 1e-3 mm off does not, and is snapped or cut.
void TestTolerance()
{
  std::vector<mitral::HalfSpace> region = ColumnStrip();
  region[0].Origin.x() += 1e-12;
  const mitral::ResectionResult near = Run(flatleaflet::Shell(), region, 0.0);
  CHECK(near.Cut.NewNodes.empty() && near.Measures.SuturePairCount == 7);
  region[0].Origin.x() = 4.0 + 1e-3;
  const mitral::ResectionResult cut = Run(flatleaflet::Shell(), region, 0.0);
  CHECK(cut.Cut.NewNodes.size() == 7); // one on each edge of row r crossing x = 4.001
  CHECK(cut.Cut.OnPlane[static_cast<std::size_t>(NodeId(4, 0))] == 0u);
  const mitral::ResectionResult snapped = Run(flatleaflet::Shell(), region, 0.2);
  CHECK(snapped.Cut.NewNodes.empty() && snapped.Measures.SnappedNodeCount == 7);
}

/// Elements that may not be removed stay whole even inside the region, and the mesh stays
/// conforming: the strip 4.5 < x < 7.5 with only the rows below z = −3 removable takes a 3 × 3 mm
/// notch out of the free edge, and the kept elements above it take the new nodes on their edges.
void TestRemovable()
{
  const mitral::ResectionInput mesh = flatleaflet::Shell();
  std::vector<mitral::HalfSpace> region;
  CHECK(mitral::MakeBoxResectionRegion({ 6, 0, -3 }, { 3, 2, 10 }, { 0, 0, 0 }, region, nullptr));
  std::vector<char> removable;
  for (int c = 0; c + 1 < Columns; ++c)
  {
    for (int r = 0; r + 1 < Rows; ++r)
    {
      removable.push_back(r >= 3);
    }
  }
  const mitral::SurfaceCut cut = mitral::CutSurface(
    mesh.Nodes, mesh.ShellOffsets, mesh.ShellConnectivity, region, 0.0, removable);
  const double removedArea = KeptArea(cut, cut.Removed);
  std::vector<std::vector<int>> kept;
  for (const mitral::CutFace& face : cut.Kept)
  {
    kept.push_back(face.Nodes);
  }
  const double boundary =
    mitral::ShellTopology::Length(mitral::ShellTopology(kept).BoundaryEdges(), cut.Nodes);
  std::cout << "removable rows only: removed " << removedArea << " mm2, kept boundary " << boundary
            << " mm\n";
  CHECK_NEAR(removedArea, 9.0, 1e-9);
  CHECK_NEAR(KeptArea(cut, cut.Kept), 72.0 - 9.0, 1e-9);
  // The outer boundary (36 mm) less the notch's 3 mm of free edge, plus its three 3 mm sides:
  // no edge of a kept element is left beside the split edges of its removable neighbours.
  CHECK_NEAR(boundary, 36.0 - 3.0 + 9.0, 1e-9);
  for (const mitral::CutFace& face : cut.Removed)
  {
    CHECK(removable[static_cast<std::size_t>(face.Parent)]);
  }
}
}

int main()
{
  TestDiagonalWedge();
  TestColumnStrip();
  TestTolerance();
  TestRemovable();
  return mitraltest::Finish("TestSurfaceCut");
}
