// SPDX-License-Identifier: BSD-3-Clause
#include "EdgeToEdgeStitch.h"

#include "MeshQuality.h"
#include "SuturePairing.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace mitral
{
namespace
{
using Edge = std::pair<int, int>;
Edge Key(int a, int b)
{
  return a < b ? Edge(a, b) : Edge(b, a);
}

/// A leaflet's free edge: its pieces in order from the anterolateral commissure, each node with
/// its arc length from there (the gaps between pieces not counted).
struct FreeEdgeArc
{
  std::vector<int> Nodes;
  std::vector<double> ArcLength;
  std::vector<int> Piece;
  double Length = 0.0;
};

/// Angle (degrees) of @p p from the anterolateral commissure, growing along the leaflet's arc
/// (clockwise on the anterior leaflet, counter-clockwise on the posterior), in [-90, 270).
double AngleFromLateral(const ValveLandmarks& landmarks, const Point3& p, LeafletSide side)
{
  const double theta = landmarks.Frame.AngleDegrees(p);
  const double lateral = landmarks.CommissureAngles[0];
  const double along = side == LeafletSide::Anterior ? lateral - theta : theta - lateral;
  return WrapDegrees(along + 90.0) - 90.0;
}

bool TraceFreeEdge(const SurfaceCut& mesh,
                   const std::vector<char>& freeEdge,
                   const std::vector<LeafletSide>& side,
                   const ValveLandmarks& landmarks,
                   LeafletSide leaflet,
                   FreeEdgeArc& arc,
                   std::string& why)
{
  const char* name = leaflet == LeafletSide::Anterior ? "anterior" : "posterior";
  std::map<Edge, std::pair<int, std::size_t>> uses; // count, first face
  for (std::size_t f = 0; f < mesh.Kept.size(); ++f)
  {
    const std::vector<int>& ring = mesh.Kept[f].Nodes;
    for (std::size_t k = 0; k < ring.size(); ++k)
    {
      auto& use = uses[Key(ring[k], ring[(k + 1) % ring.size()])];
      if (use.first++ == 0)
      {
        use.second = f;
      }
    }
  }
  auto isFree = [&](int id)
  {
    return id >= 0 && static_cast<std::size_t>(id) < freeEdge.size() &&
           freeEdge[static_cast<std::size_t>(id)];
  };
  std::map<int, std::vector<int>> neighbours;
  for (const auto& [edge, use] : uses)
  {
    if (use.first == 1 && use.second < side.size() && side[use.second] == leaflet &&
        isFree(edge.first) && isFree(edge.second))
    {
      neighbours[edge.first].push_back(edge.second);
      neighbours[edge.second].push_back(edge.first);
    }
  }
  if (neighbours.empty())
  {
    why = std::string("the ") + name + " leaflet has no free edge (no boundary edge of its " +
          "elements has both nodes in FREE_EDGE)";
    return false;
  }
  for (const auto& [node, next] : neighbours)
  {
    if (next.size() > 2)
    {
      why = std::string("the ") + name + " free edge branches at node " + std::to_string(node);
      return false;
    }
  }
  // Walk each chain from one of its ends; a closed loop has none.
  std::map<int, bool> visited;
  std::vector<std::vector<int>> pieces;
  for (const auto& [start, next] : neighbours)
  {
    if (next.size() != 1 || visited[start])
    {
      continue;
    }
    std::vector<int> piece{ start };
    visited[start] = true;
    int previous = -1, current = start;
    for (bool moved = true; moved;)
    {
      moved = false;
      for (int candidate : neighbours[current])
      {
        if (candidate != previous && !visited[candidate])
        {
          previous = current;
          current = candidate;
          visited[current] = true;
          piece.push_back(current);
          moved = true;
          break;
        }
      }
    }
    pieces.push_back(piece);
  }
  for (const auto& entry : neighbours)
  {
    if (!visited[entry.first])
    {
      why = std::string("the ") + name + " free edge is a closed loop; it must run from " +
            "commissure to commissure (are ELSET_ANTERIOR and ELSET_POSTERIOR both present?)";
      return false;
    }
  }
  auto angle = [&](int id)
  { return AngleFromLateral(landmarks, mesh.Nodes[static_cast<std::size_t>(id)], leaflet); };
  for (std::vector<int>& piece : pieces)
  {
    if (angle(piece.back()) < angle(piece.front()))
    {
      std::reverse(piece.begin(), piece.end());
    }
  }
  std::sort(pieces.begin(),
            pieces.end(),
            [&](const std::vector<int>& a, const std::vector<int>& b)
            { return angle(a.front()) < angle(b.front()); });
  double length = 0.0;
  for (std::size_t p = 0; p < pieces.size(); ++p)
  {
    for (std::size_t k = 0; k < pieces[p].size(); ++k)
    {
      if (k > 0)
      {
        length += (mesh.Nodes[static_cast<std::size_t>(pieces[p][k])] -
                   mesh.Nodes[static_cast<std::size_t>(pieces[p][k - 1])])
                    .norm();
      }
      arc.Nodes.push_back(pieces[p][k]);
      arc.ArcLength.push_back(length);
      arc.Piece.push_back(static_cast<int>(p));
    }
  }
  arc.Length = length;
  return true;
}

bool SelectWindow(const FreeEdgeArc& arc,
                  double fraction,
                  double width,
                  const char* name,
                  std::vector<int>& nodes,
                  std::string& why)
{
  std::ostringstream message;
  if (width > arc.Length)
  {
    message << "StitchWidth " << width << " mm is wider than the " << name << " free edge ("
            << arc.Length << " mm)";
    why = message.str();
    return false;
  }
  const double centre = fraction * arc.Length;
  const double from = centre - 0.5 * width;
  const double to = centre + 0.5 * width;
  if (from < 0.0 || to > arc.Length)
  {
    message << "a stitch " << width << " mm wide centred " << centre << " mm along the " << name
            << " free edge (fraction " << fraction
            << ") runs past the commissure (the free edge is " << arc.Length
            << " mm); move Position toward A2 or narrow StitchWidth";
    why = message.str();
    return false;
  }
  const double slack = 1e-9 * std::max(1.0, arc.Length);
  int piece = -1;
  for (std::size_t k = 0; k < arc.Nodes.size(); ++k)
  {
    if (arc.ArcLength[k] >= from - slack && arc.ArcLength[k] <= to + slack)
    {
      if (piece >= 0 && arc.Piece[k] != piece)
      {
        message << "the stitch spans a gap in the " << name << " free edge (a resection) at "
                << arc.ArcLength[k] << " mm; move Position away from it";
        why = message.str();
        return false;
      }
      piece = arc.Piece[k];
      nodes.push_back(arc.Nodes[k]);
    }
  }
  if (nodes.size() < 2)
  {
    message << "StitchWidth " << width << " mm holds " << nodes.size() << " node(s) of the " << name
            << " free edge; a stitch needs at least 2 on each leaflet (widen it or refine "
            << "the mesh)";
    why = message.str();
    return false;
  }
  return true;
}
}

bool StitchFraction(const ValveLandmarks& landmarks, double thetaDegrees, double& fraction)
{
  if (!std::isfinite(thetaDegrees))
  {
    return false;
  }
  const double lateral = landmarks.CommissureAngles[0];
  const double arc = WrapDegrees(lateral - landmarks.CommissureAngles[1]);
  const double along = WrapDegrees(lateral - thetaDegrees);
  if (!(arc > 0.0) || !(along > 0.0) || !(along < arc))
  {
    return false;
  }
  fraction = along / arc;
  return true;
}

bool PlaceEdgeToEdgeStitch(SurfaceCut& mesh,
                           const std::vector<char>& freeEdge,
                           const std::vector<LeafletSide>& side,
                           const ValveLandmarks& landmarks,
                           double thetaDegrees,
                           double width,
                           StitchPlacement& placement,
                           std::string* why)
{
  std::string reason;
  auto fail = [&](const std::string& message)
  {
    if (why)
    {
      *why = message;
    }
    return false;
  };
  if (!std::isfinite(width) || width <= 0.0)
  {
    std::ostringstream message;
    message << "StitchWidth " << width << " mm is not a positive length";
    return fail(message.str());
  }
  double fraction = 0.0;
  if (!StitchFraction(landmarks, thetaDegrees, fraction))
  {
    std::ostringstream message;
    message << "Position " << thetaDegrees << " degrees is not on the coaptation line: the "
            << "anterior arc runs from the posteromedial commissure at "
            << landmarks.CommissureAngles[1] << " degrees through 0 (A2) to the anterolateral "
            << "commissure at " << landmarks.CommissureAngles[0] << " degrees";
    return fail(message.str());
  }
  FreeEdgeArc anterior, posterior;
  if (!TraceFreeEdge(mesh, freeEdge, side, landmarks, LeafletSide::Anterior, anterior, reason) ||
      !TraceFreeEdge(mesh, freeEdge, side, landmarks, LeafletSide::Posterior, posterior, reason))
  {
    return fail(reason);
  }
  SutureSides sides;
  if (!SelectWindow(anterior, fraction, width, "anterior", sides.Side1, reason) ||
      !SelectWindow(posterior, fraction, width, "posterior", sides.Side2, reason))
  {
    return fail(reason);
  }
  if (mesh.OnPlane.size() < mesh.Nodes.size())
  {
    mesh.OnPlane.resize(mesh.Nodes.size(), 0u);
  }
  EqualizeSutureSides(sides, mesh);
  placement.Anterior = sides.Side1;
  placement.Posterior = sides.Side2;
  placement.Fraction = fraction;
  placement.AnteriorEdgeLength = anterior.Length;
  placement.PosteriorEdgeLength = posterior.Length;
  placement.AnteriorSpan = PolylineLength(placement.Anterior, mesh.Nodes);
  placement.PosteriorSpan = PolylineLength(placement.Posterior, mesh.Nodes);
  return true;
}

std::vector<Point3> StitchDisplacements(const std::vector<Point3>& nodes,
                                        const StitchPlacement& placement)
{
  std::vector<Point3> motion(nodes.size(), Point3::Zero());
  const std::size_t pairs = std::min(placement.Anterior.size(), placement.Posterior.size());
  for (std::size_t k = 0; k < pairs; ++k)
  {
    const auto a = static_cast<std::size_t>(placement.Anterior[k]);
    const auto p = static_cast<std::size_t>(placement.Posterior[k]);
    const Point3 middle = 0.5 * (nodes[a] + nodes[p]);
    motion[a] = middle - nodes[a];
    motion[p] = middle - nodes[p];
  }
  return motion;
}

const ClipDevice* ClipDevices()
{
  // Grasp width and arm length as published by the makers: Abbott's MitraClip NTR/XTR (third
  // generation) and G4 NT, NTW, XT, XTW (the W sizes 6 mm wide, the X sizes with 12 mm arms);
  // Edwards' PASCAL (10 mm paddles) and PASCAL Ace (6 mm paddles). See
  // docs/sections/edge_to_edge.md.
  static const ClipDevice devices[ClipDeviceCount] = {
    { "MitraClip NTR", 4.0, 9.0 },    { "MitraClip XTR", 4.0, 12.0 },
    { "MitraClip G4 NT", 4.0, 9.0 },  { "MitraClip G4 NTW", 6.0, 9.0 },
    { "MitraClip G4 XT", 4.0, 12.0 }, { "MitraClip G4 XTW", 6.0, 12.0 },
    { "PASCAL", 10.0, 10.0 },         { "PASCAL Ace", 6.0, 10.0 },
  };
  return devices;
}
}

namespace mitral
{
double SmallestAngle(const SurfaceCut& mesh)
{
  QualitySummary quality;
  for (const CutFace& face : mesh.Kept)
  {
    std::vector<Point3> corners;
    for (int id : face.Nodes)
    {
      corners.push_back(mesh.Nodes[static_cast<std::size_t>(id)]);
    }
    quality.Add(corners.data(), static_cast<int>(corners.size()));
  }
  return quality.MinimumAngle;
}

bool StitchLeaflets(const StitchValve& valve,
                    const StitchOptions& options,
                    StitchedLeaflets& result,
                    std::string* error,
                    const std::function<void(double)>& progress)
{
  result = StitchedLeaflets();
  auto fail = [error](const std::string& why)
  {
    if (error)
    {
      *error = "Cannot stitch: " + why + ".";
    }
    return false;
  };
  if (options.Device < 0 || options.Device > ClipDeviceCount)
  {
    return fail("Device " + std::to_string(options.Device) +
                " is neither 0 (Custom) nor one of the clips 1-" + std::to_string(ClipDeviceCount));
  }
  result.Width = options.Width;
  if (options.Device > 0)
  {
    const ClipDevice& device = ClipDevices()[options.Device - 1];
    result.Width = device.GraspWidth;
    result.ArmLength = device.ArmLength;
  }
  result.Position = options.UseStitchPoint ? valve.Landmarks.Frame.AngleDegrees(options.StitchPoint)
                                           : options.Position;
  result.Mesh = valve.Surface;
  result.MinimumAngleBefore = SmallestAngle(result.Mesh);
  if (progress)
  {
    progress(0.3);
  }
  std::string why;
  if (!PlaceEdgeToEdgeStitch(result.Mesh,
                             valve.FreeEdge,
                             valve.Sides,
                             valve.Landmarks,
                             result.Position,
                             result.Width,
                             result.Placement,
                             &why))
  {
    return fail(why);
  }
  if (progress)
  {
    progress(0.6);
  }
  result.Displacement = StitchDisplacements(result.Mesh.Nodes, result.Placement);
  result.MinimumAngleAfter = SmallestAngle(result.Mesh);
  if (result.MinimumAngleAfter < result.MinimumAngleBefore - 1e-9)
  {
    std::ostringstream warning;
    warning << "The nodes inserted for the stitch lowered the leaflet's smallest angle from "
            << result.MinimumAngleBefore << " to " << result.MinimumAngleAfter << " degrees.";
    result.Warnings.push_back(warning.str());
  }
  return true;
}
}
