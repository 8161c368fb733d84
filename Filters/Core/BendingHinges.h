// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BendingHinges.h
 * @brief The leaflets' bending regulariser: every interior edge of the
 * membranes is a hinge between its two triangles with energy ½ k_e (θ − θ₀)², θ
 * the signed dihedral angle, k_e = 3 D |e₀|² / (A₁ + A₂), D = BendingStiffness
 * · M h³ / 12 (ClosureSolver.h); |e₀|² / (A₁ + A₂) is capped at its value for two triangles
 * of 15° angles (HingeArea).
 */
#ifndef MitralKit_BendingHinges_h
#define MitralKit_BendingHinges_h

#include "MembraneElements.h"

#include <algorithm>
#include <cmath>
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

/// atan2 to about 1e-5 rad (a minimax polynomial of atan on [0, 1]). Inline: every hinge
/// calls it in every iteration.
inline double FastAtan2(double y, double x)
{
  const double ax = std::fabs(x), ay = std::fabs(y);
  const double big = std::max(ax, ay), small = std::min(ax, ay);
  if (!(big > 0.0))
  {
    return 0.0;
  }
  const double t = small / big, t2 = t * t, t4 = t2 * t2;
  // Estrin's scheme: three independent pairs, then two products (a shorter
  // chain of dependent operations than Horner's).
  double r = t * ((0.99997726 - 0.33262347 * t2) + t4 * (0.19354346 - 0.11643287 * t2) +
                  t4 * t4 * (0.05265332 - 0.01172120 * t2));
  // The octant and the sign without branches (a dihedral angle's sign is as
  // likely one way as the other, and a mispredicted branch costs more than the
  // polynomial): r → π/2 − r when |y| > |x|, r → π − r when x < 0, then y's sign.
  const double steep = ay > ax ? 1.0 : 0.0;
  r += steep * (0.5 * Pi - 2.0 * r);
  const double behind = x < 0.0 ? 1.0 : 0.0;
  r += behind * (Pi - 2.0 * r);
  return std::copysign(r, y);
}

/// The diamond area A₁ + A₂ a hinge's stiffness divides by, no less than that of two triangles
/// on its edge whose every angle is at least MinimumHingeAngle (|e|² tan(α) / 2: the height onto
/// an edge of such a triangle is at least |e| tan(α) / 2). On a sliver the diamond shrinks to
/// nothing and the discrete curvature, and with it the hinge's stiffness, grows without bound:
/// a 1.8° pair is about 60 times stiffer than an equilateral one and stalls the relaxation about
/// it. Hinges of a mesh that meets the angle keep their own area.
constexpr double MinimumHingeAngle = 15.0 * Pi / 180.0;
inline double HingeArea(double edgeSquared, double areas)
{
  return std::max(areas, 0.5 * std::tan(MinimumHingeAngle) * edgeSquared);
}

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
/// Per hinge corner (slot 4 h + j, j over A, B, C, D): its force and isotropic
/// stiffness bound; Active is 0 for a hinge with a degenerate triangle (its
/// slots add nothing).
struct HingeSlotForces
{
  std::vector<Point3> Force;
  std::vector<double> Isotropic;
  std::vector<char> Active;

  void Resize(std::size_t hinges)
  {
    this->Force.assign(4 * hinges, Point3::Zero());
    this->Isotropic.assign(4 * hinges, 0.0);
    this->Active.assign(hinges, 0);
  }
};

/// AddHingeForces (with bounds when @p bounds) for hinges [@p begin, @p end), each into its
/// own slots: the nodes' sums in hinge order are AddHingeForces' to the last
/// bit.
void HingeSlots(const std::vector<Hinge>& hinges,
                const std::vector<Point3>& x,
                int begin,
                int end,
                bool bounds,
                HingeSlotForces& slots);
} // namespace mitral::closure

#endif
