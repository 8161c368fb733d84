// SPDX-License-Identifier: BSD-3-Clause
#include "TraceNoise.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace mitral
{
namespace
{
double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return 0.0;
  }
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}
}

TraceNoiseEstimate EstimateTraceNoise(const PointCloud& cloud)
{
  TraceNoiseEstimate estimate;
  const int columns = cloud.Columns;
  const int rows = cloud.Rows;
  if (columns < 4 || rows < 4 ||
      cloud.Points.size() != static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows))
  {
    return estimate;
  }
  auto at = [&](int c, int r) -> const Point3& {
    return cloud.Points[static_cast<std::size_t>(((c % columns) + columns) % columns * rows + r)];
  };
  std::vector<double> third;
  std::vector<double> steps;
  auto addThird = [&](const Point3& a, const Point3& b, const Point3& c, const Point3& d)
  {
    const Point3 difference = d - 3.0 * c + 3.0 * b - a;
    for (int k = 0; k < 3; ++k)
    {
      third.push_back(std::fabs(difference[k]));
    }
  };
  for (int c = 0; c < columns; ++c)
  {
    for (int r = 0; r < rows; ++r)
    {
      if (r + 3 < rows)
      {
        addThird(at(c, r), at(c, r + 1), at(c, r + 2), at(c, r + 3));
      }
      addThird(at(c, r), at(c + 1, r), at(c + 2, r), at(c + 3, r));
      if (r + 1 < rows)
      {
        steps.push_back((at(c, r + 1) - at(c, r)).norm());
      }
      steps.push_back((at(c + 1, r) - at(c, r)).norm());
    }
  }
  estimate.Noise = Median(std::move(third)) / (0.6745 * std::sqrt(20.0));
  estimate.Spacing = Median(std::move(steps));
  return estimate;
}
}
