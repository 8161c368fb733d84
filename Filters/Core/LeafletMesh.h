// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LeafletMesh.h
 * @brief Leaflet spline grid → shell elements with Carpentier segments and fibre axes.
 *
 * Element corners run (j, i) → (j, i+1) → (j+1, i+1) → (j+1, i), i.e. radial tangent first,
 * circumferential second, so that every element normal points away from the valve axis:
 * the ventricular face of the open leaflets, on which the transvalvular pressure acts.
 */
#ifndef MitralKit_LeafletMesh_h
#define MitralKit_LeafletMesh_h

#include "LeafletSurface.h"
#include "ValveFrame.h"

#include <array>
#include <vector>

namespace mitral
{
enum class ElementShape
{
  Triangle,
  Quad,
};

struct LeafletMesh
{
  LeafletGrid Grid;
  int NodesPerElement = 3;
  std::vector<int> Connectivity; ///< NodesPerElement ids per element
  std::vector<Segment> Segments;
  std::vector<Point3> FiberDirection;      ///< circumferential unit vector in the element plane
  std::vector<Point3> CrossFiberDirection; ///< radial unit vector, fibre × normal

  int GetNumberOfElements() const
  {
    return static_cast<int>(this->Connectivity.size()) / this->NodesPerElement;
  }
  bool IsAnnulusNode(int id) const { return id % this->Grid.Rows == 0; }
  bool IsFreeEdgeNode(int id) const { return id % this->Grid.Rows == this->Grid.Rows - 1; }
};

/// Connects the grid. Each quad of the grid becomes one quad or two triangles split along the
/// diagonal that gives the larger smallest angle (ties: the a–c diagonal). The segment of an
/// element column is the one at the valve-frame angle of the middle of its annulus edge.
LeafletMesh BuildLeafletMesh(LeafletGrid grid, ElementShape shape, const ValveLandmarks& landmarks);

/// Largest distance from a traced point to the mesh surface (each point is looked for among
/// the elements of the node columns around its own column).
double TraceResidual(const PointCloud& traced, const LeafletMesh& mesh);

struct LeafletMeasures
{
  double AnnulusPerimeter = 0.0;  ///< closed polyline of node row 0, mm
  double FreeEdgePerimeter = 0.0; ///< closed polyline of the last node row, mm
  double Area = 0.0;              ///< sum of element areas, mm²
};
LeafletMeasures MeasureLeaflet(const LeafletMesh& mesh);

/// Signs that the cloud's point order is not the convention's (c·R + r, columns counter-
/// clockwise seen from the atrium, row 0 on the annulus, outside the free edge).
struct OrderingCheck
{
  bool ColumnsClockwise = false; ///< the annulus runs clockwise about the valve frame's +z
  bool RowsReversed = false;     ///< the "annulus" row lies closer to the valve axis than the
                                 ///< "free edge" row
  int Folds = 0;                 ///< neighbouring grid cells whose normals differ by > 120°
  int Cells = 0;                 ///< grid cells checked
  /// Where the folds are, in the cloud's columns and rows (inclusive ranges).
  int FoldColumns[2] = { 0, 0 };
  int FoldRows[2] = { 0, 0 };
};
/// @p cloudRows is the traced cloud's row count, to name fold rows in its terms.
OrderingCheck CheckOrdering(const LeafletGrid& grid, const ValveFrame& frame, int cloudRows);
}

#endif
