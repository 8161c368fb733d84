// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MembraneMaterial.h
 * @brief The leaflet membrane's constitutive response in its fibre frame: the
 * Fung or Yeoh law's second Piola–Kirchhoff stress at a right Cauchy–Green
 * tensor, the tension field (wrinkling: no compression carried), the wrinkles'
 * small residual stiffness, and bounds of the material tangent for the dynamic
 * relaxation's masses (ClosureSolver.h has the formulas).
 */
#ifndef MitralKit_MembraneMaterial_h
#define MitralKit_MembraneMaterial_h

#include "DeckOptions.h"

namespace mitral::closure
{
/// Beyond this exponent the Fung law's e^Q grows linearly in Q (e^Q0 (1 + Q −
/// Q0)). With the default constants Q reaches about 2 at the in vivo peak
/// strains and 8 at 20 % circumferential strain, where the stress is already 50
/// times the systolic; only a prescribed motion that overstretches tissue (a
/// suture pulling a cut edge far) gets there, and an unbounded exponential
/// would then stall the relaxation (stiffness ratios of 1e20 and more).
constexpr double MaximumExponent = 8.0;

/// The constants of one leaflet's membrane law.
struct Law
{
  // Fung: W = C/2 (e^Q − 1), Q = A1 E11² + A2 E22² + 2 A3 E11 E22 + 2 B E12².
  double C = 0.0, A1 = 0.0, A2 = 0.0, A3 = 0.0, B = 0.0;
  // Yeoh: W = C10 x + C20 x² + C30 x³.
  double C10 = 0.0, C20 = 0.0, C30 = 0.0;
  double Modulus = 0.0; ///< small-strain membrane modulus (MPa) of the law in use
};

/// The law of a leaflet with the deck's Fung constants @p fung: both the Fung
/// constants (the shear one from @p shearFraction) and the Yeoh substitute;
/// Modulus is the Fung law's C (A1 + A2) / 2 when @p fungInUse, else the Yeoh
/// law's 8 C10.
Law MembraneLaw(const FungLeaflet& fung, double shearFraction, bool fungInUse);

/// Membrane response at one element: strain, (tension-field) stress and a bound
/// of the material tangent's norm.
struct MembraneResponse
{
  double C11, C22, C12;
  double E11, E22, E12;
  double S11, S22, S12;
  double TangentNorm;     ///< of the law at the (relaxed) strain
  double CompressionNorm; ///< of the wrinkled membrane's residual compression
                          ///< stiffness
  int State;              ///< 0 taut, 1 wrinkled (uniaxial tension), 2 slack
  /// The Fung law's tangent as a matrix: the Hessian of W in x = (E11, E22,
  /// E12) at the (relaxed) strain, less what the wrinkles take up (symmetric:
  /// 00, 11, 22, 01, 02, 12); HasHessian false for the Yeoh law.
  double Hessian[6];
  bool HasHessian;
};

/// The membrane's stress at the right Cauchy–Green tensor (c11, c22, c12) of
/// its fibre frame, by the Fung law (@p fung) or the Yeoh law. Tension field
/// (@p wrinkle ≥ 0): a membrane whose stress would have a negative principal
/// value wrinkles. Its stress is then the law's at the relaxed strain E* = E +
/// β w wᵀ, with w the compressed direction and β ≥ 0 such that wᵀ S(E*) w = 0
/// (the wrinkles take up the compression: a pure tension along the other
/// direction), the Fung law's w minimising Q(E*), i.e. its energy; a membrane
/// stretched in no direction is slack, E* = 0. To that comes the wrinkles' own
/// small stiffness, ½ k (ln(λ / λ*))² per compressed direction with k = @p
/// wrinkle × the law's small-strain modulus. @p cache holds the element's last
/// wrinkle direction (zero when none). @p wrinkle < 0: the law itself, in
/// compression too. @p tangent false: no Hessian (HasHessian false) and the
/// Fung law's TangentNorm at the strain rather than the wrinkles' (for forces
/// without stiffness bounds).
void Respond(const Law& law,
             bool fung,
             double wrinkle,
             double c11,
             double c22,
             double c12,
             double cache[2],
             MembraneResponse& r,
             bool tangent = true);

/// The largest principal Cauchy stress F S Fᵀ of incompressible tissue (the
/// eigenvalues of S C) and the largest principal Green–Lagrange strain of a
/// response.
void PrincipalValues(const MembraneResponse& r, double& stress, double& strain);
} // namespace mitral::closure

#endif
