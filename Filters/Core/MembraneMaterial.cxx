// SPDX-License-Identifier: BSD-3-Clause
// Leaflet membrane material: Fung and Yeoh stresses, the tension field and the
// wrinkle penalty.
#include "MembraneMaterial.h"

#include "LeafletMaterial.h"

#include <algorithm>
#include <cmath>

namespace mitral::closure
{
namespace
{
/// Eigenvalues (low, high) of the symmetric [[a, b], [b, d]] and the unit
/// eigenvector of the low (@p low true) or high one.
inline void Eigen2(double a, double b, double d, bool low, double& lo, double& hi, double v[2])
{
  const double mean = 0.5 * (a + d), radius = std::sqrt(0.25 * (a - d) * (a - d) + b * b);
  lo = mean - radius;
  hi = mean + radius;
  const double target = low ? lo : hi;
  // Rows (a − λ, b) and (b, d − λ): take the better conditioned null vector.
  double x = b, y = target - a;
  if (std::fabs(a - target) < std::fabs(d - target))
  {
    x = target - d;
    y = b;
  }
  const double norm = std::sqrt(x * x + y * y);
  if (norm > 0.0)
  {
    v[0] = x / norm;
    v[1] = y / norm;
  }
  else
  {
    v[0] = (a <= d) == low ? 1.0 : 0.0;
    v[1] = 1.0 - v[0];
  }
}

/// Fung law: S = C e^Q G(E), G linear; the tangent bound at E, and C e^Q
/// (capped) for the Hessian.
inline void FungStress(const Law& law,
                       double e11,
                       double e22,
                       double e12,
                       double g[3],
                       double& scale,
                       double& tangent,
                       double& exponential)
{
  g[0] = law.A1 * e11 + law.A3 * e22;
  g[1] = law.A2 * e22 + law.A3 * e11;
  g[2] = law.B * e12;
  const double raw =
    law.A1 * e11 * e11 + law.A2 * e22 * e22 + 2.0 * law.A3 * e11 * e22 + 2.0 * law.B * e12 * e12;
  // e^0 = 1 exactly: a slack membrane (E = 0) needs no exponential.
  const double grow = raw == 0.0 ? 1.0 : std::exp(std::min(raw, MaximumExponent));
  scale = law.C * grow * (1.0 + std::max(0.0, raw - MaximumExponent));
  const double gs = std::fabs(g[0]) + std::fabs(g[1]) + 2.0 * std::fabs(g[2]);
  tangent =
    scale * (std::max(law.A1, law.A2) + std::fabs(law.A3) + law.B) + law.C * grow * 2.0 * gs * gs;
  exponential = scale / (1.0 + std::max(0.0, raw - MaximumExponent));
}

/// The Fung law's energy Hessian in x = (E11, E22, E12) from FungStress's G,
/// scale and C e^Q: H = scale P + 2 C e^Q (P x)(P x)ᵀ, P = [[A1, A3, 0], [A3,
/// A2, 0], [0, 0, 2 B]], P x = (G11, G22, 2 G12) (beyond the exponent cap Q0,
/// C e^Q0 in the second term). With @p w, a wrinkled membrane's: relaxing the
/// strain along m = (w0², w1², w0 w1) removes (H m)(H m)ᵀ / mᵀ H m, the Schur
/// complement, positive semi-definite (the turning of w would remove more, so it
/// bounds the relaxed membrane's tangent). Returns its trace, a bound of its
/// norm.
inline double FungHessian(const Law& law,
                          const double g[3],
                          double scale,
                          double exponential,
                          const double* w,
                          double out[6])
{
  const double h0 = g[0], h1 = g[1], h2 = 2.0 * g[2], twice = 2.0 * exponential;
  // Symmetric storage: 00, 11, 22, 01, 02, 12.
  out[0] = scale * law.A1 + twice * h0 * h0;
  out[1] = scale * law.A2 + twice * h1 * h1;
  out[2] = scale * 2.0 * law.B + twice * h2 * h2;
  out[3] = scale * law.A3 + twice * h0 * h1;
  out[4] = twice * h0 * h2;
  out[5] = twice * h1 * h2;
  if (w)
  {
    const double m0 = w[0] * w[0], m1 = w[1] * w[1], m2 = w[0] * w[1];
    const double hm[3] = { out[0] * m0 + out[3] * m1 + out[4] * m2,
                           out[3] * m0 + out[1] * m1 + out[5] * m2,
                           out[4] * m0 + out[5] * m1 + out[2] * m2 };
    const double mhm = m0 * hm[0] + m1 * hm[1] + m2 * hm[2];
    if (mhm > 0.0)
    {
      const double inverse = 1.0 / mhm;
      out[0] -= hm[0] * hm[0] * inverse;
      out[1] -= hm[1] * hm[1] * inverse;
      out[2] -= hm[2] * hm[2] * inverse;
      out[3] -= hm[0] * hm[1] * inverse;
      out[4] -= hm[0] * hm[2] * inverse;
      out[5] -= hm[1] * hm[2] * inverse;
    }
  }
  return std::max(out[0] + out[1] + out[2], 0.0);
}

/// Yeoh incompressible membrane: S = 2 W'(I1) (I − C⁻¹ / det C); the tangent
/// bound at C.
inline void YeohStress(const Law& law,
                       double c11,
                       double c22,
                       double c12,
                       double s[3],
                       double& tangent)
{
  const double j2 = std::max(c11 * c22 - c12 * c12, 1e-6);
  const double inv2 = 1.0 / (j2 * j2);
  const double x = std::max(c11 + c22 + 1.0 / j2 - 3.0, 0.0);
  const double w1 = law.C10 + 2.0 * law.C20 * x + 3.0 * law.C30 * x * x;
  const double w11 = 2.0 * law.C20 + 6.0 * law.C30 * x;
  s[0] = 2.0 * w1 * (1.0 - c22 * inv2);
  s[1] = 2.0 * w1 * (1.0 - c11 * inv2);
  s[2] = 2.0 * w1 * c12 * inv2;
  const double m2 = (c11 * c11 + c22 * c22 + 2.0 * c12 * c12) * inv2; // ‖C⁻¹‖²
  const double g =
    std::sqrt((1.0 - c22 * inv2) * (1.0 - c22 * inv2) + (1.0 - c11 * inv2) * (1.0 - c11 * inv2) +
              2.0 * c12 * c12 * inv2 * inv2);
  tangent = 4.0 * w11 * g * (1.5 + std::sqrt(m2) / j2) + 8.0 * w1 * (1.0 + m2 / j2);
}

/// Fung wrinkling: the direction w and β ≥ 0 minimising Q(E + β w wᵀ), the
/// relaxed strain. For a given w = (cos φ, sin φ) the best β = −a / b, a = wᵀ
/// G(E) w, b = wᵀ G(w wᵀ) w, and Q drops by a² / b; φ maximises that, h = 2 a'
/// b − a b' = 0 (primes d/dφ), found by Newton steps from the start @p w (the
/// last solution or the law's most compressed direction). False when no
/// direction is compressed.
inline bool WrinkleDirection(const Law& law,
                             double e11,
                             double e22,
                             double e12,
                             double w[2],
                             double relaxed[3])
{
  const double g0 = law.A1 * e11 + law.A3 * e22, g1 = law.A2 * e22 + law.A3 * e11;
  const double g2 = law.B * e12, k = law.A3 + law.B;
  double c = w[0], s = w[1], a = 0.0, b = 1.0;
  for (int pass = 0; pass < 8; ++pass)
  {
    const double cc = c * c, ss = s * s, cs = c * s, diff = cc - ss;
    a = g0 * cc + g1 * ss + 2.0 * g2 * cs;
    b = law.A1 * cc * cc + law.A2 * ss * ss + 2.0 * k * cc * ss;
    const double da = 2.0 * (g1 - g0) * cs + 2.0 * g2 * diff;
    const double db = 4.0 * cs * (law.A2 * ss - law.A1 * cc + k * diff);
    const double dda = 2.0 * (g1 - g0) * diff - 8.0 * g2 * cs;
    const double ddb = 12.0 * (law.A1 + law.A2) * cc * ss - 4.0 * law.A1 * cc * cc -
                       4.0 * law.A2 * ss * ss + 4.0 * k * (diff * diff - 4.0 * cc * ss);
    const double h = 2.0 * da * b - a * db;
    const double dh = 2.0 * dda * b + da * db - a * ddb;
    if (!(dh != 0.0))
    {
      break;
    }
    // A maximum of a² / b: step toward it, at most 0.3 rad (a rotation by
    // atan(step)).
    double step = -h / dh;
    if (dh * a > 0.0)
    {
      step = h * a > 0.0 ? 0.3 : -0.3; // not a maximum: move uphill instead
    }
    step = std::max(-0.3, std::min(0.3, step));
    // The rotation by atan(step) without its normalisation: w grows by
    // √(1 + step²) a pass, and a² / b, the step and the signs tested are all
    // invariant to the length of w (a ∝ |w|², b ∝ |w|⁴, h and h' ∝ |w|⁶), so w is
    // normalised once, after the passes.
    const double cn = c - step * s, sn = s + step * c;
    c = cn;
    s = sn;
    // Newton converges quadratically: after a step below 1e-4 rad the direction
    // is within about 1e-8 rad of the optimum (the stress within 1e-8 of its
    // value there), and a further pass would only confirm it.
    if (std::fabs(step) < 1e-4)
    {
      break;
    }
  }
  const double length = 1.0 / std::sqrt(c * c + s * s);
  c *= length;
  s *= length;
  a = g0 * c * c + g1 * s * s + 2.0 * g2 * c * s;
  b = law.A1 * c * c * c * c + law.A2 * s * s * s * s + 2.0 * k * c * c * s * s;
  if (!(a < 0.0))
  {
    c = w[0],
    s = w[1]; // the steps left the compressed directions: keep the start
    a = g0 * c * c + g1 * s * s + 2.0 * g2 * c * s;
    b = law.A1 * c * c * c * c + law.A2 * s * s * s * s + 2.0 * k * c * c * s * s;
    if (!(a < 0.0))
    {
      return false;
    }
  }
  w[0] = c;
  w[1] = s;
  const double beta = -a / b;
  relaxed[0] = e11 + beta * c * c;
  relaxed[1] = e22 + beta * s * s;
  relaxed[2] = e12 + beta * c * s;
  return true;
}

/// The compression a wrinkled or slack membrane takes up still costs a little:
/// energy ½ k (ln(λ / λ*))² per compressed direction, k = @p stiffness, λ the
/// stretch across the wrinkles w (λ² = wᵀ C w) and λ* its natural value (@p
/// natural = λ*²) when wrinkled, the principal stretches below 1 when slack; S
/// += k ln(λ / λ*) w wᵀ / λ². It keeps a wrinkled region from being a mechanism
/// and an element from collapsing.
inline void AddWrinklePenalty(double stiffness,
                              const double w[2],
                              double natural,
                              MembraneResponse& r)
{
  double directions[2][2] = { { w[0], w[1] }, { 0.0, 0.0 } };
  double naturals[2] = { natural, 1.0 };
  int count = 1;
  if (r.State == 2)
  {
    double lo = 0.0, hi = 0.0;
    Eigen2(r.C11, r.C12, r.C22, true, lo, hi, directions[0]);
    directions[1][0] = -directions[0][1];
    directions[1][1] = directions[0][0];
    naturals[0] = 1.0;
    count = 2;
  }
  // The smallest l2 / λ*² and its logarithm (one log per direction).
  double smallest = 1.0, logSmallest = 0.0;
  for (int k = 0; k < count; ++k)
  {
    const double* d = directions[k];
    const double l2 = d[0] * d[0] * r.C11 + d[1] * d[1] * r.C22 + 2.0 * d[0] * d[1] * r.C12;
    if (!(l2 < naturals[k]) || !(l2 > 0.0))
    {
      continue;
    }
    const double ratio = l2 / naturals[k];
    const double logRatio = std::log(ratio);
    const double f = stiffness * 0.5 * logRatio / l2;
    r.S11 += f * d[0] * d[0];
    r.S22 += f * d[1] * d[1];
    r.S12 += f * d[0] * d[1];
    if (ratio < smallest)
    {
      smallest = ratio;
      logSmallest = logRatio;
    }
  }
  r.CompressionNorm = 2.0 * stiffness * (1.0 - 0.5 * logSmallest) / (smallest * smallest);
}
} // namespace

Law MembraneLaw(const FungLeaflet& fung, double shearFraction, bool fungInUse)
{
  Law law;
  law.C = fung.C;
  law.A1 = fung.A1;
  law.A2 = fung.A2;
  law.A3 = fung.A3;
  law.B = FungShearConstant(fung, shearFraction);
  const YeohConstants yeoh = YeohFromFung(fung);
  law.C10 = yeoh.C10;
  law.C20 = yeoh.C20;
  law.C30 = yeoh.C30;
  law.Modulus = fungInUse ? fung.C * 0.5 * (fung.A1 + fung.A2) : 8.0 * yeoh.C10;
  return law;
}

void Respond(const Law& law,
             bool fung,
             double wrinkle,
             double c11,
             double c22,
             double c12,
             double cache[2],
             MembraneResponse& r,
             bool tangent)
{
  r.C11 = c11;
  r.C22 = c22;
  r.C12 = c12;
  r.E11 = 0.5 * (c11 - 1.0);
  r.E22 = 0.5 * (c22 - 1.0);
  r.E12 = 0.5 * c12;
  r.State = 0;
  r.CompressionNorm = 0.0;
  r.HasHessian = fung && tangent;
  double lo = 0.0, hi = 0.0, v[2] = { 1.0, 0.0 };
  double relaxed[3] = { 0.0, 0.0, 0.0 }; // E* of a wrinkled Fung membrane
  if (fung)
  {
    double g[3] = { law.A1 * r.E11 + law.A3 * r.E22,
                    law.A2 * r.E22 + law.A3 * r.E11,
                    law.B * r.E12 };
    double scale = 0.0, exponential = 0.0;
    if (wrinkle < 0.0 || (g[0] + g[1] >= 0.0 && g[0] * g[1] >= g[2] * g[2]))
    {
      // Taut (G positive semi-definite) or no tension field: the law.
      FungStress(law, r.E11, r.E22, r.E12, g, scale, r.TangentNorm, exponential);
      if (tangent)
      {
        FungHessian(law, g, scale, exponential, nullptr, r.Hessian);
      }
      r.S11 = scale * g[0];
      r.S22 = scale * g[1];
      r.S12 = scale * g[2];
      return;
    }
    // Stretched in some direction (largest principal strain positive):
    // wrinkled, else slack.
    const double e1 =
      0.5 * (r.E11 + r.E22) + std::sqrt(0.25 * (r.E11 - r.E22) * (r.E11 - r.E22) + r.E12 * r.E12);
    r.State = 2;
    r.S11 = r.S22 = r.S12 = 0.0;
    bool start = false;
    if (e1 > 0.0 && (cache[0] != 0.0 || cache[1] != 0.0))
    {
      // Start from the last solution when it is still a compressed direction.
      const double a =
        cache[0] * cache[0] * g[0] + cache[1] * cache[1] * g[1] + 2.0 * cache[0] * cache[1] * g[2];
      if (a < 0.0)
      {
        v[0] = cache[0];
        v[1] = cache[1];
        start = true;
      }
    }
    if (e1 > 0.0 && !start)
    {
      Eigen2(g[0], g[2], g[1], true, lo, hi,
             v); // the law's most compressed direction
    }
    if (e1 > 0.0 && WrinkleDirection(law, r.E11, r.E22, r.E12, v, relaxed))
    {
      cache[0] = v[0];
      cache[1] = v[1];
      FungStress(law, relaxed[0], relaxed[1], relaxed[2], g, scale, r.TangentNorm, exponential);
      if (tangent)
      {
        r.TangentNorm = FungHessian(law, g, scale, exponential, v, r.Hessian);
      }
      // At the optimum G(E*) = γ u uᵀ, u ⊥ w; slack when γ ≤ 0.
      const double gamma = v[1] * v[1] * g[0] + v[0] * v[0] * g[1] - 2.0 * v[0] * v[1] * g[2];
      if (gamma > 0.0)
      {
        r.State = 1;
        r.S11 = scale * gamma * v[1] * v[1];
        r.S22 = scale * gamma * v[0] * v[0];
        r.S12 = -scale * gamma * v[0] * v[1];
      }
    }
    if (r.State == 2)
    {
      FungStress(law, 0.0, 0.0, 0.0, g, scale, r.TangentNorm, exponential);
      if (tangent)
      {
        FungHessian(law, g, scale, exponential, nullptr, r.Hessian);
      }
    }
    const double natural = 1.0 + 2.0 * (v[0] * v[0] * relaxed[0] + v[1] * v[1] * relaxed[1] +
                                        2.0 * v[0] * v[1] * relaxed[2]);
    AddWrinklePenalty(law.Modulus * wrinkle, v, natural, r);
    return;
  }
  double s[3];
  YeohStress(law, c11, c22, c12, s, r.TangentNorm);
  Eigen2(s[0], s[2], s[1], true, lo, hi, v);
  if (wrinkle < 0.0 || lo >= 0.0)
  {
    r.S11 = s[0];
    r.S22 = s[1];
    r.S12 = s[2];
    return;
  }
  // Isotropic: the wrinkles run across the larger principal stretch λ1, and the
  // natural width of incompressible uniaxial tension is λ2 = λ1^(−1/2).
  double e1 = 0.0, e2 = 0.0, u[2];
  Eigen2(r.E11, r.E12, r.E22, false, e2, e1, u);
  r.State = 2;
  r.S11 = r.S22 = r.S12 = 0.0;
  if (e1 > 0.0)
  {
    const double l2 = 1.0 + 2.0 * e1, l = std::sqrt(l2);
    double t[3];
    YeohStress(law, l2, 1.0 / l, 0.0, t, r.TangentNorm);
    r.State = 1;
    r.S11 = t[0] * u[0] * u[0];
    r.S22 = t[0] * u[1] * u[1];
    r.S12 = t[0] * u[0] * u[1];
    const double w[2] = { -u[1], u[0] };
    AddWrinklePenalty(law.Modulus * wrinkle, w, 1.0 / l, r);
    return;
  }
  YeohStress(law, 1.0, 1.0, 0.0, s, r.TangentNorm);
  AddWrinklePenalty(law.Modulus * wrinkle, u, 1.0, r);
}

void PrincipalValues(const MembraneResponse& r, double& stress, double& strain)
{
  // Principal Cauchy stresses F S Fᵀ: the eigenvalues of S C.
  const double m11 = r.S11 * r.C11 + r.S12 * r.C12, m22 = r.S12 * r.C12 + r.S22 * r.C22;
  const double trace = m11 + m22;
  const double det = (r.S11 * r.S22 - r.S12 * r.S12) * (r.C11 * r.C22 - r.C12 * r.C12);
  stress = 0.5 * trace + std::sqrt(std::max(0.25 * trace * trace - det, 0.0));
  strain = 0.5 * (r.E11 + r.E22) + std::hypot(0.5 * (r.E11 - r.E22), r.E12);
}
} // namespace mitral::closure
