// SPDX-License-Identifier: BSD-3-Clause
#include "GridRelaxation.h"

#include "MeshQuality.h"

#include <algorithm>
#include <cmath>

namespace mitral
{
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

int RelaxGrid(LeafletGrid& grid,
              std::vector<double>& t,
              std::vector<double>& s,
              double period,
              const SurfaceMap& surface,
              double targetAngle,
              int sweeps)
{
  const int columns = grid.Columns;
  const int rows = grid.Rows;
  if (rows < 3 || columns < 3)
  {
    return 0;
  }
  // Interior nodes within two cells of a poor cell.
  std::vector<char> active(grid.Nodes.size(), 0);
  int poor = 0;
  for (int j = 0; j < columns; ++j)
  {
    for (int i = 0; i + 1 < rows; ++i)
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
          if (row >= 0 && row <= rows - 1)
          {
            active[static_cast<std::size_t>(grid.NodeId(((j + dj) % columns + columns) % columns, row))] = 1;
          }
        }
      }
    }
  }
  if (poor == 0)
  {
    return 0;
  }
  const LeafletGrid before = grid;
  const std::vector<double> tBefore = t;
  const std::vector<double> sBefore = s;
  const double worstBefore = WorstCellAngle(grid);
  // Unwrapped circumferential parameter of node (j', i) seen from column j.
  auto tAt = [&](int j, int i, int from)
  {
    double value = t[static_cast<std::size_t>(grid.NodeId((j % columns + columns) % columns, i))];
    const double reference = t[static_cast<std::size_t>(grid.NodeId(from, i))];
    value -= period * std::round((value - reference) / period);
    return value;
  };
  int moved = 0;
  for (int sweep = 0; sweep < sweeps; ++sweep)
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
