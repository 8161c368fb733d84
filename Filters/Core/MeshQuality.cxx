// SPDX-License-Identifier: BSD-3-Clause
#include "MeshQuality.h"

#include <algorithm>
#include <cmath>

namespace mitral
{
double MinimumAngleDegrees(const Point3* corners, int count)
{
  constexpr double degreesPerRadian = 57.295779513082320876798;
  // The smallest angle has the largest cosine: only the corners whose cosine comes within
  // rounding of the largest need the (costlier, more accurate) arc tangent.
  constexpr int most = 8;
  double cosine[most];
  double largest = -2.0;
  for (int k = 0; k < count && count <= most; ++k)
  {
    const Point3 toPrev = corners[(k + count - 1) % count] - corners[k];
    const Point3 toNext = corners[(k + 1) % count] - corners[k];
    const double lengths = toPrev.norm() * toNext.norm();
    cosine[k] = lengths > 0.0 ? toPrev.dot(toNext) / lengths : 2.0;
    largest = std::max(largest, cosine[k]);
  }
  double smallest = 180.0;
  for (int k = 0; k < count; ++k)
  {
    if (count <= most && cosine[k] < largest - 1e-9)
    {
      continue;
    }
    const Point3 toPrev = corners[(k + count - 1) % count] - corners[k];
    const Point3 toNext = corners[(k + 1) % count] - corners[k];
    const double angle = std::atan2(toPrev.cross(toNext).norm(), toPrev.dot(toNext));
    smallest = std::min(smallest, angle * degreesPerRadian);
  }
  return smallest;
}

double AspectRatio(const Point3* corners, int count)
{
  double shortest = HUGE_VAL;
  double longest = 0.0;
  for (int k = 0; k < count; ++k)
  {
    const double edge = (corners[(k + 1) % count] - corners[k]).norm();
    shortest = std::min(shortest, edge);
    longest = std::max(longest, edge);
  }
  return shortest > 0.0 ? longest / shortest : HUGE_VAL;
}

void QualitySummary::Add(const Point3* corners, int count)
{
  this->MinimumAngle = std::min(this->MinimumAngle, MinimumAngleDegrees(corners, count));
  this->MaximumAspectRatio = std::max(this->MaximumAspectRatio, AspectRatio(corners, count));
  ++this->Elements;
}
}
