// SPDX-License-Identifier: BSD-3-Clause
#include "ChordaeBuilder.h"

#include "BoxGrid.h"
#include "ShellTopology.h"
#include "ValveMeasures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace mitral
{
void ChordaeInput::AddCell(const std::vector<int>& nodes, bool shell)
{
  this->Connectivity.insert(this->Connectivity.end(), nodes.begin(), nodes.end());
  this->Offsets.push_back(static_cast<int>(this->Connectivity.size()));
  this->Shell.push_back(shell ? 1 : 0);
}

namespace
{
bool Flag(const std::vector<char>& flags, std::size_t k)
{
  return k < flags.size() && flags[k] != 0;
}

/// The triangles of the shells: a quad split along its shorter diagonal, as VTK intersects a
/// line with a quad, any other polygon fanned from its first corner.
std::vector<std::array<Point3, 3>> Facets(const std::vector<std::vector<int>>& shells,
                                          const std::vector<Point3>& points)
{
  std::vector<std::array<Point3, 3>> facets;
  facets.reserve(2 * shells.size());
  for (const std::vector<int>& face : shells)
  {
    auto at = [&](std::size_t k) -> const Point3&
    { return points[static_cast<std::size_t>(face[k])]; };
    if (face.size() == 4 && (at(0) - at(2)).squaredNorm() > (at(1) - at(3)).squaredNorm())
    {
      facets.push_back({ at(0), at(1), at(3) });
      facets.push_back({ at(1), at(2), at(3) });
      continue;
    }
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
    {
      facets.push_back({ at(0), at(k), at(k + 1) });
    }
  }
  return facets;
}

std::string Text(const Point3& p)
{
  std::ostringstream out;
  out << p.transpose();
  return out.str();
}
}

int CountChordsCrossing(const std::vector<std::vector<int>>& shells,
                        const std::vector<Point3>& points,
                        const Chordae& chordae)
{
  const TriangleGrid facets(Facets(shells, points));
  if (facets.Empty())
  {
    return 0;
  }
  const auto existing = static_cast<int>(points.size());
  auto at = [&](int id) -> const Point3&
  {
    return id < existing ? points[static_cast<std::size_t>(id)]
                         : chordae.NewNodes[static_cast<std::size_t>(id - existing)];
  };
  // The leaflet's edges count as the leaflet: a chord through one crosses.
  constexpr double onEdge = -1e-9;
  int crossing = 0;
  for (const Chord& chord : chordae.Chords)
  {
    bool crosses = false;
    for (std::size_t k = 0; !crosses && k + 1 < chord.Nodes.size(); ++k)
    {
      const Point3 a = at(chord.Nodes[k]);
      const Point3 b = at(chord.Nodes[k + 1]);
      const double margin = std::min(0.05, 0.25 * (b - a).norm()); // mm kept off each end
      const Point3 d = (b - a).normalized() * margin;
      crosses = facets.FirstCrossed(a + d, b - d, onEdge) >= 0;
    }
    crossing += crosses ? 1 : 0;
  }
  return crossing;
}

ChordaeResult AddChordae(const ChordaeInput& input,
                         const ChordaeParameters& given,
                         const std::function<void(double)>& progress)
{
  ChordaeResult result;
  auto report = [&](double fraction)
  {
    if (progress)
    {
      progress(fraction);
    }
  };
  const std::size_t nodeCount = input.Nodes.size();
  const int cellCount = input.CellCount();
  if (nodeCount == 0)
  {
    result.Error = "Cannot add chordae: the input mesh is empty.";
    return result;
  }
  for (std::size_t p = 0; p < nodeCount; ++p)
  {
    if (!input.Nodes[p].allFinite())
    {
      std::ostringstream out;
      out << "Cannot add chordae: node " << p << " has a non-finite coordinate ("
          << input.Nodes[p].x() << ", " << input.Nodes[p].y() << ", " << input.Nodes[p].z() << ").";
      result.Error = out.str();
      return result;
    }
  }
  if (input.FreeEdge.size() != nodeCount)
  {
    result.Error = "Cannot add chordae: the input has no NSET_FREE_EDGE point array; apply Point "
                   "Cloud To Leaflet (or keep the free-edge set) first.";
    return result;
  }
  for (int c = 0; c < cellCount; ++c)
  {
    for (int k = input.Offsets[static_cast<std::size_t>(c)];
         k < input.Offsets[static_cast<std::size_t>(c) + 1];
         ++k)
    {
      const int id = input.Connectivity[static_cast<std::size_t>(k)];
      if (id < 0 || static_cast<std::size_t>(id) >= nodeCount)
      {
        result.Error = "Cannot add chordae: cell " + std::to_string(c) + " uses node " +
                       std::to_string(id) + ", not one of the " + std::to_string(nodeCount) +
                       " nodes.";
        return result;
      }
    }
  }

  // 1. Drop earlier chordae and the nodes only they (or an old tip set) used.
  std::vector<char> usedByLeaflet(nodeCount, 0);
  std::vector<char> usedByChord(nodeCount, 0);
  for (int c = 0; c < cellCount; ++c)
  {
    const bool chord = Flag(input.OldChord, static_cast<std::size_t>(c));
    for (int k = input.Offsets[static_cast<std::size_t>(c)];
         k < input.Offsets[static_cast<std::size_t>(c) + 1];
         ++k)
    {
      (chord ? usedByChord : usedByLeaflet)[static_cast<std::size_t>(
        input.Connectivity[static_cast<std::size_t>(k)])] = 1;
    }
    if (!chord)
    {
      result.KeptCells.push_back(c);
    }
  }
  result.NodeMap.assign(nodeCount, -1);
  for (std::size_t p = 0; p < nodeCount; ++p)
  {
    const bool chordOnly = usedByChord[p] && !usedByLeaflet[p];
    if (chordOnly || (Flag(input.OldTip, p) && !usedByLeaflet[p]))
    {
      continue;
    }
    result.NodeMap[p] = static_cast<int>(result.Nodes.size());
    result.Nodes.push_back(input.Nodes[p]);
  }
  report(0.2);

  // 2. The free edge: kept free-edge nodes and the boundary edges of the kept shells joining two.
  const std::vector<Point3>& nodes = result.Nodes;
  std::vector<char> onFreeEdge(nodes.size(), 0);
  std::vector<int> freeEdgeNodes;
  std::vector<Point3> freeEdgePoints;
  std::vector<Point3> annulusPoints;
  std::vector<int> inputAnnulus;
  std::vector<int> inputFreeEdge;
  for (std::size_t p = 0; p < nodeCount; ++p)
  {
    const int id = result.NodeMap[p];
    const bool annulus = Flag(input.Annulus, p);
    if (annulus)
    {
      inputAnnulus.push_back(static_cast<int>(p));
    }
    if (input.FreeEdge[p])
    {
      inputFreeEdge.push_back(static_cast<int>(p));
    }
    if (id >= 0 && input.FreeEdge[p])
    {
      onFreeEdge[static_cast<std::size_t>(id)] = 1;
      freeEdgeNodes.push_back(id);
      freeEdgePoints.push_back(nodes[static_cast<std::size_t>(id)]);
    }
    if (id >= 0 && annulus)
    {
      annulusPoints.push_back(nodes[static_cast<std::size_t>(id)]);
    }
  }
  ShellTopology topology;
  std::vector<std::vector<int>> shells;
  for (int c : result.KeptCells)
  {
    if (!Flag(input.Shell, static_cast<std::size_t>(c)))
    {
      continue;
    }
    std::vector<int> face;
    for (int k = input.Offsets[static_cast<std::size_t>(c)];
         k < input.Offsets[static_cast<std::size_t>(c) + 1];
         ++k)
    {
      face.push_back(
        result.NodeMap[static_cast<std::size_t>(input.Connectivity[static_cast<std::size_t>(k)])]);
    }
    topology.AddFace(face.data(), face.size());
    shells.push_back(std::move(face));
  }
  topology.Finish();
  const std::vector<ShellTopology::Edge> freeEdgeEdges = topology.BoundaryEdgesWithin(
    [&](int id) { return onFreeEdge[static_cast<std::size_t>(id)] != 0; });

  // 3. Everything directional comes from the valve's own frame.
  std::vector<char> onAnterior;
  if (!input.Anterior.empty() && !input.Carried)
  {
    onAnterior.assign(nodeCount, 0);
    for (int c = 0; c < cellCount; ++c)
    {
      if (Flag(input.Anterior, static_cast<std::size_t>(c)))
      {
        for (int k = input.Offsets[static_cast<std::size_t>(c)];
             k < input.Offsets[static_cast<std::size_t>(c) + 1];
             ++k)
        {
          onAnterior[static_cast<std::size_t>(input.Connectivity[static_cast<std::size_t>(k)])] = 1;
        }
      }
    }
  }
  result.Landmarks = LandmarksOfSets(input.Nodes,
                                     inputAnnulus,
                                     onAnterior,
                                     inputFreeEdge,
                                     input.Carried ? &*input.Carried : nullptr);
  const ValveLandmarks& landmarks = result.Landmarks;
  const ValveFrame& frame = landmarks.Frame;
  const std::vector<FreeEdgePiece> pieces =
    OrderFreeEdge(freeEdgeNodes, freeEdgeEdges, nodes, frame.Origin, frame.Z(), frame.X());
  report(0.4);

  // 4. The papillary tips.
  ChordaeParameters parameters = given;
  if (parameters.AutoPlacePapillaryMuscles)
  {
    if (annulusPoints.size() < 3)
    {
      result.Error = "Cannot place the papillary muscles automatically: the input has " +
                     std::to_string(annulusPoints.size()) +
                     " NSET_ANNULUS nodes (at least 3 are needed); set PapillaryMuscle1/2.";
      return result;
    }
    parameters.PapillaryTips = EstimatePapillaryTips(landmarks, annulusPoints, freeEdgePoints);
  }
  std::string error;
  if (!ValidateChordae(pieces, parameters, &error))
  {
    result.Error = "Cannot add chordae: " + error + ".";
    return result;
  }
  for (int k = 0; k < 2; ++k)
  {
    const double height = frame.Height(parameters.PapillaryTips[static_cast<std::size_t>(k)]);
    if (height >= 0.0)
    {
      std::ostringstream out;
      out << "PapillaryMuscle" << k + 1 << " ("
          << Text(parameters.PapillaryTips[static_cast<std::size_t>(k)]) << ") lies " << height
          << " mm on or above the annulus plane; papillary tips belong below it, in the "
             "ventricle (toward -z).";
      result.Warnings.push_back(out.str());
    }
  }

  // 5. The chordae; automatic tips whose chordae pass through the leaflet (a wide, dilated
  // annulus) are brought toward the valve axis in steps until no chord crosses.
  Chordae chordae = BuildChordae(nodes, pieces, parameters);
  int crossing = CountChordsCrossing(shells, nodes, chordae);
  for (int step = 1; parameters.AutoPlacePapillaryMuscles && crossing > 0 && step <= 8; ++step)
  {
    ChordaeParameters moved = parameters;
    moved.PapillaryTips =
      EstimatePapillaryTips(landmarks, annulusPoints, freeEdgePoints, 1.0 - 0.1 * step);
    Chordae candidate = BuildChordae(nodes, pieces, moved);
    const int candidateCrossing = CountChordsCrossing(shells, nodes, candidate);
    if (candidateCrossing < crossing)
    {
      parameters = moved;
      chordae = std::move(candidate);
      crossing = candidateCrossing;
    }
  }
  if (crossing > 0)
  {
    result.Warnings.push_back(std::to_string(crossing) + " of " +
                              std::to_string(chordae.Chords.size()) +
                              " chordae cross the leaflet surface; check the papillary tip "
                              "positions.");
  }
  report(0.7);

  // 6. The truss elements and the figures.
  ChordaeFigures& figures = result.Figures;
  double lengthSum = 0.0;
  figures.ChordLengthMin = HUGE_VAL;
  figures.MainChordLengthMin = HUGE_VAL;
  for (const Chord& chord : chordae.Chords)
  {
    for (std::size_t k = 0; k + 1 < chord.Nodes.size(); ++k)
    {
      result.Elements.push_back({ chord.Nodes[k], chord.Nodes[k + 1] });
      result.MainElement.push_back(chord.Main ? 1 : 0);
    }
    lengthSum += chord.Length;
    figures.ChordLengthMin = std::min(figures.ChordLengthMin, chord.Length);
    figures.ChordLengthMax = std::max(figures.ChordLengthMax, chord.Length);
    if (chord.Main)
    {
      ++figures.MainChordCount;
      figures.MainChordLengthMin = std::min(figures.MainChordLengthMin, chord.Length);
      figures.MainChordLengthMax = std::max(figures.MainChordLengthMax, chord.Length);
    }
  }
  figures.ChordCount = static_cast<int>(chordae.Chords.size());
  figures.SubChordCount = figures.ChordCount - figures.MainChordCount;
  figures.CrossingChordCount = crossing;
  figures.ChordLengthMean = lengthSum / std::max(figures.ChordCount, 1);
  result.Parameters = parameters;
  result.Chordae = std::move(chordae);
  return result;
}
}
