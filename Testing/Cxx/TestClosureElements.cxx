// SPDX-License-Identifier: BSD-3-Clause
// The closure solver's element units on their own: the closest point of a triangle in each of
// its Voronoi regions, the hinge's dihedral angle, fast atan2 and diamond-area floor, a cable's
// tension, a chordal branch point brought to the balance of its cables, a membrane's forces (in
// equilibrium; the follower pressure −p n A / 3 per corner; the uniaxial Fung force of a stretched
// square), the pressure's share on tissue facing the atrium, and contact pushing two close sheets
// apart.
#include "TestHarness.h"

#include "BendingHinges.h"
#include "ChordaeCables.h"
#include "DeckOptions.h"
#include "Geometry.h"
#include "LeafletContact.h"
#include "MembraneElements.h"

#include <cmath>
#include <cstdio>
#include <random>

using mitral::Point3;
using namespace mitral::closure;

namespace
{
/// Residual forces and stiffness bounds of @p nodes nodes, all zero; @p bounds
/// asks the element loops for the bounds too.
NodalForces ZeroForces(std::size_t nodes, bool bounds = false)
{
  NodalForces forces;
  forces.R.assign(nodes, Point3::Zero());
  forces.Bound.assign(nodes, Sym3());
  forces.Bounds = bounds;
  return forces;
}

void TestClosestPoint()
{
  const Point3 a(0, 0, 0), b(4, 0, 0), c(0, 3, 0);
  struct Case
  {
    Point3 P;
    bool Face;
    double W[3];
  };
  const Case cases[] = {
    { Point3(1, 1, 2), true, { 1.0 - 0.25 - 1.0 / 3.0, 0.25, 1.0 / 3.0 } }, // over the face
    { Point3(-1, -1, 1), false, { 1, 0, 0 } },                              // corner a
    { Point3(6, -1, 0), false, { 0, 1, 0 } },                               // corner b
    { Point3(-1, 5, -1), false, { 0, 0, 1 } },                              // corner c
    { Point3(2, -2, 1), false, { 0.5, 0.5, 0 } },                           // edge ab
    { Point3(-2, 1.5, 0), false, { 0.5, 0, 0.5 } },                         // edge ac
  };
  for (const Case& k : cases)
  {
    double w[3];
    const bool face = ClosestPointOnTriangle(k.P, a, b, c, w);
    CHECK(face == k.Face);
    for (int v = 0; v < 3; ++v)
    {
      CHECK_NEAR(w[v], k.W[v], 1e-12);
    }
  }
  // Edge bc, and random points against the distance of Geometry.h.
  double w[3];
  CHECK(!ClosestPointOnTriangle(Point3(4, 3, 0), a, b, c, w));
  CHECK_NEAR(w[0], 0.0, 1e-12);
  CHECK_NEAR(w[1] + w[2], 1.0, 1e-12);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-3.0, 6.0);
  for (int k = 0; k < 2000; ++k)
  {
    const Point3 p(u(random), u(random), u(random) - 1.5);
    ClosestPointOnTriangle(p, a, b, c, w);
    const Point3 closest = w[0] * a + w[1] * b + w[2] * c;
    CHECK(w[0] >= -1e-12 && w[1] >= -1e-12 && w[2] >= -1e-12);
    CHECK_NEAR((p - closest).norm(), mitral::PointTriangleDistance(p, a, b, c), 1e-9);
  }
}

void TestHingeAngle()
{
  double worst = 0.0;
  for (int k = -1000; k <= 1000; ++k)
  {
    const double angle = 3.14159 * k / 1000.0;
    for (double r : { 1e-3, 1.0, 50.0 })
    {
      worst = std::max(worst,
                       std::fabs(FastAtan2(r * std::sin(angle), r * std::cos(angle)) -
                                 std::atan2(std::sin(angle), std::cos(angle))));
    }
  }
  std::cout << "FastAtan2: largest error " << worst << " rad\n";
  CHECK(worst < 2e-5);
  CHECK(FastAtan2(0.0, 0.0) == 0.0);
  // The edge a→b along x, c in the first triangle at +y, d in the second.
  const Point3 a(0, 0, 0), b(1, 0, 0), c(0.5, 1, 0);
  CHECK_NEAR(DihedralAngle(a, b, c, Point3(0.5, -1, 0)), 0.0, 1e-12); // flat
  const double right = DihedralAngle(a, b, c, Point3(0.5, 0, 1));
  const double left = DihedralAngle(a, b, c, Point3(0.5, 0, -1));
  CHECK_NEAR(std::fabs(right), 0.5 * mitral::Pi, 2e-5);
  CHECK_NEAR(right, -left, 1e-12);

  // The hinge's diamond area: two equilateral triangles on a unit edge keep theirs (√3 / 2);
  // a pair of 15° isosceles triangles on it sits exactly at the floor (tan 15° / 2); a sliver
  // pair of 1.8° triangles, and a degenerate one, are raised to that floor, so their hinge is no
  // stiffer than the 15° pair's.
  const double equilateral = std::sqrt(3.0) / 2.0;
  CHECK(HingeArea(1.0, equilateral) == equilateral);
  const double floor15 = 0.5 * std::tan(15.0 * mitral::Pi / 180.0);
  CHECK_NEAR(HingeArea(1.0, floor15), floor15, 1e-15);
  CHECK_NEAR(HingeArea(4.0, 0.5 * std::tan(1.8 * mitral::Pi / 180.0) * 4.0), 4.0 * floor15, 1e-15);
  CHECK_NEAR(HingeArea(1.0, 0.0), floor15, 1e-15);
  CHECK_NEAR(1.0 / HingeArea(1.0, 0.0), 2.0 / std::tan(15.0 * mitral::Pi / 180.0), 1e-12);
}

void TestCable()
{
  Cable cable{ { 0, 1 }, 10.0, 2.0, 0 };
  std::vector<Point3> x = { Point3(0, 0, 0), Point3(0, 0, 11) };
  CHECK_NEAR(CableTension(cable, x), 2.0 * 1.0 / 10.0, 1e-15);
  NodalForces forces = ZeroForces(2);
  AddCableForces({ cable }, x, forces);
  CHECK_NEAR(forces.R[0].z(), 0.2, 1e-15); // pulls the ends together
  CHECK_NEAR(forces.R[1].z(), -0.2, 1e-15);
  x[1] = Point3(0, 0, 9); // slack
  CHECK(CableTension(cable, x) == 0.0);
  // A chain's inner nodes on the line between its ends.
  Chain chain;
  chain.A = 0;
  chain.B = 1;
  chain.Interior = { 2 };
  chain.Fraction = { 0.25 };
  x = { Point3(0, 0, 0), Point3(4, 0, 0), Point3(9, 9, 9) };
  PlaceChainInteriors({ chain }, x);
  CHECK_NEAR((x[2] - Point3(1, 0, 0)).norm(), 0.0, 1e-15);
}

/// A branch point of the chordae (a Y: one chord from the papillary tip, two to
/// the leaflet) goes to the balance of its cables; with every cable slack it
/// stays; leaflet and held nodes are no branch points.
void TestChordalBranches()
{
  // 0 the papillary tip (held), 1 the branch point, 2 and 3 leaflet nodes.
  const std::vector<Cable> cables = { { { 0, 1 }, 10.0, 50.0, 0 },
                                      { { 1, 2 }, 5.0, 20.0, 1 },
                                      { { 3, 1 }, 5.0, 30.0, 2 } };
  const std::vector<char> unknown = { 0, 1, 1, 1 }, onLeaflet = { 0, 0, 1, 1 };
  const ChordalBranches branches = FindChordalBranches(cables, unknown, onLeaflet);
  CHECK(branches.Nodes.size() == 1 && branches.Nodes[0] == 1);
  CHECK(branches.Start.size() == 2 && branches.Start[1] - branches.Start[0] == 3);
  std::vector<Point3> x = { Point3(0, 0, 0), Point3(1, 0, 9), Point3(-4, 0, 17), Point3(4, 1, 16) };
  EquilibrateChordalBranches(branches, cables, 30, 0.5, x);
  NodalForces forces = ZeroForces(4);
  AddCableForces(cables, x, forces);
  const double pull = CableTension(cables[0], x);
  CHECK(pull > 0.0 && CableTension(cables[1], x) > 0.0 && CableTension(cables[2], x) > 0.0);
  CHECK(forces.R[1].norm() < 1e-9 * pull); // balanced
  CHECK_NEAR(x[0].norm(), 0.0, 0.0);       // the other ends stay
  CHECK_NEAR((x[2] - Point3(-4, 0, 17)).norm(), 0.0, 0.0);
  // Every cable slack: nothing moves the branch point.
  std::vector<Point3> slack = {
    Point3(0, 0, 0), Point3(0, 0, 5), Point3(0, 0, 8), Point3(1, 0, 8)
  };
  const Point3 before = slack[1];
  EquilibrateChordalBranches(branches, cables, 4, 0.5, slack);
  CHECK(slack[1] == before);
  // One step is at most the largest step asked for.
  std::vector<Point3> far = {
    Point3(0, 0, 0), Point3(30, 0, 9), Point3(-4, 0, 17), Point3(4, 1, 16)
  };
  EquilibrateChordalBranches(branches, cables, 1, 0.5, far);
  CHECK((far[1] - Point3(30, 0, 9)).norm() <= 0.5 + 1e-12);
}

/// One square of two membranes, 10 mm, fibres along x.
mitral::FEModel Square()
{
  mitral::FEModel m;
  m.Nodes = { Point3(0, 0, 0), Point3(10, 0, 0), Point3(10, 10, 0), Point3(0, 10, 0) };
  m.Kinds = { mitral::ElementKind::Quad };
  m.Offsets = { 0, 4 };
  m.Connectivity = { 0, 1, 2, 3 };
  m.FiberDirection = { Point3(1, 0, 0) };
  m.CrossFiberDirection = { Point3(0, 1, 0) };
  return m;
}

/// The membranes' stiffness bounds (the relaxation's masses) hold the square's
/// stiffness, by finite differences of its forces, taut and wrinkled: uᵀ K u ≤
/// Σ u_kᵀ B_k u_k for random motions u of its corners, with the margin the
/// blocks carry (the material blocks alone already bound it).
void TestMembraneBounds()
{
  const mitral::FEModel m = Square();
  const mitral::DeckOptions deck;
  std::vector<double> area(4, 0.0);
  int collapsed = 0;
  std::vector<std::string> warnings;
  std::vector<Membrane> membranes = BuildMembranes(
    m, std::vector<char>(4, 0), m.Nodes, deck.LeafletThickness, area, collapsed, warnings);
  const std::vector<Law> laws = { MembraneLaw(deck.AnteriorFung, deck.FungShearFraction, true) };
  std::mt19937 random(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  // Taut: stretched 6 % along the fibres and 4 % across. Wrinkled: stretched 12 % along the
  // diagonal, shortened across it.
  const std::vector<std::vector<Point3>> shapes = {
    { Point3(0, 0, 0), Point3(10.6, 0, 0), Point3(10.6, 10.4, 0), Point3(0, 10.4, 0) },
    { Point3(0, 0, 0), Point3(10.4, 0.8, 0.3), Point3(11.2, 11.2, 0), Point3(0.8, 10.4, -0.3) }
  };
  for (const std::vector<Point3>& shape : shapes)
  {
    std::vector<Membrane> mem = membranes;
    auto forcesAt = [&](const std::vector<Point3>& x, bool bounds)
    {
      NodalForces f = ZeroForces(4, bounds);
      std::vector<Point3> normals(2, Point3::Zero());
      AddMembraneForces(mem, laws, true, 0.05, 0.0, x, f, normals);
      return f;
    };
    const NodalForces at = forcesAt(shape, true);
    // K by central differences, column by column.
    const double step = 1e-6;
    double k[12][12];
    for (int c = 0; c < 12; ++c)
    {
      std::vector<Point3> up = shape, down = shape;
      up[c / 3][c % 3] += step;
      down[c / 3][c % 3] -= step;
      const NodalForces fu = forcesAt(up, false), fd = forcesAt(down, false);
      for (int r = 0; r < 12; ++r)
      {
        k[r][c] = -(fu.R[r / 3][r % 3] - fd.R[r / 3][r % 3]) / (2.0 * step);
      }
    }
    double worst = 0.0;
    for (int trial = 0; trial < 2000; ++trial)
    {
      double u[12];
      for (double& value : u)
      {
        value = normal(random);
      }
      double stiffness = 0.0, bound = 0.0;
      for (int r = 0; r < 12; ++r)
      {
        for (int c = 0; c < 12; ++c)
        {
          stiffness += u[r] * 0.5 * (k[r][c] + k[c][r]) * u[c];
        }
      }
      for (int node = 0; node < 4; ++node)
      {
        const double* v = &u[3 * node];
        const double* b = at.Bound[node].m;
        bound += b[0] * v[0] * v[0] + b[1] * v[1] * v[1] + b[2] * v[2] * v[2] +
                 2.0 * (b[3] * v[0] * v[1] + b[4] * v[0] * v[2] + b[5] * v[1] * v[2]);
      }
      worst = std::max(worst, stiffness / bound);
    }
    CHECK(worst > 0.05); // not vacuous
    CHECK(worst <= 0.5); // the blocks' margin of 2 kept
    std::printf("membrane bounds: largest uᵀKu / uᵀBu %.3f\n", worst);
  }
}

void TestMembraneForces()
{
  const mitral::FEModel m = Square();
  const mitral::DeckOptions deck;
  const double h = deck.LeafletThickness;
  std::vector<double> area(4, 0.0);
  int collapsed = 0;
  std::vector<std::string> warnings;
  std::vector<Membrane> membranes =
    BuildMembranes(m, std::vector<char>(4, 0), m.Nodes, h, area, collapsed, warnings);
  CHECK(membranes.size() == 2);
  CHECK(collapsed == 0 && warnings.empty());
  CHECK_NEAR(area[0] + area[1] + area[2] + area[3], 100.0, 1e-12);
  const std::vector<Law> laws = { MembraneLaw(deck.AnteriorFung, deck.FungShearFraction, true) };
  // Stretched 5 % along the fibres, held at its width: S11 = C e^Q A1 E11, the nodal force at
  // the stretched edge h · 10 mm · F11 S11 (F11 = 1.05).
  std::vector<Point3> x = m.Nodes;
  x[1].x() = x[2].x() = 10.5;
  NodalForces forces = ZeroForces(4, true);
  std::vector<Point3> normals(2, Point3::Zero());
  AddMembraneForces(membranes, laws, true, 0.05, 0.0, x, forces, normals);
  const Law& l = laws[0];
  const double e11 = 0.5 * (1.05 * 1.05 - 1.0);
  const double s11 = l.C * std::exp(l.A1 * e11 * e11) * l.A1 * e11;
  Point3 total = Point3::Zero();
  for (const Point3& f : forces.R)
  {
    total += f;
  }
  CHECK_NEAR(total.norm(), 0.0, 1e-12);
  CHECK_NEAR(forces.R[1].x() + forces.R[2].x(), -h * 10.0 * 1.05 * s11, 1e-9);
  for (const Sym3& b : forces.Bound)
  {
    CHECK(b.m[0] > 0.0 && b.m[1] > 0.0);
  }
  CHECK_NEAR(normals[0].z(), 1.0, 1e-12);
  // The follower pressure on the flat, unstretched square: −p n A in all.
  forces.R.assign(4, Point3::Zero());
  AddMembraneForces(membranes, laws, true, 0.05, 0.016, m.Nodes, forces, normals);
  total.setZero();
  for (const Point3& f : forces.R)
  {
    total += f;
  }
  CHECK_NEAR(total.z(), -0.016 * 100.0, 1e-12);
  CHECK_NEAR(total.x(), 0.0, 1e-12);
  // Per element stress and strain.
  std::vector<double> stress, strain;
  MembraneResults(membranes, laws, true, 0.05, x, 1, stress, strain);
  CHECK_NEAR(strain[0], e11, 1e-12);
  CHECK_NEAR(stress[0], 1.05 * 1.05 * s11, 1e-9);
}

/// The pressure's share on tissue facing the atrium above the annulus plane (z = 0, atrium +z,
/// band 0.5 mm): none on an everted face high above the plane, all of it below the plane, on a
/// face that looks down or sideways or less than 17° up, and with the unloading off; in between
/// along both ramps and with a partial weight. And the weights: the quarter of a strip next to
/// its annulus row keeps the pressure, its free half may shed it.
void TestAtrialFacingShare()
{
  PressureLoad load(0.016);
  const Point3 up(0, 0, 2), down(0, 0, -2), side(0, 3, 0);
  const Point3 high(0, 0, 5), low(0, 0, -5);
  CHECK(load.Share(high, up) == 1.0); // off
  load.UnloadAtrialFacing = true;
  load.Band = 0.5;
  CHECK(load.Share(high, up) == 0.0);
  CHECK(load.Share(low, up) == 1.0);
  CHECK(load.Share(high, down) == 1.0);
  CHECK(load.Share(high, side) == 1.0);
  const double onset = AtrialFacingOnset;
  CHECK(load.Share(high, Point3(std::sqrt(1.0 - onset * onset), 0, onset)) == 1.0);
  // Half-way up the band, looking straight up: 1 − s(1) s(½) = ½; with weight ½: ¾.
  CHECK_NEAR(load.Share(Point3(0, 0, 0.25), up), 0.5, 1e-12);
  CHECK_NEAR(load.Share(Point3(0, 0, 0.25), up, 0.5), 0.75, 1e-12);
  // High above, the facing half-way from the onset to straight up: 1 − s(½) = ½.
  const double c = 0.5 * (onset + 1.0);
  CHECK_NEAR(load.Share(high, Point3(std::sqrt(1.0 - c * c), 0, c)), 0.5, 1e-12);
  CHECK(load.Share(high, up, 0.0) == 1.0);
  // The tilted plane of a ring or a pose is honoured.
  load.Atrial = Point3(1, 0, 0);
  load.Origin = Point3(10, 0, 0);
  CHECK(load.Share(Point3(12, 0, 0), Point3(3, 0, 0)) == 0.0);
  CHECK(load.Share(Point3(8, 0, 0), Point3(3, 0, 0)) == 1.0);
  // A degenerate triangle keeps the whole pressure (its load is zero anyway).
  CHECK(load.Share(Point3(12, 0, 0), Point3::Zero()) == 1.0);

  // A strip 1 mm wide and 8 mm long in 8 rows of two triangles: annulus row y = 0, free edge
  // y = 8. Row r (y from r to r + 1) has σ = (r + ½ ± ⅙) / 8 at its two triangles' centres.
  std::vector<Point3> nodes;
  for (int r = 0; r <= 8; ++r)
  {
    nodes.emplace_back(0.0, r, 0.0);
    nodes.emplace_back(1.0, r, 0.0);
  }
  std::vector<Membrane> strip;
  for (int r = 0; r < 8; ++r)
  {
    Membrane a{}, b{};
    a.Node[0] = 2 * r, a.Node[1] = 2 * r + 1, a.Node[2] = 2 * r + 3;
    b.Node[0] = 2 * r, b.Node[1] = 2 * r + 3, b.Node[2] = 2 * r + 2;
    strip.push_back(a);
    strip.push_back(b);
  }
  const std::vector<double> weights = EversibleWeights(strip, nodes, { 0, 1 }, { 16, 17 });
  CHECK(weights.size() == strip.size());
  for (int r = 0; r < 8; ++r)
  {
    for (int k = 0; k < 2; ++k)
    {
      const double w = weights[2 * r + k];
      CHECK(w >= 0.0 && w <= 1.0);
      if (r < 2)
      {
        CHECK(w == 0.0); // σ < 1/4: next to the annulus
      }
      if (r >= 4)
      {
        CHECK(w == 1.0); // σ > 1/2: the free half
      }
    }
  }
  CHECK(weights[4] > 0.0 && weights[4] < 1.0 && weights[6] > weights[4]);
  // Without a free edge, the distance from the annulus over the largest.
  const std::vector<double> alone = EversibleWeights(strip, nodes, { 0, 1 }, {});
  CHECK(alone[0] == 0.0 && alone[15] == 1.0);
}

/// Two parallel squares 0.3 h apart: contact pushes the upper one up and the lower one down.
void TestContactForces()
{
  const double h = 0.5;
  mitral::FEModel m = Square();
  const int below = 4;
  for (int k = 0; k < 4; ++k)
  {
    m.Nodes.push_back(m.Nodes[k] + Point3(0, 0, -0.3 * h));
  }
  m.Kinds.push_back(mitral::ElementKind::Quad);
  m.Offsets.push_back(8);
  for (int k = 0; k < 4; ++k)
  {
    m.Connectivity.push_back(below + k);
  }
  m.FiberDirection.push_back(Point3(1, 0, 0));
  m.CrossFiberDirection.push_back(Point3(0, 1, 0));
  // A finer upper sheet would do too; here every node of one sheet meets the other's faces.
  std::vector<double> area(8, 0.0);
  int collapsed = 0;
  std::vector<std::string> warnings;
  const std::vector<Membrane> membranes =
    BuildMembranes(m, std::vector<char>(8, 0), m.Nodes, h, area, collapsed, warnings);
  CHECK(membranes.size() == 4);
  LeafletContact contact;
  contact.Setup(8, membranes, h, 1.0);
  CHECK(contact.Nodes().size() == 8);
  // Exclusion from the positions 20 mm apart (no node within 2 h of another sheet's).
  std::vector<Point3> apart = m.Nodes;
  for (int k = below; k < 8; ++k)
  {
    apart[k].z() -= 20.0;
  }
  contact.SetupExclusion(apart);
  contact.BuildPairs(membranes, m.Nodes);
  CHECK(contact.HasPairs());
  NodalForces forces = ZeroForces(8);
  std::vector<Point3> normals(4, Point3(0, 0, 1));
  std::vector<Point3> reported(8, Point3::Zero());
  contact.AddForces(membranes, normals, area, m.Nodes, forces, &reported);
  Point3 total = Point3::Zero(), up = Point3::Zero();
  for (int k = 0; k < 8; ++k)
  {
    total += forces.R[k];
    up += k < below ? forces.R[k] : Point3::Zero();
    CHECK_NEAR((reported[k] - forces.R[k]).norm(), 0.0, 1e-15);
  }
  CHECK_NEAR(total.norm(), 0.0, 1e-12); // action and reaction
  CHECK(up.z() > 0.0);
  // Each corner node pushes with k_c a_i (h − g) over the other sheet's face and is pushed
  // back as much: the upper sheet's share of it is at least the node penalties.
  CHECK(up.z() >= 1.0 * 100.0 * 0.7 * h - 1e-9);
  CHECK(contact.LargestMoveSquared(m.Nodes) == 0.0);
}
}

int main()
{
  TestClosestPoint();
  TestHingeAngle();
  TestCable();
  TestChordalBranches();
  TestMembraneForces();
  TestMembraneBounds();
  TestAtrialFacingShare();
  TestContactForces();
  return mitraltest::Finish("TestClosureElements");
}
