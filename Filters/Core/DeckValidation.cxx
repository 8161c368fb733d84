// SPDX-License-Identifier: BSD-3-Clause
// Deck input validation: every problem that would make a deck unrunnable or ambiguous, named.
#include "AbaqusDeck.h"

#include "DeckSections.h"

#include <cmath>
#include <set>

namespace mitral
{
namespace
{
using Problems = std::vector<std::string>;

bool IsValidSetName(const std::string& name)
{
  if (name.empty() || name.size() > 80 || name[0] < 'A' || name[0] > 'Z')
  {
    return false;
  }
  for (char c : name)
  {
    if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'))
    {
      return false;
    }
  }
  return true;
}

bool IsFinite(const Point3& p)
{
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

void CheckPositive(Problems& problems, const char* what, double value)
{
  if (!(value > 0.0) || !std::isfinite(value))
  {
    problems.push_back(std::string(what) + " must be positive, got " + deck::Number(value));
  }
}

void CheckOptions(Problems& problems, const DeckOptions& o)
{
  CheckPositive(problems, "leaflet thickness (mm)", o.LeafletThickness);
  CheckPositive(problems, "density (t/mm^3)", o.Density);
  const std::pair<const char*, const FungLeaflet*> leaflets[] = {
    { "anterior", &o.AnteriorFung },
    { "posterior", &o.PosteriorFung },
  };
  for (const auto& leaflet : leaflets)
  {
    const std::string name = std::string(leaflet.first) + " Fung ";
    const FungLeaflet& f = *leaflet.second;
    CheckPositive(problems, (name + "C (MPa)").c_str(), f.C);
    CheckPositive(problems, (name + "A1").c_str(), f.A1);
    CheckPositive(problems, (name + "A2").c_str(), f.A2);
    if (!std::isfinite(f.A3) || f.A3 * f.A3 >= f.A1 * f.A2)
    {
      problems.push_back(name + "A3 = " + deck::Number(f.A3) +
                         " makes Q indefinite (need A3^2 < A1 A2)");
    }
  }
  CheckPositive(problems, "Fung shear fraction", o.FungShearFraction);
  CheckPositive(problems, "Fung out-of-plane fraction", o.FungOutOfPlaneFraction);
  CheckPositive(problems, "bulk-to-shear modulus ratio", o.BulkToShearRatio);
  if (o.ShellSectionPoints < 1 || o.ShellSectionPoints % 2 == 0)
  {
    problems.push_back("shell section points must be odd and positive (Simpson), got " +
                       std::to_string(o.ShellSectionPoints));
  }
  const std::pair<const char*, const ChordaeMaterial*> chordae[] = {
    { "main chordae", &o.MainChordae },
    { "sub chordae", &o.SubChordae },
  };
  for (const auto& chord : chordae)
  {
    const std::string name = chord.first;
    CheckPositive(problems, (name + " Young's modulus (MPa)").c_str(), chord.second->YoungsModulus);
    CheckPositive(problems, (name + " area (mm^2)").c_str(), chord.second->Area);
    const double nu = chord.second->PoissonRatio;
    if (!(nu >= 0.0 && nu < 0.5))
    {
      problems.push_back(name + " Poisson's ratio must lie in [0, 0.5), got " + deck::Number(nu));
    }
  }
  if (!(o.MassDampingAlpha >= 0.0) || !std::isfinite(o.MassDampingAlpha))
  {
    problems.push_back("mass damping alpha must be zero or positive, got " +
                       deck::Number(o.MassDampingAlpha));
  }
  if (!(o.FrictionCoefficient >= 0.0) || !std::isfinite(o.FrictionCoefficient))
  {
    problems.push_back("friction coefficient must be zero or positive, got " +
                       deck::Number(o.FrictionCoefficient));
  }
  CheckPositive(problems, "peak systolic pressure (MPa)", o.PeakSystolicPressure);
  CheckPositive(problems, "suture step time (s)", o.SutureStepTime);
  CheckPositive(problems, "cardiac-cycle step time (s)", o.CycleStepTime);
  CheckPositive(problems, "implicit initial increment (s)", o.ImplicitInitialIncrement);
  CheckPositive(problems, "implicit minimum increment (s)", o.ImplicitMinimumIncrement);
  CheckPositive(problems, "implicit maximum increment (s)", o.ImplicitMaximumIncrement);
  CheckPositive(problems, "CalculiX pressure fraction", o.CalculixPressureFraction);
  CheckPositive(problems, "CalculiX mass damping (1/s)", o.CalculixMassDamping);
  if (o.OutputIntervals < 1)
  {
    problems.push_back("output intervals must be at least 1, got " +
                       std::to_string(o.OutputIntervals));
  }
  if (!(o.CalculixLeafletSpring >= 0.0) || !std::isfinite(o.CalculixLeafletSpring))
  {
    problems.push_back("CalculiX leaflet spring must be zero or positive, got " +
                       deck::Number(o.CalculixLeafletSpring));
  }
  if (o.PressureCurve.size() < 2)
  {
    problems.push_back("the pressure curve needs at least 2 points, got " +
                       std::to_string(o.PressureCurve.size()));
  }
  for (std::size_t i = 0; i < o.PressureCurve.size(); ++i)
  {
    const PressurePoint& p = o.PressureCurve[i];
    if (!std::isfinite(p.Time) || !std::isfinite(p.Fraction) || p.Time < 0.0 ||
        (i > 0 && !(p.Time > o.PressureCurve[i - 1].Time)))
    {
      problems.push_back("pressure curve point " + std::to_string(i + 1) + " (" +
                         deck::Number(p.Time) + " s, " + deck::Number(p.Fraction) +
                         ") must be finite with times starting at 0 or later, increasing");
    }
  }
}

void CheckSets(Problems& problems, const std::vector<NamedIdSet>& sets, const char* kind, int count)
{
  std::set<std::string> seen;
  for (const NamedIdSet& set : sets)
  {
    const std::string& name = set.first;
    if (!IsValidSetName(name))
    {
      problems.push_back(std::string(kind) + " set name " + deck::Quoted(name) +
                         " is not a valid Abaqus name (upper case A-Z, 0-9, _, starting with a "
                         "letter, at most 80 characters)");
    }
    else if (deck::IsReservedName(name))
    {
      problems.push_back(std::string(kind) + " set name " + deck::Quoted(name) +
                         " is reserved for the sets the writer generates (SEC_*, LEAFLETS)");
    }
    if (!seen.insert(name).second)
    {
      problems.push_back(std::string(kind) + " set " + deck::Quoted(name) + " is defined twice");
    }
    for (int id : set.second)
    {
      if (id < 0 || id >= count)
      {
        problems.push_back(std::string(kind) + " set " + deck::Quoted(name) + " holds id " +
                           std::to_string(id + 1) + ", outside 1.." + std::to_string(count));
        break;
      }
    }
  }
}

bool CheckTopology(Problems& problems, const FEModel& m)
{
  const int elements = m.GetNumberOfElements();
  if (elements == 0)
  {
    problems.push_back("the model has no elements (no leaflet shells, no chordae)");
    return false;
  }
  if (m.Offsets.size() != std::size_t(elements) + 1 || m.Offsets.front() != 0 ||
      m.Offsets.back() != int(m.Connectivity.size()))
  {
    problems.push_back("element offsets (" + std::to_string(m.Offsets.size()) + ") do not match " +
                       std::to_string(elements) + " elements and " +
                       std::to_string(m.Connectivity.size()) + " connectivity entries");
    return false;
  }
  for (int e = 0; e < elements; ++e)
  {
    const int size = m.Offsets[e + 1] - m.Offsets[e];
    const std::string label = "element " + std::to_string(e + 1);
    if (size != NodesPerElement(m.Kinds[e]))
    {
      problems.push_back(label + " has " + std::to_string(size) +
                         " nodes: the deck represents triangles (3), quads (4) and chordae "
                         "trusses (2) only");
      continue;
    }
    std::set<int> distinct;
    for (int k = m.Offsets[e]; k < m.Offsets[e + 1]; ++k)
    {
      const int node = m.Connectivity[k];
      if (node < 0 || node >= m.GetNumberOfNodes())
      {
        problems.push_back(label + " uses node " + std::to_string(node + 1) + ", outside 1.." +
                           std::to_string(m.GetNumberOfNodes()));
        return false;
      }
      distinct.insert(node);
    }
    if (int(distinct.size()) != size)
    {
      problems.push_back(label + " repeats a node (degenerate element)");
    }
  }
  for (int n = 0; n < m.GetNumberOfNodes(); ++n)
  {
    if (!IsFinite(m.Nodes[n]))
    {
      problems.push_back("node " + std::to_string(n + 1) + " has a non-finite coordinate");
    }
  }
  return true;
}

void CheckMaterialAxes(Problems& problems, const FEModel& m, const DeckOptions& options)
{
  const bool fung = options.Dialect == DeckDialect::Abaqus;
  const std::size_t elements = m.Kinds.size();
  for (const auto* axes : { &m.FiberDirection, &m.CrossFiberDirection })
  {
    if (!axes->empty() && axes->size() != elements)
    {
      problems.push_back("material directions have " + std::to_string(axes->size()) +
                         " entries for " + std::to_string(elements) + " elements");
      return;
    }
  }
  if (!fung)
  {
    return;
  }
  int reported = 0;
  for (std::size_t e = 0; e < elements && reported < 10; ++e)
  {
    if (!IsLeafletKind(m.Kinds[e]))
    {
      continue;
    }
    const Point3 fibre = m.FiberDirection.empty() ? Point3::Zero() : m.FiberDirection[e];
    const Point3 cross = m.CrossFiberDirection.empty() ? Point3::Zero() : m.CrossFiberDirection[e];
    const char* reason = nullptr;
    if (!IsFinite(fibre) || fibre.norm() < 1e-12)
    {
      reason = "FiberDirection is missing or zero";
    }
    else if (!IsFinite(cross) || cross.norm() < 1e-12)
    {
      reason = "CrossFiberDirection is missing or zero";
    }
    else if (fibre.normalized().cross(cross.normalized()).norm() < 1e-6)
    {
      reason = "FiberDirection and CrossFiberDirection are parallel";
    }
    if (reason)
    {
      problems.push_back("leaflet element " + std::to_string(e + 1) + ": " + reason +
                         ", but the Abaqus Fung law needs both material axes");
      ++reported;
    }
  }
}

void CheckRepairs(Problems& problems, const FEModel& m, const deck::DeckPlan& plan)
{
  for (const RepairMotionKind& kind : RepairMotionKinds())
  {
    const std::vector<Point3>& motion = m.*kind.Field;
    const std::string name = kind.ArrayName;
    if (motion.empty())
    {
      continue;
    }
    if (motion.size() != m.Nodes.size())
    {
      problems.push_back(name + " has " + std::to_string(motion.size()) + " entries for " +
                         std::to_string(m.Nodes.size()) + " nodes");
      continue;
    }
    std::set<int> driven;
    for (const deck::RepairStep& step : plan.RepairSteps)
    {
      if (step.Kind == &kind)
      {
        driven.insert(step.Nodes.begin(), step.Nodes.end());
      }
    }
    for (int n = 0; n < m.GetNumberOfNodes(); ++n)
    {
      const Point3& d = motion[n];
      if (!IsFinite(d))
      {
        problems.push_back("node " + std::to_string(n + 1) + " has a non-finite " + name);
      }
      else if (d.norm() > 0.0 && !driven.count(n))
      {
        problems.push_back("node " + std::to_string(n + 1) + " has a non-zero " + name + " but is in no " +
                           kind.SetPrefix + " node set");
      }
    }
  }
}
}

std::vector<std::string> ValidateDeckInput(const FEModel& model, const DeckOptions& options)
{
  Problems problems;
  CheckOptions(problems, options);
  if (!CheckTopology(problems, model))
  {
    return problems;
  }
  CheckSets(problems, model.NodeSets, "node", model.GetNumberOfNodes());
  CheckSets(problems, model.ElementSets, "element", model.GetNumberOfElements());
  if (!problems.empty())
  {
    return problems;
  }
  const std::vector<int>* annulus = FEModel::FindSet(model.NodeSets, "ANNULUS");
  if (!annulus || annulus->empty())
  {
    problems.push_back("there is no ANNULUS node set (or it is empty): nothing holds the valve");
  }
  const std::vector<int>* anterior = FEModel::FindSet(model.ElementSets, "ANTERIOR");
  const std::vector<int>* posterior = FEModel::FindSet(model.ElementSets, "POSTERIOR");
  if (anterior && posterior)
  {
    const std::set<int> front(anterior->begin(), anterior->end());
    for (int e : *posterior)
    {
      if (front.count(e))
      {
        problems.push_back("element " + std::to_string(e + 1) +
                           " is in both ANTERIOR and POSTERIOR: it would get two sections");
        break;
      }
    }
  }
  const std::vector<int>* main = FEModel::FindSet(model.ElementSets, "CHORDAE_MAIN");
  const std::vector<int>* sub = FEModel::FindSet(model.ElementSets, "CHORDAE_SUB");
  if (main && sub)
  {
    const std::set<int> mains(main->begin(), main->end());
    for (int e : *sub)
    {
      if (mains.count(e) && model.Kinds[e] == ElementKind::Truss)
      {
        problems.push_back("element " + std::to_string(e + 1) +
                           " is in both CHORDAE_MAIN and CHORDAE_SUB: it would get two sections");
        break;
      }
    }
  }
  CheckMaterialAxes(problems, model, options);
  const deck::DeckPlan plan = deck::PlanDeck(model);
  CheckRepairs(problems, model, plan);
  if (options.Dialect == DeckDialect::CalculiX)
  {
    // Only chordae written as B31 beams need a section axis; cables have none.
    const deck::ElementTypes types = deck::CalculixElementTypes(options);
    for (const deck::Section& section : plan.Sections)
    {
      Point3 axis;
      if (!deck::IsLeafletRole(section.Role) && !deck::WrittenAsCables(section, types) &&
          !deck::ChooseBeamAxis(model, section, axis))
      {
        problems.push_back("the chordae of " + section.SetName +
                           " run in every direction: no CalculiX beam section axis fits them");
      }
    }
  }
  return problems;
}

}
