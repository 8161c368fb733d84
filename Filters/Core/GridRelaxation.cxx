// SPDX-License-Identifier: BSD-3-Clause
#include "GridRelaxation.h"

#include "MeshQuality.h"

#include <algorithm>
#include <cmath>

namespace mitral
{
namespace
{
/// RaiseSmallestAngles' passes, per averaging sweep asked for (each pass moves a node by a
/// fraction of its room; passes end early once none helps).
constexpr int RaiseSweeps = 4;
}

double SplitMinimumAngle(const Point3& a, const Point3& b, const Point3& c, const Point3& d)
{
  const Point3 first[3] = { a, b, c };
  const Point3 second[3] = { a, c, d };
  return std::min(MinimumAngleDegrees(first, 3), MinimumAngleDegrees(second, 3));
}

double WorstCellAngle(const LeafletGrid& grid)
{
  double worst = 180.0;
  for (int j = 0; j < grid.Columns; ++j)
  {
    for (int i = 0; i + 1 < grid.Rows; ++i)
    {
      worst = std::min(worst, CellMinimumAngle(grid, j, i));
    }
  }
  return worst;
}

double CellMinimumAngle(const LeafletGrid& grid, int j, int i)
{
  const int next = (j + 1) % grid.Columns;
  const Point3& a = grid.Nodes[static_cast<std::size_t>(grid.NodeId(j, i))];
  const Point3& b = grid.Nodes[static_cast<std::size_t>(grid.NodeId(j, i + 1))];
  const Point3& c = grid.Nodes[static_cast<std::size_t>(grid.NodeId(next, i + 1))];
  const Point3& d = grid.Nodes[static_cast<std::size_t>(grid.NodeId(next, i))];
  return std::max(SplitMinimumAngle(a, b, c, d), SplitMinimumAngle(b, c, d, a));
}

namespace
{
/// Unit normal of cell (j, i) (the cross product of its diagonals).
Point3 CellNormal(const LeafletGrid& grid, int j, int i)
{
  const int next = (j + 1) % grid.Columns;
  const Point3 d1 = grid.Nodes[static_cast<std::size_t>(grid.NodeId(next, i + 1))] -
                    grid.Nodes[static_cast<std::size_t>(grid.NodeId(j, i))];
  const Point3 d2 = grid.Nodes[static_cast<std::size_t>(grid.NodeId(j, i + 1))] -
                    grid.Nodes[static_cast<std::size_t>(grid.NodeId(next, i))];
  const Point3 n = d1.cross(d2);
  const double length = n.norm();
  return length > 0.0 ? Point3(n / length) : Point3::Zero();
}

/// Circumferential parameter of node (j, i) (j taken around the grid), unwrapped to within half
/// a period of column @p from's on the same row.
double UnwrappedT(const LeafletGrid& grid,
                  const std::vector<double>& t,
                  double period,
                  int j,
                  int i,
                  int from)
{
  const int columns = grid.Columns;
  double value = t[static_cast<std::size_t>(grid.NodeId((j % columns + columns) % columns, i))];
  const double reference = t[static_cast<std::size_t>(grid.NodeId(from, i))];
  value -= period * std::round((value - reference) / period);
  return value;
}

/// A trial move may turn none of the node's cells by more than this (degrees). Moving along a
/// smooth surface keeps the cells tangent to it; one that turns further has been carried onto a
/// fold of the spline surface between noisy traced points (or over a crease), where the mesh
/// would fold too.
constexpr double LargestCellTurn = 30.0;
const double TurnCosine = std::cos(LargestCellTurn * Pi / 180.0);

/// Smallest CellMinimumAngle of the (up to four) cells around node (j, i); with @p normals, the
/// cells' unit normals too (@p count of them).
double AngleAroundNode(const LeafletGrid& grid,
                       int j,
                       int i,
                       Point3* normals = nullptr,
                       int* count = nullptr)
{
  double worst = 180.0;
  int k = 0;
  for (int dj = -1; dj <= 0; ++dj)
  {
    for (int di = -1; di <= 0; ++di)
    {
      const int row = i + di;
      if (row >= 0 && row + 1 < grid.Rows)
      {
        const int column = (j + dj + grid.Columns) % grid.Columns;
        worst = std::min(worst, CellMinimumAngle(grid, column, row));
        if (normals)
        {
          normals[k] = CellNormal(grid, column, row);
        }
        ++k;
      }
    }
  }
  if (count)
  {
    *count = k;
  }
  return worst;
}

}

int RaiseSmallestAngles(LeafletGrid& grid,
                        std::vector<double>& t,
                        std::vector<double>& s,
                        double period,
                        const SurfaceMap& surface,
                        const std::vector<char>& active,
                        double targetAngle,
                        int sweeps)
{
  const int columns = grid.Columns;
  const int rows = grid.Rows;
  auto tAt = [&](int j, int i, int from) { return UnwrappedT(grid, t, period, j, i, from); };
  // Trial steps: fractions of the room between the neighbours, in 8 directions.
  constexpr double Fractions[] = { 0.25, 0.125, 0.0625, 0.03125 };
  constexpr int Directions[8][2] = { { 1, 0 }, { -1, 0 }, { 0, 1 },  { 0, -1 },
                                     { 1, 1 }, { 1, -1 }, { -1, 1 }, { -1, -1 } };
  int moved = 0;
  std::vector<char> counted(grid.Nodes.size(), 0);
  for (int sweep = 0; sweep < sweeps; ++sweep)
  {
    bool improved = false;
    for (int j = 0; j < columns; ++j)
    {
      for (int i = 0; i < rows; ++i)
      {
        const auto id = static_cast<std::size_t>(grid.NodeId(j, i));
        if (!active[id])
        {
          continue;
        }
        const bool edgeRow = i == 0 || i == rows - 1; // slides along its own curve only
        const double tLow = tAt(j - 1, i, j), tHigh = tAt(j + 1, i, j);
        const double sLow = edgeRow ? s[id] : s[static_cast<std::size_t>(grid.NodeId(j, i - 1))];
        const double sHigh = edgeRow ? s[id] : s[static_cast<std::size_t>(grid.NodeId(j, i + 1))];
        double best = AngleAroundNode(grid, j, i);
        if (best >= targetAngle)
        {
          continue; // its cells are good enough: it stays
        }
        Point3 normals[4];
        AngleAroundNode(grid, j, i, normals);
        const double t0 = t[id], s0 = s[id];
        const Point3 p0 = grid.Nodes[id];
        double bestT = t0, bestS = s0;
        Point3 bestP = p0;
        for (double fraction : Fractions)
        {
          for (const auto& d : Directions)
          {
            if (edgeRow && d[1] != 0)
            {
              continue;
            }
            // Within the middle 80 % of the room between the neighbours: no cell inverts in
            // the parameters.
            const double tTry = std::clamp(t0 + d[0] * fraction * (tHigh - tLow),
                                           tLow + 0.1 * (tHigh - tLow),
                                           tHigh - 0.1 * (tHigh - tLow));
            const double sTry = edgeRow ? s0
                                        : std::clamp(s0 + d[1] * fraction * (sHigh - sLow),
                                                     sLow + 0.1 * (sHigh - sLow),
                                                     sHigh - 0.1 * (sHigh - sLow));
            const Point3 q = surface(tTry, sTry);
            if (!q.allFinite())
            {
              continue;
            }
            grid.Nodes[id] = q;
            Point3 after[4];
            int cells = 0;
            const double angle = AngleAroundNode(grid, j, i, after, &cells);
            bool turned = false;
            for (int k = 0; k < cells; ++k)
            {
              turned = turned || after[k].dot(normals[k]) < TurnCosine;
            }
            if (!turned && angle > best + 1e-9)
            {
              best = angle;
              bestT = tTry;
              bestS = sTry;
              bestP = q;
            }
          }
          if (bestT != t0 || bestS != s0)
          {
            break; // the largest step that helped
          }
        }
        grid.Nodes[id] = bestP;
        if (bestT != t0 || bestS != s0)
        {
          t[id] = bestT;
          s[id] = bestS;
          improved = true;
          if (!counted[id])
          {
            counted[id] = 1;
            ++moved;
          }
        }
      }
    }
    if (!improved)
    {
      break;
    }
  }
  return moved;
}

std::vector<char> NodesAroundPoorCells(const LeafletGrid& grid, double targetAngle, int* poorCells)
{
  std::vector<char> around(grid.Nodes.size(), 0);
  int poor = 0;
  for (int j = 0; j < grid.Columns; ++j)
  {
    for (int i = 0; i + 1 < grid.Rows; ++i)
    {
      if (CellMinimumAngle(grid, j, i) >= targetAngle)
      {
        continue;
      }
      ++poor;
      for (int dj = -2; dj <= 3; ++dj)
      {
        for (int di = -2; di <= 3; ++di)
        {
          const int row = i + di;
          if (row >= 0 && row < grid.Rows)
          {
            const int column = ((j + dj) % grid.Columns + grid.Columns) % grid.Columns;
            around[static_cast<std::size_t>(grid.NodeId(column, row))] = 1;
          }
        }
      }
    }
  }
  if (poorCells)
  {
    *poorCells = poor;
  }
  return around;
}

int RelaxGrid(LeafletGrid& grid,
              std::vector<double>& t,
              std::vector<double>& s,
              double period,
              const SurfaceMap& surface,
              double targetAngle,
              int sweeps,
              bool averageFirst)
{
  const int columns = grid.Columns;
  const int rows = grid.Rows;
  if (rows < 3 || columns < 3)
  {
    return 0;
  }
  int poor = 0;
  const std::vector<char> active = NodesAroundPoorCells(grid, targetAngle, &poor);
  if (poor == 0)
  {
    return 0;
  }
  const LeafletGrid before = grid;
  const std::vector<double> tBefore = t;
  const std::vector<double> sBefore = s;
  const double worstBefore = WorstCellAngle(grid);
  auto tAt = [&](int j, int i, int from) { return UnwrappedT(grid, t, period, j, i, from); };
  int moved = 0;
  for (int sweep = 0; averageFirst && sweep < sweeps; ++sweep)
  {
    for (int j = 0; j < columns; ++j)
    {
      for (int i = 0; i < rows; ++i)
      {
        const auto id = static_cast<std::size_t>(grid.NodeId(j, i));
        if (!active[id])
        {
          continue;
        }
        if (i == 0 || i == rows - 1)
        {
          // Annulus and free-edge nodes slide along their own curve only.
          const Point3 along =
            0.5 * (grid.Nodes[static_cast<std::size_t>(grid.NodeId((j + 1) % columns, i))] +
                   grid.Nodes[static_cast<std::size_t>(grid.NodeId((j + columns - 1) % columns, i))]);
          const double t0 = t[id];
          constexpr double step = 1e-4;
          const Point3 dt = (surface(t0 + step, s[id]) - surface(t0 - step, s[id])) / (2.0 * step);
          if (!(dt.squaredNorm() > 1e-18))
          {
            continue;
          }
          const double tLow = tAt(j - 1, i, j);
          const double tHigh = tAt(j + 1, i, j);
          const double tNew = std::clamp(t0 + 0.5 * dt.dot(along - grid.Nodes[id]) / dt.squaredNorm(),
                                         tLow + 0.1 * (t0 - tLow), tHigh - 0.1 * (tHigh - t0));
          const Point3 q = surface(tNew, s[id]);
          if (q.allFinite())
          {
            t[id] = tNew;
            grid.Nodes[id] = q;
            moved += sweep == 0;
          }
          continue;
        }
        const Point3 target =
          0.25 * (grid.Nodes[static_cast<std::size_t>(grid.NodeId((j + 1) % columns, i))] +
                  grid.Nodes[static_cast<std::size_t>(grid.NodeId((j + columns - 1) % columns, i))] +
                  grid.Nodes[static_cast<std::size_t>(grid.NodeId(j, i + 1))] +
                  grid.Nodes[static_cast<std::size_t>(grid.NodeId(j, i - 1))]);
        const double t0 = t[id];
        const double s0 = s[id];
        const Point3 p = grid.Nodes[id];
        constexpr double step = 1e-4;
        const Point3 dt = (surface(t0 + step, s0) - surface(t0 - step, s0)) / (2.0 * step);
        const Point3 ds = (surface(t0, s0 + step) - surface(t0, s0 - step)) / (2.0 * step);
        Eigen::Matrix2d normal;
        normal << dt.dot(dt), dt.dot(ds), ds.dot(dt), ds.dot(ds);
        const Eigen::Vector2d rhs(dt.dot(target - p), ds.dot(target - p));
        if (!(std::fabs(normal.determinant()) > 1e-18))
        {
          continue;
        }
        const Eigen::Vector2d delta = 0.5 * normal.inverse() * rhs;
        // Stay strictly between the neighbours in both parameters.
        const double tLow = tAt(j - 1, i, j);
        const double tHigh = tAt(j + 1, i, j);
        const double sLow = s[static_cast<std::size_t>(grid.NodeId(j, i - 1))];
        const double sHigh = s[static_cast<std::size_t>(grid.NodeId(j, i + 1))];
        const double tNew = std::clamp(t0 + delta[0], tLow + 0.1 * (t0 - tLow), tHigh - 0.1 * (tHigh - t0));
        const double sNew = std::clamp(s0 + delta[1], sLow + 0.1 * (s0 - sLow), sHigh - 0.1 * (sHigh - s0));
        const Point3 q = surface(tNew, sNew);
        if (!q.allFinite())
        {
          continue;
        }
        t[id] = tNew;
        s[id] = sNew;
        grid.Nodes[id] = q;
        moved += sweep == 0;
      }
    }
  }
  if (WorstCellAngle(grid) < targetAngle)
  {
    moved +=
      RaiseSmallestAngles(grid, t, s, period, surface, active, targetAngle, RaiseSweeps * sweeps);
  }
  if (WorstCellAngle(grid) <= worstBefore)
  {
    grid = before;
    t = tBefore;
    s = sBefore;
    return 0;
  }
  return moved;
}
}
