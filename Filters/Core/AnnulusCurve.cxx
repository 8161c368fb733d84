// SPDX-License-Identifier: BSD-3-Clause
#include "AnnulusCurve.h"

#include "SurfacePaths.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <sstream>

namespace mitral
{
namespace
{
constexpr int Samples = 720; ///< points of the resampled loop

double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return a.x() * b.y() - a.y() * b.x();
}
}

bool AnnulusCurve::Build(const std::vector<Point3>& points, std::string* error)
{
  const auto fail = [error](const std::string& message)
  {
    if (error)
    {
      *error = message;
    }
    return false;
  };
  *this = AnnulusCurve();
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    const Point3& p = points[k];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
    {
      std::ostringstream out;
      out << "annulus point " << k << " is not finite (" << p.x() << ", " << p.y() << ", " << p.z()
          << ")";
      return fail(out.str());
    }
    if (this->Input.empty() || p != this->Input.back())
    {
      this->Input.push_back(p);
    }
  }
  while (this->Input.size() > 1 && this->Input.back() == this->Input.front())
  {
    this->Input.pop_back();
  }
  if (this->Input.size() < 3)
  {
    return fail("the annulus curve has " + std::to_string(this->Input.size()) +
                " distinct points; at least 3 are needed");
  }
  std::vector<Point3> closed = this->Input;
  closed.push_back(this->Input.front());
  const double length = PolylineLength(closed);
  for (int k = 0; k < Samples; ++k)
  {
    this->Loop.push_back(PointAtLength(closed, length * k / Samples));
    this->Centre += this->Loop.back() / Samples;
  }
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Point3& p : this->Loop)
  {
    covariance += (p - this->Centre) * (p - this->Centre).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const Eigen::Vector3d spread = solver.eigenvalues(); // ascending
  if (!(spread(1) > 1e-10 * spread(2)))
  {
    std::ostringstream out;
    out << "the annulus points are collinear (they span no plane; curve length " << length
        << " mm)";
    return fail(out.str());
  }
  this->Normal = solver.eigenvectors().col(0).normalized();
  return true;
}

double AnnulusCurve::Orient(const Point3& below)
{
  const double depth = this->Normal.dot(below - this->Centre);
  if (depth > 0.0)
  {
    this->Normal = -this->Normal;
  }
  const Point3& n = this->Normal;
  Point3 e1 = this->Input.front() - this->Centre;
  e1 -= e1.dot(n) * n;
  this->E1 = e1.norm() > 1e-12 ? Point3(e1.normalized()) : Point3(n.unitOrthogonal());
  this->E2 = n.cross(this->E1);
  this->Projected.clear();
  this->MeanRadius = 0.0;
  for (const Point3& p : this->Loop)
  {
    this->Projected.push_back(this->Project(p));
    this->MeanRadius += this->Projected.back().norm() / Samples;
  }
  return std::fabs(depth);
}

double AnnulusCurve::AngleOf(const Point3& p) const
{
  const Eigen::Vector2d q = this->Project(p);
  return WrapTwoPi(std::atan2(q.y(), q.x()));
}

std::optional<Point3> AnnulusCurve::At(double theta) const
{
  return this->Crossing(Eigen::Vector2d::Zero(), { std::cos(theta), std::sin(theta) }, true);
}

std::optional<Point3> AnnulusCurve::Ahead(const Point3& p, const Point3& direction) const
{
  const Eigen::Vector2d d(direction.dot(this->E1), direction.dot(this->E2));
  if (d.norm() < 1e-9)
  {
    return std::nullopt;
  }
  return this->Crossing(this->Project(p), d.normalized(), false);
}

bool AnnulusCurve::Surrounds(const Point3& p) const
{
  const Eigen::Vector2d q = this->Project(p);
  int winding = 0;
  const std::size_t n = this->Projected.size();
  for (std::size_t k = 0; k < n; ++k)
  {
    const Eigen::Vector2d a = this->Projected[k] - q;
    const Eigen::Vector2d b = this->Projected[(k + 1) % n] - q;
    if (a.y() <= 0.0 && b.y() > 0.0 && Cross2(a, b) > 0.0)
    {
      ++winding;
    }
    else if (a.y() > 0.0 && b.y() <= 0.0 && Cross2(a, b) < 0.0)
    {
      --winding;
    }
  }
  return winding != 0;
}

std::optional<Point3> AnnulusCurve::Crossing(const Eigen::Vector2d& from,
                                             const Eigen::Vector2d& along,
                                             bool farthest) const
{
  std::optional<Point3> best;
  double bestT = farthest ? 0.0 : std::numeric_limits<double>::infinity();
  const std::size_t n = this->Loop.size();
  for (std::size_t k = 0; k < n; ++k)
  {
    const Eigen::Vector2d q = this->Projected[k] - from;
    const Eigen::Vector2d dq = this->Projected[(k + 1) % n] - this->Projected[k];
    const double denominator = Cross2(along, dq);
    if (denominator == 0.0)
    {
      continue;
    }
    const double s = Cross2(q, along) / denominator; // along the segment
    const double t = Cross2(q, dq) / denominator;    // along the ray
    if (s < 0.0 || s > 1.0 || t <= 0.0 || (farthest ? t <= bestT : t >= bestT))
    {
      continue;
    }
    bestT = t;
    best = this->Loop[k] + s * (this->Loop[(k + 1) % n] - this->Loop[k]);
  }
  return best;
}
}
