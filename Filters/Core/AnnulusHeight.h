// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AnnulusHeight.h
 * @brief How high a leaflet point stands above the annulus, read as long-axis echo views read
 * it.
 *
 * The mitral annulus is a saddle: high at the anterior and posterior hinges (A2, P2), low at the
 * commissures. A height taken above the least-squares plane reads the horns as billow, and one
 * taken above the annulus at the point's own angle about the axis compares a point near the
 * orifice's centre with the low commissure it happens to lie toward. Both read a normal valve as
 * prolapsing. Prolapse is diagnosed in long-axis views, which cut the annulus at its anterior
 * and posterior hinges: the leaflet must rise more than 2 mm above the line joining them
 * (Levine et al., Circulation 1989;80:589-598, which showed that the four-chamber view, cutting
 * the annulus at its low points, over-diagnoses prolapse because of the saddle).
 *
 * AnnulusHeight does the same in every plane parallel to that one. The annulus loop is given in
 * the annulus plane's coordinates (x, y in the plane, z the height above it) and the slices run
 * along a direction d in the plane (the anteroposterior one: across the intercommissural line).
 * For a point q, the line through q along d crosses the loop's edges; the nearest crossing on
 * each side of q bounds the slice's annulus chord, and the reference height is the chord's
 * height at q, interpolated linearly between the two. A point beyond the loop on the line (both
 * crossings on one side) takes the nearer crossing's height; a point whose line misses the loop
 * (beyond a commissure) takes the loop's height at its own angle about the origin. Points of the
 * loop itself stand at height 0.
 */
#ifndef MitralKit_AnnulusHeight_h
#define MitralKit_AnnulusHeight_h

#include "Geometry.h"

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace mitral
{
class AnnulusHeight
{
public:
  /// @p loop: the annulus points in plane coordinates, in order around the loop (closed: the
  /// last joins the first). @p slice: the slices' direction in the plane (need not be unit).
  AnnulusHeight(std::vector<Point3> loop, const Eigen::Vector2d& slice);

  /// The annulus height under @p q (plane coordinates) in its long-axis slice.
  double Reference(const Point3& q) const;

  /// @p q's height above the annulus: q.z() − Reference(q).
  double Above(const Point3& q) const { return q.z() - Reference(q); }

private:
  double AtAngle(const Point3& q) const;

  std::vector<Point3> Loop;
  Eigen::Vector2d Slice;
  std::vector<std::pair<double, double>> ByAngle; ///< (angle about the origin, height), sorted
};
}

#endif
