// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BoxGrid.h
 * @brief Which of many axis-aligned boxes (the bounds of leaflet triangles, say) a query box
 * may overlap, without testing them all: a uniform grid of bins, each listing the boxes that
 * reach into it; and, on it, which of many triangles a segment passes through.
 */
#ifndef MitralKit_BoxGrid_h
#define MitralKit_BoxGrid_h

#include "Geometry.h"

#include <array>
#include <functional>
#include <vector>

namespace mitral
{
class BoxGrid
{
public:
  /// Bins box k = [@p lows[k], @p highs[k]] in cubic bins of edge @p bin mm; 0 takes the mean
  /// largest extent of the boxes (each box then reaches into a few bins). At most about 64
  /// bins per box are made along an axis; a larger spread makes the bins larger.
  BoxGrid(const std::vector<Point3>& lows, const std::vector<Point3>& highs, double bin = 0.0);

  /// Every box whose bins meet the bins of [@p low, @p high], each once, in ascending order, in
  /// @p boxes (replaced). A superset of the boxes that overlap the query; none that do is missed.
  void Candidates(const Point3& low, const Point3& high, std::vector<int>& boxes) const;

  /// The edge of a bin, mm.
  double BinSize() const { return this->Bin; }

private:
  /// The bin range [first, last] along each axis that [low, high] reaches, clamped to the grid.
  void Range(const Point3& low, const Point3& high, int first[3], int last[3]) const;

  Point3 Origin = Point3::Zero();
  double Bin = 1.0;
  int Dims[3] = { 1, 1, 1 };
  std::vector<int> Start; ///< bin b lists Boxes[Start[b] .. Start[b + 1])
  std::vector<int> Boxes;
  mutable std::vector<unsigned> Seen; ///< per box, the query that listed it last
  mutable unsigned Query = 0;
};

/// Triangles binned by their bounds (a BoxGrid), for asking which one a segment passes
/// through.
class TriangleGrid
{
public:
  explicit TriangleGrid(std::vector<std::array<Point3, 3>> triangles);

  /// The first triangle, in ascending order, that the segment (@p p, @p q) passes through
  /// (SegmentCrossesTriangle with @p margin) and that @p skip (if set) does not leave out; -1
  /// for none.
  int FirstCrossed(const Point3& p,
                   const Point3& q,
                   double margin,
                   const std::function<bool(int)>& skip = {}) const;

  bool Empty() const { return this->Triangles.empty(); }

private:
  std::vector<std::array<Point3, 3>> Triangles;
  std::vector<Point3> Lows, Highs;
  BoxGrid Grid;
  mutable std::vector<int> Near;
};
}

#endif
