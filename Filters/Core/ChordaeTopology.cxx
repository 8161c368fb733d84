// SPDX-License-Identifier: BSD-3-Clause
#include "ChordaeTopology.h"

#include "ShellTopology.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

namespace mitral
{
std::vector<FreeEdgePiece> OrderFreeEdge(const std::vector<int>& freeEdgeNodes,
                                         const std::vector<std::pair<int, int>>& edges,
                                         const std::vector<Point3>& points,
                                         const Point3& centre,
                                         const Point3& axis,
                                         const Point3& zeroDirection)
{
  auto theta = [&](int id)
  { return AngleAbout(points[static_cast<std::size_t>(id)], centre, axis, zeroDirection); };
  // The free edge's chains: open ones from their lower-numbered end, in the order of that end,
  // then closed ones (ShellTopology::Chains walks each edge once).
  const std::vector<std::vector<int>> chains = ShellTopology::Chains(edges);
  std::map<int, int> degree;
  for (int id : freeEdgeNodes)
  {
    degree[id];
  }
  for (const auto& edge : edges)
  {
    ++degree[edge.first];
    ++degree[edge.second];
  }
  // Every node lands in one piece. Where the free edge branches (pieces that meet at a node),
  // the node stays in the first chain that reaches it, and a later chain through it is split
  // there, so each piece runs along free-edge edges and no node gets two chords.
  std::set<int> placed;
  std::vector<FreeEdgePiece> pieces;
  auto place = [&](const std::vector<int>& chain, bool closed)
  {
    const std::size_t n = closed ? chain.size() - 1 : chain.size();
    std::size_t start = 0;
    if (closed)
    {
      // A closed chain cut at a node placed before: start after that node, so the run that
      // wraps round the chain's first node stays one piece.
      for (std::size_t k = 0; k < n; ++k)
      {
        if (placed.count(chain[k]))
        {
          start = k + 1;
          closed = false;
          break;
        }
      }
    }
    FreeEdgePiece piece;
    auto flush = [&]()
    {
      if (!piece.Nodes.empty())
      {
        pieces.push_back(std::move(piece));
      }
      piece = FreeEdgePiece();
    };
    for (std::size_t j = 0; j < n; ++j)
    {
      const int id = chain[(start + j) % n];
      if (!placed.insert(id).second)
      {
        flush();
        continue;
      }
      piece.Nodes.push_back(id);
    }
    piece.Closed = closed;
    flush();
  };
  // Open chains and the nodes on no free-edge edge (single-node pieces) by their first node,
  // then the closed chains.
  std::size_t next = 0;
  for (const auto& entry : degree)
  {
    for (; next < chains.size() && degree[chains[next].front()] == 1 &&
           chains[next].front() < entry.first;
         ++next)
    {
      place(chains[next], false);
    }
    if (entry.second == 0)
    {
      place({ entry.first }, false);
    }
  }
  for (; next < chains.size(); ++next)
  {
    const std::vector<int>& chain = chains[next];
    place(chain, chain.size() > 3 && chain.front() == chain.back());
  }
  for (FreeEdgePiece& piece : pieces)
  {
    const std::size_t n = piece.Nodes.size();
    if (n < 2)
    {
      continue;
    }
    // Orient counter-clockwise: the signed angular sweep along the piece must be positive.
    double sweep = 0.0;
    for (std::size_t k = 0; k + 1 < n; ++k)
    {
      sweep += WrapRadians(theta(piece.Nodes[k + 1]) - theta(piece.Nodes[k]));
    }
    if (sweep < 0.0)
    {
      std::reverse(piece.Nodes.begin(), piece.Nodes.end());
    }
    if (piece.Closed)
    {
      // Start at the node nearest to θ = 0, whatever the mesh numbering.
      auto nearest =
        std::min_element(piece.Nodes.begin(),
                         piece.Nodes.end(),
                         [&](int a, int b) { return std::fabs(theta(a)) < std::fabs(theta(b)); });
      std::rotate(piece.Nodes.begin(), nearest, piece.Nodes.end());
    }
  }
  // Pieces in order of their starting angle, so the chord numbering is reproducible.
  std::stable_sort(pieces.begin(),
                   pieces.end(),
                   [&](const FreeEdgePiece& a, const FreeEdgePiece& b)
                   {
                     double ta = theta(a.Nodes.front());
                     double tb = theta(b.Nodes.front());
                     ta += ta < 0.0 ? 2.0 * Pi : 0.0;
                     tb += tb < 0.0 ? 2.0 * Pi : 0.0;
                     return ta < tb;
                   });
  return pieces;
}

int BranchIndex(int elementsPerChord, double branchFraction)
{
  const int index = static_cast<int>(std::lround(branchFraction * elementsPerChord));
  return std::clamp(index, 1, std::max(1, elementsPerChord - 1));
}

bool ValidateChordae(const std::vector<FreeEdgePiece>& pieces,
                     const ChordaeParameters& parameters,
                     std::string* error)
{
  auto fail = [&](const std::string& message)
  {
    if (error)
    {
      *error = message;
    }
    return false;
  };
  std::size_t freeEdgeNodes = 0;
  for (const FreeEdgePiece& piece : pieces)
  {
    freeEdgeNodes += piece.Nodes.size();
  }
  if (freeEdgeNodes == 0)
  {
    return fail("the free edge has no nodes");
  }
  if (parameters.MainChordGroupSize < 1 ||
      static_cast<std::size_t>(parameters.MainChordGroupSize) > freeEdgeNodes)
  {
    return fail("MainChordGroupSize is " + std::to_string(parameters.MainChordGroupSize) +
                "; it must lie between 1 and the " + std::to_string(freeEdgeNodes) +
                " free-edge nodes");
  }
  if (parameters.ElementsPerChord < 1)
  {
    return fail("ElementsPerChord is " + std::to_string(parameters.ElementsPerChord) +
                "; every chord needs at least one element");
  }
  if (!(parameters.BranchFraction > 0.0 && parameters.BranchFraction < 1.0))
  {
    return fail("BranchFraction is " + std::to_string(parameters.BranchFraction) +
                "; it must lie strictly between 0 and 1");
  }
  for (int k = 0; k < 2; ++k)
  {
    if (!parameters.PapillaryTips[k].allFinite())
    {
      return fail("PapillaryMuscle" + std::to_string(k + 1) + " is not a finite position");
    }
  }
  if ((parameters.PapillaryTips[0] - parameters.PapillaryTips[1]).norm() < 1e-9)
  {
    return fail("the two papillary tips coincide; each muscle needs its own position");
  }
  return true;
}

Chordae BuildChordae(const std::vector<Point3>& points,
                     const std::vector<FreeEdgePiece>& pieces,
                     const ChordaeParameters& parameters)
{
  Chordae chordae;
  const int existing = static_cast<int>(points.size());
  auto addNode = [&](const Point3& p)
  {
    chordae.NewNodes.push_back(p);
    return existing + static_cast<int>(chordae.NewNodes.size()) - 1;
  };
  auto position = [&](int id) -> const Point3&
  {
    return id < existing ? points[static_cast<std::size_t>(id)]
                         : chordae.NewNodes[static_cast<std::size_t>(id - existing)];
  };
  chordae.TipNodes[0] = addNode(parameters.PapillaryTips[0]);
  chordae.TipNodes[1] = addNode(parameters.PapillaryTips[1]);
  const int elements = parameters.ElementsPerChord;
  // A straight chain from node `from` to node `to` with evenly spaced new interior nodes.
  auto chain = [&](int from, int to, bool main, int papillary)
  {
    Chord chord;
    chord.Main = main;
    chord.Papillary = papillary;
    const Point3 a = position(from);
    const Point3 b = position(to);
    chord.Length = (b - a).norm();
    chord.Nodes.push_back(from);
    for (int k = 1; k < elements; ++k)
    {
      chord.Nodes.push_back(addNode(a + (b - a) * (static_cast<double>(k) / elements)));
    }
    chord.Nodes.push_back(to);
    chordae.Chords.push_back(std::move(chord));
    return chordae.Chords.size() - 1;
  };
  const int branch = BranchIndex(elements, parameters.BranchFraction);
  const int group = parameters.MainChordGroupSize;
  for (const FreeEdgePiece& piece : pieces)
  {
    const int n = static_cast<int>(piece.Nodes.size());
    for (int first = 0; first < n; first += group)
    {
      const int last = std::min(first + group, n); // the final run may be shorter
      const int mainAt = first + (last - first - 1) / 2;
      const int mainNode = piece.Nodes[static_cast<std::size_t>(mainAt)];
      const Point3& leaflet = points[static_cast<std::size_t>(mainNode)];
      const int papillary = (leaflet - parameters.PapillaryTips[0]).norm() <=
                                (leaflet - parameters.PapillaryTips[1]).norm()
                              ? 0
                              : 1;
      const std::size_t mainChord = chain(mainNode, chordae.TipNodes[papillary], true, papillary);
      const int branchNode = chordae.Chords[mainChord].Nodes[static_cast<std::size_t>(branch)];
      for (int k = first; k < last; ++k)
      {
        if (k != mainAt)
        {
          chain(branchNode, piece.Nodes[static_cast<std::size_t>(k)], false, papillary);
        }
      }
    }
  }
  return chordae;
}

std::array<Point3, 2> EstimatePapillaryTips(const ValveLandmarks& landmarks,
                                            const std::vector<Point3>& annulus,
                                            const std::vector<Point3>& freeEdge,
                                            double inward,
                                            double tipToLeafletDistance)
{
  const ValveFrame& frame = landmarks.Frame;
  const Point3 centre = frame.Origin;
  const Point3 normal = frame.Z();
  const Point3 e1 = frame.X();
  double posteriorRadius = 0.0;
  for (const Point3& p : annulus)
  {
    posteriorRadius = std::max(posteriorRadius, -(p - centre).dot(e1));
  }
  // In-plane unit directions of the two commissures.
  std::array<Point3, 2> toward;
  for (int k = 0; k < 2; ++k)
  {
    const double theta = landmarks.CommissureAngles[static_cast<std::size_t>(k)] / DegreesPerRadian;
    toward[static_cast<std::size_t>(k)] = std::cos(theta) * e1 + std::sin(theta) * frame.Y();
  }
  std::array<Point3, 2> tips;
  for (int k = 0; k < 2; ++k)
  {
    const Point3 side = toward[static_cast<std::size_t>(k)];
    Point3 commissure = landmarks.CommissurePoints[static_cast<std::size_t>(k)] - centre;
    double radius = (commissure - commissure.dot(normal) * normal).norm();
    if (!(radius > 0.0))
    {
      for (const Point3& p : annulus)
      {
        radius = std::max(radius, (p - centre).dot(side));
      }
    }
    const Point3 above = centre + inward * (0.6 * radius * side - 0.3 * posteriorRadius * e1);
    // The free-edge nodes this tip serves: those nearer its commissure's direction. Nodes on
    // the dividing plane, as on a symmetric valve, serve both whatever the pose: "on" allows
    // for the frame's own rounding (about 1e-9 of the valve's size) with a wide margin.
    const Point3 split = side - toward[static_cast<std::size_t>(1 - k)];
    const double onPlane = 1e-6 * (1.0 + posteriorRadius);
    std::vector<Point3> served;
    for (const Point3& p : freeEdge)
    {
      if ((p - centre).dot(split) >= -onPlane)
      {
        served.push_back(p);
      }
    }
    if (served.empty())
    {
      served = freeEdge;
    }
    auto meanDistance = [&](double depth)
    {
      double sum = 0.0;
      for (const Point3& p : served)
      {
        sum += (p - (above - depth * normal)).norm();
      }
      return sum / static_cast<double>(served.size());
    };
    // Below the served free edge the mean distance grows with depth: bisect there. Should
    // the free edge already be farther than the target, hang the tip half the target below it.
    double freeEdgeDepth = 0.0;
    for (const Point3& p : served)
    {
      freeEdgeDepth += (centre - p).dot(normal) / static_cast<double>(served.size());
    }
    double low = std::max(freeEdgeDepth, 0.0);
    double high = low + 100.0;
    double depth = low + 0.5 * tipToLeafletDistance;
    if (meanDistance(low) < tipToLeafletDistance)
    {
      for (int iteration = 0; iteration < 60; ++iteration)
      {
        const double middle = 0.5 * (low + high);
        (meanDistance(middle) < tipToLeafletDistance ? low : high) = middle;
      }
      depth = 0.5 * (low + high);
    }
    tips[static_cast<std::size_t>(k)] = above - depth * normal;
  }
  return tips;
}
}
