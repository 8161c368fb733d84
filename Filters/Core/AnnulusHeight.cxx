// SPDX-License-Identifier: BSD-3-Clause
#include "AnnulusHeight.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mitral
{
namespace
{
double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return a.x() * b.y() - a.y() * b.x();
}
}

AnnulusHeight::AnnulusHeight(std::vector<Point3> loop, const Eigen::Vector2d& slice)
  : Loop(std::move(loop))
  , Slice(slice.norm() > 0.0 && slice.allFinite() ? Eigen::Vector2d(slice.normalized())
                                                  : Eigen::Vector2d::UnitX())
{
  for (const Point3& p : Loop)
  {
    ByAngle.emplace_back(std::atan2(p.y(), p.x()), p.z());
  }
  std::sort(ByAngle.begin(), ByAngle.end());
}

double AnnulusHeight::Reference(const Point3& q) const
{
  constexpr double Infinity = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d at = q.head<2>();
  double before = -Infinity, after = Infinity; // the nearest crossings' parameters along Slice
  double zBefore = 0.0, zAfter = 0.0;
  const std::size_t n = Loop.size();
  for (std::size_t k = 0; n >= 2 && k < n; ++k)
  {
    const Point3& a = Loop[k];
    const Point3& b = Loop[(k + 1) % n];
    const Eigen::Vector2d edge = b.head<2>() - a.head<2>();
    const double denominator = Cross2(Slice, edge);
    if (std::fabs(denominator) <= 1e-12 * edge.norm())
    {
      continue; // along the slice: its ends are crossings of the edges beside it
    }
    const Eigen::Vector2d offset = a.head<2>() - at;
    const double s = Cross2(offset, Slice) / denominator; // along the edge, 0 at a
    if (s < -1e-12 || s > 1.0 + 1e-12)
    {
      continue;
    }
    const double t = Cross2(offset, edge) / denominator; // along the slice, 0 at q
    const double z = a.z() + std::clamp(s, 0.0, 1.0) * (b.z() - a.z());
    if (t <= 0.0 && t > before)
    {
      before = t;
      zBefore = z;
    }
    if (t >= 0.0 && t < after)
    {
      after = t;
      zAfter = z;
    }
  }
  const bool hasBefore = before > -Infinity, hasAfter = after < Infinity;
  if (hasBefore && hasAfter)
  {
    const double span = after - before;
    return span > 0.0 ? zBefore + (-before / span) * (zAfter - zBefore) : zBefore;
  }
  if (hasBefore || hasAfter)
  {
    return hasBefore ? zBefore : zAfter;
  }
  return AtAngle(q);
}

double AnnulusHeight::AtAngle(const Point3& q) const
{
  if (ByAngle.empty())
  {
    return 0.0;
  }
  const double angle = std::atan2(q.y(), q.x());
  std::size_t k = 0;
  while (k < ByAngle.size() && ByAngle[k].first <= angle)
  {
    ++k;
  }
  const auto& a = ByAngle[(k + ByAngle.size() - 1) % ByAngle.size()];
  const auto& b = ByAngle[k % ByAngle.size()];
  constexpr double TwoPi = 6.283185307179586;
  double span = b.first - a.first, past = angle - a.first;
  span += span <= 0.0 ? TwoPi : 0.0;
  past += past < 0.0 ? TwoPi : 0.0;
  const double f = span > 0.0 ? std::min(1.0, past / span) : 0.0;
  return a.second + f * (b.second - a.second);
}
}
