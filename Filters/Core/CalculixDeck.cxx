// SPDX-License-Identifier: BSD-3-Clause
// The CalculiX 2.20 body of the deck: isotropic leaflet substitute, B31 (or cable) chordae,
// stabilising springs, supports and static or damped dynamic NLGEOM steps (the repairs, then the
// systolic pressure ramp).
#include "ChordaeCables.h"
#include "DeckSections.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace mitral
{
namespace deck
{
namespace
{
/// The density, and with damped dynamic steps the mass-proportional damping.
void WriteInertia(std::ostream& out, const DeckOptions& o, bool dynamic)
{
  out << "*DENSITY\n" << Number(o.Density) << "\n";
  if (dynamic)
  {
    out << "*DAMPING, ALPHA=" << Number(o.CalculixMassDamping) << "\n";
  }
}

void WriteLeafletMaterial(std::ostream& out,
                          const std::string& name,
                          const FungLeaflet& f,
                          const DeckOptions& o,
                          bool dynamic)
{
  const double k = f.A1 + f.A2 + 2.0 * f.A3;
  const double mu = FungShearModulus(f);
  const double d1 = 2.0 / (o.BulkToShearRatio * mu);
  out << "*MATERIAL, NAME=" << name << "\n"
      << "** Isotropic stand-in for the Fung law (C = " << Number(f.C)
      << " MPa, A1 = " << Number(f.A1) << ", A2 = " << Number(f.A2) << ", A3 = " << Number(f.A3)
      << "):\n"
      << "** small-strain shear modulus mu = C (A1 + A2 + 2 A3) / 12 = " << Number(mu)
      << " MPa (equal equibiaxial\n** membrane stiffness), D1 = 2 / (" << Number(o.BulkToShearRatio)
      << " mu).\n";
  if (o.CalculixLaw == CalculixLeafletLaw::NeoHooke)
  {
    out << "*HYPERELASTIC, NEO HOOKE\n" << Numbers({ mu / 2.0, d1 }) << "\n";
  }
  else
  {
    out << "** Yeoh terms of C/2 (exp(K (I1 - 3) / 12) - 1), K = A1 + A2 + 2 A3 = " << Number(k)
        << ":\n** C10 = C K / 24, C20 = C K^2 / 576, C30 = C K^3 / 20736; D2 = D3 = D1.\n"
        << "*HYPERELASTIC, YEOH\n"
        << Numbers({ f.C * k / 24.0, f.C * k * k / 576.0, f.C * k * k * k / 20736.0, d1, d1, d1 })
        << "\n";
  }
  WriteInertia(out, o, dynamic);
}

void WriteSectionsAndMaterials(std::ostream& out,
                               const FEModel& model,
                               const DeckPlan& plan,
                               const DeckOptions& o,
                               bool dynamic)
{
  std::vector<std::string> written;
  const ElementTypes types = CalculixElementTypes(o);
  for (const Section& section : plan.Sections)
  {
    if (WrittenAsCables(section, types))
    {
      continue; // WriteCables
    }
    const bool leaflet = IsLeafletRole(section.Role);
    if (std::find(written.begin(), written.end(), section.Material) == written.end())
    {
      written.push_back(section.Material);
      if (leaflet)
      {
        WriteLeafletMaterial(out, section.Material, LeafletFung(o, section.Role), o, dynamic);
      }
      else
      {
        const ChordaeMaterial chord = ChordaeFor(o, section.Role, model);
        out << "*MATERIAL, NAME=" << section.Material << "\n*ELASTIC\n"
            << Numbers({ chord.YoungsModulus, chord.PoissonRatio }) << "\n";
        WriteInertia(out, o, dynamic);
      }
    }
    if (leaflet)
    {
      out << "*SHELL SECTION, ELSET=" << section.SetName << ", MATERIAL=" << section.Material
          << "\n"
          << Number(o.LeafletThickness) << "\n";
      continue;
    }
    Point3 axis;
    ChooseBeamAxis(model, section, axis); // validated: a fitting axis exists
    const double side = std::sqrt(ChordaeFor(o, section.Role, model).Area);
    out << "** Chordae as B31 beams of a square section of the chordae's area (a chain of\n"
        << "** trusses is a mechanism under a static step); direction 1 is the axis least\n"
        << "** aligned with these chordae.\n"
        << "*BEAM SECTION, ELSET=" << section.SetName << ", MATERIAL=" << section.Material
        << ", SECTION=RECT\n"
        << Numbers({ side, side }) << "\n"
        << Numbers({ axis.x(), axis.y(), axis.z() }) << "\n";
  }
}

/// The chains written as cables (neochordae; every chord with CalculixChordaeCables), from
/// closure::BuildChordae with the papillary nodes held.
struct DeckCables
{
  std::vector<const Section*> Sections;
  closure::ChordaeCables Chordae;
  struct Written
  {
    const closure::Cable* Cable;
    const Section* Owner; ///< the section its chain's elements belong to
  };
  std::vector<Written> Cables; ///< the cables of those sections
  /// Junctions of written cables on no other element and not held: the branch nodes.
  std::vector<int> BranchNodes;
};

DeckCables PlanCables(const FEModel& model, const DeckPlan& plan, const DeckOptions& o)
{
  DeckCables cables;
  const ElementTypes types = CalculixElementTypes(o);
  for (const Section& section : plan.Sections)
  {
    if (WrittenAsCables(section, types))
    {
      cables.Sections.push_back(&section);
    }
  }
  if (cables.Sections.empty())
  {
    return cables;
  }
  std::vector<char> held(static_cast<std::size_t>(model.GetNumberOfNodes()), 0);
  for (const std::string& name : plan.PapillarySets)
  {
    for (int n : *FEModel::FindSet(model.NodeSets, name))
    {
      held[static_cast<std::size_t>(n)] = 1;
    }
  }
  std::vector<std::string> warnings; // about the chordae, not this deck's business
  cables.Chordae = closure::BuildChordae(model, o, held, false, warnings);
  // Nodes some element written as an element (a shell, a beam) holds.
  std::vector<char> onElement(static_cast<std::size_t>(model.GetNumberOfNodes()), 0);
  const std::vector<int> omitted = OmittedElements(plan, types);
  for (int e = 0; e < model.GetNumberOfElements(); ++e)
  {
    if (!std::binary_search(omitted.begin(), omitted.end(), e))
    {
      for (int k = model.Offsets[e]; k < model.Offsets[e + 1]; ++k)
      {
        onElement[static_cast<std::size_t>(model.Connectivity[k])] = 1;
      }
    }
  }
  std::set<int> branches;
  for (const closure::Cable& cable : cables.Chordae.Cables)
  {
    const closure::Chain& chain = cables.Chordae.Chains[static_cast<std::size_t>(cable.Chain)];
    const auto section = std::find_if(
      cables.Sections.begin(),
      cables.Sections.end(),
      [&chain](const Section* s)
      { return std::binary_search(s->Elements.begin(), s->Elements.end(), chain.Elements[0]); });
    if (section == cables.Sections.end())
    {
      continue;
    }
    cables.Cables.push_back({ &cable, *section });
    for (int n : cable.Node)
    {
      if (!held[static_cast<std::size_t>(n)] && !onElement[static_cast<std::size_t>(n)])
      {
        branches.insert(n);
      }
    }
  }
  cables.BranchNodes.assign(branches.begin(), branches.end());
  return cables;
}

/// Nodes of leaflet elements that nothing else holds: not on the annulus, the papillary tips
/// or a repair (suture, stitch, ring).
std::vector<int> FreeLeafletNodes(const FEModel& model, const DeckPlan& plan)
{
  const std::vector<int> repaired = RepairNodes(plan);
  std::set<int> held(repaired.begin(), repaired.end());
  for (const NamedIdSet& set : model.NodeSets)
  {
    const std::string& name = set.first;
    if (name == "ANNULUS" ||
        std::find(plan.PapillarySets.begin(), plan.PapillarySets.end(), name) !=
          plan.PapillarySets.end())
    {
      held.insert(set.second.begin(), set.second.end());
    }
  }
  std::set<int> free;
  for (int e : plan.LeafletElements)
  {
    for (int k = model.Offsets[e]; k < model.Offsets[e + 1]; ++k)
    {
      if (!held.count(model.Connectivity[k]))
      {
        free.insert(model.Connectivity[k]);
      }
    }
  }
  return std::vector<int>(free.begin(), free.end());
}

/// Writes the stabilising springs, on the free leaflet nodes and the cables' branch nodes;
/// returns the last element id used.
int WriteSprings(std::ostream& out,
                 const FEModel& model,
                 const DeckPlan& plan,
                 const DeckOptions& o,
                 const std::vector<int>& branchNodes)
{
  std::vector<int> nodes = FreeLeafletNodes(model, plan);
  nodes.insert(nodes.end(), branchNodes.begin(), branchNodes.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  if (o.CalculixLeafletSpring <= 0.0 || nodes.empty())
  {
    return model.GetNumberOfElements();
  }
  out << "** Stabilising springs: each free leaflet node is tied to the ground by a spring of\n"
      << "** " << Number(o.CalculixLeafletSpring) << " N/mm per direction, the static stand-in "
      << "for the damping of the dynamic model;\n"
      << "** without them the closing leaflets (no contact) have no stiffness against folding.\n";
  int id = model.GetNumberOfElements();
  for (int dof = 1; dof <= 3; ++dof)
  {
    out << "*ELEMENT, TYPE=SPRING1, ELSET=SEC_SPRING_" << dof << "\n";
    for (int n : nodes)
    {
      out << ++id << ", " << n + 1 << "\n";
    }
  }
  for (int dof = 1; dof <= 3; ++dof)
  {
    out << "*SPRING, ELSET=SEC_SPRING_" << dof << "\n"
        << dof << "\n"
        << Number(o.CalculixLeafletSpring) << "\n";
  }
  return id;
}

/// The cables: each chain of trusses between two junctions (a papillary tip, a branch node, a
/// leaflet node: closure::BuildChordae's chains, the papillary nodes held) in a section written
/// as cables (the neochordae; every chord with DeckOptions::CalculixChordaeCables) becomes one
/// SPRINGA between them, tension-only, slack until the ends are the chain's length L apart and
/// then of stiffness E A / L. The chain's elements are left out of the deck (WriteElements)
/// and its interior nodes, which no element then uses, are held. A slack suture laid on its
/// arc as a chain of beams could only be straightened by ccx in tiny increments (7 % of the
/// pressure in 4 minutes on the normal valve's P2 neochordae; as cables, all of it). Ids follow
/// @p lastId. Returns the interior nodes (0-based) to hold.
std::vector<int> WriteCables(std::ostream& out,
                             const FEModel& model,
                             const DeckCables& cables,
                             const DeckOptions& o,
                             int lastId)
{
  std::vector<int> interior;
  std::vector<std::string> laws;
  for (const DeckCables::Written& written : cables.Cables)
  {
    const closure::Cable& cable = *written.Cable;
    const closure::Chain& chain = cables.Chordae.Chains[static_cast<std::size_t>(cable.Chain)];
    interior.insert(interior.end(), chain.Interior.begin(), chain.Interior.end());
    const double distance = (model.Nodes[cable.Node[1]] - model.Nodes[cable.Node[0]]).norm();
    const double slack = cable.Length - distance;
    const int id = ++lastId;
    const std::string set =
      std::string(written.Owner->Role == SectionRole::Neochordae ? "NEOCHORD" : "CHORD") +
      "_CABLE_" + std::to_string(id);
    out << "*ELEMENT, TYPE=SPRINGA, ELSET=" << set << "\n"
        << id << ", " << cable.Node[0] + 1 << ", " << cable.Node[1] + 1 << "\n";
    laws.push_back("*SPRING, ELSET=" + set + ", NONLINEAR\n" +
                   Numbers({ 0.0, std::min(slack, 0.0) - cable.Length }) + "\n" +
                   Numbers({ 0.0, slack }) + "\n" +
                   Numbers({ cable.Stiffness, slack + cable.Length }) + "\n");
  }
  if (cables.Cables.empty())
  {
    return interior;
  }
  out << "** Cables: force against the change of the ends' distance, zero while the cable is\n"
      << "** slack (by its length L less that distance), then E A / L:\n";
  for (const Section* section : cables.Sections)
  {
    const ChordaeMaterial material = ChordaeFor(o, section->Role, model);
    out << "** " << section->SetName << ": E = " << Number(material.YoungsModulus)
        << " MPa, A = " << Number(material.Area) << " mm2.\n";
  }
  if (!cables.BranchNodes.empty())
  {
    out << "** The " << cables.BranchNodes.size()
        << " branch nodes, where only cables meet, have the stabilising springs too:\n"
        << "** their cables lie nearly in one plane, and slack ones hold nothing.\n";
  }
  for (const std::string& law : laws)
  {
    out << law;
  }
  std::sort(interior.begin(), interior.end());
  interior.erase(std::unique(interior.begin(), interior.end()), interior.end());
  return interior;
}

/// The amplitude of a damped dynamic pressure step: full at half the step, then held.
const char* const SystoleAmplitude = "SYSTOLE";

/// The first damped dynamic step (DeckOptions::CalculixProcedure), counting the repair steps
/// from 0 and the pressure step last; past the pressure step when every step is static. Automatic:
/// the annuloplasty step and the pressure step after it; the repairs before the ring (suture,
/// plication, stitch), which a static step passes, stay static.
std::size_t FirstDynamicStep(const DeckPlan& plan, const DeckOptions& o)
{
  const std::size_t none = plan.RepairSteps.size() + 1;
  switch (o.CalculixProcedure)
  {
    case CalculixStepProcedure::Static:
      return none;
    case CalculixStepProcedure::DampedDynamic:
      return 0;
    case CalculixStepProcedure::Automatic:
      break;
  }
  for (std::size_t k = 0; k < plan.RepairSteps.size(); ++k)
  {
    if (std::string(plan.RepairSteps[k].Kind->Step) == "ANNULOPLASTY")
    {
      return k;
    }
  }
  return none;
}

/// ccx's C_n: the largest correction of an iteration, as a fraction of the increment's largest
/// displacement, below which (with the force residual converged) an increment converges.
constexpr double DisplacementCorrection = 0.05;

/// An NLGEOM step of unit time, static or damped dynamic: loads ramp linearly over it
/// (CalculiX's default for a static step; AMPLITUDE=RAMP for a dynamic one, whose default
/// would apply them at once).
void WriteStep(std::ostream& out, bool dynamic, double initial, double maximum)
{
  if (dynamic)
  {
    out << "*STEP, NLGEOM, INC=1000, AMPLITUDE=RAMP\n*DYNAMIC\n"
        << Numbers({ std::min(initial, 0.01), 1, 1e-6, std::min(maximum, 0.05) }) << "\n";
  }
  else
  {
    out << "*STEP, NLGEOM, INC=1000\n*STATIC\n" << Numbers({ initial, 1, 1e-5, maximum }) << "\n";
  }
  out << "** Increments grow after up to 6 iterations (default 4).\n"
      << "*CONTROLS, PARAMETERS=TIME INCREMENTATION\n4, 8, 9, 16, 10, 6, 0, 5\n"
      << "** Convergence: the force residual within 0.5 % of the average force, as by default;\n"
      << "** the largest displacement correction within 5 % of the increment's largest\n"
      << "** displacement (default 1 %), because the nodes ccx adds to expand the shells and\n"
      << "** beams keep nearly free modes whose corrections swing by 1-2 % of the increment\n"
      << "** while the forces already balance.\n"
      << "*CONTROLS, PARAMETERS=FIELD\n"
      << Numbers({ 0.005, DisplacementCorrection, 0, 0, 0.02, 1e-5, 1e-3, 1e-8 }) << "\n";
}

/// Results on the original shells and chordae (.frd); the free edge's displacements also go
/// to the .dat, which lets a reader of the .frd be checked against ccx's own print.
/// Damped dynamic steps also write the velocities, which say how far the motion settled; in a
/// deck with any, the first step also writes the energies (ENER): ccx 2.20 stops a nonlinear
/// dynamic step after a static one unless energy output was selected in the first step.
void WriteOutput(std::ostream& out, bool first, bool printFreeEdge, bool dynamic, bool anyDynamic)
{
  out << "*NODE FILE" << (first ? ", OUTPUT=2D, FREQUENCY=1000" : "") << "\nU, RF"
      << (dynamic ? ", V" : "") << "\n*EL FILE\nS, E" << (first && anyDynamic ? ", ENER" : "")
      << "\n";
  if (printFreeEdge)
  {
    out << "*NODE PRINT, NSET=FREE_EDGE" << (first ? ", FREQUENCY=1000" : "") << "\nU\n";
  }
  out << "*END STEP\n";
}
}

bool ChooseBeamAxis(const FEModel& model, const Section& section, Point3& axis)
{
  // The axes, the face diagonals and the body diagonals (up to sign).
  const Point3 candidates[] = {
    { 1, 0, 0 }, { 0, 1, 0 },  { 0, 0, 1 }, { 1, 1, 0 },  { 1, -1, 0 }, { 1, 0, 1 },  { 1, 0, -1 },
    { 0, 1, 1 }, { 0, 1, -1 }, { 1, 1, 1 }, { 1, 1, -1 }, { 1, -1, 1 }, { -1, 1, 1 },
  };
  double best = 2.0;
  for (const Point3& raw : candidates)
  {
    const Point3 candidate = raw.normalized();
    double worst = 0.0;
    for (int e : section.Elements)
    {
      const int k = model.Offsets[e];
      const Point3 t =
        (model.Nodes[model.Connectivity[k + 1]] - model.Nodes[model.Connectivity[k]]).normalized();
      worst = std::max(worst, std::fabs(t.dot(candidate)));
    }
    if (worst < best - 1e-12)
    {
      best = worst;
      axis = candidate;
    }
  }
  return best < 0.999;
}

void WriteCalculixBody(std::ostream& out,
                       const FEModel& model,
                       const DeckPlan& plan,
                       const DeckOptions& o)
{
  const std::size_t firstDynamic = FirstDynamicStep(plan, o);
  const bool dynamic = firstDynamic <= plan.RepairSteps.size(); // the pressure step at least
  out << "** CalculiX 2.20 has no Fung law, no anisotropic hyperelasticity and no general\n"
      << "** contact: isotropic leaflets, no contact, "
      << (firstDynamic == 0 ? "damped dynamic"
          : dynamic         ? "static, then damped dynamic"
                            : "static")
      << " NLGEOM steps.\n";
  WriteSectionsAndMaterials(out, model, plan, o, dynamic);
  const DeckCables cables = PlanCables(model, plan, o);
  const std::vector<int> cableInterior =
    WriteCables(out, model, cables, o, WriteSprings(out, model, plan, o, cables.BranchNodes));
  out << "** Papillary tips are held in rotation too: a free tip joining dozens of chordae\n"
      << "** beams becomes one large rotating knot, which doubles the run time.\n";
  WriteSupports(out, plan, LastFixedDof(o.Fixity), 6);
  if (!cableInterior.empty())
  {
    out << "** The cables' interior nodes, on no element of this deck, are held.\n";
    for (int n : cableInterior)
    {
      out << n + 1 << ", 1, 6\n";
    }
  }
  const std::vector<int>* freeEdge = FEModel::FindSet(model.NodeSets, "FREE_EDGE");
  const bool printFreeEdge = freeEdge && !freeEdge->empty();
  if (dynamic)
  {
    out << "** Damped dynamic steps of unit pseudo-time: mass-proportional damping ALPHA = "
        << Number(o.CalculixMassDamping) << " / s\n"
        << "** carries the leaflets through the buckles the ring causes. The pressure rises over\n"
        << "** the first half of its step and is held for the second, so the damped motion\n"
        << "** settles onto the static equilibrium (the velocities V in the .frd show how far).\n"
        << "*AMPLITUDE, NAME=" << SystoleAmplitude << "\n"
        << Numbers({ 0, 0, 0.5, 1, 1, 1 }) << "\n";
  }
  // Each repair in a step of its own (linear ramp) at zero pressure; the earlier ones are held.
  // A dynamic step after a static one starts from the static equilibrium, at rest.
  for (std::size_t k = 0; k < plan.RepairSteps.size(); ++k)
  {
    const RepairStep& step = plan.RepairSteps[k];
    out << "** " << step.Kind->Step << " step (linear ramp). " << step.Kind->Applied << "\n";
    WriteStep(out, k >= firstDynamic, 0.1, 0.25);
    WriteHeldRepairs(out, model, plan, k);
    out << "*BOUNDARY\n";
    WriteRepairBoundary(out, model, step);
    WriteOutput(out, k == 0, printFreeEdge, k >= firstDynamic, dynamic);
  }
  const double pressure = o.CalculixPressureFraction * o.PeakSystolicPressure;
  out << "** Pressure step: " << (dynamic ? "ramp over half the step, then held, " : "linear ramp ")
      << "to " << Number(o.CalculixPressureFraction) << " of the peak systolic pressure ("
      << Number(pressure) << " MPa), in\n"
      << "** increments of at most 5 %: larger ones overshoot into the Yeoh law's steep range.\n";
  WriteStep(out, dynamic, 0.05, 0.05);
  WriteHeldRepairs(out, model, plan, plan.RepairSteps.size());
  if (!plan.LeafletElements.empty())
  {
    out << "** CalculiX pushes a positive shell pressure along the element normal, i.e. toward\n"
        << "** the ventricle here; the systolic load pushes toward the atrium, hence P < 0.\n"
        << "*DLOAD" << (dynamic ? std::string(", AMPLITUDE=") + SystoleAmplitude : "") << "\n"
        << LeafletSetName << ", P, " << Number(-pressure) << "\n";
  }
  WriteOutput(out, plan.RepairSteps.empty(), printFreeEdge, dynamic, dynamic);
}
}
}
