// SPDX-License-Identifier: BSD-3-Clause
// Cubic spline core: interpolation, exact knots, C² continuity, the cyclic solver, bad input.
#include "CubicSpline.h"
#include "TestHarness.h"

#include <Eigen/Dense>

#include <cmath>
#include <vector>

using mitral::CubicSpline;
using mitral::Point3;

namespace
{
using mitral::Pi;

std::vector<Point3> Circle(int count, double radius)
{
  std::vector<Point3> points;
  for (int k = 0; k < count; ++k)
  {
    const double t = 2.0 * Pi * k / count;
    points.emplace_back(radius * std::cos(t), radius * std::sin(t), 0.0);
  }
  return points;
}

void TestPeriodicCircle()
{
  CubicSpline spline;
  const std::vector<Point3> knots = Circle(36, 15.0);
  CHECK(spline.Fit(knots, CubicSpline::Ends::Periodic));
  CHECK(spline.GetNumberOfIntervals() == 36);
  const std::vector<Point3> dense = spline.Resample(3600);
  CHECK(dense.size() == 3600u);
  double worst = 0.0;
  for (const Point3& p : dense)
  {
    worst = std::max(worst, std::fabs(p.head<2>().norm() - 15.0));
    CHECK(p.z() == 0.0);
  }
  std::cout << "periodic spline through 36 points of a 15 mm circle: max radial error " << worst
            << " mm\n";
  CHECK(worst < 1.0e-3);
  // A whole refinement (k = 10) returns every knot bit for bit.
  for (int c = 0; c < 36; ++c)
  {
    CHECK(dense[static_cast<std::size_t>(c * 100)] == knots[static_cast<std::size_t>(c)]);
  }
}

void TestNaturalLineAndKnots()
{
  CubicSpline spline;
  std::vector<Point3> knots = { { 0, 0, 0 }, { 1, 2, 3 }, { 3, 6, 9 }, { 3.5, 7, 10.5 } };
  CHECK(spline.Fit(knots, CubicSpline::Ends::Natural));
  CHECK(spline.GetNumberOfIntervals() == 3);
  const std::vector<Point3> samples = spline.Resample(3 * 7 + 1);
  for (std::size_t k = 0; k < samples.size(); ++k)
  {
    // Collinear knots: the natural spline is the straight line itself.
    CHECK_NEAR(samples[k].cross(Point3(1, 2, 3)).norm(), 0.0, 1e-12);
  }
  for (int i = 0; i < 4; ++i)
  {
    CHECK(samples[static_cast<std::size_t>(7 * i)] == knots[static_cast<std::size_t>(i)]);
  }
  CHECK_NEAR(spline.GetChordLength(), 3.5 * std::sqrt(14.0), 1e-12);
}

void TestSecondDerivativeContinuity()
{
  // Uneven knots on a wavy curve; compare one-sided second differences at an interior knot.
  std::vector<Point3> knots;
  for (double t : { 0.0, 0.7, 1.1, 2.4, 3.0, 4.2, 5.0 })
  {
    knots.emplace_back(t, std::sin(t), 0.3 * t * t);
  }
  CubicSpline spline;
  CHECK(spline.Fit(knots, CubicSpline::Ends::Natural));
  const int knot = 3; // between intervals 2 and 3
  const double hLeft = (knots[3] - knots[2]).norm();
  const double hRight = (knots[4] - knots[3]).norm();
  const double delta = 1e-3;
  const Point3 p0 = spline.Evaluate(knot, 0.0);
  const Point3 right =
    (spline.Evaluate(knot, 2 * delta / hRight) - 2.0 * spline.Evaluate(knot, delta / hRight) + p0) /
    (delta * delta);
  const Point3 left = (spline.Evaluate(knot - 1, 1.0 - 2 * delta / hLeft) -
                       2.0 * spline.Evaluate(knot - 1, 1.0 - delta / hLeft) + p0) /
                      (delta * delta);
  CHECK_NEAR((right - left).norm(), 0.0, 1e-2 * (1.0 + right.norm()));
  // First derivative continuity too.
  const Point3 slopeRight = (spline.Evaluate(knot, delta / hRight) - p0) / delta;
  const Point3 slopeLeft = (p0 - spline.Evaluate(knot - 1, 1.0 - delta / hLeft)) / delta;
  CHECK_NEAR((slopeRight - slopeLeft).norm(), 0.0, 1e-2);
}

void TestCyclicSolverAgainstDense()
{
  const int n = 7;
  std::vector<double> sub(n), diag(n), sup(n);
  std::vector<Point3> rhs(n);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd b(n, 3);
  for (int i = 0; i < n; ++i)
  {
    sub[i] = 1.0 + 0.1 * i;
    sup[i] = 0.5 + 0.2 * i;
    diag[i] = 4.0 + i;
    rhs[i] = Point3(i, 1.0 - i, 0.5 * i * i);
    b.row(i) = rhs[i].transpose();
    dense(i, i) = diag[i];
    dense(i, (i + n - 1) % n) += sub[i];
    dense(i, (i + 1) % n) += sup[i];
  }
  const Eigen::MatrixXd expected = dense.partialPivLu().solve(b);
  mitral::SolveCyclicTridiagonal(sub, diag, sup, rhs);
  for (int i = 0; i < n; ++i)
  {
    CHECK_NEAR((rhs[i] - expected.row(i).transpose()).norm(), 0.0, 1e-12);
  }
}

void TestBadInput()
{
  CubicSpline spline;
  std::string error;
  CHECK(!spline.Fit({ { 0, 0, 0 } }, CubicSpline::Ends::Natural, &error));
  CHECK(error.find("at least 2") != std::string::npos);
  CHECK(!spline.Fit({ { 0, 0, 0 }, { 1, 0, 0 } }, CubicSpline::Ends::Periodic, &error));
  CHECK(error.find("at least 3") != std::string::npos);
  CHECK(!spline.Fit(
    { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } }, CubicSpline::Ends::Natural, &error));
  CHECK(error.find("zero-length") != std::string::npos);
  CHECK(error.find("points 1 and 2") != std::string::npos);
  const double nan = std::nan("");
  CHECK(
    !spline.Fit({ { 0, 0, 0 }, { nan, 0, 0 }, { 2, 0, 0 } }, CubicSpline::Ends::Natural, &error));
}
}

int main()
{
  TestPeriodicCircle();
  TestNaturalLineAndKnots();
  TestSecondDerivativeContinuity();
  TestCyclicSolverAgainstDense();
  TestBadInput();
  return mitraltest::Finish("TestCubicSpline");
}
