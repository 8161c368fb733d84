// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NodalAssembly.h
 * @brief What the closure solver's element units assemble into: per node, the
 * residual force and a symmetric 3 × 3 bound of the tangent stiffness (the
 * dynamic relaxation's fictitious mass is built from it).
 */
#ifndef MitralKit_NodalAssembly_h
#define MitralKit_NodalAssembly_h

#include "Geometry.h"

#include <cmath>
#include <vector>

namespace mitral::closure
{
/// Symmetric 3 × 3 matrix: xx, yy, zz, xy, xz, yz.
struct Sym3
{
  double m[6] = { 0, 0, 0, 0, 0, 0 };

  void AddIsotropic(double s)
  {
    this->m[0] += s;
    this->m[1] += s;
    this->m[2] += s;
  }
  void Add(const Sym3& other)
  {
    for (int k = 0; k < 6; ++k)
    {
      this->m[k] += other.m[k];
    }
  }
  /// Adds s (I − n nᵀ) (n unit) when @p inPlane, s n nᵀ otherwise.
  void AddProjected(double s, const Point3& n, bool inPlane)
  {
    const double sign = inPlane ? -s : s;
    if (inPlane)
    {
      this->AddIsotropic(s);
    }
    this->m[0] += sign * n.x() * n.x();
    this->m[1] += sign * n.y() * n.y();
    this->m[2] += sign * n.z() * n.z();
    this->m[3] += sign * n.x() * n.y();
    this->m[4] += sign * n.x() * n.z();
    this->m[5] += sign * n.y() * n.z();
  }
};

/// Inverse of a symmetric positive definite 3 × 3 matrix applied to r.
inline Point3 SolveSym(const Sym3& s, const Point3& r)
{
  const double a = s.m[0], b = s.m[1], c = s.m[2], d = s.m[3], e = s.m[4], f = s.m[5];
  // [[a d e] [d b f] [e f c]]
  const double c00 = b * c - f * f, c01 = e * f - d * c, c02 = d * f - b * e;
  const double c11 = a * c - e * e, c12 = d * e - a * f, c22 = a * b - d * d;
  const double det = a * c00 + d * c01 + e * c02;
  return Point3(c00 * r.x() + c01 * r.y() + c02 * r.z(),
                c01 * r.x() + c11 * r.y() + c12 * r.z(),
                c02 * r.x() + c12 * r.y() + c22 * r.z()) /
         det;
}

/// Per node: the residual force R (external less internal) and, when Bounds,
/// the stiffness bound. The element units add to both.
struct NodalForces
{
  std::vector<Point3> R;
  std::vector<Sym3> Bound;
  bool Bounds = false; ///< whether this assembly also bounds the stiffness
};

inline bool Finite(const Point3& p)
{
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}
} // namespace mitral::closure

#endif
