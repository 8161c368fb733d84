// SPDX-License-Identifier: BSD-3-Clause
#include "ValveMeasures.h"

#include "ChordaeTopology.h"
#include "LeafletMesh.h"
#include "MeshQuality.h"
#include "ShellTopology.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace mitral
{
namespace
{
using Edge = ShellTopology::Edge;

std::vector<char> Membership(const std::vector<int>* ids, std::size_t count)
{
  std::vector<char> member(count, 0);
  if (ids)
  {
    for (int id : *ids)
    {
      member[static_cast<std::size_t>(id)] = 1;
    }
  }
  return member;
}

/// Leaflet boundary edges (used by one shell element), each once.
std::vector<Edge> BoundaryEdges(const FEModel& model)
{
  return ShellTopology(model.Offsets,
                       model.Connectivity,
                       [&model](int e) { return IsLeafletKind(model.Kinds[static_cast<std::size_t>(e)]); })
    .BoundaryEdges();
}

double SetBoundaryLength(const FEModel& model,
                         const std::vector<Edge>& boundary,
                         const std::string& set)
{
  const std::vector<char> member =
    Membership(FEModel::FindSet(model.NodeSets, set), model.Nodes.size());
  std::vector<Edge> inSet;
  for (const Edge& e : boundary)
  {
    if (member[static_cast<std::size_t>(e.first)] && member[static_cast<std::size_t>(e.second)])
    {
      inSet.push_back(e);
    }
  }
  return ShellTopology::Length(inSet, model.Nodes);
}

/// Chains of the truss elements of one set: their lengths.
std::vector<double> ChordLengths(const FEModel& model, const std::vector<int>& elements)
{
  std::map<int, std::vector<std::pair<int, int>>> around; // node -> (neighbour, element)
  for (int e : elements)
  {
    const int begin = model.Offsets[static_cast<std::size_t>(e)];
    const int a = model.Connectivity[static_cast<std::size_t>(begin)];
    const int b = model.Connectivity[static_cast<std::size_t>(begin + 1)];
    around[a].emplace_back(b, e);
    around[b].emplace_back(a, e);
  }
  std::map<int, bool> used;
  std::vector<double> lengths;
  for (const auto& entry : around)
  {
    if (entry.second.size() == 2)
    {
      continue; // chains start where they branch, end or meet a tip
    }
    for (const auto& step : entry.second)
    {
      if (used[step.second])
      {
        continue;
      }
      double length = 0.0;
      int previous = entry.first;
      int current = step.first;
      int element = step.second;
      for (;;)
      {
        used[element] = true;
        length += (model.Nodes[static_cast<std::size_t>(previous)] -
                   model.Nodes[static_cast<std::size_t>(current)])
                    .norm();
        const auto& next = around[current];
        if (next.size() != 2)
        {
          break;
        }
        const auto& onward = next[0].second == element ? next[1] : next[0];
        previous = current;
        current = onward.first;
        element = onward.second;
      }
      lengths.push_back(length);
    }
  }
  return lengths;
}
}

ValveLandmarks LandmarksOfSets(const std::vector<Point3>& nodes,
                               const std::vector<int>& annulus,
                               const std::vector<char>& onAnterior,
                               const std::vector<int>& freeEdge,
                               const ValveLandmarks* carried)
{
  std::vector<Point3> loop;
  std::vector<char> anterior;
  for (int id : annulus)
  {
    const auto k = static_cast<std::size_t>(id);
    loop.push_back(nodes[k]);
    anterior.push_back(k < onAnterior.size() ? onAnterior[k] : 0);
  }
  if (carried)
  {
    ValveLandmarks landmarks = *carried;
    for (std::size_t k = 0; k < 2; ++k)
    {
      landmarks.CommissurePoints[k] =
        LoopPointAtAngle(landmarks.Frame, loop, landmarks.CommissureAngles[k]);
    }
    landmarks.AnteriorMidpoint = LoopPointAtAngle(landmarks.Frame, loop, 0.0);
    return landmarks;
  }
  Point3 centroid = Point3::Zero();
  for (int id : freeEdge)
  {
    centroid += nodes[static_cast<std::size_t>(id)];
  }
  if (!freeEdge.empty())
  {
    centroid /= static_cast<double>(freeEdge.size());
  }
  return LandmarksFromMesh(loop, anterior, centroid);
}

ValveLandmarks LandmarksOfModel(const FEModel& model, const std::vector<int>& annulusSet)
{
  if (model.HasLandmarks)
  {
    return model.Landmarks;
  }
  // Anterior annulus nodes: those of an ANTERIOR element.
  std::vector<char> onAnterior(model.Nodes.size(), 0);
  if (const std::vector<int>* anterior = FEModel::FindSet(model.ElementSets, "ANTERIOR"))
  {
    for (int e : *anterior)
    {
      const auto at = static_cast<std::size_t>(e);
      for (int k = model.Offsets[at]; k < model.Offsets[at + 1]; ++k)
      {
        onAnterior[static_cast<std::size_t>(model.Connectivity[static_cast<std::size_t>(k)])] = 1;
      }
    }
  }
  const std::vector<int>* freeEdge = FEModel::FindSet(model.NodeSets, "FREE_EDGE");
  return LandmarksOfSets(
    model.Nodes, annulusSet, onAnterior, freeEdge ? *freeEdge : std::vector<int>());
}

double FindMeasure(const std::vector<ValveMeasure>& measures, const std::string& name)
{
  for (const ValveMeasure& m : measures)
  {
    if (m.Name == name)
    {
      return m.Value;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::vector<ValveMeasure> MeasureValve(const FEModel& model)
{
  std::vector<ValveMeasure> rows;
  const std::vector<Edge> boundary = BoundaryEdges(model);
  const std::vector<int>* annulusSet = FEModel::FindSet(model.NodeSets, "ANNULUS");
  if (annulusSet && annulusSet->size() >= 3)
  {
    const ValveLandmarks landmarks = LandmarksOfModel(model, *annulusSet);
    const ValveFrame& frame = landmarks.Frame;
    // The annulus in the valve frame, ordered by angle.
    std::vector<std::pair<double, Point3>> loop;
    for (int id : *annulusSet)
    {
      const Point3 p = model.Nodes[static_cast<std::size_t>(id)];
      loop.emplace_back(frame.AngleDegrees(p), frame.ToValve(p));
    }
    std::sort(loop.begin(), loop.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    double lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL };
    double hi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
    double twiceArea = 0.0;
    for (std::size_t k = 0; k < loop.size(); ++k)
    {
      const Point3& a = loop[k].second;
      const Point3& b = loop[(k + 1) % loop.size()].second;
      for (int axis = 0; axis < 3; ++axis)
      {
        lo[axis] = std::min(lo[axis], a[axis]);
        hi[axis] = std::max(hi[axis], a[axis]);
      }
      twiceArea += a.x() * b.y() - a.y() * b.x();
    }
    std::vector<Point3> annulus;
    for (int id : *annulusSet)
    {
      annulus.push_back(model.Nodes[static_cast<std::size_t>(id)]);
    }
    auto at = [&](double theta) { return LoopPointAtAngle(frame, annulus, theta); };
    const double ap = (at(0.0) - at(180.0)).norm();
    const double commissural =
      (at(landmarks.CommissureAngles[0]) - at(landmarks.CommissureAngles[1])).norm();
    const double transverse = hi[1] - lo[1];
    rows.push_back({ "AnnulusPerimeter", SetBoundaryLength(model, boundary, "ANNULUS"), "mm" });
    rows.push_back({ "AnteroposteriorDiameter", ap, "mm" });
    rows.push_back({ "CommissuralDiameter", commissural, "mm" });
    rows.push_back({ "SphericityIndex", transverse > 0.0 ? ap / transverse : 0.0, "" });
    rows.push_back({ "CommissureAngle1", landmarks.CommissureAngles[0], "deg" });
    rows.push_back({ "CommissureAngle2", landmarks.CommissureAngles[1], "deg" });
    rows.push_back({ "AnnularHeight", hi[2] - lo[2], "mm" });
    rows.push_back({ "AnnulusProjectedArea", 0.5 * std::fabs(twiceArea), "mm2" });
  }
  if (FEModel::FindSet(model.NodeSets, "FREE_EDGE"))
  {
    rows.push_back({ "FreeEdgePerimeter", SetBoundaryLength(model, boundary, "FREE_EDGE"), "mm" });
  }

  // Leaflet areas and quality.
  std::vector<double> area(static_cast<std::size_t>(model.GetNumberOfElements()), 0.0);
  QualitySummary quality;
  double total = 0.0;
  long shells = 0;
  long trusses = 0;
  for (int e = 0; e < model.GetNumberOfElements(); ++e)
  {
    if (!IsLeafletKind(model.Kinds[static_cast<std::size_t>(e)]))
    {
      ++trusses;
      continue;
    }
    Point3 corners[4];
    const int begin = model.Offsets[static_cast<std::size_t>(e)];
    const int n = model.Offsets[static_cast<std::size_t>(e) + 1] - begin;
    for (int k = 0; k < n; ++k)
    {
      corners[k] =
        model
          .Nodes[static_cast<std::size_t>(model.Connectivity[static_cast<std::size_t>(begin + k)])];
    }
    area[static_cast<std::size_t>(e)] = PolygonArea(corners, n);
    total += area[static_cast<std::size_t>(e)];
    quality.Add(corners, n);
    ++shells;
  }
  rows.push_back({ "LeafletArea", total, "mm2" });
  const std::pair<const char*, const char*> areas[] = {
    { "ANTERIOR", "AnteriorArea" }, { "POSTERIOR", "PosteriorArea" }, { "A1", "SegmentA1Area" },
    { "A2", "SegmentA2Area" },      { "A3", "SegmentA3Area" },        { "P1", "SegmentP1Area" },
    { "P2", "SegmentP2Area" },      { "P3", "SegmentP3Area" }
  };
  for (const auto& [set, label] : areas)
  {
    if (const std::vector<int>* members = FEModel::FindSet(model.ElementSets, set))
    {
      double sum = 0.0;
      for (int e : *members)
      {
        sum += area[static_cast<std::size_t>(e)];
      }
      rows.push_back({ label, sum, "mm2" });
    }
  }

  // Chordae.
  std::vector<double> chords;
  for (const char* name : { "CHORDAE_MAIN", "CHORDAE_SUB" })
  {
    if (const std::vector<int>* set = FEModel::FindSet(model.ElementSets, name))
    {
      const std::vector<double> lengths = ChordLengths(model, *set);
      chords.insert(chords.end(), lengths.begin(), lengths.end());
    }
  }
  if (!chords.empty())
  {
    double sum = 0.0;
    for (double l : chords)
    {
      sum += l;
    }
    rows.push_back({ "ChordCount", static_cast<double>(chords.size()), "" });
    rows.push_back({ "ChordLengthMin", *std::min_element(chords.begin(), chords.end()), "mm" });
    rows.push_back({ "ChordLengthMean", sum / static_cast<double>(chords.size()), "mm" });
    rows.push_back({ "ChordLengthMax", *std::max_element(chords.begin(), chords.end()), "mm" });
  }

  // Resection.
  for (const char* name : { "CUT_EDGE_1", "CUT_EDGE_2" })
  {
    if (FEModel::FindSet(model.NodeSets, name))
    {
      rows.push_back({ std::string("CutEdge") + name[9] + "Length",
                       SetBoundaryLength(model, boundary, name),
                       "mm" });
    }
  }

  rows.push_back({ "NodeCount", static_cast<double>(model.Nodes.size()), "" });
  rows.push_back({ "ShellElementCount", static_cast<double>(shells), "" });
  rows.push_back({ "TrussElementCount", static_cast<double>(trusses), "" });
  if (shells > 0)
  {
    rows.push_back({ "MinimumAngle", quality.MinimumAngle, "deg" });
    rows.push_back({ "MaximumAspectRatio", quality.MaximumAspectRatio, "" });
  }
  return rows;
}
}
