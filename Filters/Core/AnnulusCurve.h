// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AnnulusCurve.h
 * @brief The annulus curve as SurfaceColumns uses it: closed, resampled evenly by arc length,
 *        with its least-squares plane (the valve axis through the centroid, along the normal)
 *        and a frame in which angles run counter-clockwise about the normal.
 */
#ifndef MitralKit_AnnulusCurve_h
#define MitralKit_AnnulusCurve_h

#include "Geometry.h"

#include <optional>
#include <string>
#include <vector>

namespace mitral
{
struct AnnulusCurve
{
  std::vector<Point3> Input;              ///< the distinct input points, not closed
  std::vector<Point3> Loop;               ///< resampled evenly by arc length, not closed
  std::vector<Eigen::Vector2d> Projected; ///< Loop in the frame (E1, E2)
  Point3 Centre = Point3::Zero();
  Point3 Normal = Point3::UnitZ();
  Point3 E1 = Point3::UnitX();
  Point3 E2 = Point3::UnitY();
  double MeanRadius = 0.0; ///< mean distance of the loop from the axis

  /// Closes and resamples @p points (consecutive repeats and a repeated first point dropped).
  /// False with a message naming the value for a non-finite point, fewer than 3 distinct points
  /// or collinear points.
  bool Build(const std::vector<Point3>& points, std::string* error);

  /// Turns the normal away from @p below (the side the leaflets hang on) and sets the frame, E1
  /// toward the first input point so that it moves with the input. Returns the distance of
  /// @p below from the plane.
  double Orient(const Point3& below);

  Point3 Direction(double theta) const
  {
    return std::cos(theta) * this->E1 + std::sin(theta) * this->E2;
  }
  Eigen::Vector2d Project(const Point3& p) const
  {
    const Point3 d = p - this->Centre;
    return { d.dot(this->E1), d.dot(this->E2) };
  }
  /// Angle of @p p about the axis, in [0, 2π).
  double AngleOf(const Point3& p) const;
  /// The curve's point at angle @p theta: its farthest crossing of the half-plane there.
  std::optional<Point3> At(double theta) const;
  /// The curve's first point ahead of @p p along @p direction, both projected onto the plane.
  std::optional<Point3> Ahead(const Point3& p, const Point3& direction) const;
  /// Whether @p p projects inside the curve (non-zero winding number).
  bool Surrounds(const Point3& p) const;

private:
  std::optional<Point3> Crossing(const Eigen::Vector2d& from,
                                 const Eigen::Vector2d& along,
                                 bool farthest) const;
};
}

#endif
