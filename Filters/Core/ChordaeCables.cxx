// SPDX-License-Identifier: BSD-3-Clause
// Chordae as tension-only cables along chains of trusses, lengthened to their
// systolic span.
#include "ChordaeCables.h"

#include "SystolicChordLength.h"
#include "ValveMeasures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace mitral::closure
{
namespace
{
void LengthenToSystole(const FEModel& m,
                       const std::vector<char>& leafletNode,
                       const std::vector<char>& kind,
                       ChordaeCables& out)
{
  const int n = m.GetNumberOfNodes();
  const std::vector<int>* annulus = FEModel::FindSet(m.NodeSets, "ANNULUS");
  if (!annulus || out.Cables.empty())
  {
    return;
  }
  const std::vector<Point3> systole =
    EstimateSystolicPositions(m, LandmarksOfModel(m, *annulus).Frame);
  // Path length from the nearest papillary tip along the cables (Dijkstra), and
  // that tip.
  std::vector<std::vector<int>> at(static_cast<std::size_t>(n));
  for (std::size_t c = 0; c < out.Cables.size(); ++c)
  {
    at[out.Cables[c].Node[0]].push_back(static_cast<int>(c));
    at[out.Cables[c].Node[1]].push_back(static_cast<int>(c));
  }
  std::vector<double> path(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<int> tip(static_cast<std::size_t>(n), -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (const NamedIdSet& set : m.NodeSets)
  {
    if (set.first.rfind("PAPILLARY", 0) == 0)
    {
      for (int id : set.second)
      {
        path[id] = 0.0;
        tip[id] = id;
        queue.push({ 0.0, id });
      }
    }
  }
  while (!queue.empty())
  {
    const Entry top = queue.top();
    queue.pop();
    if (top.first > path[top.second] || leafletNode[top.second])
    {
      continue; // no path runs through the leaflet
    }
    for (int c : at[top.second])
    {
      const Cable& cable = out.Cables[c];
      const int next = cable.Node[0] == top.second ? cable.Node[1] : cable.Node[0];
      if (top.first + cable.Length < path[next])
      {
        path[next] = top.first + cable.Length;
        tip[next] = tip[top.second];
        queue.push({ path[next], next });
      }
    }
  }
  for (Cable& cable : out.Cables)
  {
    const Chain& chain = out.Chains[cable.Chain];
    if (chain.Elements.empty() || kind[chain.Elements.front()] == 2)
    {
      continue; // neochordae keep the length the surgeon chose
    }
    for (int end = 0; end < 2; ++end)
    {
      const int leaf = cable.Node[end], root = cable.Node[1 - end];
      if (!leafletNode[leaf] || leafletNode[root] || tip[root] < 0)
      {
        continue;
      }
      const double needed = (systole[leaf] - m.Nodes[tip[root]]).norm() - path[root];
      if (needed > cable.Length)
      {
        out.Lengthened += 1;
        cable.Length = needed;
      }
    }
  }
}
}

ChordaeCables BuildChordae(const FEModel& m,
                           const DeckOptions& materials,
                           const std::vector<char>& held,
                           bool systolic,
                           std::vector<std::string>& warnings)
{
  ChordaeCables out;
  const int n = m.GetNumberOfNodes();
  // Chordae: each chain of trusses between junctions (a leaflet node, a held
  // node, or a node where other than two trusses meet) is one cable, straight
  // when taut, slack otherwise. Its inner nodes are no unknowns (a slack chain
  // of trusses is a mechanism): they are shown on the straight line between its
  // ends, at their share of its rest length. Per truss: 0 main chordae, 1 sub
  // chordae, 2 neochordae.
  std::vector<char> sub(m.GetNumberOfElements(), 0);
  for (const auto& named : { std::make_pair("CHORDAE_SUB", 1), std::make_pair("NEOCHORDAE", 2) })
  {
    if (const std::vector<int>* set = FEModel::FindSet(m.ElementSets, named.first))
    {
      for (int e : *set)
      {
        sub[e] = static_cast<char>(named.second);
      }
    }
  }
  ChordaeMaterial neochord = materials.Neochordae;
  if (m.NeochordModulus > 0.0 && m.NeochordDiameter > 0.0)
  {
    neochord.YoungsModulus = m.NeochordModulus;
    neochord.Area = 0.25 * Pi * m.NeochordDiameter * m.NeochordDiameter;
  }
  std::vector<std::vector<int>> trusses(n);
  std::vector<char> leafletNode(n, 0);
  for (int e = 0; e < m.GetNumberOfElements(); ++e)
  {
    for (int k = m.Offsets[e]; k < m.Offsets[e + 1]; ++k)
    {
      if (m.Kinds[e] == ElementKind::Truss)
      {
        trusses[m.Connectivity[k]].push_back(e);
      }
      else
      {
        leafletNode[m.Connectivity[k]] = 1;
      }
    }
  }
  auto junction = [&](int i) { return leafletNode[i] || held[i] || trusses[i].size() != 2; };
  auto other = [&](int e, int i)
  {
    const int a = m.Connectivity[m.Offsets[e]];
    return a == i ? m.Connectivity[m.Offsets[e] + 1] : a;
  };
  auto compliance = [&](int e)
  {
    const ChordaeMaterial& chord = sub[e] == 2 ? neochord
                                   : sub[e]    ? materials.SubChordae
                                               : materials.MainChordae;
    const double length =
      (m.Nodes[m.Connectivity[m.Offsets[e] + 1]] - m.Nodes[m.Connectivity[m.Offsets[e]]]).norm();
    return std::make_pair(length, length / (chord.YoungsModulus * chord.Area));
  };
  std::vector<char> visited(m.GetNumberOfElements(), 0);
  out.Slaved.assign(n, 0);
  auto addChain = [&](Chain& chain, double length, double flexibility)
  {
    Cable cable;
    cable.Node[0] = chain.A;
    cable.Node[1] = chain.B;
    cable.Length = length;
    cable.Stiffness = length / flexibility;
    cable.Chain = static_cast<int>(out.Chains.size());
    for (double& f : chain.Fraction)
    {
      f /= length;
    }
    if (chain.A != chain.B)
    {
      out.Cables.push_back(cable);
    }
    out.Chains.push_back(std::move(chain));
  };
  for (int start = 0; start < n; ++start)
  {
    if (!junction(start))
    {
      continue;
    }
    for (int first : trusses[start])
    {
      if (visited[first])
      {
        continue;
      }
      Chain chain;
      chain.A = start;
      double length = 0.0, flexibility = 0.0;
      int e = first, node = start;
      while (true)
      {
        visited[e] = 1;
        chain.Elements.push_back(e);
        const auto part = compliance(e);
        length += part.first;
        flexibility += part.second;
        node = other(e, node);
        if (junction(node))
        {
          break;
        }
        chain.Interior.push_back(node);
        chain.Fraction.push_back(length);
        out.Slaved[node] = 1;
        e = trusses[node][0] == e ? trusses[node][1] : trusses[node][0];
      }
      chain.B = node;
      addChain(chain, length, flexibility);
    }
  }
  for (int e = 0; e < m.GetNumberOfElements(); ++e)
  {
    if (m.Kinds[e] == ElementKind::Truss && !visited[e])
    {
      // A closed loop of trusses with no junction: its elements one by one.
      Chain chain;
      chain.A = m.Connectivity[m.Offsets[e]];
      chain.B = m.Connectivity[m.Offsets[e] + 1];
      chain.Elements.push_back(e);
      out.Slaved[chain.A] = out.Slaved[chain.B] = 0;
      const auto part = compliance(e);
      addChain(chain, part.first, part.second);
    }
  }
  if (systolic)
  {
    LengthenToSystole(m, leafletNode, sub, out);
  }
  if (out.Cables.empty())
  {
    warnings.push_back("no chordae: the leaflets will evert");
  }
  else
  {
    bool papillary = false;
    for (const NamedIdSet& set : m.NodeSets)
    {
      papillary = papillary || (set.first.rfind("PAPILLARY", 0) == 0 && !set.second.empty());
    }
    if (!papillary)
    {
      warnings.push_back("the chordae are not anchored: the model has no PAPILLARY node set");
    }
  }

  return out;
}

void AddCableForces(const std::vector<Cable>& cables,
                    const std::vector<Point3>& x,
                    NodalForces& forces)
{
  const bool bounds = forces.Bounds;
  for (const Cable& cable : cables)
  {
    const Point3 d = x[cable.Node[1]] - x[cable.Node[0]];
    const double l = d.norm();
    const Point3 axis = l > 0.0 ? Point3(d / l) : Point3::UnitZ();
    double force = 0.0;
    if (l > cable.Length)
    {
      force = cable.Stiffness * (l - cable.Length) / cable.Length;
      forces.R[cable.Node[0]] += force * axis;
      forces.R[cable.Node[1]] -= force * axis;
    }
    if (bounds)
    {
      const double axial = 2.0 * cable.Stiffness / cable.Length;
      const double lateral = l > 0.0 ? 2.0 * force / l : 0.0;
      for (int k = 0; k < 2; ++k)
      {
        Sym3& b = forces.Bound[cable.Node[k]];
        b.AddProjected(axial - lateral, axis, false);
        b.AddIsotropic(lateral);
      }
    }
  }
}

ChordalBranches FindChordalBranches(const std::vector<Cable>& cables,
                                    const std::vector<char>& unknown,
                                    const std::vector<char>& onLeaflet)
{
  const int n = static_cast<int>(unknown.size());
  std::vector<std::vector<int>> at(static_cast<std::size_t>(n));
  for (std::size_t c = 0; c < cables.size(); ++c)
  {
    for (int node : cables[c].Node)
    {
      if (unknown[node] && !onLeaflet[node])
      {
        at[node].push_back(static_cast<int>(c));
      }
    }
  }
  ChordalBranches branches;
  branches.Start.push_back(0);
  for (int i = 0; i < n; ++i)
  {
    if (!at[i].empty())
    {
      branches.Nodes.push_back(i);
      branches.CableIndex.insert(branches.CableIndex.end(), at[i].begin(), at[i].end());
      branches.Start.push_back(static_cast<int>(branches.CableIndex.size()));
    }
  }
  return branches;
}

void EquilibrateChordalBranches(const ChordalBranches& branches,
                                const std::vector<Cable>& cables,
                                int passes,
                                double maximumStep,
                                std::vector<Point3>& x)
{
  for (int pass = 0; pass < passes; ++pass)
  {
    for (std::size_t b = 0; b < branches.Nodes.size(); ++b)
    {
      const int node = branches.Nodes[b];
      Point3 force = Point3::Zero();
      Sym3 stiffness;
      double scale = 0.0;
      for (int k = branches.Start[b]; k < branches.Start[b + 1]; ++k)
      {
        const Cable& cable = cables[branches.CableIndex[k]];
        const int other = cable.Node[0] == node ? cable.Node[1] : cable.Node[0];
        const Point3 d = x[other] - x[node];
        const double l = d.norm();
        const double axial = cable.Stiffness / cable.Length;
        scale = std::max(scale, axial);
        if (!(l > cable.Length))
        {
          continue;
        }
        const Point3 axis = d / l;
        const double tension = axial * (l - cable.Length);
        force += tension * axis;
        // The tangent of a taut cable: axial along it, T / l across.
        stiffness.AddProjected(axial - tension / l, axis, false);
        stiffness.AddIsotropic(tension / l);
      }
      if (force.squaredNorm() == 0.0)
      {
        continue; // every cable slack: any position nearby is an equilibrium
      }
      // A branch point held by one taut cable has no stiffness across it; a
      // small isotropic share keeps the solve regular (the force lies along
      // the taut cables, so the step does not depend on it).
      stiffness.AddIsotropic(1e-9 * scale);
      Point3 step = SolveSym(stiffness, force);
      const double length = step.norm();
      if (!(length <= maximumStep))
      {
        step *= std::isfinite(length) ? maximumStep / length : 0.0;
      }
      x[node] += step;
    }
  }
}

double CableTension(const Cable& cable, const std::vector<Point3>& x)
{
  const double l = (x[cable.Node[1]] - x[cable.Node[0]]).norm();
  return l > cable.Length ? cable.Stiffness * (l - cable.Length) / cable.Length : 0.0;
}

void PlaceChainInteriors(const std::vector<Chain>& chains, std::vector<Point3>& x)
{
  for (const Chain& chain : chains)
  {
    const Point3 a = x[chain.A], b = x[chain.B];
    for (std::size_t k = 0; k < chain.Interior.size(); ++k)
    {
      x[chain.Interior[k]] = a + chain.Fraction[k] * (b - a);
    }
  }
}
}
