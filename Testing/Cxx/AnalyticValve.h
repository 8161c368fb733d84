// SPDX-License-Identifier: BSD-3-Clause
// A smooth analytic valve for tests: elliptic saddle annulus, leaflets hanging inward and down.
#ifndef MitralKit_AnalyticValve_h
#define MitralKit_AnalyticValve_h

#include "CubicSpline.h"

#include <cmath>
#include <vector>

namespace mitraltest
{
using mitral::Pi;

struct AnalyticValve
{
  double SemiAxisX = 14.0;   // half the anteroposterior diameter, mm
  double SemiAxisY = 17.0;   // half the commissural diameter, mm
  double SaddleHeight = 6.0; // annular height, mm
  double TiltDegrees = 25.0; // inward tilt of the leaflets from vertical

  mitral::Point3 Annulus(double theta) const
  {
    return { this->SemiAxisX * std::cos(theta),
             this->SemiAxisY * std::sin(theta),
             0.5 * this->SaddleHeight * std::cos(2.0 * theta) };
  }
  double LeafletHeight(double theta) const
  {
    return 11.625 + 3.75 * std::cos(theta) + 4.625 * std::cos(2.0 * theta);
  }
  /// Surface point at angle theta and fraction s in [0, 1] from annulus to free edge.
  mitral::Point3 Surface(double theta, double s) const
  {
    const double tilt = this->TiltDegrees * Pi / 180.0;
    const mitral::Point3 radial(std::cos(theta), std::sin(theta), 0.0);
    const double length = this->LeafletHeight(theta);
    const double billow = 1.0 * std::sin(Pi * s);
    return this->Annulus(theta) +
           s * length * (-std::sin(tilt) * radial - std::cos(tilt) * mitral::Point3::UnitZ()) +
           billow * radial;
  }
  /// Ordered cloud c * rows + r at theta_c = 2 pi c / columns, s_r = r / (rows - 1).
  std::vector<mitral::Point3> Cloud(int columns, int rows) const
  {
    std::vector<mitral::Point3> points;
    for (int c = 0; c < columns; ++c)
    {
      for (int r = 0; r < rows; ++r)
      {
        points.push_back(this->Surface(2.0 * Pi * c / columns, double(r) / (rows - 1)));
      }
    }
    return points;
  }
  /// Perimeter of the analytic annulus by a very fine polygon.
  double TrueAnnulusPerimeter() const
  {
    const int n = 400000;
    double length = 0.0;
    for (int k = 0; k < n; ++k)
    {
      length += (this->Annulus(2.0 * Pi * (k + 1) / n) - this->Annulus(2.0 * Pi * k / n)).norm();
    }
    return length;
  }
};
}

#endif
