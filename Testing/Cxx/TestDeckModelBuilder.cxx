// SPDX-License-Identifier: BSD-3-Clause
// mitral::BuildDeckModel, the core MakeDeckModel reads a mesh's arrays with: a small valve of
// two quads, a triangle and two chordae trusses with its sets, material axes and motions;
// ghost cells; motions that move no node; and bad input (a cell type a deck does not hold, a
// point id out of range, the wrong corner count, arrays of the wrong length).
#include "DeckModelBuilder.h"
#include "TestHarness.h"

#include <string>
#include <vector>

using mitral::Point3;

namespace
{
/// Six leaflet nodes in two rows (0-2 annulus, 3-5 free edge) and a papillary tip (6): the quad
/// 0-3-4-1, the triangles 1-4-5 and 1-5-2, then the trusses 3-6 and 5-6.
mitral::DeckModelInput SmallValve()
{
  mitral::DeckModelInput input;
  for (int r = 0; r < 2; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      input.Points.emplace_back(c, 0.0, -r);
    }
  }
  input.Points.emplace_back(1.0, -1.0, -10.0);
  input.AddCell(mitral::DeckQuad, { 0, 3, 4, 1 });
  input.AddCell(mitral::DeckTriangle, { 1, 4, 5 });
  input.AddCell(mitral::DeckTriangle, { 1, 5, 2 });
  input.AddCell(mitral::DeckLine, { 3, 6 });
  input.AddCell(mitral::DeckLine, { 5, 6 });
  // Sets in the order the filters add them; POSTERIOR comes before ANTERIOR here on purpose.
  input.NodeSets.push_back({ "ANNULUS", { 1, 1, 1, 0, 0, 0, 0 } });
  input.NodeSets.push_back({ "FREE_EDGE", { 0, 0, 0, 1, 1, 1, 0 } });
  input.NodeSets.push_back({ "PAPILLARY_1", { 0, 0, 0, 0, 0, 0, 1 } });
  input.ElementSets.push_back({ "POSTERIOR", { 0, 1, 1, 0, 0 } });
  input.ElementSets.push_back({ "ANTERIOR", { 1, 0, 0, 0, 0 } });
  input.ElementSets.push_back({ "CHORDAE_MAIN", { 0, 0, 0, 1, 1 } });
  input.CellVectors.push_back(
    { mitral::FiberDirectionArray,
      { Point3::UnitX(), Point3::UnitX(), Point3::UnitX(), Point3::Zero(), Point3::Zero() } });
  input.CellVectors.push_back(
    { mitral::CrossFiberDirectionArray,
      { -Point3::UnitZ(), -Point3::UnitZ(), -Point3::UnitZ(), Point3::Zero(), Point3::Zero() } });
  input.CellVectors.push_back({ "Normals", std::vector<Point3>(5, Point3::UnitY()) });
  return input;
}

void TestSmallValve()
{
  mitral::DeckModelInput input = SmallValve();
  // The suture brings node 3 and node 5 together; the ring moves no node (passed through).
  std::vector<Point3> suture(7, Point3::Zero());
  suture[3] = Point3(1.0, 0.0, 0.0);
  suture[5] = Point3(-1.0, 0.0, 0.0);
  input.PointVectors.push_back({ "SutureDisplacement", suture });
  input.PointVectors.push_back({ "AnnulusDisplacement", std::vector<Point3>(7, Point3::Zero()) });
  input.NeochordModulus = 30.0;
  input.NeochordDiameter = 0.4;
  mitral::FEModel model;
  std::string error;
  CHECK(mitral::BuildDeckModel(input, model, &error));
  CHECK(error.empty());
  CHECK(model.GetNumberOfNodes() == 7 && model.GetNumberOfElements() == 5);
  CHECK((model.Nodes[6] - Point3(1.0, -1.0, -10.0)).norm() == 0.0);
  CHECK(model.Kinds == std::vector<mitral::ElementKind>({ mitral::ElementKind::Quad,
                                                          mitral::ElementKind::Triangle,
                                                          mitral::ElementKind::Triangle,
                                                          mitral::ElementKind::Truss,
                                                          mitral::ElementKind::Truss }));
  CHECK(model.Offsets == std::vector<int>({ 0, 4, 7, 10, 12, 14 }));
  CHECK(model.Connectivity == std::vector<int>({ 0, 3, 4, 1, 1, 4, 5, 1, 5, 2, 3, 6, 5, 6 }));
  // Sets: members in id order, in the arrays' order.
  CHECK(model.NodeSets.size() == 3 && model.NodeSets[0].first == "ANNULUS" &&
        model.NodeSets[1].first == "FREE_EDGE" && model.NodeSets[2].first == "PAPILLARY_1");
  CHECK(model.NodeSets[0].second == std::vector<int>({ 0, 1, 2 }));
  CHECK(model.NodeSets[1].second == std::vector<int>({ 3, 4, 5 }));
  CHECK(model.NodeSets[2].second == std::vector<int>({ 6 }));
  CHECK(model.ElementSets.size() == 3 && model.ElementSets[0].first == "POSTERIOR" &&
        model.ElementSets[1].first == "ANTERIOR");
  CHECK(model.ElementSets[0].second == std::vector<int>({ 1, 2 }));
  CHECK(model.ElementSets[1].second == std::vector<int>({ 0 }));
  CHECK(model.ElementSets[2].second == std::vector<int>({ 3, 4 }));
  // Material axes per element; other cell vectors are not read.
  CHECK(model.FiberDirection.size() == 5 && model.CrossFiberDirection.size() == 5);
  CHECK(model.FiberDirection[2] == Point3::UnitX() && model.FiberDirection[4] == Point3::Zero());
  CHECK(model.CrossFiberDirection[0] == -Point3::UnitZ());
  // The suture moves nodes: kept whole; the ring moves none: no ring.
  CHECK(model.SutureDisplacement.size() == 7);
  CHECK(model.SutureDisplacement[3] == Point3(1.0, 0.0, 0.0));
  CHECK(model.SutureDisplacement[0] == Point3::Zero());
  CHECK(model.AnnulusDisplacement.empty() && model.StitchDisplacement.empty());
  CHECK(model.NeochordModulus == 30.0 && model.NeochordDiameter == 0.4);
  CHECK(!model.HasLandmarks);
}

void TestMotionsThatMoveNothing()
{
  mitral::DeckModelInput input = SmallValve();
  input.PointVectors.push_back({ "SutureDisplacement", std::vector<Point3>(7, Point3::Zero()) });
  std::vector<Point3> stitch(7, Point3::Zero());
  stitch[4] = Point3(0.0, 0.0, 1e-100); // any motion at all counts
  input.PointVectors.push_back({ "StitchDisplacement", stitch });
  mitral::FEModel model;
  CHECK(mitral::BuildDeckModel(input, model, nullptr));
  CHECK(model.SutureDisplacement.empty());
  CHECK(model.StitchDisplacement.size() == 7 && model.StitchDisplacement[4].z() == 1e-100);
  // Without material axes there are none.
  input.CellVectors.clear();
  CHECK(mitral::BuildDeckModel(input, model, nullptr));
  CHECK(model.FiberDirection.empty() && model.CrossFiberDirection.empty());
}

void TestGhostCells()
{
  // Cell 1 (the first triangle) is a ghost copy: left out, and the cell arrays skip its row.
  mitral::DeckModelInput input = SmallValve();
  input.DuplicateCells = { 0, 1, 0, 0, 0 };
  mitral::FEModel model;
  CHECK(mitral::BuildDeckModel(input, model, nullptr));
  CHECK(model.GetNumberOfElements() == 4);
  CHECK(model.Connectivity == std::vector<int>({ 0, 3, 4, 1, 1, 5, 2, 3, 6, 5, 6 }));
  CHECK(model.ElementSets[0].second == std::vector<int>({ 1 })); // POSTERIOR: the second triangle
  CHECK(model.ElementSets[2].second == std::vector<int>({ 2, 3 }));
  CHECK(model.FiberDirection.size() == 4 && model.FiberDirection[2] == Point3::Zero());
  CHECK(model.GetNumberOfNodes() == 7); // every point stays a node
}

/// BuildDeckModel refuses @p input with a message containing @p expected and an empty model.
void CheckRefused(const mitral::DeckModelInput& input, const std::string& expected)
{
  mitral::FEModel model;
  model.Nodes.assign(3, Point3::Zero());
  std::string error;
  CHECK(!mitral::BuildDeckModel(input, model, &error));
  CHECK(model.Nodes.empty() && model.Kinds.empty() && model.NodeSets.empty());
  if (error.find(expected) == std::string::npos)
  {
    std::cerr << "expected \"" << expected << "\" in \"" << error << "\"\n";
    CHECK(false);
  }
  CHECK(!mitral::BuildDeckModel(input, model, nullptr)); // no message asked for: still refused
}

void TestBadInput()
{
  mitral::DeckModelInput polygon = SmallValve();
  polygon.CellTypes[2] = 7;
  CheckRefused(polygon,
               "cell 2 is a vtkPolygon (VTK type 7); a deck holds triangles (S3R), "
               "quads (S4R) and lines (T3D2) only");
  mitral::DeckModelInput unknown = SmallValve();
  unknown.CellTypes[0] = 1000;
  CheckRefused(unknown, "cell 0 is a cell (VTK type 1000)");
  mitral::DeckModelInput outOfRange = SmallValve();
  outOfRange.CellConnectivity[12] = 7;
  CheckRefused(outOfRange, "cell 4 uses point id 7; the mesh has 7 points (ids 0 to 6)");
  mitral::DeckModelInput negative = SmallValve();
  negative.CellConnectivity[0] = -1;
  CheckRefused(negative, "cell 0 uses point id -1");
  mitral::DeckModelInput corners = SmallValve();
  corners.CellTypes[1] = mitral::DeckQuad;
  CheckRefused(corners, "cell 1 is a vtkQuad with 3 corners; it needs 4");
  mitral::DeckModelInput offsets = SmallValve();
  offsets.CellOffsets.pop_back();
  CheckRefused(offsets, "the cells' 5 offsets do not describe 5 cells over 14 point ids");
  mitral::DeckModelInput shortSet = SmallValve();
  shortSet.NodeSets[1].Members.pop_back();
  CheckRefused(shortSet, "the set array NSET_FREE_EDGE has 6 values for 7 points");
  mitral::DeckModelInput longSet = SmallValve();
  longSet.ElementSets[2].Members.push_back(1);
  CheckRefused(longSet, "the set array ELSET_CHORDAE_MAIN has 6 values for 5 cells");
  mitral::DeckModelInput shortFibre = SmallValve();
  shortFibre.CellVectors[0].Values.pop_back();
  CheckRefused(shortFibre, "the array FiberDirection has 4 vectors for 5 cells");
  mitral::DeckModelInput shortMotion = SmallValve();
  shortMotion.PointVectors.push_back(
    { "AnnulusDisplacement", std::vector<Point3>(6, Point3::UnitX()) });
  CheckRefused(shortMotion, "the array AnnulusDisplacement has 6 vectors for 7 points");
  mitral::DeckModelInput ghosts = SmallValve();
  ghosts.DuplicateCells = { 0, 0 };
  CheckRefused(ghosts, "the ghost-cell flags have 2 values for 5 cells");
  // A ghost cell of a type a deck does not hold is not written, so it is no error.
  mitral::DeckModelInput ghostPolygon = polygon;
  ghostPolygon.DuplicateCells = { 0, 0, 1, 0, 0 };
  mitral::FEModel model;
  CHECK(mitral::BuildDeckModel(ghostPolygon, model, nullptr) && model.GetNumberOfElements() == 4);
}

void TestEmptyMesh()
{
  mitral::DeckModelInput input;
  input.Points = { Point3::Zero(), Point3::UnitX() };
  input.NodeSets.push_back({ "ANNULUS", { 0, 1 } });
  mitral::FEModel model;
  CHECK(mitral::BuildDeckModel(input, model, nullptr));
  CHECK(model.GetNumberOfNodes() == 2 && model.GetNumberOfElements() == 0);
  CHECK(model.Offsets == std::vector<int>({ 0 }));
  CHECK(model.NodeSets.size() == 1 && model.NodeSets[0].second == std::vector<int>({ 1 }));
}
}

int main()
{
  TestSmallValve();
  TestMotionsThatMoveNothing();
  TestGhostCells();
  TestBadInput();
  TestEmptyMesh();
  return mitraltest::Finish("TestDeckModelBuilder");
}
