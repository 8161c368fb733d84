// SPDX-License-Identifier: BSD-3-Clause
// The light optimisation of a leaflet grid (GridRelaxation.h), on surfaces whose answers are
// known: a smooth cylinder, where nodes pushed next to their neighbours make slivers that the
// second stage must undo without moving any node whose cells are good, and a cylinder with a
// sharp ridge, which no node may be carried across.
#include "GridRelaxation.h"
#include "TestHarness.h"

#include <algorithm>
#include <cmath>
#include <vector>

using mitral::LeafletGrid;
using mitral::Point3;

namespace
{
constexpr int Columns = 24;    // around the (periodic) strip
constexpr int Rows = 7;        // annulus ... free edge
constexpr double Width = 1.0;  // mm per column
constexpr double Height = 6.0; // mm from the annulus to the free edge

/// A cylinder of circumference Columns × Width around y (the rows run down it), its radius
/// raised by a tent of slope @p ridge per column either side of column 12 (a sharp crease
/// there; 0: none).
mitral::SurfaceMap Cylinder(double ridge)
{
  return [ridge](double t, double s)
  {
    const double radius = Columns * Width / (2.0 * 3.14159265358979323846) +
                          std::max(0.0, ridge * (2.0 - std::fabs(t - 12.0)));
    const double angle = 2.0 * 3.14159265358979323846 * t / Columns;
    return Point3(radius * std::cos(angle), s * Height, radius * std::sin(angle));
  };
}

/// A grid at parameters (t, s) of @p surface: column j at t = j, row i at s = i / (Rows − 1).
LeafletGrid MakeGrid(const mitral::SurfaceMap& surface,
                     std::vector<double>& t,
                     std::vector<double>& s)
{
  LeafletGrid grid;
  grid.Columns = Columns;
  grid.Rows = Rows;
  grid.Nodes.resize(static_cast<std::size_t>(Columns * Rows));
  t.resize(grid.Nodes.size());
  s.resize(grid.Nodes.size());
  for (int j = 0; j < Columns; ++j)
  {
    grid.ColumnKnots.push_back(j);
    for (int i = 0; i < Rows; ++i)
    {
      const auto id = static_cast<std::size_t>(grid.NodeId(j, i));
      t[id] = j;
      s[id] = static_cast<double>(i) / (Rows - 1);
      grid.Nodes[id] = surface(t[id], s[id]);
    }
  }
  return grid;
}

void SmoothCylinder()
{
  // The strip z = 0, x along the columns (periodic), y down the rows.
  const mitral::SurfaceMap smooth = Cylinder(0.0);
  std::vector<double> t, s;
  LeafletGrid grid = MakeGrid(smooth, t, s);
  CHECK(mitral::WorstCellAngle(grid) > 44.0); // about 1 × 1 mm cells split corner to corner: 45°
  // Push interior node (10, 3) most of the way to its right-hand neighbour, and free-edge node
  // (15, 6) most of the way along its row: slivers on both sides of each.
  const auto pushed = static_cast<std::size_t>(grid.NodeId(10, 3));
  t[pushed] = 10.9;
  s[pushed] = 3.0 / (Rows - 1) + 0.1;
  grid.Nodes[pushed] = smooth(t[pushed], s[pushed]);
  const auto edge = static_cast<std::size_t>(grid.NodeId(15, Rows - 1));
  t[edge] = 15.9;
  grid.Nodes[edge] = smooth(t[edge], s[edge]);
  const double before = mitral::WorstCellAngle(grid);
  CHECK(before < 10.0);
  const LeafletGrid start = grid;
  const std::vector<double> sStart = s;
  const std::vector<char> active = mitral::NodesAroundPoorCells(grid, 16.0);
  const int moved = mitral::RaiseSmallestAngles(grid, t, s, Columns, smooth, active, 16.0, 32);
  const double after = mitral::WorstCellAngle(grid);
  std::cout << "smooth cylinder: worst cell " << before << " -> " << after << " degrees, " << moved
            << " nodes moved\n";
  CHECK(moved >= 2);
  CHECK(after >= 16.0);
  CHECK(after > before);
  for (std::size_t id = 0; id < grid.Nodes.size(); ++id)
  {
    // On the surface, and the annulus and free-edge rows on their own curves.
    CHECK_NEAR((grid.Nodes[id] - smooth(t[id], s[id])).norm(), 0.0, 1e-12);
    const int row = static_cast<int>(id) % Rows;
    if (row == 0 || row == Rows - 1)
    {
      CHECK(s[id] == sStart[id]);
    }
    // A node moves only if one of its cells was below the target.
    if ((grid.Nodes[id] - start.Nodes[id]).norm() > 0.0)
    {
      const int j = static_cast<int>(id) / Rows;
      double worst = 180.0;
      for (int dj = -1; dj <= 0; ++dj)
      {
        for (int di = -1; di <= 0; ++di)
        {
          if (row + di >= 0 && row + di + 1 < Rows)
          {
            worst = std::min(
              worst, mitral::CellMinimumAngle(start, (j + dj + Columns) % Columns, row + di));
          }
        }
      }
      CHECK(worst < 16.0);
    }
  }
  // Every node stays strictly between its neighbours along its row and its column.
  for (int j = 0; j < Columns; ++j)
  {
    for (int i = 0; i < Rows; ++i)
    {
      const auto id = static_cast<std::size_t>(grid.NodeId(j, i));
      if (j > 0 && j + 1 < Columns)
      {
        CHECK(t[id] > t[static_cast<std::size_t>(grid.NodeId(j - 1, i))]);
        CHECK(t[id] < t[static_cast<std::size_t>(grid.NodeId(j + 1, i))]);
      }
      if (i > 0)
      {
        CHECK(s[id] > s[static_cast<std::size_t>(grid.NodeId(j, i - 1))]);
      }
    }
  }
  // A grid with no poor cell is left alone.
  std::vector<double> t2, s2;
  LeafletGrid regular = MakeGrid(smooth, t2, s2);
  const std::vector<char> all(regular.Nodes.size(), 1);
  CHECK(mitral::RaiseSmallestAngles(regular, t2, s2, Columns, smooth, all, 16.0, 8) == 0);
}

void Ridge()
{
  // A tent on the cylinder, folded sharply along the column t = 12 (faces 3 mm out per column,
  // 72° to the cylinder). The node pushed beside the ridge may slide along its own face, but
  // not over the crest to the other one (its room ends at the crest's node).
  const mitral::SurfaceMap roof = Cylinder(3.0);
  std::vector<double> t, s;
  LeafletGrid grid = MakeGrid(roof, t, s);
  const auto pushed = static_cast<std::size_t>(grid.NodeId(11, 3));
  t[pushed] = 11.95;
  grid.Nodes[pushed] = roof(t[pushed], s[pushed]);
  const double before = mitral::WorstCellAngle(grid);
  const std::vector<char> active = mitral::NodesAroundPoorCells(grid, 16.0);
  mitral::RaiseSmallestAngles(grid, t, s, Columns, roof, active, 16.0, 32);
  std::cout << "ridge: worst cell " << before << " -> " << mitral::WorstCellAngle(grid)
            << " degrees; the pushed node at t = " << t[pushed] << "\n";
  CHECK(mitral::WorstCellAngle(grid) >= before);
  CHECK(t[pushed] < 12.0); // still on its own face
  for (std::size_t id = 0; id < grid.Nodes.size(); ++id)
  {
    // Nodes off the ridge stay off it: each on the face it started on.
    const double startT = static_cast<double>(static_cast<int>(id) / Rows);
    if (startT < 12.0)
    {
      CHECK(t[id] < 12.0);
    }
    else if (startT > 12.0)
    {
      CHECK(t[id] > 12.0);
    }
  }
}
}

int main()
{
  SmoothCylinder();
  Ridge();
  return mitraltest::Finish("TestGridRelaxation");
}
