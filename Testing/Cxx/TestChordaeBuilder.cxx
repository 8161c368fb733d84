// SPDX-License-Identifier: BSD-3-Clause
// mitral::AddChordae, the chordae step vtkChordaeGenerator runs, on an analytic funnel valve:
// chord counts, tips at the documented rule, the frame carried or derived, a rigid motion,
// replacement of earlier chordae, the crossing count and the refusals.
#include "ChordaeBuilder.h"
#include "TestHarness.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

using namespace mitral;

namespace
{
constexpr int Columns = 36; // 10 degrees apart, column 0 at theta = 0
constexpr int Rows = 5;
constexpr double AnnulusRadius = 15.0;
constexpr double FreeEdgeRadius = 9.0;
constexpr double Depth = 10.0; // free edge below the annulus plane, mm

/// A funnel: annulus (row 0) a circle of 15 mm in z = 0, free edge (last row) one of 9 mm at
/// z = -10, quads between. The anterior leaflet spans theta in (-60, 60) degrees.
ChordaeInput Funnel(const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity())
{
  ChordaeInput mesh;
  for (int c = 0; c < Columns; ++c)
  {
    const double theta = 2.0 * Pi * c / Columns;
    for (int r = 0; r < Rows; ++r)
    {
      const double s = static_cast<double>(r) / (Rows - 1);
      const double radius = AnnulusRadius + s * (FreeEdgeRadius - AnnulusRadius);
      mesh.Nodes.push_back(pose *
                           Point3(radius * std::cos(theta), radius * std::sin(theta), -Depth * s));
      mesh.Annulus.push_back(r == 0);
      mesh.FreeEdge.push_back(r == Rows - 1);
    }
  }
  for (int c = 0; c < Columns; ++c)
  {
    const int next = (c + 1) % Columns;
    for (int r = 0; r + 1 < Rows; ++r)
    {
      mesh.AddCell({ c * Rows + r, c * Rows + r + 1, next * Rows + r + 1, next * Rows + r }, true);
      const double middle = WrapDegrees(10.0 * c + 5.0);
      mesh.Anterior.push_back(middle < 60.0 || middle > 300.0);
    }
  }
  return mesh;
}

ValveLandmarks CarriedFrame(const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity())
{
  ValveLandmarks landmarks;
  landmarks.Frame.Origin = pose.translation();
  landmarks.Frame.Axes = pose.linear().transpose(); // rows: the moved x, y, z
  landmarks.CommissureAngles = { 60.0, 300.0 };
  landmarks.AnteriorArcDegrees = 120.0;
  landmarks.CommissuresDetected = true;
  return landmarks;
}

ChordaeParameters Automatic()
{
  ChordaeParameters parameters;
  parameters.AutoPlacePapillaryMuscles = true;
  return parameters;
}

/// Mean distance from tip @p k to the free-edge nodes it serves (those on its side of the
/// plane between the commissures, y = 0 of the valve frame, that plane included).
double MeanServedDistance(const ChordaeInput& mesh,
                          const Point3& tip,
                          int k,
                          const ValveFrame& frame)
{
  double sum = 0.0;
  int count = 0;
  for (std::size_t p = 0; p < mesh.Nodes.size(); ++p)
  {
    const double y = frame.ToValve(mesh.Nodes[p]).y();
    if (mesh.FreeEdge[p] && (k == 0 ? y >= -1e-9 : y <= 1e-9))
    {
      sum += (mesh.Nodes[p] - tip).norm();
      ++count;
    }
  }
  return sum / count;
}

void TestCountsAndTips()
{
  ChordaeInput mesh = Funnel();
  mesh.Carried = CarriedFrame();
  int reports = 0;
  double last = 0.0;
  const ChordaeResult result =
    AddChordae(mesh, Automatic(), [&](double done) { ++reports, last = done; });
  CHECK(result.Ok());
  CHECK(reports == 3 && last == 0.7);
  // 36 free-edge nodes in one closed piece, runs of 5: 7 runs and a last run of one node.
  CHECK(result.Figures.ChordCount == 36);
  CHECK(result.Figures.MainChordCount == 8);
  CHECK(result.Figures.SubChordCount == 28);
  CHECK(result.Figures.CrossingChordCount == 0);
  CHECK(result.Warnings.empty());
  CHECK(result.Elements.size() == 36u * 6u && result.MainElement.size() == 36u * 6u);
  CHECK(result.Chordae.NewNodes.size() == 2u + 36u * 5u);
  CHECK(result.Nodes.size() == mesh.Nodes.size() && result.KeptCells.size() == 144u);
  CHECK(result.NodeMap[17] == 17);
  // Tip k: at 60 % of the commissure radius toward its commissure (60 or 300 degrees) and 30 %
  // of the posterior radius (15 mm) toward the posterior: x = 0.6 * 15 cos 60 - 0.3 * 15 = 0,
  // y = +-0.6 * 15 sin 60; deep enough for a mean distance of 22 mm to the nodes it serves.
  const double y = 0.6 * AnnulusRadius * std::sin(Pi / 3.0);
  std::cout << "funnel tips: (" << result.Parameters.PapillaryTips[0].transpose() << "), ("
            << result.Parameters.PapillaryTips[1].transpose() << ")\n";
  for (int k = 0; k < 2; ++k)
  {
    const Point3 tip = result.Parameters.PapillaryTips[static_cast<std::size_t>(k)];
    CHECK_NEAR(tip.x(), 0.0, 1e-9);
    CHECK_NEAR(tip.y(), k == 0 ? y : -y, 1e-9);
    CHECK(tip.z() < -Depth);
    CHECK_NEAR(MeanServedDistance(mesh, tip, k, result.Landmarks.Frame), 22.0, 1e-6);
    const int node = result.Chordae.TipNodes[static_cast<std::size_t>(k)];
    CHECK(
      (result.Chordae.NewNodes[static_cast<std::size_t>(node) - mesh.Nodes.size()] - tip).norm() ==
      0.0);
  }
  // The commissure points of the carried frame are the annulus points at 60 and 300 degrees.
  CHECK_NEAR((result.Landmarks.CommissurePoints[0] -
              Point3(AnnulusRadius * 0.5, AnnulusRadius * std::sin(Pi / 3.0), 0.0))
               .norm(),
             0.0,
             1e-9);
  // Every free-edge node gets exactly one chord; main chords end on the tip of their side.
  std::vector<int> served(mesh.Nodes.size(), 0);
  for (const Chord& chord : result.Chordae.Chords)
  {
    ++served[static_cast<std::size_t>(chord.Main ? chord.Nodes.front() : chord.Nodes.back())];
    if (chord.Main)
    {
      const double side = mesh.Nodes[static_cast<std::size_t>(chord.Nodes.front())].y();
      CHECK(chord.Nodes.back() == result.Chordae.TipNodes[side > 1e-9    ? 0
                                                          : side < -1e-9 ? 1
                                                                         : chord.Papillary]);
    }
  }
  for (std::size_t p = 0; p < mesh.Nodes.size(); ++p)
  {
    CHECK(served[p] == (mesh.FreeEdge[p] ? 1 : 0));
  }
  // Each chord's length is the distance between its ends; the figures summarise them.
  const std::size_t existing = mesh.Nodes.size();
  auto at = [&](int id)
  {
    return static_cast<std::size_t>(id) < existing
             ? mesh.Nodes[static_cast<std::size_t>(id)]
             : result.Chordae.NewNodes[static_cast<std::size_t>(id) - existing];
  };
  double mainMin = HUGE_VAL;
  for (const Chord& chord : result.Chordae.Chords)
  {
    CHECK_NEAR(chord.Length, (at(chord.Nodes.back()) - at(chord.Nodes.front())).norm(), 1e-12);
    mainMin = chord.Main ? std::min(mainMin, chord.Length) : mainMin;
  }
  CHECK(result.Figures.MainChordLengthMin == mainMin);
  CHECK(result.Figures.ChordLengthMin <= result.Figures.ChordLengthMean &&
        result.Figures.ChordLengthMean <= result.Figures.ChordLengthMax);
}

void TestDerivedFrameAndRigidMotion()
{
  // Without a carried frame the landmarks come from the sets: the anterior annulus nodes run
  // from 300 to 60 degrees, the posterior ones from 70 to 290, and each commissure lies midway
  // between the arcs' end nodes, at 65 and 295 degrees. The tips are then those of a carried
  // frame with these commissures.
  const ChordaeResult derived = AddChordae(Funnel(), Automatic());
  CHECK(derived.Ok());
  CHECK(derived.Landmarks.CommissuresDetected);
  CHECK_NEAR(derived.Landmarks.CommissureAngles[0], 65.0, 1e-6);
  CHECK_NEAR(derived.Landmarks.CommissureAngles[1], 295.0, 1e-6);
  CHECK_NEAR(derived.Landmarks.Frame.Z().z(), 1.0, 1e-9); // +z away from the free edge
  CHECK_NEAR(derived.Landmarks.Frame.X().x(), 1.0, 1e-9); // +x toward the anterior midpoint
  CHECK(derived.Figures.ChordCount == 36 && derived.Figures.MainChordCount == 8);
  ChordaeInput same = Funnel();
  same.Carried = CarriedFrame();
  same.Carried->CommissureAngles = { 65.0, 295.0 };
  const ChordaeResult sameFrame = AddChordae(same, Automatic());
  for (std::size_t k = 0; k < 2; ++k)
  {
    CHECK_NEAR((derived.Parameters.PapillaryTips[k] - sameFrame.Parameters.PapillaryTips[k]).norm(),
               0.0,
               1e-6);
  }
  const ChordaeResult carried = []
  {
    ChordaeInput mesh = Funnel();
    mesh.Carried = CarriedFrame();
    return AddChordae(mesh, Automatic());
  }();

  // Moved rigidly, the frame moves along and the tips with it.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(0.7, Point3(1.0, -2.0, 0.5).normalized()));
  pose.pretranslate(Point3(12.0, -40.0, 7.5));
  ChordaeInput moved = Funnel(pose);
  moved.Carried = CarriedFrame(pose);
  const ChordaeResult after = AddChordae(moved, Automatic());
  CHECK(after.Ok());
  CHECK(after.Figures.ChordCount == 36 && after.Figures.CrossingChordCount == 0);
  for (std::size_t k = 0; k < 2; ++k)
  {
    CHECK_NEAR(
      (after.Parameters.PapillaryTips[k] - pose * carried.Parameters.PapillaryTips[k]).norm(),
      0.0,
      1e-9);
  }
  CHECK_NEAR(after.Figures.ChordLengthMean, carried.Figures.ChordLengthMean, 1e-9);
}

/// The result of AddChordae as a mesh again: leaflet cells, then the truss elements flagged as
/// earlier chordae, the tip nodes flagged.
ChordaeInput WithChordae(const ChordaeInput& mesh, const ChordaeResult& result)
{
  ChordaeInput again = mesh;
  again.Nodes = result.Nodes;
  again.Nodes.insert(
    again.Nodes.end(), result.Chordae.NewNodes.begin(), result.Chordae.NewNodes.end());
  again.FreeEdge.resize(again.Nodes.size(), 0);
  again.Annulus.resize(again.Nodes.size(), 0);
  again.OldChord.assign(static_cast<std::size_t>(mesh.CellCount()), 0);
  for (const std::array<int, 2>& element : result.Elements)
  {
    again.AddCell({ element[0], element[1] }, false);
    again.OldChord.push_back(1);
    again.Anterior.push_back(0);
  }
  again.OldTip.assign(again.Nodes.size(), 0);
  for (int tip : result.Chordae.TipNodes)
  {
    again.OldTip[static_cast<std::size_t>(tip)] = 1;
  }
  return again;
}

void TestReplacesEarlierChordae()
{
  ChordaeInput mesh = Funnel();
  mesh.Carried = CarriedFrame();
  const ChordaeResult first = AddChordae(mesh, Automatic());
  const ChordaeInput again = WithChordae(mesh, first);
  CHECK(again.Nodes.size() == 180u + 182u && again.CellCount() == 144 + 216);
  const ChordaeResult second = AddChordae(again, Automatic());
  CHECK(second.Ok());
  // The earlier chordae and their 182 nodes are gone; the new ones are the same.
  CHECK(second.Nodes.size() == 180u && second.KeptCells.size() == 144u);
  CHECK(second.NodeMap[180] == -1 && second.NodeMap[361] == -1 && second.NodeMap[179] == 179);
  CHECK(second.Figures.ChordCount == 36 && second.Elements.size() == first.Elements.size());
  for (std::size_t k = 0; k < 2; ++k)
  {
    CHECK((second.Parameters.PapillaryTips[k] - first.Parameters.PapillaryTips[k]).norm() == 0.0);
  }
  CHECK(second.Chordae.NewNodes == first.Chordae.NewNodes);
}

void TestCrossing()
{
  // One unit square (two triangles) in z = 0 and four chords of one element each.
  const std::vector<Point3> points = {
    Point3(0, 0, 0), Point3(1, 0, 0), Point3(1, 1, 0), Point3(0, 1, 0)
  };
  Chordae chordae;
  chordae.NewNodes = { Point3(0.3, 0.4, 1), Point3(0.3, 0.4, -1), Point3(2, 2, 1),
                       Point3(2, 2, -1),    Point3(0.5, 0.5, 1),  Point3(0.5, 0.5, -1),
                       Point3(0.0, 0.0, -1) };
  auto chord = [](int a, int b)
  {
    Chord c;
    c.Nodes = { a, b };
    return c;
  };
  chordae.Chords = { chord(4, 5),    // through the inside of a face
                     chord(6, 7),    // beside the square
                     chord(8, 9),    // through the shared diagonal (0.5, 0.5): the leaflet's edge
                     chord(0, 10) }; // from a leaflet node straight down: touches only at its end
  CHECK(CountChordsCrossing({ { 0, 1, 2, 3 } }, points, chordae) == 2);
  CHECK(CountChordsCrossing({}, points, chordae) == 0);

  // On the funnel, tips set outside it on the -x side: the chords from the +x half run through
  // the funnel and out through its far wall. Set tips are not moved.
  ChordaeInput mesh = Funnel();
  mesh.Carried = CarriedFrame();
  ChordaeParameters across;
  across.PapillaryTips = { Point3(-20.0, 5.0, -5.0), Point3(-20.0, -5.0, -5.0) };
  const ChordaeResult result = AddChordae(mesh, across);
  CHECK(result.Ok());
  // A main chord from a node at x > 4 heads into the funnel and ends 20.6 mm off its axis at
  // z = -5, where the wall is 12 mm off it: it must pass through the wall.
  int mainsAcross = 0;
  for (const Chord& c : result.Chordae.Chords)
  {
    mainsAcross += c.Main && mesh.Nodes[static_cast<std::size_t>(c.Nodes.front())].x() > 4.0;
  }
  const int crossing = result.Figures.CrossingChordCount;
  CHECK(mainsAcross >= 2 && crossing >= mainsAcross && crossing < 36);
  std::cout << "tips set across the funnel: " << crossing << " of 36 chordae cross (" << mainsAcross
            << " main chordae that must)\n";
  CHECK(result.Parameters.PapillaryTips[0] == across.PapillaryTips[0]);
  CHECK(result.Warnings.size() == 1 &&
        result.Warnings[0] == std::to_string(crossing) +
                                " of 36 chordae cross the leaflet surface; check the papillary "
                                "tip positions.");
  // The chordae from the far (-x) side do not cross: none of those from nodes at x < -5.
  std::vector<std::vector<int>> shells;
  for (int c = 0; c < mesh.CellCount(); ++c)
  {
    shells.emplace_back(mesh.Connectivity.begin() + mesh.Offsets[static_cast<std::size_t>(c)],
                        mesh.Connectivity.begin() + mesh.Offsets[static_cast<std::size_t>(c) + 1]);
  }
  Chordae farSide;
  farSide.NewNodes = result.Chordae.NewNodes;
  Chordae nearSide = farSide;
  for (const Chord& c : result.Chordae.Chords)
  {
    const double x =
      mesh.Nodes[static_cast<std::size_t>(c.Main ? c.Nodes.front() : c.Nodes.back())].x();
    (x < -5.0 ? farSide : nearSide).Chords.push_back(c);
  }
  CHECK(!farSide.Chords.empty());
  CHECK(CountChordsCrossing(shells, mesh.Nodes, farSide) == 0);
  CHECK(CountChordsCrossing(shells, mesh.Nodes, nearSide) == crossing);
  // Tips above the annulus plane are warned about, naming the tip and its height.
  ChordaeParameters above = across;
  above.PapillaryTips[1] = Point3(0.0, -5.0, 3.0);
  const ChordaeResult high = AddChordae(mesh, above);
  CHECK(!high.Warnings.empty() && high.Warnings[0].find("PapillaryMuscle2 (") == 0 &&
        high.Warnings[0].find(") lies 3 mm on or above the annulus plane") != std::string::npos);
}

void TestRefusals()
{
  ChordaeInput noAnnulus = Funnel();
  noAnnulus.Annulus.clear();
  CHECK(AddChordae(noAnnulus, Automatic()).Error ==
        "Cannot place the papillary muscles automatically: the input has 0 NSET_ANNULUS nodes "
        "(at least 3 are needed); set PapillaryMuscle1/2.");
  ChordaeParameters group = Automatic();
  group.MainChordGroupSize = 37;
  CHECK(AddChordae(Funnel(), group)
          .Error.find("MainChordGroupSize is 37; it must lie between 1 "
                      "and the 36 free-edge nodes") != std::string::npos);
  ChordaeInput notFinite = Funnel();
  notFinite.Nodes[7].y() = std::nan("");
  CHECK(AddChordae(notFinite, Automatic()).Error.find("node 7 has a non-finite coordinate") !=
        std::string::npos);
  ChordaeInput noFreeEdge = Funnel();
  noFreeEdge.FreeEdge.clear();
  CHECK(AddChordae(noFreeEdge, Automatic()).Error.find("no NSET_FREE_EDGE") != std::string::npos);
  ChordaeInput badCell = Funnel();
  badCell.AddCell({ 0, 1, 999 }, true);
  CHECK(AddChordae(badCell, Automatic()).Error ==
        "Cannot add chordae: cell 144 uses node 999, not one of the 180 nodes.");
  CHECK(AddChordae(ChordaeInput(), Automatic()).Error ==
        "Cannot add chordae: the input mesh is empty.");
}
}

int main()
{
  TestCountsAndTips();
  TestDerivedFrameAndRigidMotion();
  TestReplacesEarlierChordae();
  TestCrossing();
  TestRefusals();
  return mitraltest::Finish("TestChordaeBuilder");
}
