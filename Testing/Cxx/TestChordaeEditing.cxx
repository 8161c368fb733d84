// SPDX-License-Identifier: BSD-3-Clause
// The chordae-editing algorithms on their own: cutting chordae built by BuildChordae (a sub
// chord, a main chord with its subs kept, a whole group, a node without a chord), arcs across
// 0 degrees, even spreading, the automatic neochord length and the laid neochord's geometry;
// then the whole edit (EditChordae) on a band of shells with those chordae: selections by arc,
// segment set and points, the nodes and elements kept, neochordae laid, and every refusal.
#include "ChordaeEditing.h"
#include "ChordaeTopology.h"
#include "TestHarness.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>
#include <string>

namespace
{
/// A ring of @p n free-edge nodes (radius 12 mm, 8 mm below the annulus plane) with chordae
/// in groups of 5, 6 elements each, as ChordaeGenerator builds them.
struct Ring
{
  std::vector<mitral::Point3> Points;
  mitral::Chordae Chordae;
  mitral::ChordGraph Graph;
};

Ring MakeRing(int n)
{
  Ring ring;
  mitral::FreeEdgePiece piece;
  piece.Closed = true;
  for (int k = 0; k < n; ++k)
  {
    const double t = 2.0 * mitral::Pi * k / n;
    ring.Points.emplace_back(12.0 * std::cos(t), 12.0 * std::sin(t), -8.0);
    piece.Nodes.push_back(k);
  }
  mitral::ChordaeParameters parameters;
  parameters.PapillaryTips = { mitral::Point3(5.0, 6.0, -25.0), mitral::Point3(5.0, -6.0, -25.0) };
  ring.Chordae = mitral::BuildChordae(ring.Points, { piece }, parameters);
  ring.Graph.NodeCount = n + static_cast<int>(ring.Chordae.NewNodes.size());
  ring.Graph.LeafletNode.assign(static_cast<std::size_t>(ring.Graph.NodeCount), 0);
  for (int k = 0; k < n; ++k)
  {
    ring.Graph.LeafletNode[static_cast<std::size_t>(k)] = 1;
  }
  for (const mitral::Chord& chord : ring.Chordae.Chords)
  {
    for (std::size_t k = 0; k + 1 < chord.Nodes.size(); ++k)
    {
      ring.Graph.Elements.push_back({ { chord.Nodes[k], chord.Nodes[k + 1] } });
    }
  }
  ring.Graph.TipNodes = { ring.Chordae.TipNodes[0], ring.Chordae.TipNodes[1] };
  return ring;
}

/// Every insertion not in @p cut still reaches a tip through kept elements; none in @p cut
/// touches a kept element.
void CheckStillHanging(const Ring& ring, const mitral::ChordCut& result, const std::set<int>& cut)
{
  const auto& graph = ring.Graph;
  std::vector<std::vector<int>> next(static_cast<std::size_t>(graph.NodeCount));
  for (std::size_t e = 0; e < graph.Elements.size(); ++e)
  {
    if (!result.RemoveElement[e])
    {
      next[graph.Elements[e][0]].push_back(graph.Elements[e][1]);
      next[graph.Elements[e][1]].push_back(graph.Elements[e][0]);
    }
  }
  const int n = static_cast<int>(ring.Points.size());
  for (int node = 0; node < n; ++node)
  {
    if (cut.count(node))
    {
      CHECK(next[node].empty());
      continue;
    }
    std::set<int> seen{ node };
    std::vector<int> stack{ node };
    bool tip = false;
    while (!stack.empty())
    {
      const int at = stack.back();
      stack.pop_back();
      tip = tip || at == graph.TipNodes[0] || at == graph.TipNodes[1];
      for (int other : next[at])
      {
        if (seen.insert(other).second && !(other < n && other != node))
        {
          stack.push_back(other);
        }
      }
    }
    CHECK(tip);
  }
}

int Removed(const mitral::ChordCut& cut);

/// The ring's free edge as the margin of a band of triangles (an annulus ring of 20 nodes at
/// radius 18 mm, z = 0, above it), with the ring's chordae as line elements.
mitral::ChordaeValve MakeValve(const Ring& ring)
{
  mitral::ChordaeValve valve;
  const int n = static_cast<int>(ring.Points.size());
  valve.Nodes = ring.Points;
  valve.Nodes.insert(valve.Nodes.end(), ring.Chordae.NewNodes.begin(), ring.Chordae.NewNodes.end());
  const int annulus = static_cast<int>(valve.Nodes.size());
  for (int k = 0; k < n; ++k)
  {
    const double t = 2.0 * mitral::Pi * k / n;
    valve.Nodes.emplace_back(18.0 * std::cos(t), 18.0 * std::sin(t), 0.0);
  }
  for (int k = 0; k < n; ++k)
  {
    const int next = (k + 1) % n;
    valve.Elements.push_back({ k, next, annulus + next });
    valve.Elements.push_back({ k, annulus + next, annulus + k });
  }
  const std::size_t shells = valve.Elements.size();
  for (const auto& element : ring.Graph.Elements)
  {
    valve.Elements.push_back({ element[0], element[1] });
  }
  valve.Line.assign(valve.Elements.size(), 1);
  std::fill(valve.Line.begin(), valve.Line.begin() + static_cast<long>(shells), 0);
  valve.Chord = valve.Line;
  valve.FreeEdge.assign(valve.Nodes.size(), 0);
  std::fill(valve.FreeEdge.begin(), valve.FreeEdge.begin() + n, 1);
  valve.Tips = { { ring.Chordae.TipNodes[0], ring.Chordae.TipNodes[1] } };
  valve.Landmarks.Frame.Origin = mitral::Point3(0.0, 0.0, 0.0);
  return valve;
}

/// Runs EditChordae, expecting it to refuse with a message holding @p text.
void CheckRefused(const mitral::ChordaeValve& valve,
                  const mitral::ChordaeEditOptions& options,
                  const std::string& text)
{
  mitral::ChordaeEditResult result;
  std::string error;
  CHECK(!mitral::EditChordae(valve, options, result, &error));
  if (error.find(text) == std::string::npos)
  {
    std::cerr << "expected '" << text << "' in: " << error << "\n";
    CHECK(false);
  }
}

void CheckEditChordae(const Ring& ring)
{
  const mitral::ChordaeValve valve = MakeValve(ring);
  const int n = static_cast<int>(ring.Points.size());
  const std::size_t shells = 2 * static_cast<std::size_t>(n);

  // The arc from 330 to 30 degrees holds free-edge nodes 19, 0 and 1 (18 degrees apart).
  mitral::ChordaeEditOptions options;
  options.Selection = mitral::ChordSelection::AngleRange;
  options.Arc = { { 330.0, 30.0 } };
  mitral::ChordaeEditResult result;
  std::string error;
  std::vector<double> progress;
  CHECK(
    mitral::EditChordae(valve, options, result, &error, [&](double f) { progress.push_back(f); }));
  CHECK(error.empty());
  CHECK(progress == std::vector<double>({ 0.2, 0.5, 0.7 }));
  const mitral::ChordCut direct = mitral::CutChordae(ring.Graph, { 19, 0, 1 });
  CHECK(result.CutChordCount == 3);
  CHECK(static_cast<int>(direct.CutInsertions.size()) == 3);
  CHECK(result.KeepElement.size() == valve.Elements.size());
  int kept = 0;
  for (std::size_t c = 0; c < valve.Elements.size(); ++c)
  {
    CHECK(result.KeepElement[c] == (c < shells ? 1 : !direct.RemoveElement[c - shells]));
    kept += result.KeepElement[c];
  }
  CHECK(kept == static_cast<int>(valve.Elements.size()) - Removed(direct));
  CHECK(result.Neochord.size() == static_cast<std::size_t>(kept));
  CHECK(result.RestLength.size() == static_cast<std::size_t>(kept));
  CHECK(result.AddedNodes.empty() && result.AddedLines.empty() && result.NeochordCount == 0);
  CHECK(result.NeochordLength == 0.0 && result.Warnings.empty());
  // Nodes: every leaflet node and both tips stay, renumbered in order; a removed chord's
  // interior nodes go.
  int next = 0;
  int removedNodes = 0;
  for (std::size_t p = 0; p < valve.Nodes.size(); ++p)
  {
    const int id = result.NewNodeId[p];
    if (id >= 0)
    {
      CHECK(id == next);
      ++next;
    }
    removedNodes += id < 0;
  }
  CHECK(removedNodes > 0);
  for (int p = 0; p < n; ++p)
  {
    CHECK(result.NewNodeId[static_cast<std::size_t>(p)] >= 0);
  }
  CHECK(result.NewNodeId[static_cast<std::size_t>(valve.Tips[0])] >= 0);
  CHECK(result.NewNodeId[static_cast<std::size_t>(valve.Tips[1])] >= 0);
  // Rest lengths: 0 on shells, the current length on the kept chord elements.
  for (std::size_t c = 0, out = 0; c < valve.Elements.size(); ++c)
  {
    if (!result.KeepElement[c])
    {
      continue;
    }
    const auto& ids = valve.Elements[c];
    const double length = c < shells ? 0.0
                                     : (valve.Nodes[static_cast<std::size_t>(ids[1])] -
                                        valve.Nodes[static_cast<std::size_t>(ids[0])])
                                         .norm();
    CHECK_NEAR(result.RestLength[out], length, 1e-12);
    CHECK(result.Neochord[out] == 0);
    ++out;
  }

  // Cutting nodes already cut: the warning, nothing removed.
  {
    mitral::ChordaeValve cutValve = valve;
    for (std::size_t c = shells; c < valve.Elements.size(); ++c)
    {
      cutValve.Chord[c] = result.KeepElement[c];
      cutValve.Line[c] = 1;
    }
    mitral::ChordaeEditResult again;
    CHECK(mitral::EditChordae(cutValve, options, again, &error));
    CHECK(again.CutChordCount == 0);
    CHECK(again.Warnings.size() == 1u &&
          again.Warnings[0] == "None of the 3 selected free-edge nodes has a chord left to cut.");
  }

  // Two neochordae of 30 mm from tip 1, no cut: 6 elements of 5 mm each, from the tip's node
  // to the picked nodes (the middles of two equal shares of the 3 selected: nodes 19 and 1).
  options.CutChordae = false;
  options.AddNeochordae = true;
  options.Tip = mitral::NeochordTip::Tip1;
  options.NeochordLength = 30.0;
  CHECK(mitral::EditChordae(valve, options, result, &error));
  const std::size_t elements = valve.Elements.size();
  CHECK(result.NeochordCount == 2 && result.CutChordCount == 0);
  CHECK_NEAR(result.NeochordLength, 30.0, 1e-12);
  CHECK(result.AddedNodes.size() == 2u * (mitral::NeochordElements - 1));
  CHECK(result.AddedLines.size() == 2u * mitral::NeochordElements);
  CHECK(result.Neochord.size() == elements + result.AddedLines.size());
  const int keptNodes = static_cast<int>(valve.Nodes.size()); // nothing cut, nothing removed
  const int tipId = result.NewNodeId[static_cast<std::size_t>(valve.Tips[0])];
  CHECK(result.AddedLines[0][0] == tipId && result.AddedLines[0][1] == keptNodes);
  CHECK(result.AddedLines[5][0] == keptNodes + 4 && result.AddedLines[5][1] == 19);
  CHECK(result.AddedLines[6][0] == tipId && result.AddedLines[11][1] == 1);
  for (std::size_t k = 0; k < result.AddedLines.size(); ++k)
  {
    CHECK(result.Neochord[elements + k] == 1);
    CHECK_NEAR(result.RestLength[elements + k], 5.0, 1e-12);
  }
  for (const mitral::Point3& node : result.AddedNodes)
  {
    CHECK(node.allFinite());
  }

  // Automatic lengths: from the systolic positions when given, else to the annulus plane.
  options.NeochordLength = 0.0;
  options.Tip = mitral::NeochordTip::Nearer;
  options.NeochordCount = 1; // the middle node, 0
  mitral::ChordaeValve systolic = valve;
  int asked = 0;
  systolic.SystolicPositions = [&]()
  {
    ++asked;
    std::vector<mitral::Point3> positions = valve.Nodes;
    positions[0] = mitral::Point3(12.0, 0.0, 0.0);
    return positions;
  };
  CHECK(mitral::EditChordae(systolic, options, result, &error));
  CHECK(asked == 1);
  const mitral::Point3& tip1 = valve.Nodes[static_cast<std::size_t>(valve.Tips[0])];
  const mitral::Point3& tip2 = valve.Nodes[static_cast<std::size_t>(valve.Tips[1])];
  const mitral::Point3& node0 = valve.Nodes[0];
  const mitral::Point3& nearer = (tip1 - node0).norm() <= (tip2 - node0).norm() ? tip1 : tip2;
  CHECK_NEAR(result.NeochordLength, (mitral::Point3(12.0, 0.0, 0.0) - nearer).norm(), 1e-12);
  CHECK(mitral::EditChordae(valve, options, result, &error));
  CHECK_NEAR(result.NeochordLength,
             mitral::AutomaticNeochordLength(valve.Landmarks.Frame, nearer, node0),
             1e-12);

  // A segment set holding every shell selects the whole free edge: cutting all 20 removes
  // every chord element and every interior chord node, but not the tips.
  {
    mitral::ChordaeValve segmentValve = valve;
    segmentValve.SegmentSets[static_cast<std::size_t>(mitral::Segment::A1)].assign(elements, 0);
    std::fill_n(segmentValve.SegmentSets[0].begin(), shells, 1);
    mitral::ChordaeEditOptions whole;
    whole.SegmentName = "A1";
    CHECK(mitral::EditChordae(segmentValve, whole, result, &error));
    CHECK(result.CutChordCount == n);
    for (std::size_t c = shells; c < elements; ++c)
    {
      CHECK(!result.KeepElement[c]);
    }
    const int left = static_cast<int>(std::count_if(
      result.NewNodeId.begin(), result.NewNodeId.end(), [](int id) { return id >= 0; }));
    CHECK(left == 2 * n + 2);
  }

  // The user's points: only the free-edge ones count.
  {
    mitral::ChordaeValve picked = valve;
    picked.Selected.assign(valve.Nodes.size(), 0);
    picked.Selected[7] = 1;
    picked.Selected[static_cast<std::size_t>(valve.Nodes.size() - 1)] = 1; // an annulus node
    picked.SelectedCount = 2;
    mitral::ChordaeEditOptions points;
    points.Selection = mitral::ChordSelection::Points;
    CHECK(mitral::EditChordae(picked, points, result, &error));
    CHECK(result.CutChordCount == 1);
    picked.Selected[7] = 0;
    CheckRefused(picked, points, "the selection holds no free-edge node (2 selected points)");
  }

  // Refusals, each naming the value.
  mitral::ChordaeEditOptions bad;
  bad.Selection = static_cast<mitral::ChordSelection>(7);
  CheckRefused(valve, bad, "Cannot edit the chordae: Selection is 7;");
  bad = mitral::ChordaeEditOptions();
  bad.SegmentName = "Q9";
  CheckRefused(valve, bad, "Segment 'Q9' is no Carpentier segment");
  bad = mitral::ChordaeEditOptions();
  bad.AddNeochordae = true;
  bad.NeochordCount = 0;
  CheckRefused(valve, bad, "NeochordCount is 0; at least 1 neochord is needed");
  bad.NeochordCount = 2;
  bad.NeochordLength = -1.0;
  CheckRefused(valve, bad, "NeochordLength is -1 mm");
  bad.NeochordLength = 0.0;
  bad.Tip = static_cast<mitral::NeochordTip>(3);
  CheckRefused(valve, bad, "PapillaryTip is 3;");
  bad.Tip = mitral::NeochordTip::Nearer;
  bad.NeochordMaterial = 2;
  CheckRefused(valve, bad, "NeochordMaterial is 2;");
  bad.NeochordMaterial = 0;
  bad.NeochordCount = 500;
  bad.Selection = mitral::ChordSelection::AngleRange;
  bad.Arc = { { 330.0, 30.0 } };
  CheckRefused(valve, bad, "NeochordCount is 500 but the selection holds only 3 free-edge nodes.");
  bad.NeochordCount = 2;
  mitral::ChordaeValve noTips = valve;
  noTips.Tips = { { -1, -1 } };
  CheckRefused(noTips, bad, "PapillaryTip is Nearer but the input has no papillary tip node");
  bad.Tip = mitral::NeochordTip::Tip2;
  noTips.Tips = { { valve.Tips[0], -1 } };
  CheckRefused(noTips, bad, "(NSET_PAPILLARY_2 is missing or empty)");
  mitral::ChordaeValve noChords = valve;
  std::fill(noChords.Chord.begin(), noChords.Chord.end(), 0);
  CheckRefused(noChords, mitral::ChordaeEditOptions(), "Cannot cut chordae: the input has none");
  mitral::ChordaeValve noFreeEdge = valve;
  noFreeEdge.FreeEdge.clear();
  CheckRefused(noFreeEdge, mitral::ChordaeEditOptions(), "no NSET_FREE_EDGE point array");
  bad = mitral::ChordaeEditOptions();
  bad.Selection = mitral::ChordSelection::AngleRange;
  bad.Arc = { { 100.0, 101.0 } };
  CheckRefused(valve, bad, "(arc 100.000000 to 101.000000 degrees)");
}

int Removed(const mitral::ChordCut& cut)
{
  int count = 0;
  for (char r : cut.RemoveElement)
  {
    count += r;
  }
  return count;
}
}

int main()
{
  const Ring ring = MakeRing(20); // 4 groups of 5: main at index 2 of each group
  const int elements = 6;
  const int branch = mitral::BranchIndex(6, 0.5); // 3
  CHECK(ring.Graph.Elements.size() == 20u * elements);

  // Nothing selected, or a node with no chord: nothing goes.
  mitral::ChordCut none = mitral::CutChordae(ring.Graph, {});
  CHECK(Removed(none) == 0 && none.CutInsertions.empty());
  none = mitral::CutChordae(ring.Graph, { ring.Chordae.TipNodes[0], 999 });
  CHECK(Removed(none) == 0 && none.CutInsertions.empty());

  // One sub chord (node 0 of group 0): its own 6 elements.
  mitral::ChordCut sub = mitral::CutChordae(ring.Graph, { 0 });
  CHECK(Removed(sub) == elements && sub.RemovedElementCount == elements);
  CHECK(sub.CutInsertions.size() == 1u && sub.CutInsertions[0] == 0);
  CheckStillHanging(ring, sub, { 0 });

  // The main chord's insertion (node 2) with its subs kept: from the insertion to the branch.
  mitral::ChordCut main = mitral::CutChordae(ring.Graph, { 2 });
  CHECK(Removed(main) == branch);
  CheckStillHanging(ring, main, { 2 });

  // The whole group 0..4: main (6) and four subs (24), tip kept for the other groups.
  mitral::ChordCut group = mitral::CutChordae(ring.Graph, { 4, 3, 2, 1, 0 });
  CHECK(Removed(group) == 5 * elements);
  CHECK(group.CutInsertions.size() == 5u && group.UnrootedElementCount == 0);
  CheckStillHanging(ring, group, { 0, 1, 2, 3, 4 });

  // Every node: every element goes.
  std::vector<int> all;
  for (int k = 0; k < 20; ++k)
  {
    all.push_back(k);
  }
  CHECK(Removed(mitral::CutChordae(ring.Graph, all)) == 20 * elements);

  // Chordae hanging from no tip are left alone.
  mitral::ChordGraph loose = ring.Graph;
  loose.TipNodes.clear();
  const mitral::ChordCut unrooted = mitral::CutChordae(loose, { 0 });
  CHECK(Removed(unrooted) == 0 && unrooted.UnrootedElementCount == 20 * elements);

  // Arcs, order and spreading.
  CHECK(mitral::AngleInArc(350.0, 300.0, 20.0) && mitral::AngleInArc(10.0, 300.0, 20.0));
  CHECK(!mitral::AngleInArc(100.0, 300.0, 20.0) && mitral::AngleInArc(20.0, 300.0, 20.0));
  CHECK(mitral::AngleInArc(45.0, 45.0, 45.0) && !mitral::AngleInArc(46.0, 45.0, 45.0));
  const std::vector<int> order = mitral::OrderAlongArc({ 10.0, 350.0, 330.0, 0.0 });
  CHECK(order.size() == 4u && order[0] == 2 && order[1] == 1 && order[2] == 3 && order[3] == 0);
  const std::vector<int> one = mitral::SpreadEvenly(9, 1);
  CHECK(one.size() == 1u && one[0] == 4);
  const std::vector<int> three = mitral::SpreadEvenly(9, 3);
  CHECK(three.size() == 3u && three[0] == 1 && three[1] == 4 && three[2] == 7);
  CHECK(mitral::SpreadEvenly(3, 4).empty() && mitral::SpreadEvenly(3, 0).empty());
  CHECK(mitral::SpreadEvenly(4, 4).size() == 4u && mitral::SpreadEvenly(4, 4)[3] == 3);

  // Automatic length in a tilted, moved frame: tip to the node's foot on the annulus plane.
  mitral::ValveFrame frame;
  frame.Origin = mitral::Point3(3.0, -2.0, 7.0);
  const mitral::Point3 z = mitral::Point3(0.2, -0.1, 1.0).normalized();
  const mitral::Point3 x = mitral::Point3(1.0, 0.0, 0.0).cross(z).cross(z).normalized() * -1.0;
  frame.Axes.row(0) = x.transpose();
  frame.Axes.row(1) = z.cross(x).transpose();
  frame.Axes.row(2) = z.transpose();
  const mitral::Point3 node = frame.ToInput(mitral::Point3(4.0, 9.0, -6.0));
  const mitral::Point3 tip = frame.ToInput(mitral::Point3(1.0, 5.0, -24.0));
  CHECK_NEAR(
    mitral::AutomaticNeochordLength(frame, tip, node), std::sqrt(9.0 + 16.0 + 576.0), 1e-9);

  // A slack neochord: on an arc through both ends, every element the same length, total L.
  const double straight = (node - tip).norm();
  for (double length : { straight * 1.01, straight * 1.3, straight * 2.5 })
  {
    const mitral::Neochord chord = mitral::LayNeochord(tip, node, length, 6, frame.Origin);
    CHECK(chord.Slack && chord.Interior.size() == 5u);
    CHECK_NEAR(chord.ElementRestLength, length / 6.0, 1e-12);
    CHECK_NEAR(chord.StraightDistance, straight, 1e-12);
    double total = 0.0;
    mitral::Point3 previous = tip;
    for (std::size_t k = 0; k <= chord.Interior.size(); ++k)
    {
      const mitral::Point3 at = k < chord.Interior.size() ? chord.Interior[k] : node;
      // Each element is exactly its rest length.
      CHECK_NEAR((at - previous).norm(), length / 6.0, 1e-9 * length);
      total += (at - previous).norm();
      previous = at;
    }
    CHECK_NEAR(total, length, 1e-8 * length);
    // It bulges toward the valve axis (frame.Origin lies off the chord on that side).
    const mitral::Point3 middle = chord.Interior[2];
    const mitral::Point3 along = (node - tip).normalized();
    const mitral::Point3 toward = (frame.Origin - tip) - (frame.Origin - tip).dot(along) * along;
    CHECK((middle - (tip + (middle - tip).dot(along) * along)).dot(toward) > 0.0);
  }
  // A neochord shorter than the distance: straight, shorter rest length.
  const mitral::Neochord tight = mitral::LayNeochord(tip, node, straight * 0.9, 6, frame.Origin);
  CHECK(!tight.Slack && tight.Interior.size() == 5u);
  CHECK_NEAR((tight.Interior[0] - tip).norm(), straight / 6.0, 1e-9);
  CHECK_NEAR(tight.ElementRestLength, straight * 0.9 / 6.0, 1e-12);

  // Materials.
  CHECK(mitral::NeochordMaterials()[0].Diameter > mitral::NeochordMaterials()[1].Diameter);
  CHECK(std::string(mitral::NeochordMaterials()[1].Name) == "CV-5");
  CheckEditChordae(ring);
  return mitraltest::Finish("TestChordaeEditing");
}
