// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SurfaceColumns.h
 * @brief Segmented leaflet surface (triangles) + annulus curve → the ordered C × R point cloud of
 *        the conventions (point c·R + r, r = 0 on the annulus, r = R − 1 on the free edge).
 *
 * Method:
 *  1. The annulus polyline is closed and resampled evenly by arc length; its least-squares plane
 *     gives the valve axis (through the annulus centroid O, along the plane normal n). n is
 *     turned toward the atrium: away from the area-weighted centroid of the surface, since the
 *     leaflets hang on the ventricular side of the annulus plane.
 *  2. The path at angle θ (counter-clockwise about n, seen from the atrium) is the cut of the
 *     surface by the plane that contains the valve axis and the annulus point A(θ) (the annulus
 *     curve's farthest crossing of the half-plane at θ). It starts at the crossing of a boundary
 *     edge nearest A(θ) and follows the cut from triangle to triangle until the first of:
 *     - a boundary edge: the free edge (separate leaflet surfaces, or an open valve);
 *     - a non-manifold edge (three or more triangles): where the other leaflet's surface joins;
 *     - a valley: the path, after having gone below its start, climbs again toward the atrium
 *       by more than 5 % of the mean annulus radius; it ends at its lowest point.
 *     Paths are cut at 360 angles.
 *  3. Closed valve: when the paths of one arc of the annulus cross the valve axis before they
 *     end, that leaflet covers the axis and its free edge, the coaptation line, spans far more
 *     of the valve than its annulus arc; planes through the axis do not follow it. The
 *     coaptation line is then built first: from the ends of the other leaflet's paths when they
 *     ended on a boundary or a junction (separate or joined surfaces); when they ended in a
 *     valley (one surface in which the leaflets merge), by tracing the valley from its deepest
 *     point in both directions, each step the lowest point of a cross-section perpendicular to
 *     it, until it meets the annulus or flattens out (it is then extended straight to the
 *     annulus). When the surface is one sheet whose free edge is a closed loop (boundary edges
 *     farther than 10 % of the mean radius from the annulus), the leaflets end there even where
 *     the other leaflet lies 1 mm away: no valley is looked for, the line is the covering
 *     leaflet's own arc of the loop between its two points farthest apart (the commissures'
 *     tips), the other leaflet's columns are its planes through the axis, and a covering column
 *     whose cut passes beside its end goes on straight to it. Its ends on the annulus are the
 *     commissures. Every column then ends on the line:
 *     a column of the other leaflet where its plane through the axis meets the line, a column of
 *     the leaflet that covers the axis at the point matched in order along the line (linearly
 *     in angle between the commissures); each is cut by the plane that contains n, its annulus
 *     point and its end.
 *  4. Column 0 lies on the anterior leaflet, the taller one: in the middle of the arc around the
 *     longest path (path lengths averaged over ±5°) where the paths are at least 90 % as long.
 *     Column c lies at θ₀ + 2πc/C.
 *  5. Each column's path is resampled to R points evenly by arc length; every point lies on a
 *     triangle of the surface.
 *
 * Exactly coincident nodes are merged first, so a triangle soup (as STL stores it) and leaflet
 * surfaces that share nodes become one connected surface.
 */
#ifndef MitralKit_SurfaceColumns_h
#define MitralKit_SurfaceColumns_h

#include "SurfacePaths.h"

#include <functional>
#include <string>
#include <vector>

namespace mitral
{
struct SurfaceColumnsOptions
{
  int Columns = 36; ///< C, at least 8
  int Rows = 10;    ///< R, at least 4
  /// Annulus points farther than this from the surface boundary (mm) are reported.
  double AnnulusTolerance = 2.0;
};

struct SurfaceColumns
{
  int Columns = 0;
  int Rows = 0;
  std::vector<Point3> Points;        ///< Columns × Rows, point c·Rows + r
  std::vector<double> ColumnLengths; ///< arc length of each column path (mm)
  std::vector<ColumnEnd> Ends;       ///< how each column path ended
  std::vector<bool> Matched;         ///< column of the leaflet that covers the axis (closed valve)
  /// Closed valve: the coaptation line from the commissure at the end of the matched arc to the
  /// one at its start (empty for an open valve).
  std::vector<Point3> CoaptationLine;
  Point3 Centre = Point3::Zero();      ///< annulus centroid
  Point3 Atrial = Point3::UnitZ();     ///< unit normal of the annulus plane, toward the atrium
  Point3 ColumnZero = Point3::UnitX(); ///< unit direction of column 0 in the annulus plane
  /// Largest distance from an annulus point to the surface boundary, and that point's index.
  double AnnulusDistance = 0.0;
  int FarthestAnnulusPoint = -1;
  /// What the caller should report as warnings (the result is still valid).
  std::vector<std::string> Warnings;
};

/// Computes the ordered cloud. Returns false with a message naming the problem and the value for
/// fewer than 8 columns or 4 rows, an empty or non-finite surface, a surface with no boundary
/// (closed), fewer than 3 distinct or non-finite annulus points, a degenerate (collinear)
/// annulus, a surface whose projected centroid lies outside the annulus, and a column that finds
/// no surface. @p progress (may be empty) receives fractions in [0, 1].
bool ComputeSurfaceColumns(const TriangleSurface& surface,
                           const std::vector<Point3>& annulus,
                           const SurfaceColumnsOptions& options,
                           SurfaceColumns& result,
                           std::string* error,
                           const std::function<void(double)>& progress = {});
}

#endif
