// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DeckOptions.h
 * @brief Every material, load and step parameter of the finite-element deck, with its default
 * and where the default comes from.
 *
 * Units are the deck's consistent set mm · N · MPa · tonne · s. "Thesis" is the seed thesis
 * (Gade 2014, University of Iowa), its reference numbers in brackets. A value marked
 * "assumption" was not traced to a publication: it is a documented, editable starting point.
 */
#ifndef MitralKit_DeckOptions_h
#define MitralKit_DeckOptions_h

#include "Geometry.h"

#include <string>
#include <vector>

namespace mitral
{
enum class DeckDialect
{
  Abaqus,   ///< Fung leaflets, general contact, explicit or implicit dynamics
  CalculiX, ///< ccx 2.20: isotropic substitute, static steps, no contact
};

/// How ANNULUS and PAPILLARY_* nodes are held: translations only, or also rotations.
enum class BoundaryFixity
{
  Pinned,   ///< degrees of freedom 1-3
  Encastre, ///< degrees of freedom 1-6 (trusses have 1-3 only)
};

enum class StepProcedure
{
  ExplicitDynamic, ///< Abaqus/Explicit *DYNAMIC, EXPLICIT (the thesis ran a damped dynamic model)
  Implicit,        ///< Abaqus/Standard *DYNAMIC (implicit time integration)
};

/// How the CalculiX steps are solved.
enum class CalculixStepProcedure
{
  /// For a deck that carries an annuloplasty ring, its ring step and the pressure step after it
  /// damped dynamic (the repairs before it, which a static step passes, static); Static
  /// otherwise. The ring pulls the annulus in against leaflets that buckle, a bifurcation a
  /// static step cannot pass (ccx stops at 74 % of the ring step on the normal sample).
  Automatic,
  /// Every step *STATIC NLGEOM, each load ramped over the unit step time.
  Static,
  /// Every step *DYNAMIC NLGEOM of unit (pseudo-)time with mass-proportional damping
  /// (CalculixMassDamping): the damping and the mass carry a leaflet through a buckle, and the
  /// pressure step ramps over its first half and holds for the second, so that the damped
  /// motion settles onto the static equilibrium before the step ends.
  DampedDynamic,
};

/// Isotropic leaflet law for CalculiX, which has no anisotropic hyperelasticity.
enum class CalculixLeafletLaw
{
  /// W = C10 (I1 - 3) with 2 C10 = mu = C (A1 + A2 + 2 A3) / 12: the Fung law's small-strain
  /// stiffness on the equibiaxial membrane path (Fung S = C (A1 + A2 + 2 A3) / 2 · E there, an
  /// incompressible isotropic membrane S = 6 mu E). Without the Fung law's stiffening it has an
  /// inflation limit point: on the valve-like test model the static ramp stops at 47 % of
  /// 120 mmHg (57 mmHg).
  NeoHooke,
  /// Yeoh W = C10 x + C20 x² + C30 x³, x = I1 - 3: the first three terms of the isotropic
  /// exponential C/2 (exp(K x / 12) - 1), K = A1 + A2 + 2 A3, which equals the Fung law on an
  /// incompressible equibiaxial membrane path to leading order (x ≈ 12 E² there). Same
  /// small-strain stiffness as NeoHooke, plus the Fung law's stiffening. Reaches 120 mmHg on
  /// the valve-like test model.
  Yeoh,
};

/// 2-D Fung law of the thesis, eqs. 10-12: W = C/2 (e^Q - 1),
/// Q = A1 E11² + A2 E22² + 2 A3 E11 E22, 1 = fibre (circumferential), 2 = cross-fibre (radial).
struct FungLeaflet
{
  double C = 0.0;  ///< MPa
  double A1 = 0.0; ///< circumferential
  double A2 = 0.0; ///< radial
  double A3 = 0.0; ///< coupling
};

struct ChordaeMaterial
{
  double YoungsModulus = 0.0; ///< MPa
  double PoissonRatio = 0.0;
  double Area = 0.0; ///< cross-section, mm²
};

/// One point of the transvalvular pressure curve: time in the cycle (s) and fraction of the
/// peak systolic pressure, positive when the ventricle is at the higher pressure (closing).
struct PressurePoint
{
  double Time = 0.0;
  double Fraction = 0.0;
};

struct DeckOptions
{
  DeckDialect Dialect = DeckDialect::Abaqus;
  /// Tool version named in the heading (the VTK writer passes the project version).
  std::string ToolVersion = "0.1.0";

  // --- Leaflets -------------------------------------------------------------------------
  /// 0.51 mm: thesis §4.2, citing May-Newman & Yin 1995 [66].
  double LeafletThickness = 0.51;
  /// 1100 kg/m³ = 1.1e-9 t/mm³ (leaflets and chordae): thesis §4.2, citing Kim et al. 2007 [62].
  double Density = 1.1e-9;
  /// Fung constants. The porcine fits the thesis used (May-Newman & Yin 1998 [65]) were not
  /// found. Assumption: C, A1, A2, A3 chosen so that an equibiaxial membrane stress of about
  /// 0.2 MPa occurs near the in vivo peak leaflet strains (about 5 % circumferential and 8 %
  /// radial, ovine anterior leaflet, PMC3111015); small-strain stiffness C·A1 = 1 MPa, C·A2 =
  /// 0.5 MPa. Replace with fitted values.
  FungLeaflet AnteriorFung{ 0.005, 200.0, 100.0, 20.0 };
  /// Assumption: as the anterior leaflet with a less stiff circumferential direction.
  FungLeaflet PosteriorFung{ 0.005, 150.0, 100.0, 20.0 };
  /// The thesis models normal components only (no shear data, §3.5); Abaqus needs a positive
  /// definite Q. Assumption: b1212 = this fraction × min(A1, A2), and the out-of-plane terms
  /// b3333 = b1313 = b2323 = FungOutOfPlaneFraction × min(A1, A2), b1133 = b2233 = 0.
  double FungShearFraction = 0.5;
  double FungOutOfPlaneFraction = 0.01;
  /// Abaqus compressibility D of the Fung law (bulk modulus 2 / D). Assumption: D = 2 / (100 mu)
  /// with mu the small-strain shear modulus, i.e. nearly incompressible; the same ratio sets
  /// D1 of the CalculiX substitute. Expressed as the bulk-to-shear modulus ratio.
  double BulkToShearRatio = 100.0;
  /// Shell section points through the thickness (Simpson). Assumption: Abaqus' default 5.
  int ShellSectionPoints = 5;

  // --- Chordae --------------------------------------------------------------------------
  /// Area 4 mm²: thesis §4.2, citing Prot et al. 2010 [49]. E = 40 MPa and nu = 0.45:
  /// assumption (linear elastic trusses as in the thesis; no modulus was traced to a stored
  /// source; replace with a measured value).
  ChordaeMaterial MainChordae{ 40.0, 0.45, 4.0 };
  /// Assumption: as the main chordae (the thesis gives one area for all chordae).
  ChordaeMaterial SubChordae{ 40.0, 0.45, 4.0 };
  /// Artificial ePTFE chordae (NEOCHORDAE) when the mesh names no material of its own (field
  /// data NeochordModulus and NeochordDiameter, written by ChordaeEdit): a CV-4 suture, as
  /// ChordaeEdit's default (0.35 mm, area 0.0962 mm²; E = 100 MPa is an assumption).
  ChordaeMaterial Neochordae{ 100.0, 0.45, 0.0962 };

  // --- Damping, loads and boundary conditions --------------------------------------------
  /// Mass-proportional damping alpha (1/s) standing in for blood (thesis §4.2, after Rim et
  /// al. 2013 [6], value not given). Assumption: 100 / s.
  double MassDampingAlpha = 100.0;
  /// Peak systolic transvalvular pressure, 120 mmHg in MPa (MegapascalPerMmHg). The
  /// thesis (§2.4) quotes about 110 mmHg; 120 mmHg, the upper end of the usual 100-120 mmHg
  /// range, is an assumption.
  double PeakSystolicPressure = 120.0 * MegapascalPerMmHg;
  /// One 0.8 s cycle from end-diastole, piecewise linear, fractions of the peak: the curve of
  /// alexkaiser/heart_valves, check_pressure_curve.m (+10 mmHg atrial during diastole,
  /// -100 mmHg during systole; opening 0.08 s, diastole 0.5 s, closing 0.02 s, systole 0.2 s),
  /// scaled so that systole is 1, times rounded to 0.1 ms. Systole there lasts 0.3 s, as in
  /// the thesis (§2.4).
  std::vector<PressurePoint> PressureCurve{
    { 0.0, 0.0 },    { 0.0073, -0.1 }, { 0.5073, -0.1 },
    { 0.5273, 1.0 }, { 0.7273, 1.0 },  { 0.8, 0.0 },
  };
  /// Assumption: the annulus and the papillary tips are held in place (thesis §3.6: displacement
  /// boundary conditions on node sets), translations only.
  BoundaryFixity Fixity = BoundaryFixity::Pinned;
  /// Leaflet-leaflet friction 0.05: thesis §4.2, citing Stevanella et al. 2009 [47].
  double FrictionCoefficient = 0.05;

  // --- Steps ----------------------------------------------------------------------------
  StepProcedure Procedure = StepProcedure::ExplicitDynamic;
  /// Duration of the suture step (s). Assumption: 0.1 s, slow against the leaflets' dynamics.
  double SutureStepTime = 0.1;
  /// Duration of the cardiac-cycle step (s): one 0.8 s beat, the span of PressureCurve.
  double CycleStepTime = 0.8;
  /// Implicit dynamic increments (s): initial, minimum, maximum. Assumption.
  double ImplicitInitialIncrement = 1e-4;
  double ImplicitMinimumIncrement = 1e-9;
  double ImplicitMaximumIncrement = 5e-3;
  /// Field output interval count per step (Abaqus *OUTPUT, NUMBER INTERVAL). Assumption.
  int OutputIntervals = 40;

  // --- CalculiX substitutes -------------------------------------------------------------
  CalculixLeafletLaw CalculixLaw = CalculixLeafletLaw::Yeoh;
  /// Fraction of PeakSystolicPressure the static pressure step ramps to. Measured with the
  /// defaults on the valve-like test model (120 × 15 nodes, 3360 shells, 720 chordae beams;
  /// ccx 2.20, 2 cores): 1.0 (120 mmHg) is reached in 31 increments, 36-53 s; with a sutured
  /// resection, suture step included, 41 s.
  double CalculixPressureFraction = 1.0;
  /// CalculiX chordae are B31 beams of a square section of side sqrt(Area): a chain of T3D2
  /// trusses is a mechanism under a static step (interior nodes have no transverse stiffness),
  /// and the papillary tips are also held in rotation. Without contact the closing leaflets
  /// have almost no stiffness against folding, so each free leaflet node gets a grounded
  /// SPRING1 of this stiffness (N/mm, each direction): the static stand-in for the damping of
  /// the dynamic model. Assumption, 0 switches it off. Measured at 120 mmHg on the valve-like
  /// model: at 1e-4 the springs carry 2.7 % of the pressure resultant (2.9 % with the
  /// resection); 1e-3 runs about twice as fast but carries 25 %.
  double CalculixLeafletSpring = 1e-4;
  /// Write every chord, not only the neochordae, as tension-only cables: each chain of
  /// trusses between two junctions (a leaflet node, a papillary tip, a branch node) one
  /// nonlinear SPRINGA of stiffness E A / L once taut, ValveClosure's own chordae model. Off
  /// (default): native chordae are B31 beams, which also carry bending.
  bool CalculixChordaeCables = false;
  /// Static or damped dynamic CalculiX steps.
  CalculixStepProcedure CalculixProcedure = CalculixStepProcedure::Automatic;
  /// Mass-proportional damping alpha (1/s) of the damped dynamic CalculiX steps: a numerical
  /// device, not blood (the steps' unit time is a pseudo-time). A leaflet mode of stiffness k
  /// per node mass m settles in about alpha m / k. Measured on the normal sample with its
  /// AutoSize ring (ccx 2.20): at 1e6 the damping still carries more than the whole pressure
  /// at the end of the step; at 1e3 the pressure ramp shrinks to 2e-5 increments by 70 %;
  /// at 1e4 the deck reaches 120 mmHg, the damping carrying 0.003 % of the pressure resultant
  /// at the end (largest speed 0.06 mm/s). Assumption otherwise.
  double CalculixMassDamping = 1e4;
};
}

#endif
