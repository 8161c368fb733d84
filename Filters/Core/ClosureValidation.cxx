// SPDX-License-Identifier: BSD-3-Clause
// Validation of a closure model and its options before anything is solved.
#include "ClosureValidation.h"

#include "LeafletMaterial.h"
#include "NodalAssembly.h"

#include <algorithm>
#include <cmath>

namespace mitral
{
std::string ValidateClosureModel(const FEModel& m, const ClosureOptions& o)
{
  const int n = m.GetNumberOfNodes();
  if (n == 0)
  {
    return "the model has no nodes";
  }
  for (int i = 0; i < n; ++i)
  {
    if (!closure::Finite(m.Nodes[i]))
    {
      return "node " + std::to_string(i) + " is not finite";
    }
  }
  const int elements = m.GetNumberOfElements();
  if (static_cast<int>(m.Offsets.size()) != elements + 1 || m.Offsets.front() != 0 ||
      m.Offsets.back() != static_cast<int>(m.Connectivity.size()))
  {
    return "the element offsets do not match the connectivity";
  }
  bool leaflets = false;
  for (int e = 0; e < elements; ++e)
  {
    if (m.Offsets[e + 1] - m.Offsets[e] != NodesPerElement(m.Kinds[e]))
    {
      return "element " + std::to_string(e) + " has the wrong number of nodes";
    }
    for (int k = m.Offsets[e]; k < m.Offsets[e + 1]; ++k)
    {
      if (m.Connectivity[k] < 0 || m.Connectivity[k] >= n)
      {
        return "element " + std::to_string(e) + " names a node that does not exist";
      }
    }
    const int* c = &m.Connectivity[m.Offsets[e]];
    if (m.Kinds[e] == ElementKind::Truss)
    {
      if (!((m.Nodes[c[1]] - m.Nodes[c[0]]).norm() > 0.0))
      {
        return "truss element " + std::to_string(e) + " has zero length";
      }
      continue;
    }
    leaflets = true;
    const int corners = NodesPerElement(m.Kinds[e]);
    for (int part = 0; part + 2 < corners; ++part)
    {
      const Point3 d1 = m.Nodes[c[1 + part]] - m.Nodes[c[0]];
      const Point3 d2 = m.Nodes[c[2 + part]] - m.Nodes[c[0]];
      if (!(d1.cross(d2).norm() > 1e-12 * std::max(d1.squaredNorm(), d2.squaredNorm())))
      {
        return "leaflet element " + std::to_string(e) + " is degenerate (zero area)";
      }
    }
  }
  if (!leaflets)
  {
    return "the model has no leaflet elements";
  }
  for (const auto* sets : { &m.NodeSets, &m.ElementSets })
  {
    const int limit = sets == &m.NodeSets ? n : elements;
    for (const NamedIdSet& set : *sets)
    {
      for (int id : set.second)
      {
        if (id < 0 || id >= limit)
        {
          return "set " + set.first + " names an id that does not exist";
        }
      }
    }
  }
  const std::vector<int>* annulus = FEModel::FindSet(m.NodeSets, "ANNULUS");
  if (!annulus || annulus->empty())
  {
    return "the model has no ANNULUS node set";
  }
  if (!(std::isfinite(o.PeakPressure) && o.PeakPressure > 0.0))
  {
    return "the peak pressure must be positive";
  }
  if (o.LoadSteps < 1)
  {
    return "at least one load step is needed";
  }
  const double h = o.Materials.LeafletThickness;
  if (!(std::isfinite(h) && h > 0.0))
  {
    return "the leaflet thickness must be positive";
  }
  if (o.MaximumIterations < 1)
  {
    return "the iteration cap must be at least 1";
  }
  if (!(std::isfinite(o.Tolerance) && o.Tolerance > 0.0))
  {
    return "the tolerance must be positive";
  }
  if (!(std::isfinite(o.BendingStiffness) && o.BendingStiffness >= 0.0) ||
      !(std::isfinite(o.ContactStiffness) && o.ContactStiffness >= 0.0) ||
      !(std::isfinite(o.WrinkleStiffness) && o.WrinkleStiffness >= 0.0))
  {
    return "the bending, contact and wrinkle stiffness must be finite and not "
           "negative";
  }
  for (const FungLeaflet* f : { &o.Materials.AnteriorFung, &o.Materials.PosteriorFung })
  {
    const double shear = FungShearConstant(*f, o.Materials.FungShearFraction);
    if (!(f->C > 0.0 && f->A1 > 0.0 && f->A2 > 0.0 && std::isfinite(f->C) && std::isfinite(f->A1) &&
          std::isfinite(f->A2) && std::isfinite(f->A3) && f->A1 * f->A2 > f->A3 * f->A3 &&
          shear > 0.0 && std::isfinite(shear)))
    {
      return "the Fung constants need C, A1, A2 and the shear constant "
             "positive and "
             "A1 A2 > A3²";
    }
    const YeohConstants y = YeohFromFung(*f);
    if (o.Law == ClosureLaw::Yeoh && !(y.C10 > 0.0 && y.C20 >= 0.0 && y.C30 >= 0.0))
    {
      return "the Yeoh substitute needs A1 + A2 + 2 A3 > 0";
    }
  }
  bool trusses = false;
  for (ElementKind kind : m.Kinds)
  {
    trusses = trusses || kind == ElementKind::Truss;
  }
  if (trusses)
  {
    for (const ChordaeMaterial* c : { &o.Materials.MainChordae, &o.Materials.SubChordae })
    {
      if (!(c->YoungsModulus > 0.0 && c->Area > 0.0 && std::isfinite(c->YoungsModulus) &&
            std::isfinite(c->Area)))
      {
        return "the chordae need a positive Young's modulus and area";
      }
    }
  }
  auto checkMotion = [&](const std::vector<Point3>& motion, const std::string& name)
  {
    if (!motion.empty() && static_cast<int>(motion.size()) != n)
    {
      return name + " must have one displacement per node";
    }
    for (const Point3& u : motion)
    {
      if (!closure::Finite(u))
      {
        return name + " is not finite";
      }
    }
    return std::string();
  };
  std::string problem;
  for (const RepairMotionKind& kind : RepairMotionKinds())
  {
    problem = problem.empty() ? checkMotion(m.*kind.Field, kind.ArrayName) : problem;
  }
  for (std::size_t k = 0; problem.empty() && k < o.PrescribedMotions.size(); ++k)
  {
    problem = checkMotion(o.PrescribedMotions[k], "prescribed motion " + std::to_string(k));
  }
  return problem;
}
} // namespace mitral
