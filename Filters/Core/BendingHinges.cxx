// SPDX-License-Identifier: BSD-3-Clause
// Bending hinges at the membranes' interior edges.
#include "BendingHinges.h"

#include <algorithm>
#include <cmath>

namespace mitral::closure
{
double DihedralAngle(const Point3& a, const Point3& b, const Point3& c, const Point3& d)
{
  const Point3 e = b - a;
  const Point3 na = e.cross(c - a);
  const Point3 nb = (a - b).cross(d - b);
  return FastAtan2(na.cross(nb).dot(e) / e.norm(), na.dot(nb));
}

std::vector<Hinge> BuildHinges(const std::vector<Membrane>& membranes,
                               const std::vector<Law>& laws,
                               const std::vector<Point3>& rest,
                               double bendingStiffness,
                               double thickness)
{
  std::vector<Hinge> hinges;
  // Every undirected edge of the triangles, with the triangle's third corner.
  struct Side
  {
    int Low, High, From, Opposite, Membrane;
  };
  std::vector<Side> sides;
  sides.reserve(membranes.size() * 3);
  for (std::size_t t = 0; t < membranes.size(); ++t)
  {
    const int* nd = membranes[t].Node;
    for (int k = 0; k < 3; ++k)
    {
      const int a = nd[k], b = nd[(k + 1) % 3], c = nd[(k + 2) % 3];
      sides.push_back({ std::min(a, b), std::max(a, b), a, c, static_cast<int>(t) });
    }
  }
  std::sort(sides.begin(),
            sides.end(),
            [](const Side& s, const Side& t)
            { return s.Low != t.Low ? s.Low < t.Low : s.High < t.High; });
  const double factor = bendingStiffness * std::pow(thickness, 3) / 12.0;
  for (std::size_t i = 0; i < sides.size();)
  {
    std::size_t j = i + 1;
    while (j < sides.size() && sides[j].Low == sides[i].Low && sides[j].High == sides[i].High)
    {
      ++j;
    }
    if (j - i == 2 && factor > 0.0)
    {
      const Side& s = sides[i];
      const Side& t = sides[i + 1];
      Hinge hinge;
      hinge.A = s.From;
      hinge.B = s.From == s.Low ? s.High : s.Low;
      hinge.C = s.Opposite;
      hinge.D = t.Opposite;
      const Membrane& ma = membranes[s.Membrane];
      const Membrane& mb = membranes[t.Membrane];
      const std::vector<Point3>& p = rest;
      hinge.Rest = DihedralAngle(p[hinge.A], p[hinge.B], p[hinge.C], p[hinge.D]);
      const double modulus = 0.5 * (laws[ma.LawIndex].Modulus + laws[mb.LawIndex].Modulus);
      const double edge2 = (p[hinge.B] - p[hinge.A]).squaredNorm();
      hinge.Stiffness = factor * modulus * 3.0 * edge2 / HingeArea(edge2, ma.Area + mb.Area);
      hinges.push_back(hinge);
    }
    i = j;
  }
  return hinges;
}

namespace
{
/// One hinge's forces on A, B, C, D at @p x and, when @p bounds, their
/// isotropic stiffness bounds; false for a degenerate triangle (no force).
inline bool HingeForce(const Hinge& hinge,
                       const std::vector<Point3>& x,
                       bool bounds,
                       Point3 force[4],
                       double isotropic[4])
{
  const Point3& a = x[hinge.A];
  const Point3& b = x[hinge.B];
  const Point3& c = x[hinge.C];
  const Point3& d = x[hinge.D];
  const Point3 e = b - a;
  const Point3 na = e.cross(c - a);
  const Point3 nb = (a - b).cross(d - b);
  const double la2 = na.squaredNorm(), lb2 = nb.squaredNorm(), l2 = e.squaredNorm();
  if (la2 <= 1e-14 * l2 * l2 || lb2 <= 1e-14 * l2 * l2)
  {
    return false; // a degenerate triangle has no normal
  }
  const double l = std::sqrt(l2), inverse = 1.0 / l;
  // atan2(y / l, x) as atan2(y, x l): one division fewer on the hinge's
  // critical path.
  double delta = FastAtan2(na.cross(nb).dot(e), na.dot(nb) * l) - hinge.Rest;
  if (delta > Pi)
  {
    delta -= 2.0 * Pi;
  }
  else if (delta < -Pi)
  {
    delta += 2.0 * Pi;
  }
  const Point3 qa = na * (1.0 / la2), qb = nb * (1.0 / lb2);
  // θ's gradient is −u (u_c = l qa, u_d = l qb, and the edge ends' shares); f
  // = k δθ u.
  const Point3 uc = qa * l;
  const Point3 ud = qb * l;
  const Point3 ua = qa * ((c - b).dot(e) * inverse) + qb * ((d - b).dot(e) * inverse);
  const Point3 ub = -(qa * ((c - a).dot(e) * inverse) + qb * ((d - a).dot(e) * inverse));
  const double k = hinge.Stiffness * delta;
  force[0] = k * ua;
  force[1] = k * ub;
  force[2] = k * uc;
  force[3] = k * ud;
  if (bounds)
  {
    // Row sums k |u_j| Σ |u_l| ≤ k (2 |u_j|² + Σ |u_l|² / 2), and the
    // curvature of θ.
    const double ka = ua.squaredNorm(), kb = ub.squaredNorm(), kc = uc.squaredNorm(),
                 kd = ud.squaredNorm();
    const double scale = hinge.Stiffness * (1.0 + std::fabs(delta));
    const double half = 0.5 * (ka + kb + kc + kd);
    isotropic[0] = scale * (2.0 * ka + half);
    isotropic[1] = scale * (2.0 * kb + half);
    isotropic[2] = scale * (2.0 * kc + half);
    isotropic[3] = scale * (2.0 * kd + half);
  }
  return true;
}
} // namespace

void AddHingeForces(const std::vector<Hinge>& hinges,
                    const std::vector<Point3>& x,
                    NodalForces& forces)
{
  const bool bounds = forces.Bounds;
  Point3 force[4];
  double isotropic[4];
  for (const Hinge& hinge : hinges)
  {
    if (!HingeForce(hinge, x, bounds, force, isotropic))
    {
      continue;
    }
    const int nodes[4] = { hinge.A, hinge.B, hinge.C, hinge.D };
    for (int j = 0; j < 4; ++j)
    {
      forces.R[nodes[j]] += force[j];
    }
    if (bounds)
    {
      for (int j = 0; j < 4; ++j)
      {
        forces.Bound[nodes[j]].AddIsotropic(isotropic[j]);
      }
    }
  }
}

void HingeSlots(const std::vector<Hinge>& hinges,
                const std::vector<Point3>& x,
                int begin,
                int end,
                bool bounds,
                HingeSlotForces& slots)
{
  for (int h = begin; h < end; ++h)
  {
    slots.Active[h] =
      HingeForce(hinges[h], x, bounds, &slots.Force[4 * h], &slots.Isotropic[4 * h]) ? 1 : 0;
  }
}
} // namespace mitral::closure
