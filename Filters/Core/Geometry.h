// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Geometry.h
 * @brief The geometric vocabulary every core unit shares: points, π, angles, planes, polylines.
 */
#ifndef MitralKit_Geometry_h
#define MitralKit_Geometry_h

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <utility>
#include <vector>

namespace mitral
{
using Point3 = Eigen::Vector3d;

constexpr double Pi = 3.14159265358979323846;
constexpr double DegreesPerRadian = 180.0 / Pi;
/// 1 mmHg in MPa (the deck's unit of pressure).
constexpr double MegapascalPerMmHg = 1.33322e-4;

/// @p degrees wrapped into [0, 360).
double WrapDegrees(double degrees);

/// @p radians wrapped into (-π, π].
double WrapRadians(double radians);

/// @p radians wrapped into [0, 2π).
double WrapTwoPi(double radians);

/// Angle of @p p about @p axis through @p centre, measured from the direction @p zero projected
/// onto the plane normal to the axis, counter-clockwise (radians, in (-π, π]).
double AngleAbout(const Point3& p, const Point3& centre, const Point3& axis, const Point3& zero);

/// Least-squares plane through @p points: centroid and unit normal. The normal's sign is the
/// eigen solver's; callers orient it from the anatomy (see ValveFrame), except that this
/// legacy form turns it toward +z.
std::pair<Point3, Point3> FitPlane(const std::vector<Point3>& points);

/// Least-squares plane of a closed polyline, each edge weighted by its length, so that the
/// result does not depend on how densely the curve is sampled. The normal is not oriented.
std::pair<Point3, Point3> FitPlaneToLoop(const std::vector<Point3>& loop);

/// Length of a closed polyline.
double LoopLength(const std::vector<Point3>& loop);

/// Point at fractional index @p t (wrapping) of a closed polyline.
Point3 LoopPoint(const std::vector<Point3>& loop, double t);

/// Unit normal and area of a planar (or nearly planar) polygon given by its corners.
Point3 PolygonNormal(const Point3* corners, int count);
double PolygonArea(const Point3* corners, int count);

/// Closest point of the triangle (a, b, c) to @p p, by the triangle's Voronoi regions: its
/// barycentric weights @p w, and whether it lies inside the triangle (not on an edge or a
/// corner; a degenerate triangle gives its nearest corner).
bool ClosestPointOnTriangle(const Point3& p,
                            const Point3& a,
                            const Point3& b,
                            const Point3& c,
                            double w[3]);

/// Distance from @p p to the triangle (a, b, c).
double PointTriangleDistance(const Point3& p, const Point3& a, const Point3& b, const Point3& c);

/// Whether the open segment (p, q) passes through the triangle (a, b, c), its end points and
/// the triangle's edges excluded by a relative margin @p margin.
bool SegmentCrossesTriangle(const Point3& p,
                            const Point3& q,
                            const Point3& a,
                            const Point3& b,
                            const Point3& c,
                            double margin = 1e-6);
}

#endif
