// SPDX-License-Identifier: BSD-3-Clause
//
// Neochord materials (GORE-TEX ePTFE suture; its sizes are "CV-n", not USP sizes):
// - CV-4 diameter 0.35 mm: the thread's diameter quoted for CV-4 beside 2-0 polypropylene
//   (0.303 mm) in the biomaterials literature on suture classification (measured in the
//   pre-expanded form; the thread is about half air by volume).
// - CV-5 diameter 0.27 mm: an estimate, not a published figure. W. L. Gore's suture brochure
//   pairs the sizes with USP sizes one step apart (CV-6 in place of 5-0 polypropylene by
//   knot-pull strength, CV-8 ~ 7-0), so CV-5 is taken one USP step finer than CV-4: 0.35 mm
//   scaled by the ratio of the middles of the USP 4-0 and 3-0 synthetic ranges (0.175 / 0.225).
// - Modulus 100 MPa for both sizes: an assumption, not a tensile test of the suture. Cochran &
//   Kunzelman (J Card Surg 1991;6:508-513) found ePTFE suture significantly stiffer than
//   native chordae (40 MPa in the decks); solid PTFE is about 0.4-0.55 GPa, and the suture
//   is about half air. Replace it when a measured value is at hand.
#include "ChordaeEditing.h"

#include "ResectionPresets.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>
#include <sstream>

namespace mitral
{
ChordCut CutChordae(const ChordGraph& graph, const std::vector<int>& cut)
{
  const auto n = static_cast<std::size_t>(graph.NodeCount);
  const std::size_t elements = graph.Elements.size();
  ChordCut result;
  result.RemoveElement.assign(elements, 0);
  std::vector<std::vector<int>> touching(n);
  for (std::size_t e = 0; e < elements; ++e)
  {
    for (int id : graph.Elements[e])
    {
      touching[static_cast<std::size_t>(id)].push_back(static_cast<int>(e));
    }
  }
  auto leaflet = [&](int id)
  { return static_cast<std::size_t>(id) < graph.LeafletNode.size() && graph.LeafletNode[id]; };
  auto otherEnd = [&](int e, int id)
  {
    const std::array<int, 2>& ends = graph.Elements[static_cast<std::size_t>(e)];
    return ends[0] == id ? ends[1] : ends[0];
  };

  // Root the forest at the tips; never walk through the leaflet.
  std::vector<int> parent(n, -1); // element toward the tip
  std::vector<char> reached(n, 0);
  std::deque<int> queue;
  for (int tip : graph.TipNodes)
  {
    if (tip >= 0 && static_cast<std::size_t>(tip) < n && !reached[tip])
    {
      reached[tip] = 1;
      queue.push_back(tip);
    }
  }
  while (!queue.empty())
  {
    const int id = queue.front();
    queue.pop_front();
    if (leaflet(id) && parent[id] >= 0)
    {
      continue;
    }
    for (int e : touching[static_cast<std::size_t>(id)])
    {
      const int next = otherEnd(e, id);
      if (!reached[next])
      {
        reached[next] = 1;
        parent[next] = e;
        queue.push_back(next);
      }
    }
  }

  std::vector<char> selected(n, 0);
  for (int id : cut)
  {
    if (id >= 0 && static_cast<std::size_t>(id) < n && !selected[id])
    {
      selected[id] = 1;
      if (leaflet(id) && !touching[static_cast<std::size_t>(id)].empty())
      {
        result.CutInsertions.push_back(id);
      }
    }
  }
  // Every kept insertion keeps its path to the tip.
  std::vector<char> keepElement(elements, 0);
  std::vector<char> keepNode(n, 0);
  for (std::size_t id = 0; id < n; ++id)
  {
    if (!leaflet(static_cast<int>(id)) || selected[id] || touching[id].empty())
    {
      continue;
    }
    int node = static_cast<int>(id);
    keepNode[node] = 1;
    while (parent[node] >= 0 && !keepElement[parent[node]])
    {
      keepElement[parent[node]] = 1;
      node = otherEnd(parent[node], node);
      keepNode[node] = 1;
    }
  }
  for (std::size_t e = 0; e < elements; ++e)
  {
    const std::array<int, 2>& ends = graph.Elements[e];
    if (!reached[ends[0]] && !reached[ends[1]])
    {
      ++result.UnrootedElementCount; // hangs from no tip: left alone
      continue;
    }
    const bool treeEdge =
      parent[ends[0]] == static_cast<int>(e) || parent[ends[1]] == static_cast<int>(e);
    const bool keep = treeEdge ? keepElement[e] : (keepNode[ends[0]] && keepNode[ends[1]]);
    if (!keep)
    {
      result.RemoveElement[e] = 1;
      ++result.RemovedElementCount;
    }
  }
  return result;
}

bool AngleInArc(double degrees, double fromDegrees, double toDegrees)
{
  const double span = WrapDegrees(toDegrees - fromDegrees);
  const double along = WrapDegrees(degrees - fromDegrees);
  const double slack = 1e-9;
  return along <= span + slack || along >= 360.0 - slack;
}

std::vector<int> OrderAlongArc(const std::vector<double>& degrees)
{
  std::vector<int> order(degrees.size());
  std::iota(order.begin(), order.end(), 0);
  if (order.size() < 2)
  {
    return order;
  }
  std::stable_sort(order.begin(),
                   order.end(),
                   [&](int a, int b) { return WrapDegrees(degrees[a]) < WrapDegrees(degrees[b]); });
  // Start after the widest gap (the gap from the last back to the first counts too).
  std::size_t start = 0;
  double widest = -1.0;
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    const std::size_t previous = (k + order.size() - 1) % order.size();
    const double gap = WrapDegrees(degrees[order[k]] - degrees[order[previous]]);
    if (gap > widest + 1e-12)
    {
      widest = gap;
      start = k;
    }
  }
  std::rotate(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(start), order.end());
  return order;
}

std::vector<int> SpreadEvenly(int available, int count)
{
  std::vector<int> picked;
  if (count < 1 || count > available)
  {
    return picked;
  }
  for (int k = 0; k < count; ++k)
  {
    picked.push_back(static_cast<int>(std::floor((k + 0.5) * available / count)));
  }
  return picked;
}

double AutomaticNeochordLength(const ValveFrame& frame, const Point3& tip, const Point3& node)
{
  const Point3 onPlane = node - frame.Height(node) * frame.Z();
  return (onPlane - tip).norm();
}

Neochord LayNeochord(const Point3& tip,
                     const Point3& node,
                     double length,
                     int elements,
                     const Point3& bowToward)
{
  Neochord chord;
  const Point3 span = node - tip;
  const double d = span.norm();
  chord.StraightDistance = d;
  chord.ElementRestLength = length / elements;
  chord.Slack = length > d * (1.0 + 1e-9);
  const Point3 along = span / d;
  if (!chord.Slack)
  {
    for (int k = 1; k < elements; ++k)
    {
      chord.Interior.push_back(tip + span * (static_cast<double>(k) / elements));
    }
    return chord;
  }
  // The bow: toward bowToward, across the chord; any normal where that is along it.
  Point3 side = (bowToward - tip) - (bowToward - tip).dot(along) * along;
  if (side.norm() < 1e-9 * (1.0 + d))
  {
    side = along.unitOrthogonal();
  }
  side.normalize();
  // The n elements are equal chords of a circular arc: with φ the angle the arc subtends,
  // d = 2 R sin(φ/2) and each element L / n = 2 R sin(φ/2n), so d/L = sin(φ/2) / (n sin(φ/2n)),
  // which falls from 1 to 0 as φ goes from 0 to 2π: bisect.
  const double ratio = d / length;
  const double n = elements;
  double low = 0.0;
  double high = 2.0 * Pi;
  for (int iteration = 0; iteration < 100; ++iteration)
  {
    const double middle = 0.5 * (low + high);
    const double value = std::sin(0.5 * middle) / (n * std::sin(0.5 * middle / n));
    (value > ratio ? low : high) = middle;
  }
  const double phi = 0.5 * (low + high);
  const double radius = length / (2.0 * n * std::sin(0.5 * phi / n));
  // Centre on the far side from the bow: the arc's middle bulges toward `side`.
  const Point3 middle = tip + 0.5 * span;
  const Point3 centre = middle - radius * std::cos(0.5 * phi) * side;
  // From the tip's direction u turn through the bulge's (side, half way) to the node's.
  const Point3 u = (tip - centre) / radius;
  Point3 w = side - side.dot(u) * u;
  w.normalize();
  for (int k = 1; k < elements; ++k)
  {
    const double angle = phi * k / elements;
    chord.Interior.push_back(centre + radius * (std::cos(angle) * u + std::sin(angle) * w));
  }
  return chord;
}

const std::array<NeochordMaterial, 2>& NeochordMaterials()
{
  static const std::array<NeochordMaterial, 2> materials{ {
    { "CV-4", 0.35, 100.0 },
    { "CV-5", 0.27, 100.0 },
  } };
  return materials;
}
}

namespace mitral
{
namespace
{
/// The first option of @p options that is out of range, as "what is wrong", or "".
std::string BadOption(const ChordaeEditOptions& options, Segment& segment)
{
  std::ostringstream bad;
  const int selection = static_cast<int>(options.Selection);
  const int tip = static_cast<int>(options.Tip);
  if (selection < 0 || selection > 2)
  {
    bad << "Selection is " << selection << "; it must be 0 (Segment), 1 (AngleRange) or 2 "
        << "(PointSelection)";
  }
  else if (options.Selection == ChordSelection::Segment &&
           !SegmentFromName(options.SegmentName, segment))
  {
    bad << "Segment '" << options.SegmentName << "' is no Carpentier segment (A1 A2 A3 P1 P2 P3)";
  }
  else if (options.AddNeochordae && options.NeochordCount < 1)
  {
    bad << "NeochordCount is " << options.NeochordCount << "; at least 1 neochord is needed";
  }
  else if (options.AddNeochordae && !(options.NeochordLength >= 0.0))
  {
    bad << "NeochordLength is " << options.NeochordLength << " mm; it must be 0 (automatic) or "
        << "a positive length";
  }
  else if (options.AddNeochordae && (tip < 0 || tip > 2))
  {
    bad << "PapillaryTip is " << tip << "; it must be 0 (Nearer), 1 or 2";
  }
  else if (options.AddNeochordae && (options.NeochordMaterial < 0 || options.NeochordMaterial > 1))
  {
    bad << "NeochordMaterial is " << options.NeochordMaterial
        << "; it must be 0 (CV-4) or 1 (CV-5)";
  }
  return bad.str();
}

/// The selected free-edge nodes of @p valve, ordered along their arc; @p arc gets the arc used.
std::vector<int> SelectFreeEdge(const ChordaeValve& valve,
                                const ChordaeEditOptions& options,
                                Segment segment,
                                std::pair<double, double>& arc)
{
  const ValveLandmarks& landmarks = valve.Landmarks;
  const std::size_t nodeCount = valve.Nodes.size();
  arc = { options.Arc[0], options.Arc[1] };
  if (options.Selection == ChordSelection::Segment)
  {
    arc = SegmentArcDegrees(landmarks, segment);
  }
  // A segment's nodes: those with more than half of their leaflet elements in its set (the
  // boundary nodes, half and half, by their angle); without the set, by angle alone.
  const std::vector<char>& segmentSet = valve.SegmentSets[static_cast<std::size_t>(segment)];
  const bool haveSet = !segmentSet.empty();
  std::vector<std::array<int, 2>> inSegment(nodeCount, { { 0, 0 } });
  for (std::size_t c = 0;
       haveSet && options.Selection == ChordSelection::Segment && c < valve.Elements.size();
       ++c)
  {
    if (!valve.Line[c])
    {
      for (int id : valve.Elements[c])
      {
        auto& count = inSegment[static_cast<std::size_t>(id)];
        count[0] += segmentSet[c] != 0;
        ++count[1];
      }
    }
  }
  auto segmentHas = [&](std::size_t p, double theta)
  {
    const auto& count = inSegment[p];
    const bool byAngle = landmarks.SegmentAt(theta) == segment;
    return haveSet && count[1] > 0
             ? 2 * count[0] > count[1] || (2 * count[0] == count[1] && byAngle)
             : byAngle;
  };
  std::vector<int> chosen;
  std::vector<double> angles;
  for (std::size_t p = 0; p < nodeCount; ++p)
  {
    if (!valve.FreeEdge[p])
    {
      continue;
    }
    const double theta = landmarks.Frame.AngleDegrees(valve.Nodes[p]);
    const bool in = options.Selection == ChordSelection::Points
                      ? p < valve.Selected.size() && valve.Selected[p] != 0
                    : options.Selection == ChordSelection::Segment
                      ? segmentHas(p, theta)
                      : AngleInArc(theta, arc.first, arc.second);
    if (in)
    {
      chosen.push_back(static_cast<int>(p));
      angles.push_back(theta);
    }
  }
  std::vector<int> ordered;
  for (int k : OrderAlongArc(angles))
  {
    ordered.push_back(chosen[static_cast<std::size_t>(k)]);
  }
  return ordered;
}

/// The native chordae of @p valve as a graph; @p chordElements gets their element ids.
ChordGraph MakeChordGraph(const ChordaeValve& valve, std::vector<std::size_t>& chordElements)
{
  ChordGraph graph;
  graph.NodeCount = static_cast<int>(valve.Nodes.size());
  graph.LeafletNode.assign(valve.Nodes.size(), 0);
  for (std::size_t c = 0; c < valve.Elements.size(); ++c)
  {
    const std::vector<int>& ids = valve.Elements[c];
    if (valve.Line[c] && ids.size() == 2 && valve.Chord[c])
    {
      chordElements.push_back(c);
      graph.Elements.push_back({ { ids[0], ids[1] } });
    }
    else if (!valve.Line[c])
    {
      for (int id : ids)
      {
        graph.LeafletNode[static_cast<std::size_t>(id)] = 1;
      }
    }
  }
  for (int tip : valve.Tips)
  {
    if (tip >= 0)
    {
      graph.TipNodes.push_back(tip);
    }
  }
  return graph;
}

/// Keeps the elements @p result says, the nodes they or the tips use, and their rest lengths.
void KeepElements(const ChordaeValve& valve, ChordaeEditResult& result)
{
  const std::size_t nodeCount = valve.Nodes.size();
  std::vector<char> used(nodeCount, 0);
  std::vector<char> keepNode(nodeCount, 1);
  for (std::size_t c = 0; c < valve.Elements.size(); ++c)
  {
    for (int id : valve.Elements[c])
    {
      const auto p = static_cast<std::size_t>(id);
      used[p] = used[p] || result.KeepElement[c];
      keepNode[p] = 0; // on some element: kept only if a kept element uses it
    }
  }
  result.NewNodeId.assign(nodeCount, -1);
  int next = 0;
  for (std::size_t p = 0; p < nodeCount; ++p)
  {
    const int id = static_cast<int>(p);
    if (keepNode[p] || used[p] || id == valve.Tips[0] || id == valve.Tips[1])
    {
      result.NewNodeId[p] = next++;
    }
  }
  for (std::size_t c = 0; c < valve.Elements.size(); ++c)
  {
    if (!result.KeepElement[c])
    {
      continue;
    }
    const std::vector<int>& ids = valve.Elements[c];
    const bool line = valve.Line[c] && ids.size() == 2;
    result.Neochord.push_back(!valve.Neochord.empty() && valve.Neochord[c] != 0);
    result.RestLength.push_back(!valve.RestLength.empty() ? valve.RestLength[c]
                                : line ? (valve.Nodes[static_cast<std::size_t>(ids[1])] -
                                          valve.Nodes[static_cast<std::size_t>(ids[0])])
                                           .norm()
                                       : 0.0);
  }
}

/// Lays a neochord to each of @p nodes (neochordae from the tips the options say).
void AddNeochordae(const ChordaeValve& valve,
                   const ChordaeEditOptions& options,
                   const std::vector<int>& nodes,
                   ChordaeEditResult& result)
{
  // The automatic length is the distance from the tip to the node's estimated systolic
  // position, the length ValveClosure gives a native chord (SystolicChordLength.h): the
  // neochord holds the free edge where a sound chord would.
  std::vector<Point3> systole;
  if (!nodes.empty() && !(options.NeochordLength > 0.0) && valve.SystolicPositions)
  {
    systole = valve.SystolicPositions();
  }
  const ValveFrame& frame = valve.Landmarks.Frame;
  const auto& tips = valve.Tips;
  int nextNode = 0;
  for (int id : result.NewNodeId)
  {
    nextNode = std::max(nextNode, id + 1);
  }
  double lengthSum = 0.0;
  for (int node : nodes)
  {
    const Point3& at = valve.Nodes[static_cast<std::size_t>(node)];
    int tip = options.Tip == NeochordTip::Tip1 ? 0 : (options.Tip == NeochordTip::Tip2 ? 1 : -1);
    if (tip < 0)
    {
      tip = tips[1] < 0 ||
                (tips[0] >= 0 && (valve.Nodes[static_cast<std::size_t>(tips[0])] - at).norm() <=
                                   (valve.Nodes[static_cast<std::size_t>(tips[1])] - at).norm())
              ? 0
              : 1;
    }
    const int tipNode = tips[static_cast<std::size_t>(tip)];
    const Point3& from = valve.Nodes[static_cast<std::size_t>(tipNode)];
    const double length = options.NeochordLength > 0.0 ? options.NeochordLength
                          : static_cast<std::size_t>(node) < systole.size()
                            ? (systole[static_cast<std::size_t>(node)] - from).norm()
                            : AutomaticNeochordLength(frame, from, at);
    const Neochord chord =
      LayNeochord(from, at, length, NeochordElements, frame.Origin + frame.Height(at) * frame.Z());
    if (!chord.Slack && length < chord.StraightDistance * (1.0 - 1e-9))
    {
      std::ostringstream warning;
      warning << "The neochord to node " << node << " is " << length << " mm long, "
              << chord.StraightDistance << " mm short of reaching it unstretched; "
              << "RestLength holds its length (the mesh shows it straight).";
      result.Warnings.push_back(warning.str());
    }
    int previous = result.NewNodeId[static_cast<std::size_t>(tipNode)];
    for (int e = 0; e < NeochordElements; ++e)
    {
      int next = result.NewNodeId[static_cast<std::size_t>(node)];
      if (e + 1 < NeochordElements)
      {
        next = nextNode++;
        result.AddedNodes.push_back(chord.Interior[static_cast<std::size_t>(e)]);
      }
      result.AddedLines.push_back({ { previous, next } });
      result.Neochord.push_back(1);
      result.RestLength.push_back(chord.ElementRestLength);
      previous = next;
    }
    lengthSum += length;
  }
  result.NeochordCount = static_cast<int>(nodes.size());
  result.NeochordLength = nodes.empty() ? 0.0 : lengthSum / static_cast<double>(nodes.size());
}
}

bool EditChordae(const ChordaeValve& valve,
                 const ChordaeEditOptions& options,
                 ChordaeEditResult& result,
                 std::string* error,
                 const std::function<void(double)>& progress)
{
  result = ChordaeEditResult();
  auto fail = [error](const std::string& message)
  {
    if (error)
    {
      *error = message;
    }
    return false;
  };
  auto report = [&progress](double fraction)
  {
    if (progress)
    {
      progress(fraction);
    }
  };
  Segment segment = Segment::P2;
  std::string bad = BadOption(options, segment);
  if (bad.empty() && valve.FreeEdge.size() != valve.Nodes.size())
  {
    bad = "the input has no NSET_FREE_EDGE point array (the free edge the chordae insert on)";
  }
  if (!bad.empty())
  {
    return fail("Cannot edit the chordae: " + bad + ".");
  }

  std::pair<double, double> arc;
  const std::vector<int> ordered = SelectFreeEdge(valve, options, segment, arc);
  if (ordered.empty())
  {
    return fail(
      "Cannot edit the chordae: the selection holds no free-edge node (" +
      (options.Selection == ChordSelection::Points
         ? std::to_string(valve.SelectedCount) + " selected points"
         : "arc " + std::to_string(arc.first) + " to " + std::to_string(arc.second) + " degrees") +
      ").");
  }
  report(0.2);

  std::vector<std::size_t> chordElements;
  const ChordGraph graph = MakeChordGraph(valve, chordElements);
  const auto& tips = valve.Tips;
  if (options.CutChordae && graph.Elements.empty())
  {
    return fail("Cannot cut chordae: the input has none (no VTK_LINE cell in "
                "ELSET_CHORDAE_MAIN or ELSET_CHORDAE_SUB); apply Chordae Generator first.");
  }
  const int tipChoice = static_cast<int>(options.Tip);
  if (options.AddNeochordae &&
      (options.Tip == NeochordTip::Nearer ? tips[0] < 0 && tips[1] < 0
                                          : tips[static_cast<std::size_t>(tipChoice - 1)] < 0))
  {
    const bool nearer = options.Tip == NeochordTip::Nearer;
    return fail("Cannot add neochordae: PapillaryTip is " +
                (nearer ? std::string("Nearer") : std::to_string(tipChoice)) +
                " but the input has no papillary tip node there (NSET_PAPILLARY_" +
                (nearer ? std::string("1/2") : std::to_string(tipChoice)) +
                " is missing or empty); apply Chordae Generator first.");
  }
  const std::vector<int> picked =
    options.AddNeochordae ? SpreadEvenly(static_cast<int>(ordered.size()), options.NeochordCount)
                          : std::vector<int>();
  if (options.AddNeochordae && picked.empty())
  {
    return fail("Cannot add neochordae: NeochordCount is " + std::to_string(options.NeochordCount) +
                " but the selection holds only " + std::to_string(ordered.size()) +
                " free-edge nodes.");
  }
  const ChordCut cut = options.CutChordae ? CutChordae(graph, ordered) : ChordCut();
  if (options.CutChordae && cut.CutInsertions.empty())
  {
    result.Warnings.push_back("None of the " + std::to_string(ordered.size()) +
                              " selected free-edge nodes has a chord left to cut.");
  }
  result.CutChordCount = static_cast<int>(cut.CutInsertions.size());
  report(0.5);

  result.KeepElement.assign(valve.Elements.size(), 1);
  for (std::size_t k = 0; k < chordElements.size() && options.CutChordae; ++k)
  {
    result.KeepElement[chordElements[k]] = !cut.RemoveElement[k];
  }
  KeepElements(valve, result);
  report(0.7);

  std::vector<int> neochordNodes;
  for (int k : picked)
  {
    neochordNodes.push_back(ordered[static_cast<std::size_t>(k)]);
  }
  AddNeochordae(valve, options, neochordNodes, result);
  return true;
}
}
