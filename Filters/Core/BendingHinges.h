// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BendingHinges.h
 * @brief The leaflets' bending regulariser: every interior edge of the
 * membranes is a hinge between its two triangles with energy ½ k_e (θ − θ₀)², θ
 * the signed dihedral angle, k_e = 3 D |e₀|² / (A₁ + A₂), D = BendingStiffness
 * · M h³ / 12 (ClosureSolver.h).
 */
#ifndef MitralKit_BendingHinges_h
#define MitralKit_BendingHinges_h

#include "MembraneElements.h"

#include <vector>

namespace mitral::closure
{
struct Hinge
{
  int A, B, C, D;   ///< edge A→B as in the first triangle, C opposite in it, D in
                    ///< the second
  double Rest;      ///< dihedral angle of the reference geometry
  double Stiffness; ///< k_e
};

/// atan2 to about 1e-5 rad (a minimax polynomial of atan on [0, 1]).
double FastAtan2(double y, double x);

/// Signed dihedral angle at the edge a→b between the triangles (a, b, c) and
/// (b, a, d): 0 when flat, positive when the second folds toward the first's
/// normal side.
double DihedralAngle(const Point3& a, const Point3& b, const Point3& c, const Point3& d);

/// A hinge at every edge shared by exactly two membranes, on the reference
/// positions @p rest, their rigidity @p bendingStiffness × (mean law modulus) ×
/// h³ / 12 (@p thickness h); none when @p bendingStiffness is 0.
std::vector<Hinge> BuildHinges(const std::vector<Membrane>& membranes,
                               const std::vector<Law>& laws,
                               const std::vector<Point3>& rest,
                               double bendingStiffness,
                               double thickness);

/// Adds the hinges' forces at @p x (and their stiffness bounds when @p forces
/// asks).
void AddHingeForces(const std::vector<Hinge>& hinges,
                    const std::vector<Point3>& x,
                    NodalForces& forces);
} // namespace mitral::closure

#endif
