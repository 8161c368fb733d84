// SPDX-License-Identifier: BSD-3-Clause
// The closure solver's membrane material on its own: the Fung and Yeoh stresses against their
// closed forms, the tension field (a wrinkled membrane in pure tension along the wrinkles, its
// direction the one of least energy; a slack one carrying nothing), the wrinkle penalty's
// sign, the wrinkled membrane's tangent bound against its finite-difference stiffness, and the
// principal Cauchy stress of incompressible tissue; without the tangent (forces only) the same
// stress.
#include "TestHarness.h"

#include "DeckOptions.h"
#include "Geometry.h"
#include "LeafletMaterial.h"
#include "MembraneMaterial.h"

#include <cmath>
#include <cstdio>

using mitral::closure::Law;
using mitral::closure::MembraneResponse;
using mitral::closure::Respond;

namespace
{
const mitral::DeckOptions Deck;

Law Fung()
{
  return mitral::closure::MembraneLaw(Deck.AnteriorFung, Deck.FungShearFraction, true);
}

Law Yeoh()
{
  return mitral::closure::MembraneLaw(Deck.AnteriorFung, Deck.FungShearFraction, false);
}

double Q(const Law& l, double e11, double e22, double e12)
{
  return l.A1 * e11 * e11 + l.A2 * e22 * e22 + 2.0 * l.A3 * e11 * e22 + 2.0 * l.B * e12 * e12;
}

MembraneResponse At(const Law& law, bool fung, double wrinkle, double c11, double c22, double c12)
{
  MembraneResponse r{};
  double cache[2] = { 0.0, 0.0 };
  Respond(law, fung, wrinkle, c11, c22, c12, cache, r);
  return r;
}

void TestLaws()
{
  const Law fung = Fung(), yeoh = Yeoh();
  CHECK_NEAR(fung.B, 0.5 * 100.0, 1e-12);
  CHECK_NEAR(fung.Modulus, 0.005 * 150.0, 1e-12);
  const mitral::YeohConstants y = mitral::YeohFromFung(Deck.AnteriorFung);
  CHECK_NEAR(yeoh.Modulus, 8.0 * y.C10, 1e-15);
  CHECK_NEAR(yeoh.C20, y.C20, 1e-15);
}

/// Fung, taut (biaxial stretch and shear): S = C e^Q (A1 E11 + A3 E22, A2 E22 + A3 E11, b E12).
void TestFungTaut()
{
  const Law l = Fung();
  const double c11 = 1.08 * 1.08, c22 = 1.04 * 1.04, c12 = 0.02;
  const double e11 = 0.5 * (c11 - 1.0), e22 = 0.5 * (c22 - 1.0), e12 = 0.5 * c12;
  const double scale = l.C * std::exp(Q(l, e11, e22, e12));
  for (double wrinkle : { -1.0, 0.05 })
  {
    const MembraneResponse r = At(l, true, wrinkle, c11, c22, c12);
    CHECK(r.State == 0);
    CHECK_NEAR(r.S11, scale * (l.A1 * e11 + l.A3 * e22), 1e-12);
    CHECK_NEAR(r.S22, scale * (l.A2 * e22 + l.A3 * e11), 1e-12);
    CHECK_NEAR(r.S12, scale * l.B * e12, 1e-12);
    CHECK(r.TangentNorm > scale * l.A1);
  }
  // Past the exponent cap e^Q grows linearly in Q: the stress stays finite and continuous.
  const double big = 1.0 + 2.0 * 0.3; // E11 = 0.3: Q = 18
  const MembraneResponse capped = At(l, true, -1.0, big, 1.0, 0.0);
  const double raw = Q(l, 0.3, 0.0, 0.0);
  CHECK_NEAR(capped.S11,
             l.C * std::exp(mitral::closure::MaximumExponent) *
               (1.0 + raw - mitral::closure::MaximumExponent) * l.A1 * 0.3,
             1e-9 * capped.S11);
}

/// Fung, wrinkled: stretched along the fibres and compressed across them. The stress is a pure
/// tension (one principal value zero) and the wrinkle direction minimises Q(E + β w wᵀ).
/// The wrinkled Fung membrane's tangent bound holds the stiffness the tension
/// field really has (δ∇W · δx ≤ TangentNorm |δx|², x = (E11, E22, E12), by
/// finite differences in many directions), and is a small part of the taut
/// law's: the law's stiffness that lies along the wrinkles is taken up by them.
void TestWrinkledTangentBound()
{
  const Law l = Fung();
  // Stretched along the diagonal of the fibre frame, the fibres themselves
  // short: wrinkled, with a large exponent (the strains near a stitch).
  struct Case
  {
    double C11, C22, C12;
  };
  for (const Case& k : { Case{ 1.03, 1.17, 0.578 }, Case{ 1.21, 0.81, 0.05 } })
  {
    const MembraneResponse r = At(l, true, 0.0, k.C11, k.C22, k.C12);
    CHECK(r.State == 1);
    const double h = 1e-7;
    double largest = 0.0;
    for (int d = 0; d < 400; ++d)
    {
      const double a = mitral::Pi * d / 20.0, b = mitral::Pi * (d % 20) / 20.0;
      // A direction on the unit sphere of x, as a change of C = I + 2 E.
      const double dx[3] = { std::cos(a) * std::sin(b), std::sin(a) * std::sin(b), std::cos(b) };
      const MembraneResponse up =
        At(l, true, 0.0, k.C11 + 2.0 * h * dx[0], k.C22 + 2.0 * h * dx[1], k.C12 + 2.0 * h * dx[2]);
      const MembraneResponse down =
        At(l, true, 0.0, k.C11 - 2.0 * h * dx[0], k.C22 - 2.0 * h * dx[1], k.C12 - 2.0 * h * dx[2]);
      // ∇W in x is (S11, S22, 2 S12).
      const double curvature = ((up.S11 - down.S11) * dx[0] + (up.S22 - down.S22) * dx[1] +
                                2.0 * (up.S12 - down.S12) * dx[2]) /
                               (2.0 * h);
      largest = std::max(largest, curvature);
    }
    CHECK(largest > 0.0);
    CHECK(r.TangentNorm >= largest);
    // The taut law at the same strain, for comparison.
    const MembraneResponse taut = At(l, true, -1.0, k.C11, k.C22, k.C12);
    CHECK(r.TangentNorm < 0.6 * taut.TangentNorm);
    std::printf("wrinkled tangent bound %.4g, largest measured %.4g, taut law's bound %.4g\n",
                r.TangentNorm,
                largest,
                taut.TangentNorm);
  }
}

void TestFungWrinkled()
{
  const Law l = Fung();
  const double c11 = 1.1 * 1.1, c22 = 0.9 * 0.9, c12 = 0.05;
  MembraneResponse r{};
  double cache[2] = { 0.0, 0.0 };
  Respond(l, true, 0.0, c11, c22, c12, cache, r);
  CHECK(r.State == 1);
  const double w[2] = { cache[0], cache[1] };
  CHECK_NEAR(w[0] * w[0] + w[1] * w[1], 1.0, 1e-12);
  // S w = 0: no stress across the wrinkles.
  CHECK_NEAR(r.S11 * w[0] + r.S12 * w[1], 0.0, 1e-12);
  CHECK_NEAR(r.S12 * w[0] + r.S22 * w[1], 0.0, 1e-12);
  const double trace = r.S11 + r.S22;
  CHECK(trace > 0.0);
  CHECK_NEAR(r.S11 * r.S22 - r.S12 * r.S12, 0.0, 1e-12 * trace * trace);
  // Least energy: for every direction φ, min over β ≥ 0 of Q(E + β u uᵀ) is no lower.
  const double e11 = 0.5 * (c11 - 1.0), e22 = 0.5 * (c22 - 1.0), e12 = 0.5 * c12;
  auto relaxed = [&](double c, double s)
  {
    const double a = (l.A1 * e11 + l.A3 * e22) * c * c + (l.A2 * e22 + l.A3 * e11) * s * s +
                     2.0 * l.B * e12 * c * s;
    const double b =
      l.A1 * c * c * c * c + l.A2 * s * s * s * s + 2.0 * (l.A3 + l.B) * c * c * s * s;
    const double beta = std::max(0.0, -a / b);
    return Q(l, e11 + beta * c * c, e22 + beta * s * s, e12 + beta * c * s);
  };
  const double best = relaxed(w[0], w[1]);
  double lowest = HUGE_VAL;
  for (int k = 0; k < 3600; ++k)
  {
    const double phi = mitral::Pi * k / 3600.0;
    lowest = std::min(lowest, relaxed(std::cos(phi), std::sin(phi)));
  }
  CHECK(best <= lowest + 1e-9);
  // And the stress is the law's at that relaxed strain E*: S = C e^Q(E*) G(E*).
  {
    const double c = w[0], s = w[1];
    const double a = (l.A1 * e11 + l.A3 * e22) * c * c + (l.A2 * e22 + l.A3 * e11) * s * s +
                     2.0 * l.B * e12 * c * s;
    const double b =
      l.A1 * c * c * c * c + l.A2 * s * s * s * s + 2.0 * (l.A3 + l.B) * c * c * s * s;
    const double beta = -a / b;
    CHECK(beta > 0.0);
    const double r11 = e11 + beta * c * c, r22 = e22 + beta * s * s, r12 = e12 + beta * c * s;
    const double scale = l.C * std::exp(Q(l, r11, r22, r12));
    CHECK_NEAR(r.S11, scale * (l.A1 * r11 + l.A3 * r22), 1e-9 * trace);
    CHECK_NEAR(r.S22, scale * (l.A2 * r22 + l.A3 * r11), 1e-9 * trace);
    CHECK_NEAR(r.S12, scale * l.B * r12, 1e-9 * trace);
  }
  // The wrinkle penalty only adds compression across the wrinkles: wᵀ S w < 0.
  const MembraneResponse p = At(l, true, 0.05, c11, c22, c12);
  CHECK(p.State == 1);
  CHECK(p.S11 * w[0] * w[0] + 2.0 * p.S12 * w[0] * w[1] + p.S22 * w[1] * w[1] < 0.0);
  CHECK(p.CompressionNorm > 0.0);
  // No tension field: the law itself, compression across the fibres included.
  const MembraneResponse law = At(l, true, -1.0, c11, c22, c12);
  CHECK(law.State == 0);
  CHECK(law.S11 * law.S22 - law.S12 * law.S12 < 0.0);
}

/// Compressed in every direction: slack, no stress without the penalty.
void TestSlack()
{
  for (bool fung : { true, false })
  {
    const Law l = fung ? Fung() : Yeoh();
    const MembraneResponse r = At(l, fung, 0.0, 0.95 * 0.95, 0.9 * 0.9, 0.01);
    CHECK(r.State == 2);
    CHECK_NEAR(r.S11, 0.0, 0.0);
    CHECK_NEAR(r.S22, 0.0, 0.0);
    CHECK_NEAR(r.S12, 0.0, 0.0);
    const MembraneResponse p = At(l, fung, 0.05, 0.95 * 0.95, 0.9 * 0.9, 0.0);
    CHECK(p.S11 < 0.0 && p.S22 < 0.0); // the penalty resists the compression
  }
}

/// Yeoh, incompressible uniaxial tension at its natural width λ2 = λ^(−1/2):
/// S11 = 2 W'(I1) (1 − λ⁻³), S22 = 0, I1 = λ² + 2 / λ; the Cauchy stress λ² S11.
void TestYeohUniaxial()
{
  const Law l = Yeoh();
  const double lambda = 1.15, c11 = lambda * lambda, c22 = 1.0 / lambda;
  const double x = c11 + 2.0 / lambda - 3.0;
  const double w1 = l.C10 + 2.0 * l.C20 * x + 3.0 * l.C30 * x * x;
  for (double wrinkle : { -1.0, 0.0 })
  {
    const MembraneResponse r = At(l, false, wrinkle, c11, c22, 0.0);
    CHECK_NEAR(r.S11, 2.0 * w1 * (1.0 - std::pow(lambda, -3.0)), 1e-12);
    CHECK_NEAR(r.S22, 0.0, 1e-12);
    CHECK_NEAR(r.S12, 0.0, 1e-15);
    double stress = 0.0, strain = 0.0;
    mitral::closure::PrincipalValues(r, stress, strain);
    CHECK_NEAR(stress, c11 * r.S11, 1e-12);
    CHECK_NEAR(strain, 0.5 * (c11 - 1.0), 1e-12);
  }
  // Narrower than natural: tension field keeps S22 = 0, the law alone compresses.
  const MembraneResponse tf = At(l, false, 0.0, c11, 0.8 * c22, 0.0);
  CHECK(tf.State == 1);
  CHECK_NEAR(tf.S22, 0.0, 1e-15);
  CHECK_NEAR(tf.S11, 2.0 * w1 * (1.0 - std::pow(lambda, -3.0)), 1e-12);
  const MembraneResponse law = At(l, false, -1.0, c11, 0.8 * c22, 0.0);
  CHECK(law.S22 < 0.0);
}

/// Forces without stiffness bounds ask for no tangent: the same stress, state and wrinkle
/// direction to the last bit, taut, wrinkled and slack, and no Hessian.
void TestWithoutTangent()
{
  const double strains[4][3] = {
    { 1.1, 1.05, 0.02 }, { 1.2, 0.9, 0.05 }, { 0.9, 1.15, -0.08 }, { 0.95 * 0.95, 0.9 * 0.9, 0.01 }
  };
  for (bool fung : { true, false })
  {
    const Law l = fung ? Fung() : Yeoh();
    for (const auto& c : strains)
    {
      for (double wrinkle : { -1.0, 0.05 })
      {
        MembraneResponse with{}, without{};
        double cacheWith[2] = { 0.0, 0.0 }, cacheWithout[2] = { 0.0, 0.0 };
        Respond(l, fung, wrinkle, c[0], c[1], c[2], cacheWith, with, true);
        Respond(l, fung, wrinkle, c[0], c[1], c[2], cacheWithout, without, false);
        CHECK(with.State == without.State);
        CHECK_NEAR(with.S11, without.S11, 0.0);
        CHECK_NEAR(with.S22, without.S22, 0.0);
        CHECK_NEAR(with.S12, without.S12, 0.0);
        CHECK_NEAR(cacheWith[0], cacheWithout[0], 0.0);
        CHECK_NEAR(cacheWith[1], cacheWithout[1], 0.0);
        CHECK(with.HasHessian == fung);
        CHECK(!without.HasHessian);
      }
    }
  }
}
}

int main()
{
  TestLaws();
  TestFungTaut();
  TestFungWrinkled();
  TestWrinkledTangentBound();
  TestSlack();
  TestYeohUniaxial();
  TestWithoutTangent();
  return mitraltest::Finish("TestMembraneMaterial");
}
