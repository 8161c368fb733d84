// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file GridRelaxation.h
 * @brief A light optimisation of a structured leaflet grid where its cells are poorly shaped.
 *
 * Where the traced surface changes quickly around the annulus (a prolapsing scallop, a cleft),
 * rows placed evenly along each column can run nearly along the columns, making slivers. Around
 * every cell whose best triangulation has a smallest angle below the target, the interior nodes
 * (the annulus and free-edge rows stay where they are) are moved toward the mean of their four
 * neighbours and put back on the surface through its parameters (one Gauss–Newton step per
 * sweep, relaxed by one half), each node kept between its neighbours in both parameters so that
 * no cell inverts. Where a cell is still below the target (columns that cross the rows
 * obliquely, which averaging does not square up), RaiseSmallestAngles then moves the same nodes
 * to raise the smallest angle directly. The result is kept only if the worst cell improved.
 */
#ifndef MitralKit_GridRelaxation_h
#define MitralKit_GridRelaxation_h

#include "LeafletSurface.h"

#include <functional>
#include <vector>

namespace mitral
{
/// Point of the surface at circumferential parameter t (periodic with period @p period) and
/// radial fraction s in [0, 1].
using SurfaceMap = std::function<Point3(double t, double s)>;

/// Smallest angle (degrees) of the triangles (a, b, c) and (a, c, d) of the quad a b c d.
double SplitMinimumAngle(const Point3& a, const Point3& b, const Point3& c, const Point3& d);

/// Smallest angle (degrees) of cell (j, i) of @p grid split along its better diagonal.
double CellMinimumAngle(const LeafletGrid& grid, int j, int i);

/// Smallest CellMinimumAngle over the grid.
double WorstCellAngle(const LeafletGrid& grid);

/// Flags of the nodes within two cells of a cell whose CellMinimumAngle is below @p
/// targetAngle (the ones the relaxation moves); @p poorCells (may be null) receives the number of
/// such cells.
std::vector<char> NodesAroundPoorCells(const LeafletGrid& grid,
                                       double targetAngle,
                                       int* poorCells = nullptr);

/// The second stage, for cells still below @p targetAngle: each @p active node whose cells'
/// smallest angle is below it (the others stay where they are) takes, in turn, of trial moves
/// along the surface (a quarter of the room between its neighbours in t and s, in 8
/// directions, halved until one helps), the one that most raises the smallest angle of the cells
/// around it, kept within the middle 80 % of that room (annulus and free-edge nodes along their
/// own curve only) and turning none of those cells by more than 30° (a cell that turns further
/// has been carried onto a fold of the spline surface between noisy traced points, or over a
/// crease). Each accepted move raises the smallest angle of its cells, so the grid's
/// smallest angle never falls, and moving only the nodes of poor cells, no farther than helps,
/// keeps the facets on a sharp feature (a prolapsing scallop's ridge) where averaging would pull
/// them off it. At most @p sweeps passes, fewer once a pass moves nothing. Returns the number of
/// nodes moved.
int RaiseSmallestAngles(LeafletGrid& grid,
                        std::vector<double>& t,
                        std::vector<double>& s,
                        double period,
                        const SurfaceMap& surface,
                        const std::vector<char>& active,
                        double targetAngle,
                        int sweeps);

/// Relaxes the grid as described above (@p averageFirst false: the second stage alone). @p t
/// and @p s hold each node's parameters (index NodeId) and are updated with it. Returns the number
/// of nodes moved (0 when every cell is at least @p targetAngle, or when relaxing did not help).
int RelaxGrid(LeafletGrid& grid,
              std::vector<double>& t,
              std::vector<double>& s,
              double period,
              const SurfaceMap& surface,
              double targetAngle,
              int sweeps = 8,
              bool averageFirst = true);
}

#endif
