// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ClosureSolver.h
 * @brief The closed (end-systolic) shape of a valve model under transvalvular pressure, in
 * seconds, without a finite-element package.
 *
 * **Model.** Units mm · N · MPa. Leaflets are nonlinear membranes: every Triangle is a constant
 * strain element, every Quad two of them (corners 0-1-2 and 0-2-3; its results are the
 * area-weighted mean of the two). Each element has its own fibre frame: FiberDirection
 * projected into the reference element plane (1, circumferential) and CrossFiberDirection made
 * orthogonal to it in that plane (2, radial); the element's first edge stands in where the
 * model has no fibre direction (a warning says so). With the deformation gradient F (3 × 2,
 * from the reference fibre frame to space) and the Green–Lagrange strain E = (Fᵀ F − I) / 2,
 * the membrane energy is h · W per unit reference area, h = DeckOptions::LeafletThickness:
 * - Fung (the thesis' law with the decks' constants): W = C/2 (e^Q − 1),
 *   Q = A1 E11² + A2 E22² + 2 A3 E11 E22 + 2 b E12², b = FungShearFraction · min(A1, A2)
 *   (FungShearConstant, the decks' b1212), so S11 = C e^Q (A1 E11 + A3 E22),
 *   S22 = C e^Q (A2 E22 + A3 E11), S12 = C e^Q b E12;
 * - Yeoh (the CalculiX deck's isotropic substitute, YeohFromFung): incompressible membrane,
 *   I1 = tr C + 1 / det C, W = C10 x + C20 x² + C30 x³, x = I1 − 3,
 *   S = 2 W'(I1) (I − C⁻¹ / det C).
 * Reported stress: the largest principal Cauchy stress F S Fᵀ of incompressible tissue
 * (current thickness h / (λ1 λ2)); strain: the largest principal value of E.
 *
 * Compression (TensionField, default): a thin leaflet wrinkles rather than carry compression.
 * Where the law's stress would have a negative principal value, the stress is the law's at the
 * relaxed strain E* = E + β w wᵀ, β ≥ 0, w the direction across the wrinkles: β makes the
 * stress across them zero, and w minimises the energy (for Fung, Q(E*); for Yeoh w is a
 * principal direction and the width is the natural one of uniaxial tension, λ2 = λ1^(−1/2)),
 * so the membrane is in pure tension along the wrinkles. Stretched in no direction, it is
 * slack (E* = 0). The strain the wrinkles take up still costs a little energy,
 * ½ k (ln(λ / λ*))² across them (each compressed principal direction when slack),
 * k = WrinkleStiffness × the law's small-strain modulus M: without it a wrinkled region is a
 * mechanism and its elements may collapse. TensionField off: the law in compression too.
 *
 * Bending (a regulariser, so that a leaflet cannot crumple): every interior edge is a hinge
 * between its two triangles with energy ½ k_e (θ − θ₀)², θ the signed dihedral angle,
 * k_e = 3 D |e₀|² / (A₁ + A₂) (the discrete-shell form of D/2 ∫ (2H)² dA, reference edge and
 * areas), D = BendingStiffness · M h³ / 12, M = C (A1 + A2) / 2 (Fung) or 8 C10 (Yeoh).
 *
 * Chordae: each chain of Truss elements between junctions (a leaflet node, a held node, a
 * branch) is one tension-only cable, T = E A (l − L) / L for l > L, else 0, l the distance of
 * its ends, L the chain's rest length, E A in series along it (MainChordae, or SubChordae for
 * CHORDAE_SUB). Its inner nodes are no unknowns (a slack chain of trusses is a mechanism):
 * they are reported on the straight line between its ends, at their share of L. Nor are the
 * branch points where chains meet off the leaflet: after every iteration each goes to the
 * balance of its cables, the other ends held (4 Gauss–Seidel sweeps of one Newton step); as
 * masses they rang between taut and slack cables and held the residual up.
 *
 * Pressure: a follower load p on the ventricular face (the one the right-hand-rule normal of
 * the connectivity points out of), recomputed on the deformed geometry: every triangle adds
 * −p n A / 3 to each corner, n A its current area vector, pushing the leaflets toward the
 * atrium. It rises in LoadSteps equal increments to PeakPressure. The pressure acts where the
 * leaflet parts ventricle from atrium. Tissue above the annulus plane whose ventricular face looks
 * up, toward the atrium (a flail scallop everted and folded back over its leaflet), has atrial
 * blood on both faces: with UnloadAtrialFacing (default) a triangle carries the share
 * 1 − w s((c − 0.3) / 0.7) s(z / h) of p, s the smoothstep 3t² − 2t³ on [0, 1], c = n · a the
 * facing of its ventricular normal n, a the annulus plane's normal toward the atrium (the
 * least-squares plane of the annulus nodes where the prescribed motions take them; a from the
 * valve frame's +z, else against the traced leaflets' summed ventricular area), z its centre's
 * height above that plane, and w = s((σ − 1/4) / (1/4)), σ its corners' mean d_a / (d_a + d_f),
 * d_a and d_f the distances along the mesh's edges (the nodes where the prescribed motions take
 * them) from the annulus and the free edge.
 * So a face looking more than 17° above the plane sheds the pressure, all of it looking straight
 * up, more than h above the plane, in the free half of the leaflet; faces that look down or
 * sideways, lie below the plane (the coapting tips in the ventricle) or in the quarter of the
 * leaflet next to the annulus (which a ring or a suture cinching the annulus turns over without
 * everting anything) carry p. Without it the follower load, pushing along the everted face's
 * normal, presses a flail scallop flat onto its leaflet. An onset at c = 0 (full at 0.6) made
 * two ringed resections of the dilated sample oscillate, tissue next to their sutures flipping
 * in and out of the unloading, and stop at 90–96 mmHg.
 *
 * Contact: every leaflet node against every leaflet triangle, both ways, within a leaflet too
 * (folds), a penalty keeping mid-surfaces one thickness h apart. With c the triangle's closest
 * point to the node: over the face the gap is g = σ (x − c) · n, σ the side the node was on
 * when the pair first came within 2 h (so a node pushed past the mid-surface is pushed back);
 * over an edge or a corner g = |x − c|, along x − c. The force k_c a_i δ (1 + (δ / δ₀)²),
 * δ = h − g > 0, acts on the node and, by the barycentric weights of c, against the triangle's
 * corners; a_i is the node's share of the reference leaflet area, k_c = ContactStiffness ·
 * p / h with p the load step's pressure, δ₀ = 0.05 h (PenaltyStiffeningDepth): about linear
 * where the pressure alone presses (δ ≈ 2 % of h at every step), and bounded where chordae
 * pinch a free edge into the other leaflet with many times the pressure's force.
 * A gap below −h/2 (no penalty gets there) means the node came round a fold or the face turned
 * over: σ flips. Candidate pairs come from a uniform grid of cell 2 h, rebuilt when a node has
 * moved h / 2 (a Verlet list); a node never meets a triangle with a corner within 2 h of it, or
 * two mesh edges or fewer away, once the prescribed motions are applied, nodes that they
 * brought together counting as one (its own neighbourhood, sutured or stitched tissue).
 * Contact is off while the prescribed motions are applied.
 * Leaflets that already pass through each other in the input (LeafletIntersections.h: an edge
 * through a triangle it does not touch) get a warning with the count of such edges.
 *
 * Supports: ANNULUS and PAPILLARY* nodes are held in place; a node with a prescribed motion
 * (the model's repairs, RepairMotionKinds, in the decks' step order: a node in a repair's sets
 * takes that repair's value in place of an earlier one's, as each deck step prescribes its
 * nodes' whole displacement; plus PrescribedMotions) is driven to it, ramped over the first 200
 * iterations of step 0 at zero pressure, and then held there, ANNULUS and papillary nodes
 * included; so is every node of a repair's sets.
 *
 * **Method: dynamic relaxation** (explicit pseudo-dynamics to the static equilibrium). Each
 * step solves R(x) = f_pressure + f_contact − f_internal = 0 on the free nodes by
 *   v ← κ v + M⁻¹ R(x) / (1 + c/2),   κ = (1 − c/2) / (1 + c/2),   x ← x + v
 * (central differences at unit pseudo-time step). M is a per-node 3 × 3 fictitious mass,
 * 0.3 × a bound of the current tangent stiffness (stable while M ≥ K / 4): the chordae's and
 * the contact's share rebuilt every iteration, as they switch on abruptly, the membranes' and
 * hinges' every 8th (their bounds change little over a few iterations, and their tangents
 * cost about a sixth of an iteration). The Fung membranes' material part is bounded corner
 * by corner along the law's own tangent: the energy V W(x), x = (E11, E22, E12), has the
 * stiffness V Gᵀ H G (G the strain's gradient, H the Hessian of W), and by Cauchy–Schwarz
 * the blocks V (Σ_l g_l / g_k) G_kᵀ H G_k (g_k the corner's shape-gradient norm) bound it; they are
 * doubled, for the stiffening within one iteration. For a wrinkled membrane H is the Schur
 * complement that relaxing along the wrinkles leaves (its stiffness along the wrinkles is
 * taken up by them). So a membrane stiff in one direction only (uniaxial tension, a sheared
 * cell next to a stitch) is not heavy in the others, and the soft out-of-plane motion of a
 * slack or billowing leaflet is not slowed by its stiff in-plane response. The Yeoh law, the
 * geometric (stress) stiffness and the wrinkles' own stiffness keep Gershgorin bounds: a norm
 * of the tangent in the element's plane, and the stress isotropically. Damping: c = 2 · ½ √λ,
 * λ = vᵀ K v / vᵀ M v the Rayleigh quotient of the last step (K v ≈ −ΔR; Underwood's
 * adaptive estimate of the lowest mode), and κ = 0 (velocities reset) when the power R · v is
 * negative (kinetic damping). A node moves at most h / 4 per iteration. From load step 3 each
 * step starts from the previous equilibrium extrapolated linearly in pressure, unless that
 * guess is far out of balance.
 *
 * Convergence: a step has converged when ‖R‖₂ over the free nodes ≤ Tolerance · ‖p a‖₂, the
 * Euclidean norm of the nodal pressure loads p a_i on the reference geometry (step 0: at the
 * first increment's pressure, or the reactions' norm if larger, and to 10 × Tolerance: unloaded,
 * a slack leaflet resists out-of-plane motion by bending alone and relaxation creeps; step 0 is
 * only where the load steps start, and each of them meets Tolerance). On the default valve model
 * the default 1e-2 places every node within 0.022 mm (0.04 h) of the 1e-4 solution. A step that
 * does not converge in MaximumIterations, or whose best residual has fallen by less than 10 %
 * over its last 5000 iterations (2 per free node on a finer mesh: no equilibrium within
 * reach) and then again over one more such window with four times the damping (which settles
 * a flail scallop ringing under the follower pressure), stops the solve: the last converged
 * state is kept,
 * Converged is false and a warning names the pressure reached. Non-finite numbers stop it the
 * same way, so no state holds NaN. Cost: O(nodes + elements + contact pairs) per iteration.
 * The membrane and hinge loops run on ClosureOptions::Threads threads: each element writes its
 * corners' contributions into its own slots and each node then sums its slots in element order,
 * the order of the serial loop, so the numbers do not depend on the thread count.
 *
 * **Units** (namespace mitral::closure, each VTK-free): MembraneMaterial (the laws, tension
 * field and wrinkle penalty at one element), MembraneElements (the constant-strain triangles:
 * fibre frames, forces, follower pressure, results), BendingHinges, ChordaeCables (the cables
 * and their systolic lengthening), LeafletContact (closest point, exclusion, Verlet pairs,
 * penalty), NodalAssembly (the residual and stiffness bounds they add to), ClosureThreads
 * (the thread count, the worker pool and the per-node slot lists), ClosureValidation
 * (mitral::ValidateClosureModel); ClosureSolver.cxx holds the supports, the prescribed motions
 * and the dynamic relaxation that drives them.
 */
#ifndef MitralKit_ClosureSolver_h
#define MitralKit_ClosureSolver_h

#include "DeckOptions.h"
#include "FEModel.h"
#include "Geometry.h"

#include <functional>
#include <string>
#include <vector>

namespace mitral
{
/// Rest length of the native chordae.
enum class ChordaeRestLength
{
  Traced,   ///< as meshed: the span of the traced (diastolic) valve
  Systolic, ///< long enough to let each insertion reach its estimated systolic position
};

/// Leaflet constitutive law of the closure solver.
enum class ClosureLaw
{
  Fung, ///< the decks' anisotropic Fung law in the fibre frame (as Abaqus)
  Yeoh, ///< the isotropic incompressible Yeoh substitute (as CalculiX), for side-by-side runs
};

struct ClosureOptions
{
  /// The one definition of the material constants, shared with the deck writer: AnteriorFung
  /// and PosteriorFung (leaflets in ANTERIOR, POSTERIOR; leaflets in neither take the anterior
  /// law, as in the decks), FungShearFraction, LeafletThickness (membrane thickness and contact
  /// gap), MainChordae and SubChordae (E and Area). Density and damping are not used: the
  /// solver's masses are fictitious.
  DeckOptions Materials;
  /// Peak transvalvular pressure (mmHg) on the ventricular face; defaults to the deck's
  /// PeakSystolicPressure.
  double PeakPressure = Materials.PeakSystolicPressure / MegapascalPerMmHg;
  /// Equal pressure increments from 0 to PeakPressure, each solved to equilibrium.
  int LoadSteps = 20;
  ClosureLaw Law = ClosureLaw::Fung;
  /// Systolic (the default): a valve traced open holds its chordae at their diastolic span,
  /// too short to let it close; each chord to a leaflet node is lengthened, where needed, to
  /// the distance from its papillary tip to the node's estimated systolic position
  /// (SystolicChordLength.h), the extra length going to the chain that inserts in the leaflet.
  /// Never shorter than traced. Traced keeps the meshed lengths. Neochordae keep theirs.
  ChordaeRestLength ChordaeLength = ChordaeRestLength::Systolic;
  /// Tension field: membranes wrinkle instead of carrying compression (see the file comment).
  bool TensionField = true;
  /// Compression stiffness left to a wrinkled or slack membrane, a fraction of its law's
  /// small-strain stiffness (it keeps a wrinkled region from being a mechanism).
  double WrinkleStiffness = 0.05;
  /// Iteration cap of each load step (and of the prescribed-motion step 0).
  int MaximumIterations = 30000;
  /// Relative residual: ‖R‖₂ ≤ Tolerance · ‖p a‖₂ over the free nodes (see the file comment).
  double Tolerance = 1e-2;
  /// Hinge stiffness as a multiple of the small-strain plate rigidity M h³ / 12 of the
  /// leaflet's own law (0.0083 N mm for the default anterior leaflet at 1); 0 switches bending
  /// off. The default 0.1 puts the bending modulus at the pre-transitional stiffness of excised
  /// anterior leaflets, 0.06–0.09 MPa (Krishnamurthy et al., J Biomech 2009;42:1909), where M
  /// is the Fung law's at zero strain (0.75 MPa): a bent leaflet's fibres are still crimped.
  double BendingStiffness = 0.1;
  /// Contact penalty as a multiple of p / h, p the pressure of the load step: with the default
  /// 50 a contact pressure equal to p costs a penetration of at most 2 % of h (each surface
  /// pushes on the other, so about half that); the penalty stiffens beyond that (see Contact
  /// above). 0 switches contact off.
  double ContactStiffness = 50.0;
  /// Leaflet tissue above the annulus plane whose ventricular face looks toward the atrium sheds
  /// the pressure (see Pressure in the file comment); false: the follower load on every leaflet
  /// triangle.
  bool UnloadAtrialFacing = true;
  /// Threads of the membrane and hinge loops. 0 (the default): the environment variable
  /// MITRALKIT_THREADS when it is a positive integer, else every core, at most one per 1000
  /// membrane triangles; a positive value is taken as it is. The result is the same to the last
  /// bit whatever the count (each node sums its elements' contributions in one fixed order), and
  /// the solver measures now and then whether the threads are faster than one (they are not on
  /// cores busy with other work) and keeps the faster.
  int Threads = 0;
  /// Further prescribed motions, each one displacement per node (mm) or empty, summed with the
  /// model's SutureDisplacement (e.g. an annuloplasty ring's AnnulusDisplacement, an
  /// edge-to-edge StitchDisplacement). A node whose total is not zero is driven to it at zero
  /// pressure and then held there.
  std::vector<std::vector<Point3>> PrescribedMotions;
};

/// One equilibrium: step 0 after the prescribed motions at zero pressure, then one per load
/// step (ParaView time steps).
struct ClosureState
{
  double Pressure = 0.0;            ///< mmHg
  std::vector<Point3> Displacement; ///< per node, mm
  /// Per element: largest principal Cauchy stress (MPa), 0 on trusses.
  std::vector<double> MembraneStress;
  /// Per element: largest principal Green–Lagrange strain, 0 on trusses.
  std::vector<double> MembraneStrain;
  std::vector<double> ChordForce;   ///< per element: axial force (N) of trusses, 0 on shells
  std::vector<Point3> ContactForce; ///< per node: total contact force on the node (N)
  bool Converged = false;
  int Iterations = 0;        ///< dynamic-relaxation iterations of this step
  double ResidualNorm = 0.0; ///< ‖R‖₂ / ‖p a‖₂ at the end of the step
};

struct ClosureResult
{
  /// States[0] at zero pressure after the prescribed motions, then one per converged load step.
  std::vector<ClosureState> States;
  bool Converged = false;       ///< every load step converged and PeakPressure was reached
  double PressureReached = 0.0; ///< mmHg, of the last state
  int Iterations = 0;           ///< all steps together
  double ResidualNorm = 0.0;    ///< of the last state
  double SolveTime = 0.0;       ///< wall-clock seconds
  bool Aborted = false;         ///< the progress callback asked to stop
  /// Chordae lengthened to their systolic span (ChordaeRestLength::Systolic).
  int LengthenedChordae = 0;
  std::vector<std::string> Warnings;
  /// Not empty: the input is unusable and nothing was solved (States is empty).
  std::string Error;
};

/// Solves the closure of @p model. @p progress (may be empty) receives the fraction done in
/// [0, 1] every few dozen iterations and returns false to abort; the result then holds the
/// states converged so far.
ClosureResult SolveClosure(const FEModel& model,
                           const ClosureOptions& options,
                           const std::function<bool(double)>& progress = {});
}

#endif
