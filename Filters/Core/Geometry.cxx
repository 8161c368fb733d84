// SPDX-License-Identifier: BSD-3-Clause
#include "Geometry.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace mitral
{
double WrapDegrees(double degrees)
{
  double wrapped = std::fmod(degrees, 360.0);
  if (wrapped < 0.0)
  {
    wrapped += 360.0;
  }
  return wrapped >= 360.0 ? 0.0 : wrapped;
}

double WrapRadians(double radians)
{
  return radians - 2.0 * Pi * std::round(radians / (2.0 * Pi));
}

double WrapTwoPi(double radians)
{
  const double wrapped = std::fmod(radians, 2.0 * Pi);
  return wrapped < 0.0 ? wrapped + 2.0 * Pi : wrapped;
}

double AngleAbout(const Point3& p, const Point3& centre, const Point3& axis, const Point3& zero)
{
  const Point3 e1 = (zero - zero.dot(axis) * axis).normalized();
  const Point3 e2 = axis.cross(e1);
  const Point3 d = p - centre;
  return std::atan2(d.dot(e2), d.dot(e1));
}

namespace
{
Point3 SmallestAxis(const Eigen::Matrix3d& scatter)
{
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  return solver.eigenvectors().col(0); // smallest eigenvalue
}
}

std::pair<Point3, Point3> FitPlane(const std::vector<Point3>& points)
{
  Point3 centroid = Point3::Zero();
  for (const Point3& p : points)
  {
    centroid += p;
  }
  centroid /= static_cast<double>(std::max<std::size_t>(points.size(), 1));
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Point3& p : points)
  {
    scatter += (p - centroid) * (p - centroid).transpose();
  }
  Point3 normal = SmallestAxis(scatter);
  if (normal.z() < 0.0)
  {
    normal = -normal;
  }
  return { centroid, normal };
}

std::pair<Point3, Point3> FitPlaneToLoop(const std::vector<Point3>& loop)
{
  const std::size_t n = loop.size();
  Point3 centroid = Point3::Zero();
  double total = 0.0;
  for (std::size_t k = 0; k < n; ++k)
  {
    const Point3& a = loop[k];
    const Point3& b = loop[(k + 1) % n];
    const double length = (b - a).norm();
    centroid += 0.5 * length * (a + b);
    total += length;
  }
  if (total <= 0.0)
  {
    return { n ? loop[0] : Point3::Zero(), Point3::UnitZ() };
  }
  centroid /= total;
  // Second moment of each straight edge about the centroid (exact for a uniform segment).
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < n; ++k)
  {
    const Point3 a = loop[k] - centroid;
    const Point3 b = loop[(k + 1) % n] - centroid;
    const double length = (loop[(k + 1) % n] - loop[k]).norm();
    scatter += length / 6.0 *
               (2.0 * a * a.transpose() + 2.0 * b * b.transpose() + a * b.transpose() +
                b * a.transpose());
  }
  return { centroid, SmallestAxis(scatter) };
}

double LoopLength(const std::vector<Point3>& loop)
{
  double length = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k)
  {
    length += (loop[(k + 1) % loop.size()] - loop[k]).norm();
  }
  return length;
}

Point3 LoopPoint(const std::vector<Point3>& loop, double t)
{
  const auto n = static_cast<double>(loop.size());
  double wrapped = std::fmod(t, n);
  if (wrapped < 0.0)
  {
    wrapped += n;
  }
  const auto k = std::min(static_cast<std::size_t>(wrapped), loop.size() - 1);
  const double f = wrapped - static_cast<double>(k);
  return (1.0 - f) * loop[k] + f * loop[(k + 1) % loop.size()];
}

Point3 PolygonNormal(const Point3* corners, int count)
{
  Point3 sum = Point3::Zero();
  for (int k = 0; k < count; ++k)
  {
    sum += corners[k].cross(corners[(k + 1) % count]);
  }
  const double norm = sum.norm();
  return norm > 0.0 ? Point3(sum / norm) : Point3::Zero();
}

double PolygonArea(const Point3* corners, int count)
{
  Point3 sum = Point3::Zero();
  for (int k = 1; k + 1 < count; ++k)
  {
    sum += (corners[k] - corners[0]).cross(corners[k + 1] - corners[0]);
  }
  return 0.5 * sum.norm();
}

bool ClosestPointOnTriangle(const Point3& p,
                            const Point3& a,
                            const Point3& b,
                            const Point3& c,
                            double w[3])
{
  const Point3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    w[0] = 1.0, w[1] = 0.0, w[2] = 0.0;
    return false;
  }
  const Point3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    w[0] = 0.0, w[1] = 1.0, w[2] = 0.0;
    return false;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double t = d1 / (d1 - d3);
    w[0] = 1.0 - t, w[1] = t, w[2] = 0.0;
    return false;
  }
  const Point3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    w[0] = 0.0, w[1] = 0.0, w[2] = 1.0;
    return false;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double t = d2 / (d2 - d6);
    w[0] = 1.0 - t, w[1] = 0.0, w[2] = t;
    return false;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    w[0] = 0.0, w[1] = 1.0 - t, w[2] = t;
    return false;
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0))
  {
    // A degenerate triangle: its nearest corner.
    const double corners[3] = { ap.squaredNorm(), bp.squaredNorm(), cp.squaredNorm() };
    const int k = static_cast<int>(std::min_element(corners, corners + 3) - corners);
    w[0] = k == 0, w[1] = k == 1, w[2] = k == 2;
    return false;
  }
  const double denominator = 1.0 / sum;
  w[1] = vb * denominator;
  w[2] = vc * denominator;
  w[0] = 1.0 - w[1] - w[2];
  return true;
}

double PointTriangleDistance(const Point3& p, const Point3& a, const Point3& b, const Point3& c)
{
  double w[3];
  ClosestPointOnTriangle(p, a, b, c, w);
  return (p - (w[0] * a + w[1] * b + w[2] * c)).norm();
}

bool SegmentCrossesTriangle(const Point3& p,
                            const Point3& q,
                            const Point3& a,
                            const Point3& b,
                            const Point3& c,
                            double margin)
{
  // Möller–Trumbore with the segment parameter and barycentric coordinates kept strictly inside.
  const Point3 direction = q - p;
  const Point3 e1 = b - a;
  const Point3 e2 = c - a;
  const Point3 h = direction.cross(e2);
  const double det = e1.dot(h);
  if (std::fabs(det) <= 1e-14 * e1.norm() * e2.norm() * direction.norm())
  {
    return false; // parallel (or degenerate)
  }
  const Point3 s = p - a;
  const double u = s.dot(h) / det;
  if (u <= margin || u >= 1.0 - margin)
  {
    return false;
  }
  const Point3 qv = s.cross(e1);
  const double v = direction.dot(qv) / det;
  if (v <= margin || u + v >= 1.0 - margin)
  {
    return false;
  }
  const double t = e2.dot(qv) / det;
  return t > margin && t < 1.0 - margin;
}
}
