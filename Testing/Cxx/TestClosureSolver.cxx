// SPDX-License-Identifier: BSD-3-Clause
// Closure solver: Hencky's pressurised membrane, the Fung law on uniaxial and equibiaxial
// strips, contact between two sheets, a valve-like funnel that closes (with and without an
// edge-to-edge stitch), the default valve model, and bad input.
#include "ClosureSolver.h"
#include "DeckTestModels.h"
#include "LeafletMaterial.h"
#include "TestHarness.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <vector>

using mitral::ClosureLaw;
using mitral::ClosureOptions;
using mitral::ClosureResult;
using mitral::ClosureState;
using mitral::ElementKind;
using mitral::FEModel;
using mitral::MegapascalPerMmHg;
using mitral::Point3;

namespace
{
using mitral::Pi;

bool AllFinite(const ClosureState& state)
{
  for (const Point3& u : state.Displacement)
  {
    if (!u.allFinite())
    {
      return false;
    }
  }
  for (const std::vector<double>* field :
       { &state.MembraneStress, &state.MembraneStrain, &state.ChordForce })
  {
    for (double v : *field)
    {
      if (!std::isfinite(v))
      {
        return false;
      }
    }
  }
  return true;
}

Point3 Position(const FEModel& m, const ClosureState& state, int node)
{
  return m.Nodes[node] + state.Displacement[node];
}

// --- 1. Hencky's membrane ---------------------------------------------------------------
// Föppl–Hencky, axisymmetric, linear elastic: with N_r = E h q^(2/3) n(ρ), q = p a / (E h),
// ρ = r / a: n'' + 3 n' / ρ + 1 / (8 n²) = 0, n'(0) = 0, and at the clamped edge u = 0:
// (1 − ν) n(1) + n'(1) = 0. Then σ_r(0) = n(0) (E p² a² / h²)^(1/3) and
// w(0) = a q^(1/3) ∫₀¹ ρ / (2 n) dρ. Shooting on n(0) with fourth-order Runge–Kutta.
struct HenckyState
{
  double N, Slope, W;
};

HenckyState HenckyShoot(double n0)
{
  auto rate = [](double r, const HenckyState& s) -> HenckyState {
    return { s.Slope, -3.0 * s.Slope / r - 1.0 / (8.0 * s.N * s.N), r / (2.0 * s.N) };
  };
  const double r0 = 1e-6;
  HenckyState s{ n0 - r0 * r0 / (64.0 * n0 * n0), -r0 / (32.0 * n0 * n0), 0.0 };
  const int steps = 4000;
  const double h = (1.0 - r0) / steps;
  double r = r0;
  for (int k = 0; k < steps; ++k)
  {
    auto add = [](const HenckyState& a, const HenckyState& b, double f) -> HenckyState {
      return { a.N + f * b.N, a.Slope + f * b.Slope, a.W + f * b.W };
    };
    const HenckyState k1 = rate(r, s);
    const HenckyState k2 = rate(r + 0.5 * h, add(s, k1, 0.5 * h));
    const HenckyState k3 = rate(r + 0.5 * h, add(s, k2, 0.5 * h));
    const HenckyState k4 = rate(r + h, add(s, k3, h));
    s.N += h / 6.0 * (k1.N + 2.0 * k2.N + 2.0 * k3.N + k4.N);
    s.Slope += h / 6.0 * (k1.Slope + 2.0 * k2.Slope + 2.0 * k3.Slope + k4.Slope);
    s.W += h / 6.0 * (k1.W + 2.0 * k2.W + 2.0 * k3.W + k4.W);
    r += h;
  }
  return s;
}

/// Hencky's constants for Poisson ratio @p nu: centre stress n(0) and centre deflection.
void Hencky(double nu, double& stress, double& deflection)
{
  double low = 0.1, high = 2.0;
  for (int k = 0; k < 60; ++k)
  {
    const double mid = 0.5 * (low + high);
    const HenckyState s = HenckyShoot(mid);
    ((1.0 - nu) * s.N + s.Slope > 0.0 ? high : low) = mid;
  }
  stress = 0.5 * (low + high);
  deflection = HenckyShoot(stress).W;
}

/// A flat disc of radius @p radius in z = 0 from concentric rings of 6 k nodes, normals −z
/// (the ventricular side below, pressure pushes +z); the outer ring is the ANNULUS.
FEModel Disc(double radius, int rings)
{
  FEModel m;
  std::vector<int> first; // first node of each ring
  for (int k = 0; k <= rings; ++k)
  {
    first.push_back(m.GetNumberOfNodes());
    const int count = k == 0 ? 1 : 6 * k;
    for (int j = 0; j < count; ++j)
    {
      const double t = 2.0 * Pi * j / count, r = radius * k / rings;
      m.Nodes.emplace_back(r * std::cos(t), r * std::sin(t), 0.0);
    }
  }
  auto node = [&](int k, int j) { return first[k] + (k == 0 ? 0 : (j % (6 * k))); };
  auto triangle = [&](int a, int b, int c)
  {
    m.AddElement(ElementKind::Triangle, { a, c, b }); // clockwise seen from +z: normal −z
    m.FiberDirection.push_back(Point3(1, 0, 0));
    m.CrossFiberDirection.push_back(Point3(0, 1, 0));
  };
  for (int k = 1; k <= rings; ++k)
  {
    // Ring k − 1 has 6 (k − 1) nodes, ring k 6 k: each of the six sectors adds one triangle.
    for (int sector = 0; sector < 6; ++sector)
    {
      for (int j = 0; j < k; ++j)
      {
        const int outer = sector * k + j, inner = sector * (k - 1) + j;
        triangle(node(k, outer), node(k, outer + 1), node(k - 1, inner));
        if (j + 1 < k)
        {
          triangle(node(k - 1, inner), node(k, outer + 1), node(k - 1, inner + 1));
        }
      }
    }
  }
  std::vector<int> annulus;
  for (int j = 0; j < 6 * rings; ++j)
  {
    annulus.push_back(node(rings, j));
  }
  m.NodeSets = { { "ANNULUS", annulus } };
  std::vector<int> all(m.GetNumberOfElements());
  for (int e = 0; e < m.GetNumberOfElements(); ++e)
  {
    all[e] = e;
  }
  m.ElementSets = { { "ANTERIOR", all } };
  return m;
}

void TestHencky()
{
  const double nu = 0.3, young = 1.0, h = 0.1, radius = 10.0, q = 1e-4;
  double stressConstant = 0.0, deflectionConstant = 0.0;
  Hencky(nu, stressConstant, deflectionConstant);
  std::cout << "Hencky, nu = 0.3: sigma0 = " << stressConstant
            << " (E p^2 a^2 / h^2)^(1/3), w0 = " << deflectionConstant << " a q^(1/3)\n";
  // Hencky's series as corrected by Fichter (NASA TP 3658): b0 / 4 = 0.4311, a0 = 0.6534.
  CHECK_NEAR(stressConstant, 0.4311, 2e-4);
  CHECK_NEAR(deflectionConstant, 0.6534, 2e-4);

  const FEModel m = Disc(radius, 24);
  ClosureOptions o;
  // The linear isotropic limit of the Fung law: with tiny strains e^Q ≈ 1, C A1 = C A2 =
  // E / (1 − ν²), A3 = ν A1 and the shear constant b = (1 − ν) A1 give plane-stress Hooke.
  o.Materials.AnteriorFung = { young / (1.0 - nu * nu), 1.0, 1.0, nu };
  o.Materials.PosteriorFung = o.Materials.AnteriorFung;
  o.Materials.FungShearFraction = 1.0 - nu;
  o.Materials.LeafletThickness = h;
  const double pressure = q * young * h / radius; // MPa
  o.PeakPressure = pressure / MegapascalPerMmHg;
  o.LoadSteps = 1;
  o.BendingStiffness = 0.0;
  o.ContactStiffness = 0.0;
  o.Tolerance = 1e-4;
  o.MaximumIterations = 20000;
  const ClosureResult r = SolveClosure(m, o);
  CHECK(r.Error.empty());
  CHECK(r.Converged);
  CHECK(r.States.size() == 2u);
  if (r.States.size() != 2u)
  {
    return;
  }
  const ClosureState& s = r.States.back();
  CHECK(AllFinite(s));
  const double w0 = s.Displacement[0].z();
  const double expectedW = deflectionConstant * radius * std::cbrt(q);
  double stress = 0.0, area = 0.0;
  for (int e = 0; e < m.GetNumberOfElements(); ++e)
  {
    const int* c = &m.Connectivity[m.Offsets[e]];
    if (c[0] == 0 || c[1] == 0 || c[2] == 0)
    {
      stress += s.MembraneStress[e];
      area += 1.0;
    }
  }
  stress /= area;
  const double expectedS =
    stressConstant * std::cbrt(young * pressure * pressure * radius * radius / (h * h));
  std::cout << "Hencky membrane (" << m.GetNumberOfElements() << " triangles, " << r.Iterations
            << " iterations, " << r.SolveTime << " s): w0 = " << w0 << " mm (Hencky " << expectedW
            << ", " << 100.0 * (w0 / expectedW - 1.0) << " %), sigma0 = " << stress
            << " MPa (Hencky " << expectedS << ", " << 100.0 * (stress / expectedS - 1.0)
            << " %)\n";
  CHECK_NEAR(w0 / expectedW, 1.0, 0.03);
  CHECK_NEAR(stress / expectedS, 1.0, 0.03);
}

// --- 2. The Fung law on strips ------------------------------------------------------------
/// W = C/2 (e^Q − 1) of the decks' law, Q with the shear constant b.
double FungEnergy(const mitral::FungLeaflet& f, double b, double e11, double e22, double e12)
{
  const double q =
    f.A1 * e11 * e11 + f.A2 * e22 * e22 + 2.0 * f.A3 * e11 * e22 + 2.0 * b * e12 * e12;
  return 0.5 * f.C * (std::exp(q) - 1.0);
}

/// S = ∂W/∂E by central differences of W (independent of the solver's formulas).
void FungStress(const mitral::FungLeaflet& f,
                double b,
                double e11,
                double e22,
                double& s11,
                double& s22)
{
  const double d = 1e-6;
  s11 = (FungEnergy(f, b, e11 + d, e22, 0) - FungEnergy(f, b, e11 - d, e22, 0)) / (2.0 * d);
  s22 = (FungEnergy(f, b, e11, e22 + d, 0) - FungEnergy(f, b, e11, e22 - d, 0)) / (2.0 * d);
}

/// A flat nu × nv grid of triangles on the plane through the origin spanned by the unit
/// vectors @p u and @p v, size lu × lv; normal u × v points to the ventricular side.
FEModel Sheet(const Point3& u,
              const Point3& v,
              double lu,
              double lv,
              int nu,
              int nv,
              const Point3& origin = Point3::Zero(),
              bool quads = false)
{
  FEModel m;
  for (int i = 0; i <= nu; ++i)
  {
    for (int j = 0; j <= nv; ++j)
    {
      m.Nodes.push_back(origin + (lu * i / nu) * u + (lv * j / nv) * v);
    }
  }
  auto id = [&](int i, int j) { return i * (nv + 1) + j; };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      // Alternate the diagonals so that the mesh has no preferred direction.
      if (quads)
      {
        m.AddElement(ElementKind::Quad, { id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
      }
      else if ((i + j) % 2 == 0)
      {
        m.AddElement(ElementKind::Triangle, { id(i, j), id(i + 1, j), id(i + 1, j + 1) });
        m.AddElement(ElementKind::Triangle, { id(i, j), id(i + 1, j + 1), id(i, j + 1) });
      }
      else
      {
        m.AddElement(ElementKind::Triangle, { id(i, j), id(i + 1, j), id(i, j + 1) });
        m.AddElement(ElementKind::Triangle, { id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
      }
    }
  }
  return m;
}

/// Stretches a strip homogeneously through prescribed motions and compares every element with
/// the closed form. @p along1: stretch along the fibre (1); otherwise along the cross fibre.
/// Uniaxial: the grips get the closed form's lateral contraction, the long sides are free;
/// equibiaxial: every boundary node is driven.
void CheckStrip(bool uniaxial, bool along1, double strain, bool quads = false)
{
  ClosureOptions o;
  const mitral::FungLeaflet& f = o.Materials.AnteriorFung;
  const double b = mitral::FungShearConstant(f, o.Materials.FungShearFraction);
  // A sheet tilted out of every coordinate plane; the fibre is given off the plane.
  const Point3 u = Point3(1, 0.2, 0.4).normalized();
  const Point3 v = u.cross(Point3(0.1, 0, 1)).normalized();
  const Point3 n = u.cross(v);
  const double lu = uniaxial ? 24.0 : 8.0, lv = uniaxial ? 4.0 : 8.0;
  FEModel m = Sheet(u, v, lu, lv, uniaxial ? 36 : 12, uniaxial ? 6 : 12, Point3::Zero(), quads);
  // Strain along u (the stretch) and across it (v).
  double eu = strain, ev = strain;
  if (uniaxial)
  {
    // S across = 0: A2 E22 + A3 E11 = 0 (stretch along 1), or A1 E11 + A3 E22 = 0.
    ev = along1 ? -f.A3 / f.A2 * strain : -f.A3 / f.A1 * strain;
  }
  const double e11 = along1 ? eu : ev, e22 = along1 ? ev : eu;
  const double lambdaU = std::sqrt(1.0 + 2.0 * eu), lambdaV = std::sqrt(1.0 + 2.0 * ev);
  const Point3 fibre = (along1 ? u : v) + 0.3 * n, cross = (along1 ? v : u) - 0.2 * n;
  std::vector<Point3> motion(m.Nodes.size(), Point3::Zero());
  std::vector<int> grips;
  for (int i = 0; i < m.GetNumberOfNodes(); ++i)
  {
    const double a = m.Nodes[i].dot(u), c = m.Nodes[i].dot(v);
    const bool end = a < 1e-9 || a > lu - 1e-9;
    const bool side = c < 1e-9 || c > lv - 1e-9;
    if (end || (!uniaxial && side))
    {
      grips.push_back(i);
      motion[i] = (lambdaU - 1.0) * a * u + (lambdaV - 1.0) * (c - 0.5 * lv) * v;
    }
  }
  for (int e = 0; e < m.GetNumberOfElements(); ++e)
  {
    m.FiberDirection.push_back(fibre);
    m.CrossFiberDirection.push_back(cross);
  }
  m.NodeSets = { { "ANNULUS", grips } };
  std::vector<int> all(m.GetNumberOfElements());
  for (int e = 0; e < m.GetNumberOfElements(); ++e)
  {
    all[e] = e;
  }
  m.ElementSets = { { "ANTERIOR", all } };
  o.PrescribedMotions.push_back(motion);
  o.LoadSteps = 1;
  o.PeakPressure = 1e-3; // only the prescribed step matters here
  o.ContactStiffness = 0.0;
  o.BendingStiffness = 0.0;
  o.Tolerance = 1e-5;
  o.MaximumIterations = 40000;
  const ClosureResult r = SolveClosure(m, o);
  CHECK(static_cast<int>(r.States.empty() ? 0 : r.States[0].MembraneStress.size()) ==
        m.GetNumberOfElements());
  CHECK(r.Error.empty());
  CHECK(!r.States.empty());
  if (r.States.empty())
  {
    return;
  }
  const ClosureState& s = r.States[0];
  CHECK(s.Converged);
  CHECK(AllFinite(s));
  double s11 = 0.0, s22 = 0.0;
  FungStress(f, b, e11, e22, s11, s22);
  // Cauchy stress of incompressible tissue along the stretch: λ² S.
  const double expectedStress =
    std::max(along1 ? lambdaU * lambdaU * s11 : lambdaV * lambdaV * s11,
             along1 ? lambdaV * lambdaV * s22 : lambdaU * lambdaU * s22);
  const double expectedStrain = std::max(eu, ev);
  double worstStress = 0.0, worstStrain = 0.0;
  for (int e = 0; e < m.GetNumberOfElements(); ++e)
  {
    worstStress = std::max(worstStress, std::fabs(s.MembraneStress[e] / expectedStress - 1.0));
    worstStrain = std::max(worstStrain, std::fabs(s.MembraneStrain[e] / expectedStrain - 1.0));
  }
  // The free long sides contract by themselves to the uniaxial width.
  double width = 0.0;
  if (uniaxial)
  {
    const int middle = 18 * 7; // node (18, 0) and (18, 6): the middle of the long sides
    width = (Position(m, s, middle + 6) - Position(m, s, middle)).norm() / lv;
    CHECK_NEAR(width / lambdaV, 1.0, 0.01);
  }
  std::cout << (uniaxial ? "uniaxial" : "equibiaxial") << (quads ? " quad" : "")
            << " Fung strip along " << (along1 ? "fibre" : "cross fibre") << ", E = " << strain
            << ": stress " << expectedStress << " MPa, worst element error " << 100.0 * worstStress
            << " %, strain error " << 100.0 * worstStrain << " %";
  if (uniaxial)
  {
    std::cout << ", width stretch " << width << " (closed form " << lambdaV << ")";
  }
  std::cout << ", " << s.Iterations << " iterations\n";
  CHECK(worstStress < 0.01);
  CHECK(worstStrain < 0.01);
}

void TestFungStrips()
{
  for (double strain : { 0.02, 0.06, 0.10 })
  {
    CheckStrip(true, true, strain);
    CheckStrip(false, true, strain);
  }
  CheckStrip(true, false, 0.08);
  CheckStrip(true, true, 0.06, true);
  CheckStrip(false, true, 0.06, true);
}

// --- 3. Contact between two sheets ----------------------------------------------------------
void TestContact()
{
  ClosureOptions o;
  const double h = o.Materials.LeafletThickness;
  // Upper sheet B (10 × 10 mm, held at its edges) with its ventricular face up, lower sheet A
  // (8 × 8 mm, free) face down, 2 h below: the pressure presses them together, atrial face to
  // atrial face.
  const FEModel b = Sheet(Point3(1, 0, 0), Point3(0, 1, 0), 10.0, 10.0, 16, 16, Point3(-5, -5, 0));
  const FEModel a =
    Sheet(Point3(0, 1, 0), Point3(1, 0, 0), 8.0, 8.0, 14, 14, Point3(-4, -4, -2.0 * h));
  FEModel m = b;
  const int offset = b.GetNumberOfNodes();
  m.Nodes.insert(m.Nodes.end(), a.Nodes.begin(), a.Nodes.end());
  for (int e = 0; e < a.GetNumberOfElements(); ++e)
  {
    const int* c = &a.Connectivity[a.Offsets[e]];
    m.AddElement(ElementKind::Triangle, { c[0] + offset, c[1] + offset, c[2] + offset });
  }
  m.FiberDirection.assign(m.GetNumberOfElements(), Point3(1, 0, 0));
  m.CrossFiberDirection.assign(m.GetNumberOfElements(), Point3(0, 1, 0));
  std::vector<int> edges, upper, lower;
  for (int i = 0; i < offset; ++i)
  {
    if (std::fabs(std::fabs(m.Nodes[i].x()) - 5.0) < 1e-9 ||
        std::fabs(std::fabs(m.Nodes[i].y()) - 5.0) < 1e-9)
    {
      edges.push_back(i);
    }
  }
  for (int e = 0; e < m.GetNumberOfElements(); ++e)
  {
    (e < b.GetNumberOfElements() ? upper : lower).push_back(e);
  }
  m.NodeSets = { { "ANNULUS", edges } };
  m.ElementSets = { { "POSTERIOR", upper }, { "ANTERIOR", lower } };
  o.Tolerance = 1e-3;
  // No valve: the two sheets face opposite ways, so no annulus plane tells atrium from
  // ventricle; both carry the whole pressure.
  o.UnloadAtrialFacing = false;
  const ClosureResult r = SolveClosure(m, o);
  CHECK(r.Error.empty());
  CHECK(r.Converged);
  CHECK(!r.Warnings.empty()); // no chordae
  if (r.States.empty())
  {
    return;
  }
  const ClosureState& s = r.States.back();
  CHECK(AllFinite(s));
  // Every node of one sheet against the other sheet's surface.
  double closest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < m.GetNumberOfNodes(); ++i)
  {
    const bool onA = i >= offset;
    for (int e = 0; e < m.GetNumberOfElements(); ++e)
    {
      if ((e >= b.GetNumberOfElements()) == onA)
      {
        continue;
      }
      const int* c = &m.Connectivity[m.Offsets[e]];
      closest = std::min(
        closest,
        mitral::PointTriangleDistance(
          Position(m, s, i), Position(m, s, c[0]), Position(m, s, c[1]), Position(m, s, c[2])));
    }
  }
  // The contact force on A balances the pressure on A's deformed area.
  Point3 contact = Point3::Zero(), load = Point3::Zero();
  for (int i = offset; i < m.GetNumberOfNodes(); ++i)
  {
    contact += s.ContactForce[i];
  }
  const double pressure = o.PeakPressure * MegapascalPerMmHg;
  for (int e : lower)
  {
    const int* c = &m.Connectivity[m.Offsets[e]];
    const Point3 p0 = Position(m, s, c[0]);
    load -= 0.5 * pressure * (Position(m, s, c[1]) - p0).cross(Position(m, s, c[2]) - p0);
  }
  std::cout << "contact of two sheets at " << o.PeakPressure << " mmHg (" << r.Iterations
            << " iterations): closest node " << closest / h
            << " h from the other sheet, contact force " << contact.transpose()
            << " N against pressure " << load.transpose() << " N ("
            << 100.0 * ((-contact.z()) / load.z() - 1.0) << " %)\n";
  CHECK(closest >= 0.95 * h);
  CHECK_NEAR(-contact.z() / load.z(), 1.0, 0.02);
  // And as vectors: the free sheet may tilt a little on the other (a few per cent of lateral
  // load at the softer bending), the contact then tilting with the pressure.
  CHECK((contact + load).norm() < 0.01 * load.norm());
}

// --- 4. A valve-like funnel ---------------------------------------------------------------
/// Two leaflets hanging as a funnel from an elliptic annulus (semi-axes 10 mm anteroposterior,
/// 13 mm commissural, z = 0), anterior
/// (θ near 0) and posterior 14 mm long in their middles, 6 mm at the commissures (θ = ±90°),
/// with a chord of two trusses from every other free-edge node to the nearer of two papillary
/// tips; each chord is 30 % longer than the straight distance (its middle node off the line), so
/// that the valve can close.
struct Funnel
{
  FEModel Model;
  std::vector<int> FreeEdge;
  std::vector<int> Side; ///< per node: 1 anterior, 2 posterior, 3 both (a commissure column)
  int Columns = 0, Rows = 0;
};

Funnel MakeFunnel(bool chordae)
{
  Funnel f;
  const int columns = 48, rows = 8;
  f.Columns = columns;
  f.Rows = rows;
  FEModel& m = f.Model;
  const double ap = 10.0, commissural = 13.0, tilt = 20.0 * Pi / 180.0;
  auto theta = [&](int j) { return 2.0 * Pi * j / columns; };
  auto height = [](double t) { return 10.0 + 4.0 * std::cos(2.0 * t); };
  for (int j = 0; j < columns; ++j)
  {
    for (int r = 0; r <= rows; ++r)
    {
      const double t = theta(j), s = double(r) / rows, l = height(t) * s;
      const Point3 ring(ap * std::cos(t), commissural * std::sin(t), 0.0);
      m.Nodes.push_back(
        ring - l * (std::sin(tilt) * ring.normalized() + std::cos(tilt) * Point3::UnitZ()));
    }
  }
  auto id = [&](int j, int r) { return (j % columns) * (rows + 1) + r; };
  std::vector<int> anterior, posterior, chords;
  auto addTriangle = [&](int a, int b, int c, double t)
  {
    // Outward (ventricular) normal: θ increases counter-clockwise seen from +z, s downward.
    const int e = m.AddElement(ElementKind::Triangle, { a, b, c });
    m.FiberDirection.emplace_back(-std::sin(t), std::cos(t), 0.0);
    m.CrossFiberDirection.emplace_back(
      -std::sin(tilt) * std::cos(t), -std::sin(tilt) * std::sin(t), -std::cos(tilt));
    (std::cos(t) > 0.0 ? anterior : posterior).push_back(e);
  };
  for (int j = 0; j < columns; ++j)
  {
    const double t = theta(j) + Pi / columns;
    for (int r = 0; r < rows; ++r)
    {
      addTriangle(id(j, r), id(j + 1, r + 1), id(j + 1, r), t);
      addTriangle(id(j, r), id(j, r + 1), id(j + 1, r + 1), t);
    }
  }
  std::vector<int> annulus;
  for (int j = 0; j < columns; ++j)
  {
    annulus.push_back(id(j, 0));
    f.FreeEdge.push_back(id(j, rows));
  }
  m.NodeSets = { { "ANNULUS", annulus }, { "FREE_EDGE", f.FreeEdge } };
  if (chordae)
  {
    const Point3 tips[2] = { { 0.0, 7.0, -20.0 }, { 0.0, -7.0, -20.0 } };
    const int tip0 = m.GetNumberOfNodes();
    m.Nodes.push_back(tips[0]);
    m.Nodes.push_back(tips[1]);
    for (int j = 0; j < columns; j += 2)
    {
      const int leaflet = id(j, rows);
      const int k = m.Nodes[leaflet].y() >= 0.0 ? 0 : 1;
      const Point3 a = m.Nodes[leaflet], b = tips[k];
      const double d = (b - a).norm();
      // Middle node off the line so that the two halves are 1.3 d long.
      const Point3 side = (b - a).cross(Point3(0, 0, 1)).normalized();
      const double offset = 0.5 * d * std::sqrt(1.3 * 1.3 - 1.0);
      const int middle = m.GetNumberOfNodes();
      m.Nodes.push_back(0.5 * (a + b) + offset * side);
      chords.push_back(m.AddElement(ElementKind::Truss, { leaflet, middle }));
      chords.push_back(m.AddElement(ElementKind::Truss, { middle, tip0 + k }));
      m.FiberDirection.resize(m.GetNumberOfElements(), Point3::Zero());
      m.CrossFiberDirection.resize(m.GetNumberOfElements(), Point3::Zero());
    }
    m.NodeSets.push_back({ "PAPILLARY_1", { tip0 } });
    m.NodeSets.push_back({ "PAPILLARY_2", { tip0 + 1 } });
  }
  m.ElementSets = { { "ANTERIOR", anterior },
                    { "POSTERIOR", posterior },
                    { "CHORDAE_MAIN", chords } };
  f.Side.assign(m.Nodes.size(), 0);
  for (int e : anterior)
  {
    for (int k = 0; k < 3; ++k)
    {
      f.Side[m.Connectivity[m.Offsets[e] + k]] |= 1;
    }
  }
  for (int e : posterior)
  {
    for (int k = 0; k < 3; ++k)
    {
      f.Side[m.Connectivity[m.Offsets[e] + k]] |= 2;
    }
  }
  return f;
}

/// Nearest distance from node @p i to the other leaflet's triangles, leaving out those within
/// @p exclude (mm) of it at rest (the commissures, where the leaflets are one surface).
double OppositeDistance(const Funnel& f, const ClosureState& s, int i, double exclude)
{
  const FEModel& m = f.Model;
  const int want = f.Side[i] == 1 ? 2 : 1;
  double best = std::numeric_limits<double>::infinity();
  for (int e = 0; e < m.GetNumberOfElements(); ++e)
  {
    if (m.Kinds[e] != ElementKind::Triangle)
    {
      continue;
    }
    const int* c = &m.Connectivity[m.Offsets[e]];
    bool other = true, near = false;
    for (int k = 0; k < 3; ++k)
    {
      other = other && f.Side[c[k]] == want;
      near = near || (m.Nodes[c[k]] - m.Nodes[i]).norm() < exclude;
    }
    if (other && !near)
    {
      best = std::min(
        best,
        mitral::PointTriangleDistance(
          Position(m, s, i), Position(m, s, c[0]), Position(m, s, c[1]), Position(m, s, c[2])));
    }
  }
  return best;
}

void CheckFunnel(const Funnel& f,
                 const ClosureResult& r,
                 const ClosureOptions& o,
                 const char* label)
{
  const FEModel& m = f.Model;
  const double h = o.Materials.LeafletThickness;
  for (int e = 0; e < m.GetNumberOfElements(); ++e)
  {
    if (m.Kinds[e] == ElementKind::Triangle)
    {
      // The ventricular side is outside the funnel.
      const int* c = &m.Connectivity[m.Offsets[e]];
      const Point3 n = (m.Nodes[c[1]] - m.Nodes[c[0]]).cross(m.Nodes[c[2]] - m.Nodes[c[0]]);
      CHECK(n.dot(Point3(m.Nodes[c[0]].x(), m.Nodes[c[0]].y(), 0.0)) > 0.0);
    }
  }
  CHECK(r.Error.empty());
  CHECK(r.Converged);
  CHECK_NEAR(r.PressureReached, o.PeakPressure, 1e-9);
  CHECK(r.States.size() == static_cast<std::size_t>(o.LoadSteps + 1));
  if (r.States.empty())
  {
    return;
  }
  const ClosureState& first = r.States.front();
  const ClosureState& last = r.States.back();
  for (const ClosureState& s : r.States)
  {
    CHECK(AllFinite(s));
    CHECK(s.Converged);
  }
  // Free edges: distance of every leaflet's own free-edge node to the other leaflet, away
  // from the commissures.
  double before = 0.0, after = 0.0, closest = std::numeric_limits<double>::infinity();
  double middle = 0.0; // the leaflets' middles, within 17° of θ = 0 and 180°
  int count = 0;
  for (int i : f.FreeEdge)
  {
    if (f.Side[i] == 3)
    {
      continue;
    }
    before += OppositeDistance(f, first, i, 3.0);
    const double gap = OppositeDistance(f, last, i, 3.0);
    after += gap;
    ++count;
    if (std::fabs(m.Nodes[i].y()) < 0.3 * m.Nodes[i].head<2>().norm())
    {
      middle = std::max(middle, gap);
    }
  }
  for (int i = 0; i < m.GetNumberOfNodes(); ++i)
  {
    if (f.Side[i] == 1 || f.Side[i] == 2)
    {
      closest = std::min(closest, OppositeDistance(f, last, i, 3.0));
    }
  }
  double contact = 0.0, chord = 0.0, stress = 0.0;
  for (const Point3& c : last.ContactForce)
  {
    contact += c.norm();
  }
  for (int e = 0; e < m.GetNumberOfElements(); ++e)
  {
    chord = std::max(chord, last.ChordForce[e]);
    stress = std::max(stress, last.MembraneStress[e]);
    if (m.Kinds[e] == ElementKind::Truss)
    {
      CHECK(last.MembraneStress[e] == 0.0);
    }
    else
    {
      CHECK(last.ChordForce[e] == 0.0);
    }
  }
  std::cout << label << ": " << r.Iterations << " iterations, " << r.SolveTime
            << " s; free edges to the other leaflet " << before / count << " mm -> "
            << after / count << " mm (middles at most " << middle / h
            << " h); closest node to the other leaflet " << closest / h << " h; contact " << contact
            << " N, chord " << chord << " N, stress " << stress << " MPa\n";
  CHECK(after < 0.5 * before);
  CHECK(middle < 1.5 * h); // they touch there
  CHECK(closest >= 0.9 * h);
  CHECK(contact > 0.0);
  CHECK(chord > 0.0);
}

void TestFunnel()
{
  const Funnel f = MakeFunnel(true);
  ClosureOptions o;
  const ClosureResult r = SolveClosure(f.Model, o);
  CHECK(r.Warnings.empty());
  CheckFunnel(f, r, o, "funnel valve, Fung");
  // The isotropic Yeoh substitute of the CalculiX deck, side by side.
  o.Law = ClosureLaw::Yeoh;
  CheckFunnel(f, SolveClosure(f.Model, o), o, "funnel valve, Yeoh");

  // An edge-to-edge stitch as a prescribed motion: the middle free-edge nodes of both leaflets
  // each move halfway to the other at zero pressure and are held there.
  ClosureOptions stitched;
  const FEModel& m = f.Model;
  const int a = f.FreeEdge[0], p = f.FreeEdge[f.Columns / 2];
  std::vector<Point3> stitch(m.Nodes.size(), Point3::Zero());
  stitch[a] = 0.5 * (m.Nodes[p] - m.Nodes[a]);
  stitch[p] = 0.5 * (m.Nodes[a] - m.Nodes[p]);
  stitched.PrescribedMotions.push_back(stitch);
  const ClosureResult s = SolveClosure(m, stitched);
  CHECK(s.Error.empty());
  CHECK(s.Converged);
  if (!s.States.empty())
  {
    const double gap0 = (Position(m, s.States[0], a) - Position(m, s.States[0], p)).norm();
    const double gap = (Position(m, s.States.back(), a) - Position(m, s.States.back(), p)).norm();
    std::cout << "stitched funnel: " << s.Iterations << " iterations; stitch gap " << gap0
              << " mm at 0 mmHg and " << gap << " mm at " << s.PressureReached << " mmHg\n";
    CHECK(gap0 < 1e-12);
    CHECK(gap < 1e-12);
    CHECK(s.States[0].Converged);
    CHECK(AllFinite(s.States.back()));
  }
}

// --- The default valve model ----------------------------------------------------------------
void TestDefaultModel()
{
  for (bool resect : { false, true })
  {
    const FEModel m = mitraltest::ValveLike(resect);
    const ClosureOptions o;
    const ClosureResult r = SolveClosure(m, o);
    CHECK(r.Error.empty());
    CHECK(r.Converged);
    double displacement = 0.0;
    for (const ClosureState& s : r.States)
    {
      CHECK(AllFinite(s));
      for (const Point3& u : s.Displacement)
      {
        displacement = std::max(displacement, u.norm());
      }
    }
    std::cout << "default valve model" << (resect ? " with the sutured resection" : "") << " ("
              << m.GetNumberOfNodes() << " nodes, " << m.GetNumberOfElements()
              << " elements): " << r.Iterations << " iterations, " << r.SolveTime
              << " s, largest displacement " << displacement << " mm\n";
    if (resect && !r.States.empty())
    {
      // The suture's nodes reach their partners and stay there.
      double worst = 0.0;
      for (const ClosureState& s : { r.States.front(), r.States.back() })
      {
        for (int i = 0; i < m.GetNumberOfNodes(); ++i)
        {
          if (m.SutureDisplacement[i] != Point3::Zero())
          {
            worst = std::max(worst, (s.Displacement[i] - m.SutureDisplacement[i]).norm());
          }
        }
      }
      CHECK(worst < 1e-12);
    }
  }
}

// --- 5. Bad input, warnings, abort ----------------------------------------------------------
void TestBadInput()
{
  const FEModel disc = Disc(10.0, 6);
  ClosureOptions o;
  auto expectError = [&](const FEModel& m, const ClosureOptions& options, const char* what)
  {
    const ClosureResult r = SolveClosure(m, options);
    std::cout << what << ": " << r.Error << "\n";
    CHECK(!r.Error.empty());
    CHECK(r.States.empty());
    CHECK(!r.Converged);
  };
  FEModel noAnnulus = disc;
  noAnnulus.NodeSets.clear();
  expectError(noAnnulus, o, "no ANNULUS set");
  for (double peak : { 0.0, -5.0, std::numeric_limits<double>::quiet_NaN() })
  {
    ClosureOptions bad = o;
    bad.PeakPressure = peak;
    expectError(disc, bad, "peak pressure <= 0");
  }
  {
    ClosureOptions bad = o;
    bad.LoadSteps = 0;
    expectError(disc, bad, "no load step");
    bad = o;
    bad.Materials.LeafletThickness = 0.0;
    expectError(disc, bad, "zero thickness");
    bad = o;
    bad.PrescribedMotions.push_back(std::vector<Point3>(3, Point3::Zero()));
    expectError(disc, bad, "prescribed motion of the wrong size");
  }
  FEModel nan = disc;
  nan.Nodes[5].y() = std::numeric_limits<double>::quiet_NaN();
  expectError(nan, o, "NaN node");
  FEModel broken = disc;
  broken.Connectivity[4] = 100000;
  expectError(broken, o, "node id out of range");

  // No chordae: a warning, and solved.
  {
    ClosureOptions small = o;
    small.PeakPressure = 1.0;
    small.LoadSteps = 2;
    const ClosureResult r = SolveClosure(disc, small);
    CHECK(r.Error.empty());
    CHECK(r.Converged);
    CHECK(r.States.size() == 3u);
    bool warned = false;
    for (const std::string& w : r.Warnings)
    {
      warned = warned || w.find("no chordae") != std::string::npos;
    }
    CHECK(warned);
  }
  // On a finer mesh the window grows to 2 iterations per free node: a pinned disc of 2611
  // nodes (2610 free) is checked every 2610 iterations, not every 2500.
  {
    FEModel pinned = Disc(10.0, 29);
    pinned.NodeSets = { { "ANNULUS", { pinned.GetNumberOfNodes() - 1 } } };
    ClosureOptions loose = o;
    loose.LoadSteps = 2;
    const ClosureResult r = SolveClosure(pinned, loose);
    std::cout << "finer pinned disc (" << pinned.GetNumberOfNodes() << " nodes): " << r.Iterations
              << " iterations, "
              << (r.Warnings.empty() ? std::string("no warning") : r.Warnings.back()) << "\n";
    CHECK(!r.Converged);
    CHECK(r.Iterations >= 3 * 2610 && r.Iterations % 2610 == 0);
    CHECK(!r.Warnings.empty() &&
          r.Warnings.back().find("over the last 5220 iterations") != std::string::npos);
  }
  // Leaflets already through each other: a second disc standing upright through the first.
  // A warning with the count of edges that pierce the other disc; none on one disc.
  {
    FEModel crossed = Disc(10.0, 6);
    const FEModel upright = Disc(6.0, 4);
    const int offset = crossed.GetNumberOfNodes();
    for (const Point3& p : upright.Nodes)
    {
      crossed.Nodes.emplace_back(p.x(), 0.3, p.y() + 0.37); // upright, no node on either plane
    }
    for (int e = 0; e < upright.GetNumberOfElements(); ++e)
    {
      const int* c = &upright.Connectivity[upright.Offsets[e]];
      crossed.AddElement(ElementKind::Triangle, { c[0] + offset, c[1] + offset, c[2] + offset });
      crossed.FiberDirection.push_back(Point3(1, 0, 0));
      crossed.CrossFiberDirection.push_back(Point3(0, 0, 1));
    }
    for (int id : upright.NodeSets[0].second)
    {
      crossed.NodeSets[0].second.push_back(id + offset);
    }
    crossed.ElementSets[0].second.clear();
    for (int e = 0; e < crossed.GetNumberOfElements(); ++e)
    {
      crossed.ElementSets[0].second.push_back(e);
    }
    ClosureOptions small = o;
    small.PeakPressure = 1.0;
    small.LoadSteps = 1;
    small.MaximumIterations = 50;
    const ClosureResult r = SolveClosure(crossed, small);
    CHECK(r.Error.empty());
    std::string found;
    for (const std::string& w : r.Warnings)
    {
      found = w.find("already intersect") != std::string::npos ? w : found;
    }
    std::cout << "crossed discs: " << found << "\n";
    // The upright disc (radius 6) crosses the flat one along |x| < 6: every upright edge that
    // spans z = 0 and every flat edge that spans y = 0.3 within it, a few dozen.
    const std::size_t at = found.find(": ");
    const int count = at == std::string::npos ? 0 : std::atoi(found.c_str() + at + 2);
    CHECK(count >= 10 && count <= 80);
    const ClosureResult alone = SolveClosure(Disc(10.0, 6), small);
    for (const std::string& w : alone.Warnings)
    {
      CHECK(w.find("already intersect") == std::string::npos);
    }
  }
  // Abort from the progress callback, halfway through the calls a whole solve makes: the
  // states so far are kept and valid.
  {
    const Funnel f = MakeFunnel(true);
    int whole = 0;
    SolveClosure(f.Model,
                 o,
                 [&](double)
                 {
                   ++whole;
                   return true;
                 });
    CHECK(whole > 4);
    int calls = 0;
    double last = -1.0;
    bool monotone = true;
    const ClosureResult r = SolveClosure(f.Model,
                                         o,
                                         [&](double fraction)
                                         {
                                           monotone =
                                             monotone && fraction >= last && fraction <= 1.0;
                                           last = fraction;
                                           return ++calls < whole / 2;
                                         });
    std::cout << "aborted after " << calls << " progress calls at " << last << ": "
              << r.States.size() << " states, pressure " << r.PressureReached << " mmHg\n";
    CHECK(r.Aborted);
    CHECK(!r.Converged);
    CHECK(monotone);
    CHECK(r.States.size() > 1u);
    CHECK(r.States.size() < static_cast<std::size_t>(o.LoadSteps + 1));
    if (!r.States.empty())
    {
      CHECK(r.States.back().Converged);
      CHECK(AllFinite(r.States.back()));
      CHECK_NEAR(r.PressureReached, r.States.back().Pressure, 0.0);
    }
  }
  // No equilibrium within reach: a disc held by one rim node under a follower pressure swings
  // about it for ever. The step stops once its best residual has fallen by less than 10 % in
  // 5000 iterations, and again in one more window with four times the damping, long before the
  // iteration cap, and says so.
  {
    FEModel pinned = Disc(10.0, 6);
    pinned.NodeSets = { { "ANNULUS", { pinned.GetNumberOfNodes() - 1 } } };
    ClosureOptions loose = o;
    loose.LoadSteps = 2;
    const ClosureResult r = SolveClosure(pinned, loose);
    std::cout << "pinned disc: " << r.Iterations << " iterations, "
              << (r.Warnings.empty() ? std::string("no warning") : r.Warnings.back()) << "\n";
    CHECK(r.Error.empty());
    CHECK(!r.Converged);
    CHECK(!r.Aborted);
    CHECK(r.Iterations >= 10000);
    CHECK(r.Iterations <= 17500);
    CHECK(r.Iterations < loose.MaximumIterations);
    CHECK(!r.Warnings.empty() &&
          r.Warnings.back().find("less than 10 % lower over the last 5000 iterations") !=
            std::string::npos);
    CHECK(r.States.size() == 1u && r.States[0].Converged && AllFinite(r.States[0]));
  }
  // A step that cannot converge in the cap: stops, keeps the last converged state, says where.
  {
    const Funnel f = MakeFunnel(true);
    ClosureOptions capped = o;
    capped.MaximumIterations = 40;
    const ClosureResult r = SolveClosure(f.Model, capped);
    CHECK(r.Error.empty());
    CHECK(!r.Converged);
    CHECK(!r.Warnings.empty());
    CHECK(!r.Aborted);
    if (!r.Warnings.empty())
    {
      std::cout << "capped: " << r.Warnings.back() << "\n";
      CHECK(r.Warnings.back().find("stopped at") != std::string::npos);
    }
    for (const ClosureState& s : r.States)
    {
      CHECK(s.Converged);
      CHECK(AllFinite(s));
    }
  }
}
}

int main()
{
  TestHencky();
  TestFungStrips();
  TestContact();
  TestFunnel();
  TestDefaultModel();
  TestBadInput();
  return mitraltest::Finish("TestClosureSolver");
}
