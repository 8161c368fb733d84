// SPDX-License-Identifier: BSD-3-Clause
#include "AnnularPlication.h"

#include <cmath>

namespace mitral
{
namespace
{
/// @p degrees wrapped into (−180, 180].
double Signed(double degrees)
{
  double d = std::fmod(degrees, 360.0);
  d += d <= -180.0 ? 360.0 : 0.0;
  d -= d > 180.0 ? 360.0 : 0.0;
  return d;
}

/// Whether the short arc from @p a to @p b (degrees) passes the angle @p c (end included).
bool Passes(double a, double b, double c)
{
  const double from = Signed(a - c), to = Signed(b - c);
  return std::fabs(Signed(b - a)) < 180.0 && (to == 0.0 || (from < 0.0) != (to < 0.0)) &&
         std::fabs(from - to) < 180.0;
}

/// Arc length from the first point to each point.
std::vector<double> ArcLengths(const std::vector<Point3>& points)
{
  std::vector<double> s(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i)
  {
    s[i] = s[i - 1] + (points[i] - points[i - 1]).norm();
  }
  return s;
}
}

PlicationStops FindPlicationStops(const std::vector<Point3>& points,
                                  const std::vector<double>& angles,
                                  const std::array<double, 2>& commissures)
{
  const std::size_t n = points.size();
  PlicationStops stops;
  if (n < 2)
  {
    return stops;
  }
  const std::vector<double> s = ArcLengths(points);
  std::size_t middle = 0;
  while (middle + 1 < n && s[middle] < 0.5 * s.back())
  {
    ++middle;
  }
  stops.Front = stops.Back = middle;
  if (angles.size() != n)
  {
    return stops;
  }
  auto passes = [&](std::size_t i, std::size_t j)
  {
    return Passes(angles[i], angles[j], commissures[0]) ||
           Passes(angles[i], angles[j], commissures[1]);
  };
  std::size_t front = 0, back = n - 1;
  while (front + 1 < n && !passes(front, front + 1))
  {
    ++front;
  }
  while (back > 0 && !passes(back, back - 1))
  {
    --back;
  }
  if (front + 1 < n && back > 0)
  {
    stops.Front = front + 1;
    stops.Back = back - 1;
  }
  return stops;
}

std::vector<Point3> SpreadPlication(const std::vector<Point3>& points,
                                    const PlicationStops& stops,
                                    const Point3& front,
                                    const Point3& back)
{
  const std::size_t n = points.size();
  std::vector<Point3> share(n, Point3::Zero());
  if (n < 2 || stops.Front >= n || stops.Back >= n)
  {
    return share;
  }
  const std::vector<double> s = ArcLengths(points);
  const double frontSpan = s[stops.Front], backSpan = s.back() - s[stops.Back];
  for (std::size_t i = 0; i < stops.Front && frontSpan > 0.0; ++i)
  {
    share[i] += (1.0 - s[i] / frontSpan) * front;
  }
  for (std::size_t i = n - 1; i > stops.Back && backSpan > 0.0; --i)
  {
    share[i] += (1.0 - (s.back() - s[i]) / backSpan) * back;
  }
  return share;
}
}
