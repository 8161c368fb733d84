// SPDX-License-Identifier: BSD-3-Clause
// Chordae topology core: counts, shared tip and branch nodes, equal elements, resected pieces,
// free-edge ordering, tip estimation and parameter validation.
#include "AnalyticValve.h"
#include "ChordaeTopology.h"
#include "TestHarness.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>

using namespace mitral;

namespace
{
std::vector<Point3> Ring(int count, double radius, double z)
{
  std::vector<Point3> points;
  for (int k = 0; k < count; ++k)
  {
    const double t = 2.0 * Pi * k / count;
    points.emplace_back(radius * std::cos(t), radius * std::sin(t), z);
  }
  return points;
}

ChordaeParameters Defaults()
{
  ChordaeParameters parameters;
  parameters.PapillaryTips = { Point3(-3.0, 9.0, -30.0), Point3(-3.0, -9.0, -30.0) };
  return parameters;
}

FreeEdgePiece Loop(int count)
{
  FreeEdgePiece piece;
  piece.Nodes.resize(static_cast<std::size_t>(count));
  std::iota(piece.Nodes.begin(), piece.Nodes.end(), 0);
  piece.Closed = true;
  return piece;
}

Point3 At(const std::vector<Point3>& points, const Chordae& chordae, int id)
{
  const int existing = static_cast<int>(points.size());
  return id < existing ? points[id] : chordae.NewNodes[id - existing];
}

void TestThesisCounts()
{
  const std::vector<Point3> points = Ring(120, 12.0, -15.0);
  const ChordaeParameters parameters = Defaults();
  std::string error;
  CHECK(ValidateChordae({ Loop(120) }, parameters, &error));
  const Chordae chordae = BuildChordae(points, { Loop(120) }, parameters);
  int mains = 0;
  std::map<int, int> chordsPerFreeEdgeNode;
  int elements = 0;
  for (const Chord& chord : chordae.Chords)
  {
    CHECK(chord.Nodes.size() == 7u);
    elements += static_cast<int>(chord.Nodes.size()) - 1;
    // Equal, straight elements.
    const Point3 a = At(points, chordae, chord.Nodes.front());
    const Point3 b = At(points, chordae, chord.Nodes.back());
    for (std::size_t k = 0; k + 1 < chord.Nodes.size(); ++k)
    {
      const Point3 p = At(points, chordae, chord.Nodes[k]);
      const Point3 q = At(points, chordae, chord.Nodes[k + 1]);
      CHECK_NEAR((q - p).norm(), chord.Length / 6.0, 1e-9);
      CHECK_NEAR((p - a).cross(b - a).norm(), 0.0, 1e-9);
    }
    CHECK_NEAR((b - a).norm(), chord.Length, 1e-12);
    if (chord.Main)
    {
      ++mains;
      CHECK(chord.Nodes.back() == chordae.TipNodes[chord.Papillary]);
      ++chordsPerFreeEdgeNode[chord.Nodes.front()];
      // The nearer tip.
      const Point3& leaflet = points[chord.Nodes.front()];
      CHECK((leaflet - parameters.PapillaryTips[chord.Papillary]).norm() <=
            (leaflet - parameters.PapillaryTips[1 - chord.Papillary]).norm());
    }
    else
    {
      ++chordsPerFreeEdgeNode[chord.Nodes.back()];
    }
  }
  CHECK(mains == 24);
  CHECK(chordae.Chords.size() == 120u);
  CHECK(elements == 720);
  CHECK(chordsPerFreeEdgeNode.size() == 120u);
  for (const auto& entry : chordsPerFreeEdgeNode)
  {
    CHECK(entry.first < 120 && entry.second == 1);
  }
  // 2 tips + 24 x 5 interior main nodes + 96 x 5 interior sub nodes.
  CHECK(chordae.NewNodes.size() == 2u + 24u * 5u + 96u * 5u);
  // Sub chordae start on the branch node (index 3 of 6) of their group's main chord.
  for (std::size_t g = 0; g < 24; ++g)
  {
    const Chord& main = chordae.Chords[5 * g];
    CHECK(main.Main && main.Nodes.front() == static_cast<int>(5 * g + 2));
    for (std::size_t s = 1; s < 5; ++s)
    {
      const Chord& sub = chordae.Chords[5 * g + s];
      CHECK(!sub.Main && sub.Nodes.front() == main.Nodes[3]);
    }
  }
  CHECK(BranchIndex(6, 0.5) == 3);
  CHECK(BranchIndex(6, 0.2) == 1);
  CHECK(BranchIndex(6, 0.99) == 5);
  CHECK(BranchIndex(1, 0.5) == 1);
}

void TestResectedPieces()
{
  // Two open pieces of 53 and 44 nodes: runs of 5 per piece, the last run shorter.
  const std::vector<Point3> points = Ring(120, 12.0, -15.0);
  FreeEdgePiece first;
  FreeEdgePiece second;
  for (int k = 0; k < 53; ++k)
  {
    first.Nodes.push_back(k);
  }
  for (int k = 60; k < 104; ++k)
  {
    second.Nodes.push_back(k);
  }
  ChordaeParameters parameters = Defaults();
  parameters.ElementsPerChord = 4;
  const Chordae chordae = BuildChordae(points, { first, second }, parameters);
  int mains = 0;
  for (const Chord& chord : chordae.Chords)
  {
    mains += chord.Main;
    CHECK(chord.Nodes.size() == 5u);
  }
  CHECK(chordae.Chords.size() == 97u);
  CHECK(mains == 11 + 9);
  // No chord of the first piece's last (3-node) run reaches into the second piece.
  CHECK(chordae.Chords[5 * 10].Main && chordae.Chords[5 * 10].Nodes.front() == 51);
}

void TestOrdering()
{
  // A shuffled, reversed ring of 40 nodes and an open arc of 10 nodes.
  std::vector<Point3> points = Ring(40, 10.0, 0.0);
  std::vector<std::pair<int, int>> edges;
  for (int k = 0; k < 40; ++k)
  {
    edges.emplace_back((k + 1) % 40, k);
  }
  std::mt19937 random(7);
  std::shuffle(edges.begin(), edges.end(), random);
  std::vector<int> nodes(40);
  std::iota(nodes.begin(), nodes.end(), 0);
  std::vector<FreeEdgePiece> pieces =
    OrderFreeEdge(nodes, edges, points, Point3::Zero(), Point3::UnitZ(), Point3::UnitX());
  CHECK(pieces.size() == 1u && pieces[0].Closed && pieces[0].Nodes.size() == 40u);
  CHECK(pieces[0].Nodes[0] == 0 && pieces[0].Nodes[1] == 1 && pieces[0].Nodes[39] == 39);

  std::vector<std::pair<int, int>> arc;
  std::vector<int> arcNodes;
  for (int k = 30; k > 20; --k)
  {
    arcNodes.push_back(k);
    if (k > 21)
    {
      arc.emplace_back(k, k - 1);
    }
  }
  pieces = OrderFreeEdge(arcNodes, arc, points, Point3::Zero(), Point3::UnitZ(), Point3::UnitX());
  CHECK(pieces.size() == 1u && !pieces[0].Closed);
  CHECK(pieces[0].Nodes.front() == 21 && pieces[0].Nodes.back() == 30); // counter-clockwise
}

/// Every node of @p nodes in exactly one piece, each piece along edges of @p edges.
void CheckPartition(const std::vector<FreeEdgePiece>& pieces,
                    const std::vector<int>& nodes,
                    const std::vector<std::pair<int, int>>& edges)
{
  std::map<int, int> seen;
  for (const FreeEdgePiece& piece : pieces)
  {
    for (std::size_t k = 0; k < piece.Nodes.size(); ++k)
    {
      ++seen[piece.Nodes[k]];
      const std::size_t next = k + 1 < piece.Nodes.size() ? k + 1 : 0;
      if (next == 0 && !piece.Closed)
      {
        continue;
      }
      const int a = piece.Nodes[k];
      const int b = piece.Nodes[next];
      CHECK(std::count(edges.begin(), edges.end(), std::make_pair(a, b)) +
              std::count(edges.begin(), edges.end(), std::make_pair(b, a)) ==
            1);
    }
  }
  CHECK(seen.size() == nodes.size());
  for (int id : nodes)
  {
    CHECK(seen[id] == 1);
  }
}

void TestBranchingFreeEdge()
{
  // Two open pieces of free edge on a ring of 24 nodes, nodes 2 ... 10 and 10 ... 18, meeting at
  // node 10, which also starts a spur 10-20-21 (three pieces meeting at one node); node 23 lies
  // on no free-edge edge.
  const std::vector<Point3> points = Ring(24, 10.0, 0.0);
  std::vector<std::pair<int, int>> edges;
  for (int k = 2; k < 18; ++k)
  {
    edges.emplace_back(k, k + 1);
  }
  edges.emplace_back(10, 20);
  edges.emplace_back(20, 21);
  std::vector<int> nodes;
  for (int k = 2; k <= 18; ++k)
  {
    nodes.push_back(k);
  }
  for (int k : { 20, 21, 23 })
  {
    nodes.push_back(k);
  }
  const std::vector<FreeEdgePiece> pieces =
    OrderFreeEdge(nodes, edges, points, Point3::Zero(), Point3::UnitZ(), Point3::UnitX());
  CheckPartition(pieces, nodes, edges);
  // The branch node stays in the first chain that reaches it (from node 2, the lowest end, on
  // to 18); the spur is left without it: 20-21, oriented counter-clockwise. Pieces by their
  // first node's angle.
  CHECK(pieces.size() == 3u);
  CHECK(pieces[0].Nodes.size() == 17u && pieces[0].Nodes.front() == 2 &&
        pieces[0].Nodes.back() == 18 && !pieces[0].Closed);
  CHECK(pieces[1].Nodes == std::vector<int>({ 20, 21 }) && !pieces[1].Closed);
  CHECK(pieces[2].Nodes == std::vector<int>({ 23 }));
  // Every free-edge node gets one chord.
  ChordaeParameters parameters = Defaults();
  parameters.MainChordGroupSize = 3;
  const Chordae chordae = BuildChordae(points, pieces, parameters);
  std::map<int, int> served;
  for (const Chord& chord : chordae.Chords)
  {
    ++served[chord.Main ? chord.Nodes.front() : chord.Nodes.back()];
  }
  CHECK(served.size() == nodes.size());
  for (int id : nodes)
  {
    CHECK(served[id] == 1);
  }

  // Two closed loops sharing node 0 (a figure of eight): the first loop stays closed, the
  // second becomes one open piece without the shared node.
  std::vector<std::pair<int, int>> eight = { { 0, 1 },  { 1, 2 },   { 2, 3 },   { 3, 0 },
                                             { 0, 13 }, { 13, 14 }, { 14, 15 }, { 15, 0 } };
  const std::vector<int> eightNodes = { 0, 1, 2, 3, 13, 14, 15 };
  const std::vector<FreeEdgePiece> loops =
    OrderFreeEdge(eightNodes, eight, points, Point3::Zero(), Point3::UnitZ(), Point3::UnitX());
  CheckPartition(loops, eightNodes, eight);
  CHECK(loops.size() == 2u);
  CHECK(loops[0].Closed && loops[0].Nodes == std::vector<int>({ 0, 1, 2, 3 }));
  CHECK(!loops[1].Closed && loops[1].Nodes == std::vector<int>({ 13, 14, 15 }));
}

void TestTipEstimate()
{
  const mitraltest::AnalyticValve valve;
  std::vector<Point3> annulus;
  std::vector<Point3> freeEdge;
  for (int k = 0; k < 120; ++k)
  {
    annulus.push_back(valve.Surface(2.0 * Pi * k / 120, 0.0));
    freeEdge.push_back(valve.Surface(2.0 * Pi * k / 120, 1.0));
  }
  // The analytic valve's own frame, with its commissures at θ = ±90°.
  ValveLandmarks landmarks;
  landmarks.CommissureAngles = { { 90.0, 270.0 } };
  landmarks.CommissurePoints = { { valve.Surface(0.5 * Pi, 0.0), valve.Surface(1.5 * Pi, 0.0) } };
  landmarks.Frame = MakeValveFrame(annulus, freeEdge[0], annulus[0]);
  const std::array<Point3, 2> tips = EstimatePapillaryTips(landmarks, annulus, freeEdge);
  CHECK(tips[0].y() > 5.0 && tips[1].y() < -5.0); // muscle 1 on the +θ side
  CHECK(tips[0].x() < 0.0 && tips[1].x() < 0.0);  // shifted toward the posterior annulus
  CHECK(tips[0].z() < -20.0 && tips[1].z() < -20.0);
  CHECK_NEAR(tips[0].y(), -tips[1].y(), 1e-3);
  double sum = 0.0;
  int served = 0;
  for (const Point3& p : freeEdge)
  {
    if (p.y() >= 0.0)
    {
      sum += (p - tips[0]).norm();
      ++served;
    }
  }
  CHECK_NEAR(sum / served, 22.0, 0.05); // the A2/P2 nodes on the AP plane may fall either side
  std::cout << "estimated tips " << tips[0].transpose() << " | " << tips[1].transpose() << "\n";
}

void TestValidation()
{
  const std::vector<FreeEdgePiece> pieces = { Loop(120) };
  ChordaeParameters parameters = Defaults();
  std::string error;
  parameters.MainChordGroupSize = 0;
  CHECK(!ValidateChordae(pieces, parameters, &error));
  CHECK(error.find("MainChordGroupSize is 0") != std::string::npos);
  parameters.MainChordGroupSize = 121;
  CHECK(!ValidateChordae(pieces, parameters, &error));
  CHECK(error.find("120 free-edge nodes") != std::string::npos);
  parameters = Defaults();
  parameters.ElementsPerChord = 0;
  CHECK(!ValidateChordae(pieces, parameters, &error));
  CHECK(error.find("ElementsPerChord is 0") != std::string::npos);
  parameters = Defaults();
  parameters.PapillaryTips[1] = parameters.PapillaryTips[0];
  CHECK(!ValidateChordae(pieces, parameters, &error));
  CHECK(error.find("coincide") != std::string::npos);
  parameters = Defaults();
  parameters.PapillaryTips[0].x() = std::nan("");
  CHECK(!ValidateChordae(pieces, parameters, &error));
  CHECK(error.find("PapillaryMuscle1 is not a finite") != std::string::npos);
  CHECK(!ValidateChordae({}, Defaults(), &error));
  CHECK(error.find("no nodes") != std::string::npos);
}
}

int main()
{
  TestThesisCounts();
  TestResectedPieces();
  TestOrdering();
  TestBranchingFreeEdge();
  TestTipEstimate();
  TestValidation();
  return mitraltest::Finish("TestChordaeTopology");
}
