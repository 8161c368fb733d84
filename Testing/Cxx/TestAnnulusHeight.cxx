// SPDX-License-Identifier: BSD-3-Clause
// Heights above the annulus as long-axis views take them (AnnulusHeight): on a saddle the
// anterior-posterior hinge chord is the reference in every slice, the loop itself stands at 0,
// a planar tilted loop gives its own plane, and points beyond the loop take the nearest annulus.
#include "AnnulusHeight.h"
#include "TestHarness.h"

#include <cmath>
#include <cstdio>
#include <vector>

using namespace mitral;

namespace
{
constexpr double Pi = 3.14159265358979323846;

/// An elliptical saddle: semi-axes a (x, anteroposterior) and b (y), height h/2 cos 2θ, sampled
/// at n polar angles from θ = 0 (a vertex on each hinge and each commissure when n % 4 == 0).
std::vector<Point3> Saddle(double a, double b, double h, int n)
{
  std::vector<Point3> loop;
  for (int k = 0; k < n; ++k)
  {
    const double t = 2.0 * Pi * k / n;
    const double r = a * b / std::hypot(b * std::cos(t), a * std::sin(t));
    loop.emplace_back(r * std::cos(t), r * std::sin(t), 0.5 * h * std::cos(2.0 * t));
  }
  return loop;
}

void TestSaddle()
{
  const double a = 14.0, b = 17.0, h = 6.0;
  const std::vector<Point3> loop = Saddle(a, b, h, 144);
  const AnnulusHeight annulus(loop, Eigen::Vector2d::UnitX());
  // The orifice's centre lies on the A2-P2 slice: its reference is the hinges' height, h/2
  // above the least-squares plane, where the height at the angle toward a commissure is -h/2.
  CHECK_NEAR(annulus.Reference(Point3(0.0, 0.0, 0.0)), 0.5 * h, 1e-12);
  CHECK_NEAR(annulus.Above(Point3(-0.4, 0.0, 3.05)), 0.05, 1e-12);
  CHECK_NEAR(annulus.Above(Point3(5.0, 0.0, 4.5)), 1.5, 1e-12);
  // Off the midline, the slice's two crossings are at the same height by symmetry: the
  // reference is theirs, anywhere between them.
  const double y = 9.0;
  const double x = a * std::sqrt(1.0 - (y / b) * (y / b));
  const AnnulusHeight fine(Saddle(a, b, h, 4000), Eigen::Vector2d::UnitX());
  const double t = std::atan2(y, x);
  const double rim = 0.5 * h * std::cos(2.0 * t);
  for (const double along : { -0.9 * x, -0.2 * x, 0.0, 0.6 * x })
  {
    CHECK_NEAR(fine.Reference(Point3(along, y, 0.0)), rim, 2e-3);
  }
  // Every loop point stands at 0 above its own annulus.
  double worst = 0.0;
  for (const Point3& p : loop)
  {
    worst = std::max(worst, std::fabs(annulus.Above(p)));
  }
  std::printf("saddle: loop points within %.3g mm of 0; centre reference %.3f mm\n",
              worst,
              annulus.Reference(Point3::Zero()));
  CHECK(worst < 1e-9);
  // Beyond the loop along its slice: the nearer crossing, the anterior hinge.
  CHECK_NEAR(annulus.Reference(Point3(a + 2.0, 0.0, 0.0)), 0.5 * h, 1e-12);
  // Beyond a commissure no slice meets the loop: the loop's height at the same angle.
  CHECK_NEAR(annulus.Reference(Point3(0.0, b + 3.0, 0.0)), -0.5 * h, 1e-12);
  // The slice direction's length and sign do not matter.
  const AnnulusHeight reversed(loop, Eigen::Vector2d(-3.0, 0.0));
  CHECK_NEAR(
    reversed.Reference(Point3(2.0, 5.0, 0.0)), annulus.Reference(Point3(2.0, 5.0, 0.0)), 1e-12);
}

void TestTiltedPlane()
{
  // A planar loop on z = 0.2 x - 0.1 y + 1: every reference is that plane, whatever the
  // slice direction, inside the loop.
  std::vector<Point3> loop = Saddle(13.0, 16.0, 0.0, 90);
  for (Point3& p : loop)
  {
    p.z() = 0.2 * p.x() - 0.1 * p.y() + 1.0;
  }
  const AnnulusHeight annulus(loop, Eigen::Vector2d(1.0, 0.3));
  double worst = 0.0;
  for (double x = -10.0; x <= 10.0; x += 2.5)
  {
    for (double y = -10.0; y <= 10.0; y += 2.5)
    {
      worst = std::max(worst,
                       std::fabs(annulus.Reference(Point3(x, y, 7.0)) - (0.2 * x - 0.1 * y + 1.0)));
    }
  }
  std::printf("tilted planar loop: references within %.3g mm of its plane\n", worst);
  CHECK(worst < 1e-9);
}

void TestDegenerate()
{
  // No loop, or a single point: finite references, no crash; a zero slice direction falls back
  // to x.
  const AnnulusHeight none({}, Eigen::Vector2d::UnitX());
  CHECK_NEAR(none.Reference(Point3(1.0, 2.0, 3.0)), 0.0, 0.0);
  const AnnulusHeight one({ Point3(1.0, 0.0, 2.0) }, Eigen::Vector2d::Zero());
  CHECK(std::isfinite(one.Reference(Point3(0.0, 0.0, 0.0))));
  const AnnulusHeight zero(Saddle(14.0, 17.0, 6.0, 144), Eigen::Vector2d::Zero());
  CHECK_NEAR(zero.Reference(Point3::Zero()), 3.0, 1e-12);
}
}

int main()
{
  TestSaddle();
  TestTiltedPlane();
  TestDegenerate();
  return mitraltest::Finish("TestAnnulusHeight");
}
