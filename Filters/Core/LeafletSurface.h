// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LeafletSurface.h
 * @brief Ordered TEE point cloud (C columns × R rows) → C² tensor-product spline grid of leaflet
 * nodes.
 *
 * Method (after Gade 2014, §3.3.1, with chord-length parameters):
 *  0. optionally (Smoothing > 0) the traced grid is smoothed first: the points q minimise
 *     Σ|q − p|² + (s/4)·(Σ|Δ³_radial q|² + Σ|Δ³_circumferential q|²), third differences taken
 *     along the columns and periodically around the rows (a discrete tensor-product smoothing
 *     spline; s is dimensionless, so the result scales with the valve). Third differences leave
 *     a locally quadratic surface, such as the annulus's circle or a leaflet's curve, all but
 *     untouched, where second differences shrink it; s/4 damps point-to-point noise (the
 *     highest frequency, |Δ³|² = 64 against |Δ²|² = 16) as s does with second differences;
 *  1. each input column c (R points, annulus → free edge) gets an open natural cubic spline;
 *  2. each node row gets a periodic cubic spline through one point per column, with centripetal
 *     parameters (CubicSpline.h), which follow a row that climbs a narrow scallop without looping;
 * Where the nodes go:
 *  - `NodePlacement::Graded` (default): along each column evenly in chord length; around the
 *    annulus so that the local node spacing grows with the local leaflet height h as h^(3/4)
 *    (equidistribution of (mean row advance) / h^(3/4)). Every grid cell then has about the same
 *    width-to-height ratio, whether it sits on the tall anterior leaflet or in a short
 *    commissure, and whether the traced columns were even or fanned; cells still poorly shaped
 *    are relaxed (GridRelaxation.h).
 *  - `NodePlacement::TracedPoints`: evenly in knot-index coordinates, as the thesis did; whole
 *    refinements (CircumferentialResolution = k·C, RadialResolution = m·(R−1)+1) then contain
 *    every traced point exactly as a node.
 */
#ifndef MitralKit_LeafletSurface_h
#define MitralKit_LeafletSurface_h

#include "CubicSpline.h"

#include <functional>
#include <string>
#include <vector>

namespace mitral
{
/// A structured grid of leaflet nodes; node (j, i) is at index j * Rows + i,
/// j = 0 .. Columns-1 around the annulus (no seam duplicate), i = 0 (annulus) .. Rows-1 (free
/// edge).
struct LeafletGrid
{
  int Columns = 0;
  int Rows = 0;
  std::vector<Point3> Nodes;
  /// Knot-index coordinate of each node column in the cloud (column c of the cloud is at c).
  std::vector<double> ColumnKnots;

  int NodeId(int column, int row) const { return column * this->Rows + row; }
};

/// The ordered cloud: point c * Rows + r is column c, row r.
struct PointCloud
{
  int Columns = 0;
  int Rows = 0;
  std::vector<Point3> Points;
};

/// Smallest cloud the method accepts (the conventions' C ≥ 8, R ≥ 4).
constexpr int MinimumCloudColumns = 8;
constexpr int MinimumCloudRows = 4;

/// Arranges @p points as a cloud of @p columns columns; returns false with a message naming the
/// value when the count is not a multiple of columns, when C < 8 or R < 4, when a coordinate is
/// not finite, or when two consecutive points (along a column or a row) coincide.
bool MakePointCloud(std::vector<Point3> points, int columns, PointCloud& cloud, std::string* error);

enum class NodePlacement
{
  Graded,
  TracedPoints,
};

struct SurfaceOptions
{
  NodePlacement Placement = NodePlacement::Graded;
  double Smoothing = 0.0; ///< s ≥ 0 of step 0; 0 interpolates every traced point
};

/// Step 0: the smoothed cloud (a copy when @p smoothing is 0).
PointCloud SmoothPointCloud(const PointCloud& cloud, double smoothing);

/// Largest, over the points of @p cloud, of the smallest @p cellDistance(point, j, i) among the
/// grid cells (j, i) around the point's own place (the node columns within one cloud interval
/// of its column, the rows around its place along the column).
double LargestCellDistance(const LeafletGrid& grid,
                           const PointCloud& cloud,
                           const std::function<double(const Point3&, int, int)>& cellDistance);

/// Largest distance from a point of @p cloud to the grid's cells (either triangulation).
double GridResidual(const LeafletGrid& grid, const PointCloud& cloud);

/// Fits and resamples the spline surface. @p progress (may be empty) receives fractions in [0, 1].
bool FitLeafletSurface(const PointCloud& cloud,
                       int circumferentialResolution,
                       int radialResolution,
                       const SurfaceOptions& options,
                       LeafletGrid& grid,
                       std::string* error,
                       const std::function<void(double)>& progress = {});
}

#endif
