// SPDX-License-Identifier: BSD-3-Clause
// Bending hinges at the membranes' interior edges.
#include "BendingHinges.h"

#include <algorithm>
#include <cmath>

namespace mitral::closure
{
double FastAtan2(double y, double x)
{
  const double ax = std::fabs(x), ay = std::fabs(y);
  const double big = std::max(ax, ay), small = std::min(ax, ay);
  if (!(big > 0.0))
  {
    return 0.0;
  }
  const double t = small / big, t2 = t * t;
  double r =
    t * (0.99997726 +
         t2 * (-0.33262347 +
               t2 * (0.19354346 + t2 * (-0.11643287 + t2 * (0.05265332 + t2 * -0.01172120)))));
  if (ay > ax)
  {
    r = 0.5 * Pi - r;
  }
  if (x < 0.0)
  {
    r = Pi - r;
  }
  return y < 0.0 ? -r : r;
}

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
      hinge.Stiffness =
        factor * modulus * 3.0 * (p[hinge.B] - p[hinge.A]).squaredNorm() / (ma.Area + mb.Area);
      hinges.push_back(hinge);
    }
    i = j;
  }
  return hinges;
}

void AddHingeForces(const std::vector<Hinge>& hinges,
                    const std::vector<Point3>& x,
                    NodalForces& forces)
{
  const bool bounds = forces.Bounds;
  for (const Hinge& hinge : hinges)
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
      continue; // a degenerate triangle has no normal
    }
    const double l = std::sqrt(l2);
    double delta = FastAtan2(na.cross(nb).dot(e) / l, na.dot(nb)) - hinge.Rest;
    if (delta > Pi)
    {
      delta -= 2.0 * Pi;
    }
    else if (delta < -Pi)
    {
      delta += 2.0 * Pi;
    }
    const Point3 qa = na / la2, qb = nb / lb2;
    // θ's gradient is −u (u_c = l qa, u_d = l qb, and the edge ends' shares); f
    // = k δθ u.
    const Point3 uc = qa * l;
    const Point3 ud = qb * l;
    const Point3 ua = qa * ((c - b).dot(e) / l) + qb * ((d - b).dot(e) / l);
    const Point3 ub = -(qa * ((c - a).dot(e) / l) + qb * ((d - a).dot(e) / l));
    const double k = hinge.Stiffness * delta;
    forces.R[hinge.A] += k * ua;
    forces.R[hinge.B] += k * ub;
    forces.R[hinge.C] += k * uc;
    forces.R[hinge.D] += k * ud;
    if (bounds)
    {
      // Row sums k |u_j| Σ |u_l| ≤ k (2 |u_j|² + Σ |u_l|² / 2), and the
      // curvature of θ.
      const double ka = ua.squaredNorm(), kb = ub.squaredNorm(), kc = uc.squaredNorm(),
                   kd = ud.squaredNorm();
      const double scale = hinge.Stiffness * (1.0 + std::fabs(delta));
      const double half = 0.5 * (ka + kb + kc + kd);
      forces.Bound[hinge.A].AddIsotropic(scale * (2.0 * ka + half));
      forces.Bound[hinge.B].AddIsotropic(scale * (2.0 * kb + half));
      forces.Bound[hinge.C].AddIsotropic(scale * (2.0 * kc + half));
      forces.Bound[hinge.D].AddIsotropic(scale * (2.0 * kd + half));
    }
  }
}
} // namespace mitral::closure
