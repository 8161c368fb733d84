// SPDX-License-Identifier: BSD-3-Clause
// Closure solver: the supports and prescribed motions, the assembly of the
// element units (MembraneElements, BendingHinges, ChordaeCables,
// LeafletContact) and the dynamic relaxation that brings every load step to
// equilibrium.
#include "ClosureSolver.h"

#include "BendingHinges.h"
#include "ChordaeCables.h"
#include "ClosureThreads.h"
#include "ClosureValidation.h"
#include "LeafletContact.h"
#include "LeafletIntersections.h"
#include "MembraneElements.h"
#include "NodalAssembly.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <utility>

namespace mitral
{
namespace
{
using namespace closure;

/// Fictitious mass = this × the stiffness bound (stability needs 1/4 at unit
/// step if the bound were exact; with the earlier, looser membrane bounds 0.25
/// still converged on the default valve model, 0.22 did not, and 0.3 kept a
/// margin; the membranes' blocks now carry their own margin of 2).
constexpr double MassFactor = 0.3;
/// Isotropic mass floor, a fraction of the bound's mean diagonal (keeps every
/// mass invertible).
constexpr double MassFloor = 1e-3;
/// Largest motion of a node in one iteration, a fraction of the thickness.
constexpr double MaximumStep = 0.25;
/// Iterations over which the prescribed motions are ramped in step 0.
constexpr int PrescribedRamp = 200;
/// Step 0 (the prescribed motions at zero pressure) meets this multiple of
/// Tolerance. Unloaded, a slack leaflet's only stiffness out of its plane is
/// bending, and dynamic relaxation creeps toward that equilibrium (on a P2
/// resection, about 30 000 iterations to reach Tolerance); the state is only
/// the start of the load steps, each of which meets Tolerance itself.
constexpr double PrescribedToleranceFactor = 10.0;
/// Damping: this fraction of Underwood's critical damping of the lowest mode
/// (measured on the default valve model: 0.5 converges in about 30 % fewer
/// iterations than 1, 0.35 is unstable).
constexpr double DampingScale = 0.5;
/// Predictor from load step 3 on: the last increment once more, dropped when
/// its residual is more than this many times the previous state's.
constexpr int PredictorStart = 3;
constexpr double PredictorLimit = 30.0;
/// A step stops, unconverged, when its best residual has not fallen below
/// StagnationProgress × its value one window earlier (checked every half
/// window). The window is StagnationWindow iterations, or StagnationPerNode ×
/// the free nodes on a finer mesh: dynamic relaxation needs iterations in
/// proportion to the nodes (about 2 per node over a whole solve), and its long
/// transients (the leaflets swinging shut in the first load step: about 1700
/// iterations at a residual near 1 on the default mesh) grow alike. On the
/// samples' and the valve family's repairs at the default resolution, a step
/// that converges lowers its best residual to at most 0.66 × in every 2500
/// iterations; one that cannot reach equilibrium (a stitch or a ring that
/// stretches tissue past what the Fung law lets it carry) stays within a few
/// per cent of its best for the rest of the MaximumIterations, which this stop
/// saves.
constexpr int StagnationWindow = 5000;
constexpr int StagnationPerNode = 2;
constexpr double StagnationProgress = 0.9;
/// A step that stagnates is given one more window with its damping this many
/// times Underwood's (at most the 1.9 cap) before it stops. A flail scallop
/// held by two neochordae, its free edge loose between them, under the
/// follower pressure (a load that turns with the tissue, so not the gradient
/// of an energy) keeps ringing: on the valve family's d01 and p04 the residual
/// rose and fell between 1 and 3 % of the load for the whole window, the
/// kinetic damping's resets never catching the mode that rings. More damping
/// brings the iteration closer to a preconditioned descent, which settles
/// there: both reach 120 mmHg. A step that converges without it is not
/// touched, so neither is any figure of a closure that converged before.
constexpr double StagnationDampingBoost = 4.0;
/// Gauss–Seidel sweeps that bring the chordae's branch points to the balance
/// of their cables after every iteration (ChordaeCables.h). On the normal
/// sample's repairs, with 1 sweep the 24 mm ring stalls in its first load step;
/// 2, 4 and 8 need about the same iterations.
constexpr int BranchSweeps = 4;
/// Progress is reported every this many iterations.
constexpr int ProgressInterval = 64;
/// With threads, the element loops now and then run ProbeLength iterations
/// serially and ProbeLength on the threads, and the faster way is kept until
/// the next probe (on a machine whose cores are busy with other work, handing
/// each iteration to threads that wait for a core costs more than it saves).
/// The threads, once faster, are checked again after ThreadedInterval
/// iterations (a free core can be taken at any time); the serial loops after
/// SerialInterval, doubled after every probe they win up to
/// LongestSerialInterval. Both ways give the same numbers to the last bit.
constexpr long ProbeLength = 16;
/// The membranes' and hinges' stiffness bounds, and so the fictitious masses
/// they give, are refreshed every BoundInterval iterations of a step (and at its
/// first); the chordae's and the contact's, which switch on abruptly (a cable
/// going taut, a node reaching a face), every iteration. A membrane's bound
/// changes little over a few iterations, in each of which no node moves more
/// than MaximumStep. On the valve family's 28 closures and the samples' (and on
/// the dilated sample's ringed and stitched repairs), 8 leaves the iterations
/// within +5 % of refreshing every iteration and every measure within the
/// tolerance's scatter, and takes about 16 % less time (4: 13 %; 16 lets the
/// 24 mm ring on the dilated sample take 15 % more iterations).
constexpr int BoundInterval = 8;
constexpr long ThreadedInterval = 256;
constexpr long SerialInterval = 1024;
constexpr long LongestSerialInterval = 8192;

class Solver
{
public:
  Solver(const FEModel& model, const ClosureOptions& options, std::vector<std::string>& warnings)
    : Model(model)
    , Options(options)
    , Thickness(options.Materials.LeafletThickness)
    , Wrinkle(options.TensionField ? options.WrinkleStiffness : -1.0)
  {
    this->Setup(warnings);
  }

  void Run(ClosureResult& result, const std::function<bool(double)>& progress);

private:
  /// Supports and prescribed motions, laws, membranes, hinges, chordae and
  /// contact.
  void Setup(std::vector<std::string>& warnings);
  /// Load's annulus plane: the least-squares plane of the annulus nodes where the prescribed
  /// motions take them, its normal turned toward the atrium (the valve frame's +z, else
  /// against the traced leaflets' summed ventricular area vector); the unloading band is the
  /// thickness; the membranes' EversibleWeights.
  void SetupPressurePlane();
  /// Residual forces at X (free and held nodes alike), and the stiffness bounds
  /// when asked.
  /// @p elementBounds false: the membranes' and hinges' bounds of the last
  /// call that refreshed them, with the chordae's and the contact's anew.
  void Forces(double pressure,
              bool contact,
              bool bounds,
              std::vector<Point3>* contactForce,
              bool elementBounds = true);
  /// The membranes' and hinges' forces and bounds on the pool's threads: each
  /// element into its slots, then each node the sum of its slots in element
  /// order (the serial loops' order, so the same numbers).
  void ThreadedElementForces(double pressure, bool bounds);
  /// The same, by the serial loops (with the bounds when @p bounds).
  void SerialElementForces(double pressure, bool bounds);
  /// Dynamic relaxation of one step to equilibrium at @p pressure (MPa); @p
  /// reference is the norm the residual is measured against; @p ramp: step 0,
  /// the prescribed motions ramped in.
  bool Relax(double pressure,
             double reference,
             bool contact,
             bool ramp,
             int& iterations,
             double& residual,
             const std::function<bool(int)>& report);
  ClosureState MakeState(double pressureMmHg, bool contact);
  /// ", less than 10 % lower over the last N iterations" after a stop for want of progress.
  std::string StagnationNote() const
  {
    return this->Stagnated
             ? ", less than " + std::to_string(std::lround(100.0 * (1.0 - StagnationProgress))) +
                 " % lower over the last " + std::to_string(this->Stagnation) + " iterations"
             : std::string();
  }
  /// Load at @p pressure (MPa).
  PressureLoad LoadAt(double pressure) const
  {
    PressureLoad load = this->Load;
    load.Pressure = pressure;
    return load;
  }
  /// ‖R‖₂ over the free nodes at X (contact pairs brought up to date).
  double ResidualNorm(double pressure);

  const FEModel& Model;
  const ClosureOptions& Options;
  const double Thickness;
  const double Wrinkle; ///< residual compression stiffness of wrinkles; < 0: no
                        ///< tension field
  int NodeCount = 0;

  std::vector<Law> Laws;
  std::vector<Membrane> Membranes;
  std::vector<Hinge> Hinges;
  ChordaeCables Chordae;
  ChordalBranches Branches; ///< the chordae's branch points: no unknowns of the relaxation
  std::vector<char> Branch; ///< per node: a branch point
  LeafletContact Contact;
  PressureLoad Load;             ///< the pressure's plane and unloading, Pressure unset
  std::vector<double> Eversible; ///< per membrane: Load.Eversible

  std::vector<char> Held;     ///< per node: position prescribed
  std::vector<Point3> Target; ///< per node: held position (X + prescribed motion)
  std::vector<int> FreeNodes;
  bool AnyPrescribed = false;
  int CollapsedTriangles = 0;   ///< leaflet triangles the prescribed motions collapse
  std::vector<double> NodeArea; ///< per node: share of the leaflets' reference area

  std::vector<Point3> X;        ///< current positions
  std::vector<Point3> V;        ///< velocities
  NodalForces Nodal;            ///< residual forces and stiffness bounds
  std::vector<Sym3> ElementBound; ///< the membranes' and hinges' share of Nodal.Bound
  std::vector<Point3> Previous; ///< residual forces of the last iteration
  std::vector<Point3> Normals;  ///< per membrane, current unit normal

  std::unique_ptr<WorkerPool> Pool; ///< null: the serial loops
  std::vector<double> StepEnergy;   ///< per free node, vᵀ M v of its last step
  MembraneSlotForces MembraneSlot;
  HingeSlotForces HingeSlot;
  NodeSlots MembraneNodeSlots;           ///< per node, its membrane corners' slots
  NodeSlots HingeNodeSlots;              ///< per node, its hinge corners' slots
  long ElementCalls = 0;                 ///< element loops with bounds since the last probe began
  long ProbeInterval = SerialInterval;   ///< element loops from one probe to the next
  bool PreferThreads = true;             ///< the last probe's choice
  double ProbeSeconds[2] = { 0.0, 0.0 }; ///< serial, threaded

  bool ContactModel = false;
  double ContactModulus = 0.0; ///< k_c at the peak pressure (MPa / mm)
  bool AbortRequested = false;
  bool Stagnated = false;            ///< the last Relax stopped for want of progress
  int Stagnation = StagnationWindow; ///< the stop's window (iterations, even), from the free nodes
};

void Solver::Setup(std::vector<std::string>& warnings)
{
  const FEModel& m = this->Model;
  this->NodeCount = m.GetNumberOfNodes();
  const int n = this->NodeCount;
  this->X = m.Nodes;
  this->V.assign(n, Point3::Zero());
  this->Nodal.R.assign(n, Point3::Zero());
  this->Previous.assign(n, Point3::Zero());
  this->Nodal.Bound.assign(n, Sym3());
  this->NodeArea.assign(n, 0.0);

  // Prescribed motions and supports.
  std::vector<Point3> motion(n, Point3::Zero());
  this->Held.assign(n, 0);
  // The repairs' motions (suture, plication, stitch, ring) in the decks' order: every node of
  // a repair's sets is held where that repair puts it, in place of an earlier repair's motion,
  // as each deck step prescribes its nodes' whole displacement (a ring after a resection moves
  // the sutured annulus onto the ring).
  for (const RepairMotionKind& kind : RepairMotionKinds())
  {
    const std::vector<Point3>& repair = m.*kind.Field;
    if (repair.empty())
    {
      continue;
    }
    std::vector<char> driven(static_cast<std::size_t>(n), 0);
    for (const NamedIdSet& set : m.NodeSets)
    {
      if (set.first.rfind(kind.SetPrefix, 0) == 0)
      {
        for (int id : set.second)
        {
          this->Held[id] = 1;
          driven[id] = 1;
        }
      }
    }
    for (int i = 0; i < n; ++i)
    {
      motion[i] = driven[i] ? repair[i] : Point3(motion[i] + repair[i]);
    }
  }
  for (const std::vector<Point3>& extra : this->Options.PrescribedMotions)
  {
    for (std::size_t i = 0; i < extra.size(); ++i)
    {
      motion[i] += extra[i];
    }
  }
  for (const NamedIdSet& set : m.NodeSets)
  {
    if (set.first == "ANNULUS" || set.first.rfind("PAPILLARY", 0) == 0)
    {
      for (int id : set.second)
      {
        this->Held[id] = 1;
      }
    }
  }
  this->Target = m.Nodes;
  for (int i = 0; i < n; ++i)
  {
    if (motion[i] != Point3::Zero())
    {
      this->Held[i] = 1;
      this->Target[i] += motion[i];
      this->AnyPrescribed = true;
    }
  }

  // Laws: 0 anterior, 1 posterior.
  const bool fung = this->Options.Law == ClosureLaw::Fung;
  const DeckOptions& materials = this->Options.Materials;
  for (const FungLeaflet* leaflet : { &materials.AnteriorFung, &materials.PosteriorFung })
  {
    this->Laws.push_back(MembraneLaw(*leaflet, materials.FungShearFraction, fung));
  }
  this->Membranes = BuildMembranes(m,
                                   this->Held,
                                   this->Target,
                                   this->Thickness,
                                   this->NodeArea,
                                   this->CollapsedTriangles,
                                   warnings);
  this->Normals.assign(this->Membranes.size(), Point3::Zero());
  this->SetupPressurePlane();
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(this->Membranes.size());
  for (const Membrane& membrane : this->Membranes)
  {
    triangles.push_back({ membrane.Node[0], membrane.Node[1], membrane.Node[2] });
  }
  if (const int crossing = CountCrossingEdges(triangles, m.Nodes))
  {
    warnings.push_back("the leaflets already intersect in the input: " + std::to_string(crossing) +
                       " leaflet edges pass through another leaflet triangle, and contact "
                       "cannot separate them there");
  }
  this->Hinges = BuildHinges(
    this->Membranes, this->Laws, m.Nodes, this->Options.BendingStiffness, this->Thickness);
  this->Chordae = BuildChordae(
    m, materials, this->Held, this->Options.ChordaeLength == ChordaeRestLength::Systolic, warnings);

  // Nodes on no element cannot move.
  std::vector<char> used(n, 0);
  for (int id : m.Connectivity)
  {
    used[id] = 1;
  }
  for (int i = 0; i < n; ++i)
  {
    if (!used[i])
    {
      this->Held[i] = 1;
    }
    if (!this->Held[i] && !this->Chordae.Slaved[i])
    {
      this->FreeNodes.push_back(i);
    }
  }
  std::vector<char> unknown(n, 0), onLeaflet(n, 0);
  for (int i : this->FreeNodes)
  {
    unknown[i] = 1;
  }
  for (const Membrane& membrane : this->Membranes)
  {
    for (int node : membrane.Node)
    {
      onLeaflet[node] = 1;
    }
  }
  this->Branches = FindChordalBranches(this->Chordae.Cables, unknown, onLeaflet);
  this->Branch.assign(n, 0);
  for (int node : this->Branches.Nodes)
  {
    this->Branch[node] = 1;
  }
  const int perNode = StagnationPerNode * static_cast<int>(this->FreeNodes.size());
  this->Stagnation = 2 * ((std::max(StagnationWindow, perNode) + 1) / 2);
  this->ContactModel = this->Options.ContactStiffness > 0.0;
  this->ContactModulus = this->Options.ContactStiffness * this->Options.PeakPressure *
                         MegapascalPerMmHg / this->Thickness;
  this->Contact.Setup(n, this->Membranes, this->Thickness, this->ContactModulus);

  const int threads = this->Options.Threads > 0
                        ? this->Options.Threads
                        : ThreadsForModel(ClosureThreadCount(0),
                                          static_cast<int>(this->Membranes.size()));
  if (threads > 1)
  {
    this->Pool = std::make_unique<WorkerPool>(threads);
    this->Contact.UsePool(this->Pool.get());
    this->MembraneSlot.Resize(this->Membranes.size());
    this->HingeSlot.Resize(this->Hinges.size());
    this->MembraneNodeSlots.Build(n,
                                  static_cast<int>(this->Membranes.size()),
                                  3,
                                  [&](int t, int k) { return this->Membranes[t].Node[k]; });
    this->HingeNodeSlots.Build(n,
                               static_cast<int>(this->Hinges.size()),
                               4,
                               [&](int h, int j)
                               {
                                 const Hinge& hinge = this->Hinges[h];
                                 const int corners[4] = { hinge.A, hinge.B, hinge.C, hinge.D };
                                 return corners[j];
                               });
  }
}

void Solver::SetupPressurePlane()
{
  this->Load.UnloadAtrialFacing = false;
  const std::vector<int>* annulus = FEModel::FindSet(this->Model.NodeSets, "ANNULUS");
  if (!this->Options.UnloadAtrialFacing || !annulus || annulus->size() < 3)
  {
    return;
  }
  std::vector<Point3> ring;
  for (int id : *annulus)
  {
    ring.push_back(this->Target[id]);
  }
  // The atrium's side: the mesh's valve frame, else the leaflets' summed ventricular area
  // vector as traced (the annulus then encloses the free edge; where the repairs take the
  // annulus, a ring drawn in past an open valve's free edge would turn that sum over).
  Point3 ventricular = Point3::Zero();
  if (this->Model.HasLandmarks)
  {
    ventricular = -this->Model.Landmarks.Frame.Z();
  }
  else
  {
    for (const Membrane& membrane : this->Membranes)
    {
      const Point3& x0 = this->Model.Nodes[membrane.Node[0]];
      ventricular +=
        (this->Model.Nodes[membrane.Node[1]] - x0).cross(this->Model.Nodes[membrane.Node[2]] - x0);
    }
  }
  const std::pair<Point3, Point3> plane = FitPlane(ring);
  if (!plane.first.allFinite() || !plane.second.allFinite() || ventricular.norm() == 0.0)
  {
    return;
  }
  this->Load.Origin = plane.first;
  this->Load.Atrial = plane.second.dot(ventricular) > 0.0 ? Point3(-plane.second) : plane.second;
  this->Load.Band = this->Thickness;
  this->Load.UnloadAtrialFacing = true;
  const std::vector<int>* freeEdge = FEModel::FindSet(this->Model.NodeSets, "FREE_EDGE");
  this->Eversible = EversibleWeights(
    this->Membranes, this->Target, *annulus, freeEdge ? *freeEdge : std::vector<int>());
  this->Load.Eversible = &this->Eversible;
}

void Solver::ThreadedElementForces(double pressure, bool bounds)
{
  const bool fung = this->Options.Law == ClosureLaw::Fung;
  const int workers = this->Pool->Size();
  const int membranes = static_cast<int>(this->Membranes.size());
  const int hinges = static_cast<int>(this->Hinges.size());
  const PressureLoad load = this->LoadAt(pressure);
  this->Pool->Run(
    [&](int worker)
    {
      int begin = 0, end = 0;
      ShareOf(membranes, worker, workers, begin, end);
      MembraneSlots(this->Membranes,
                    this->Laws,
                    fung,
                    this->Wrinkle,
                    load,
                    this->X,
                    begin,
                    end,
                    bounds,
                    this->MembraneSlot,
                    this->Normals);
      ShareOf(hinges, worker, workers, begin, end);
      HingeSlots(this->Hinges, this->X, begin, end, bounds, this->HingeSlot);
    });
  this->Pool->Run(
    [&](int worker)
    {
      int begin = 0, end = 0;
      ShareOf(this->NodeCount, worker, workers, begin, end);
      const NodeSlots& ms = this->MembraneNodeSlots;
      const NodeSlots& hs = this->HingeNodeSlots;
      for (int i = begin; i < end; ++i)
      {
        Point3 r = Point3::Zero();
        Sym3 bound;
        for (int k = ms.Start[i]; k < ms.Start[i + 1]; ++k)
        {
          const int slot = ms.Slot[k];
          r += this->MembraneSlot.Force[slot];
          if (bounds)
          {
            bound.Add(this->MembraneSlot.Block[slot]);
            bound.AddIsotropic(this->MembraneSlot.Isotropic[slot]);
          }
        }
        for (int k = hs.Start[i]; k < hs.Start[i + 1]; ++k)
        {
          const int slot = hs.Slot[k];
          if (this->HingeSlot.Active[slot / 4])
          {
            r += this->HingeSlot.Force[slot];
            if (bounds)
            {
              bound.AddIsotropic(this->HingeSlot.Isotropic[slot]);
            }
          }
        }
        this->Nodal.R[i] = r;
        if (bounds)
        {
          this->Nodal.Bound[i] = bound;
        }
      }
    });
}

void Solver::SerialElementForces(double pressure, bool bounds)
{
  std::fill(this->Nodal.R.begin(), this->Nodal.R.end(), Point3::Zero());
  if (bounds)
  {
    std::fill(this->Nodal.Bound.begin(), this->Nodal.Bound.end(), Sym3());
  }
  AddMembraneForces(this->Membranes,
                    this->Laws,
                    this->Options.Law == ClosureLaw::Fung,
                    this->Wrinkle,
                    this->LoadAt(pressure),
                    this->X,
                    this->Nodal,
                    this->Normals);
  AddHingeForces(this->Hinges, this->X, this->Nodal);
}

void Solver::Forces(double pressure,
                    bool contact,
                    bool bounds,
                    std::vector<Point3>* contactForce,
                    bool elementBounds)
{
  const bool fresh = bounds && elementBounds;
  this->Nodal.Bounds = fresh;
  if (bounds && this->Pool)
  {
    if (this->ElementCalls >= this->ProbeInterval)
    {
      this->ElementCalls = 0;
    }
    const long phase = this->ElementCalls++;
    const bool probing = phase < 2 * ProbeLength;
    const bool threaded = probing ? phase >= ProbeLength : this->PreferThreads;
    const auto start = std::chrono::steady_clock::now();
    if (threaded)
    {
      this->ThreadedElementForces(pressure, fresh);
    }
    else
    {
      this->SerialElementForces(pressure, fresh);
    }
    if (probing)
    {
      this->ProbeSeconds[threaded ? 1 : 0] +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (phase == 2 * ProbeLength - 1)
      {
        const bool wasSerial = !this->PreferThreads;
        this->PreferThreads = this->ProbeSeconds[1] < this->ProbeSeconds[0];
        if (this->PreferThreads)
        {
          this->ProbeInterval = ThreadedInterval;
        }
        else
        {
          this->ProbeInterval =
            wasSerial ? std::min(2 * this->ProbeInterval, LongestSerialInterval) : SerialInterval;
        }
        this->ProbeSeconds[0] = this->ProbeSeconds[1] = 0.0;
      }
    }
  }
  else
  {
    this->SerialElementForces(pressure, fresh);
  }
  if (fresh)
  {
    this->ElementBound = this->Nodal.Bound;
  }
  else if (bounds)
  {
    this->Nodal.Bound = this->ElementBound;
  }
  this->Nodal.Bounds = bounds;
  AddCableForces(this->Chordae.Cables, this->X, this->Nodal);
  if (contact)
  {
    this->Contact.AddForces(
      this->Membranes, this->Normals, this->NodeArea, this->X, this->Nodal, contactForce);
  }
}

bool Solver::Relax(double pressure,
                   double reference,
                   bool contact,
                   bool ramp,
                   int& iterations,
                   double& residual,
                   const std::function<bool(int)>& report)
{
  std::fill(this->V.begin(), this->V.end(), Point3::Zero());
  const double maximumStep = MaximumStep * this->Thickness;
  const double rebuild2 = 0.25 * this->Thickness * this->Thickness;
  const std::vector<Point3>& rest = this->Model.Nodes;
  iterations = 0;
  residual = std::numeric_limits<double>::infinity();
  if (contact && !this->Contact.HasPairs())
  {
    this->Contact.BuildPairs(this->Membranes, this->X);
  }
  EquilibrateChordalBranches(
    this->Branches, this->Chordae.Cables, BranchSweeps, maximumStep, this->X);
  double massNorm = 0.0; // vᵀ M v of the last update
  double damping = 0.0;
  // The best residual so far, and its value at the last two half-window
  // checkpoints (oldest first).
  double best = std::numeric_limits<double>::infinity();
  double checkpoints[2] = { best, best };
  bool boosted = false; // the step's extra window, with StagnationDampingBoost
  this->Stagnated = false;
  for (int it = 0; it < this->Options.MaximumIterations; ++it)
  {
    const bool ramping = ramp && it < PrescribedRamp;
    if (ramp && it <= PrescribedRamp)
    {
      const double fraction = std::min(1.0, (it + 1.0) / PrescribedRamp);
      for (int i = 0; i < this->NodeCount; ++i)
      {
        if (this->Held[i])
        {
          this->X[i] = rest[i] + fraction * (this->Target[i] - rest[i]);
        }
      }
    }
    if (contact && this->Contact.LargestMoveSquared(this->X) > rebuild2)
    {
      this->Contact.BuildPairs(this->Membranes, this->X);
    }
    this->Forces(pressure, contact, true, nullptr, it % BoundInterval == 0);
    double norm2 = 0.0, power = 0.0, change = 0.0;
    for (int i : this->FreeNodes)
    {
      norm2 += this->Nodal.R[i].squaredNorm();
      power += this->Nodal.R[i].dot(this->V[i]);
      change -= this->V[i].dot(this->Nodal.R[i] - this->Previous[i]);
    }
    double scale = reference;
    if (ramp)
    {
      // Step 0: relative to the reactions of the prescribed motions when they
      // are larger.
      double reactions = 0.0;
      for (int i = 0; i < this->NodeCount; ++i)
      {
        reactions += this->Held[i] ? this->Nodal.R[i].squaredNorm() : 0.0;
      }
      scale = std::max(scale, std::sqrt(reactions));
    }
    residual = std::sqrt(norm2) / scale;
    iterations = it;
    if (!std::isfinite(residual))
    {
      return false;
    }
    // Underwood's estimate of the lowest frequency: the Rayleigh quotient of
    // the last step, λ = vᵀ K v / vᵀ M v with K v ≈ −ΔR; damping c =
    // DampingScale · 2 √λ.
    if (massNorm > 0.0)
    {
      const double lambda = change / massNorm;
      damping = lambda > 0.0 ? std::min(DampingScale * 2.0 * std::sqrt(lambda), 1.9) : 0.0;
      damping = boosted ? std::min(StagnationDampingBoost * damping, 1.9) : damping;
    }
    if (!ramping && residual <= this->Options.Tolerance * (ramp ? PrescribedToleranceFactor : 1.0))
    {
      return true;
    }
    best = std::min(best, residual);
    if (it > 0 && it % (this->Stagnation / 2) == 0)
    {
      if (!ramping && best > StagnationProgress * checkpoints[0] && !boosted)
      {
        boosted = true;
        best = checkpoints[0] = checkpoints[1] = std::numeric_limits<double>::infinity();
      }
      else if (!ramping && best > StagnationProgress * checkpoints[0])
      {
        this->Stagnated = true;
        return false;
      }
      checkpoints[0] = checkpoints[1];
      checkpoints[1] = best;
    }
    if (report && it % ProgressInterval == 0 && it > 0 && !report(it))
    {
      this->AbortRequested = true;
      return false;
    }
    const double keep = power < 0.0 ? 0.0 : (1.0 - 0.5 * damping) / (1.0 + 0.5 * damping);
    const double push = 1.0 / (1.0 + 0.5 * damping);
    // Each free node's step; on the threads when the element loops are, its vᵀ M v summed
    // afterwards in node order either way.
    const int free = static_cast<int>(this->FreeNodes.size());
    const auto step = [&](int first, int last)
    {
      for (int k = first; k < last; ++k)
      {
        const int i = this->FreeNodes[k];
        if (this->Branch[i])
        {
          this->StepEnergy[k] = 0.0; // placed below, at the balance of its cables
          continue;
        }
        Sym3 mass = this->Nodal.Bound[i];
        const double floor = MassFloor * (mass.m[0] + mass.m[1] + mass.m[2]) / 3.0 + 1e-300;
        mass.AddIsotropic(floor);
        for (double& value : mass.m)
        {
          value *= MassFactor;
        }
        Point3 v = keep * this->V[i] + push * SolveSym(mass, this->Nodal.R[i]);
        const double speed = v.norm();
        if (speed > maximumStep)
        {
          v *= maximumStep / speed;
        }
        this->V[i] = v;
        this->X[i] += v;
        this->Previous[i] = this->Nodal.R[i];
        this->StepEnergy[k] = v.x() * (mass.m[0] * v.x() + mass.m[3] * v.y() + mass.m[4] * v.z()) +
                              v.y() * (mass.m[3] * v.x() + mass.m[1] * v.y() + mass.m[5] * v.z()) +
                              v.z() * (mass.m[4] * v.x() + mass.m[5] * v.y() + mass.m[2] * v.z());
      }
    };
    this->StepEnergy.resize(static_cast<std::size_t>(free));
    if (this->Pool && this->PreferThreads)
    {
      const int workers = this->Pool->Size();
      this->Pool->Run(
        [&](int worker)
        {
          int first = 0, last = 0;
          ShareOf(free, worker, workers, first, last);
          step(first, last);
        });
    }
    else
    {
      step(0, free);
    }
    massNorm = 0.0;
    for (double energy : this->StepEnergy)
    {
      massNorm += energy;
    }
    EquilibrateChordalBranches(
      this->Branches, this->Chordae.Cables, BranchSweeps, maximumStep, this->X);
  }
  iterations = this->Options.MaximumIterations;
  return false;
}

double Solver::ResidualNorm(double pressure)
{
  if (this->ContactModel)
  {
    this->Contact.UpdatePairs(this->Membranes, this->X);
  }
  this->Forces(pressure, this->ContactModel, false, nullptr);
  double norm2 = 0.0;
  for (int i : this->FreeNodes)
  {
    norm2 += this->Nodal.R[i].squaredNorm();
  }
  return std::sqrt(norm2);
}

ClosureState Solver::MakeState(double pressureMmHg, bool contact)
{
  PlaceChainInteriors(this->Chordae.Chains, this->X);
  const FEModel& m = this->Model;
  const int elements = m.GetNumberOfElements();
  ClosureState state;
  state.Pressure = pressureMmHg;
  state.Displacement.resize(this->NodeCount);
  for (int i = 0; i < this->NodeCount; ++i)
  {
    state.Displacement[i] = this->X[i] - m.Nodes[i];
  }
  state.ChordForce.assign(elements, 0.0);
  state.ContactForce.assign(this->NodeCount, Point3::Zero());
  MembraneResults(this->Membranes,
                  this->Laws,
                  this->Options.Law == ClosureLaw::Fung,
                  this->Wrinkle,
                  this->X,
                  elements,
                  state.MembraneStress,
                  state.MembraneStrain);
  for (const Cable& cable : this->Chordae.Cables)
  {
    const double force = CableTension(cable, this->X);
    for (int e : this->Chordae.Chains[cable.Chain].Elements)
    {
      state.ChordForce[e] = force;
    }
  }
  if (contact)
  {
    this->Forces(pressureMmHg * MegapascalPerMmHg, true, false, &state.ContactForce);
  }
  return state;
}

void Solver::Run(ClosureResult& result, const std::function<bool(double)>& progress)
{
  const int steps = this->Options.LoadSteps;
  const double peak = this->Options.PeakPressure * MegapascalPerMmHg;
  double areaNorm = 0.0;
  for (int i : this->FreeNodes)
  {
    areaNorm += this->NodeArea[i] * this->NodeArea[i];
  }
  areaNorm = std::sqrt(areaNorm);
  if (areaNorm == 0.0)
  {
    areaNorm = 1.0; // nothing free: every residual is zero anyway
  }
  int step = 0;
  auto report = [&](int it)
  {
    if (!progress)
    {
      return true;
    }
    const double within = static_cast<double>(it) / (it + 500.0);
    return progress(std::min(1.0, (step + within) / (steps + 1.0)));
  };
  auto finish = [&](bool converged)
  {
    result.Converged = converged;
    result.LengthenedChordae = this->Chordae.Lengthened;
    if (!result.States.empty())
    {
      result.PressureReached = result.States.back().Pressure;
      result.ResidualNorm = result.States.back().ResidualNorm;
    }
  };

  // Step 0: the prescribed motions at zero pressure, contact off.
  int iterations = 0;
  double residual = 0.0;
  bool converged = true;
  if (this->AnyPrescribed)
  {
    converged =
      this->Relax(0.0, peak / steps * areaNorm, false, true, iterations, residual, report);
  }
  else
  {
    residual = 0.0;
  }
  result.Iterations += iterations;
  if (this->AbortRequested)
  {
    result.Aborted = true;
    finish(false);
    return;
  }
  bool finite = true;
  for (const Point3& p : this->X)
  {
    finite = finite && Finite(p);
  }
  if (!finite)
  {
    result.Warnings.push_back("the prescribed motions failed: non-finite positions");
    finish(false);
    return;
  }
  ClosureState first = this->MakeState(0.0, false);
  first.Converged = converged;
  first.Iterations = iterations;
  first.ResidualNorm = residual;
  result.States.push_back(std::move(first));
  if (!converged)
  {
    char text[240];
    std::snprintf(text,
                  sizeof text,
                  "stopped at 0 of %.1f mmHg: the prescribed motions did not "
                  "reach equilibrium "
                  "in %d iterations (residual %.3g%s)",
                  this->Options.PeakPressure,
                  iterations,
                  residual,
                  this->StagnationNote().c_str());
    result.Warnings.push_back(text);
    finish(false);
    return;
  }
  this->Contact.SetupExclusion(this->X);

  std::vector<Point3> previous = this->X, before = this->X;
  for (step = 1; step <= steps; ++step)
  {
    if (progress && !progress(static_cast<double>(step) / (steps + 1.0)))
    {
      result.Aborted = true;
      break;
    }
    const double pressure = peak * step / steps;
    // The penalty follows the load: the pressure presses the leaflets the same fraction of h
    // into each other at every step. The peak's penalty under the first steps' pressure made
    // the coapting nodes heavy (their masses bound it) and slowed the leaflets swinging shut.
    this->Contact.SetModulus(this->ContactModulus * step / steps);
    if (step >= PredictorStart)
    {
      // Predictor: the last increment once more, unless it is far out of
      // balance (a guess that pushes the leaflets through each other).
      const double start = this->ResidualNorm(pressure);
      for (int i : this->FreeNodes)
      {
        this->X[i] = 2.0 * previous[i] - before[i];
      }
      if (!(this->ResidualNorm(pressure) < PredictorLimit * start))
      {
        this->X = previous;
      }
    }
    const bool ok = this->Relax(
      pressure, pressure * areaNorm, this->ContactModel, false, iterations, residual, report);
    result.Iterations += iterations;
    if (!ok)
    {
      this->X = previous;
      if (this->AbortRequested)
      {
        result.Aborted = true;
        break;
      }
      char text[240];
      std::snprintf(text,
                    sizeof text,
                    "stopped at %.1f of %.1f mmHg: the load step to %.1f mmHg "
                    "did not converge in %d iterations (residual %.3g%s)",
                    this->Options.PeakPressure * (step - 1) / steps,
                    this->Options.PeakPressure,
                    this->Options.PeakPressure * step / steps,
                    iterations,
                    residual,
                    this->StagnationNote().c_str());
      result.Warnings.push_back(text);
      this->Contact.Invalidate();
      finish(false);
      return;
    }
    ClosureState state =
      this->MakeState(this->Options.PeakPressure * step / steps, this->ContactModel);
    state.Converged = true;
    state.Iterations = iterations;
    state.ResidualNorm = residual;
    result.States.push_back(std::move(state));
    before.swap(previous);
    previous = this->X;
  }
  if (progress && !result.Aborted)
  {
    progress(1.0);
  }
  finish(!result.Aborted && static_cast<int>(result.States.size()) == steps + 1);
}
} // namespace

ClosureResult SolveClosure(const FEModel& model,
                           const ClosureOptions& options,
                           const std::function<bool(double)>& progress)
{
  const auto start = std::chrono::steady_clock::now();
  ClosureResult result;
  result.Error = ValidateClosureModel(model, options);
  if (result.Error.empty())
  {
    Solver solver(model, options, result.Warnings);
    solver.Run(result, progress);
  }
  result.SolveTime =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}
} // namespace mitral
