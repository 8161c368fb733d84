// SPDX-License-Identifier: BSD-3-Clause
#include "LeafletSurface.h"

#include "GridRelaxation.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mitral
{
namespace
{
std::string Describe(const PointCloud& cloud, int column, int row)
{
  std::ostringstream out;
  out << "point " << column * cloud.Rows + row << " (column " << column << ", row " << row << ")";
  return out.str();
}
}

bool MakePointCloud(std::vector<Point3> points, int columns, PointCloud& cloud, std::string* error)
{
  auto fail = [&](const std::string& message)
  {
    if (error)
    {
      *error = message;
    }
    return false;
  };
  const std::size_t count = points.size();
  if (count == 0)
  {
    return fail("the point cloud is empty");
  }
  if (columns < MinimumCloudColumns)
  {
    return fail("CircumferentialPoints is " + std::to_string(columns) + "; at least " +
                std::to_string(MinimumCloudColumns) + " columns are needed");
  }
  if (count % static_cast<std::size_t>(columns) != 0)
  {
    return fail(
      "the cloud has " + std::to_string(count) +
      " points, which is not a multiple of CircumferentialPoints = " + std::to_string(columns));
  }
  const int rows = static_cast<int>(count / static_cast<std::size_t>(columns));
  if (rows < MinimumCloudRows)
  {
    return fail("the cloud has " + std::to_string(rows) + " points per column (" +
                std::to_string(count) + " / " + std::to_string(columns) + "); at least " +
                std::to_string(MinimumCloudRows) + " are needed");
  }
  cloud.Columns = columns;
  cloud.Rows = rows;
  cloud.Points = std::move(points);
  for (std::size_t k = 0; k < count; ++k)
  {
    if (!cloud.Points[k].allFinite())
    {
      std::ostringstream msg;
      msg << "point " << k << " has a non-finite coordinate (" << cloud.Points[k].transpose()
          << ")";
      return fail(msg.str());
    }
  }
  for (int c = 0; c < columns; ++c)
  {
    for (int r = 0; r < rows; ++r)
    {
      const Point3& p = cloud.Points[c * rows + r];
      if (r + 1 < rows && p == cloud.Points[c * rows + r + 1])
      {
        return fail("coincident consecutive points along a column: " + Describe(cloud, c, r) +
                    " and " + Describe(cloud, c, r + 1) + " (zero-length spline interval)");
      }
      const int next = (c + 1) % columns;
      if (p == cloud.Points[next * rows + r])
      {
        return fail("coincident consecutive points around the annulus: " + Describe(cloud, c, r) +
                    " and " + Describe(cloud, next, r) + " (zero-length spline interval)");
      }
    }
  }
  return true;
}

PointCloud SmoothPointCloud(const PointCloud& cloud, double smoothing)
{
  PointCloud smoothed = cloud;
  const int columns = cloud.Columns;
  const int rows = cloud.Rows;
  if (!(smoothing > 0.0) || columns < 3 || rows < 3)
  {
    return smoothed;
  }
  const int n = columns * rows;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(n) * 33);
  for (int k = 0; k < n; ++k)
  {
    entries.emplace_back(k, k, 1.0);
  }
  // (s / 4) · DᵀD for one third difference (a, b, c, d) with weights (−1, 3, −3, 1).
  auto addDifference = [&](int a, int b, int c, int d)
  {
    const int ids[4] = { a, b, c, d };
    const double w[4] = { -1.0, 3.0, -3.0, 1.0 };
    for (int x = 0; x < 4; ++x)
    {
      for (int y = 0; y < 4; ++y)
      {
        entries.emplace_back(ids[x], ids[y], 0.25 * smoothing * w[x] * w[y]);
      }
    }
  };
  for (int c = 0; c < columns; ++c)
  {
    for (int r = 0; r + 3 < rows; ++r)
    {
      addDifference(c * rows + r, c * rows + r + 1, c * rows + r + 2, c * rows + r + 3);
    }
  }
  for (int r = 0; r < rows; ++r)
  {
    for (int c = 0; c < columns; ++c)
    {
      addDifference(c * rows + r, ((c + 1) % columns) * rows + r,
                    ((c + 2) % columns) * rows + r, ((c + 3) % columns) * rows + r);
    }
  }
  Eigen::SparseMatrix<double> system(n, n);
  system.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
  Eigen::MatrixXd rhs(n, 3);
  for (int k = 0; k < n; ++k)
  {
    rhs.row(k) = cloud.Points[static_cast<std::size_t>(k)].transpose();
  }
  const Eigen::MatrixXd q = solver.solve(rhs);
  if (solver.info() == Eigen::Success && q.allFinite())
  {
    for (int k = 0; k < n; ++k)
    {
      smoothed.Points[static_cast<std::size_t>(k)] = q.row(k).transpose();
    }
  }
  return smoothed;
}

namespace
{
/// Cells whose best triangulation has a smaller angle than this are relaxed, in this many sweeps.
constexpr double RelaxationAngle = 16.0;
constexpr int RelaxationSweeps = 8;

/// The node rows run around the annulus through one point per traced column. Where a row climbs
/// the side of a narrow scallop, a step of 6 mm follows one of 2 mm; a chord-length spline then
/// overshoots and folds the surface, where a centripetal one follows the points.
constexpr CubicSpline::Parametrization RowParameters = CubicSpline::Parametrization::Centripetal;

/// Node spacing around the annulus grows as (column length)^HeightExponent: 1 would give every
/// cell the same width-to-height ratio; 3/4 keeps most of that while the free-edge nodes, where
/// the chordae insert, stay closer to evenly spaced.
constexpr double HeightExponent = 0.75;

/// Knot-index coordinates of @p count node columns, spaced so that each node column advances
/// by about the same fraction of the local column length (see the header).
std::vector<double> GradedColumnKnots(const std::vector<CubicSpline>& rows, int columns, int count)
{
  const int samplesPerInterval = std::max(8, (4 * count + columns - 1) / columns);
  const int stations = samplesPerInterval * columns;
  // A few rows, annulus and free edge included, are enough to measure lengths.
  const int rowCount = static_cast<int>(rows.size());
  const int probes = std::min(rowCount, 17);
  std::vector<int> probeRows(static_cast<std::size_t>(probes));
  for (int k = 0; k < probes; ++k)
  {
    probeRows[static_cast<std::size_t>(k)] =
      probes > 1 ? static_cast<int>(std::lround(static_cast<double>(k) * (rowCount - 1) / (probes - 1))) : 0;
  }
  std::vector<std::vector<Point3>> at(static_cast<std::size_t>(stations + 1),
                                      std::vector<Point3>(static_cast<std::size_t>(probes)));
  std::vector<double> height(static_cast<std::size_t>(stations + 1), 0.0);
  for (int m = 0; m <= stations; ++m)
  {
    const double t = static_cast<double>(m) / samplesPerInterval;
    auto& column = at[static_cast<std::size_t>(m)];
    for (int k = 0; k < probes; ++k)
    {
      column[static_cast<std::size_t>(k)] =
        rows[static_cast<std::size_t>(probeRows[static_cast<std::size_t>(k)])].EvaluateAt(t);
      if (k > 0)
      {
        height[static_cast<std::size_t>(m)] +=
          (column[static_cast<std::size_t>(k)] - column[static_cast<std::size_t>(k - 1)]).norm();
      }
    }
  }
  double meanHeight = 0.0;
  for (int m = 0; m < stations; ++m)
  {
    meanHeight += height[static_cast<std::size_t>(m)] / stations;
  }
  // Short columns are refined, but not without bound: below this floor they count as the floor.
  const double floor = std::max(0.15 * meanHeight, 1e-12);
  std::vector<double> cumulative(static_cast<std::size_t>(stations + 1), 0.0);
  for (int m = 0; m < stations; ++m)
  {
    double advance = 0.0;
    for (int k = 0; k < probes; ++k)
    {
      advance += (at[static_cast<std::size_t>(m + 1)][static_cast<std::size_t>(k)] -
                  at[static_cast<std::size_t>(m)][static_cast<std::size_t>(k)])
                   .norm();
    }
    advance /= probes;
    const double h =
      std::max(0.5 * (height[static_cast<std::size_t>(m)] + height[static_cast<std::size_t>(m + 1)]), floor);
    cumulative[static_cast<std::size_t>(m + 1)] =
      cumulative[static_cast<std::size_t>(m)] + std::max(advance, 1e-12) / std::pow(h, HeightExponent);
  }
  std::vector<double> knots(static_cast<std::size_t>(count), 0.0);
  const double total = cumulative.back();
  int m = 0;
  for (int j = 1; j < count; ++j)
  {
    const double wanted = total * j / count;
    while (m + 1 < stations && cumulative[static_cast<std::size_t>(m + 1)] < wanted)
    {
      ++m;
    }
    const double a = cumulative[static_cast<std::size_t>(m)];
    const double b = cumulative[static_cast<std::size_t>(m + 1)];
    const double f = b > a ? std::clamp((wanted - a) / (b - a), 0.0, 1.0) : 0.0;
    knots[static_cast<std::size_t>(j)] = (m + f) / samplesPerInterval;
  }
  return knots;
}
}

double LargestCellDistance(const LeafletGrid& grid,
                           const PointCloud& cloud,
                           const std::function<double(const Point3&, int, int)>& cellDistance)
{
  if (grid.ColumnKnots.size() != static_cast<std::size_t>(grid.Columns) || cloud.Columns <= 0 ||
      cloud.Rows < 2 || grid.Rows < 2)
  {
    return 0.0;
  }
  const int cellRows = grid.Rows - 1;
  const int rowWindow = cellRows / (cloud.Rows - 1) + 2;
  double worst = 0.0;
  std::vector<double> along(static_cast<std::size_t>(cloud.Rows));
  for (int c = 0; c < cloud.Columns; ++c)
  {
    // Node columns whose knot coordinate lies within one cloud interval of column c, and the
    // two around it however coarse the grid (the last at or before c, and the next).
    std::vector<int> window;
    int before = grid.Columns - 1;
    for (int j = 0; j < grid.Columns; ++j)
    {
      const double knot = grid.ColumnKnots[static_cast<std::size_t>(j)];
      before = knot <= c ? j : before;
      double d = std::fabs(knot - c);
      d = std::min(d, cloud.Columns - d);
      if (d <= 1.0 + 1e-9)
      {
        window.push_back(j);
        window.push_back((j + grid.Columns - 1) % grid.Columns);
      }
    }
    window.push_back(before);
    window.push_back((before + grid.Columns - 1) % grid.Columns);
    window.push_back((before + 1) % grid.Columns);
    std::sort(window.begin(), window.end());
    window.erase(std::unique(window.begin(), window.end()), window.end());
    // Each point's place along its column, by chord length and by index.
    along[0] = 0.0;
    for (int r = 1; r < cloud.Rows; ++r)
    {
      along[static_cast<std::size_t>(r)] =
        along[static_cast<std::size_t>(r - 1)] +
        (cloud.Points[static_cast<std::size_t>(c * cloud.Rows + r)] -
         cloud.Points[static_cast<std::size_t>(c * cloud.Rows + r - 1)])
          .norm();
    }
    for (int r = 0; r < cloud.Rows; ++r)
    {
      const double byLength = along.back() > 0.0 ? along[static_cast<std::size_t>(r)] / along.back() : 0.0;
      const double byIndex = static_cast<double>(r) / (cloud.Rows - 1);
      const int first = std::max(0, static_cast<int>(std::floor(std::min(byLength, byIndex) * cellRows)) - rowWindow);
      const int last = std::min(cellRows - 1, static_cast<int>(std::ceil(std::max(byLength, byIndex) * cellRows)) + rowWindow);
      const Point3& p = cloud.Points[static_cast<std::size_t>(c * cloud.Rows + r)];
      double best = HUGE_VAL;
      for (int j : window)
      {
        for (int i = first; i <= last; ++i)
        {
          best = std::min(best, cellDistance(p, j, i));
        }
      }
      if (std::isfinite(best))
      {
        worst = std::max(worst, best);
      }
    }
  }
  return worst;
}

double GridResidual(const LeafletGrid& grid, const PointCloud& cloud)
{
  return LargestCellDistance(grid, cloud, [&](const Point3& p, int j, int i) {
    const int next = (j + 1) % grid.Columns;
    const Point3& a = grid.Nodes[static_cast<std::size_t>(grid.NodeId(j, i))];
    const Point3& b = grid.Nodes[static_cast<std::size_t>(grid.NodeId(j, i + 1))];
    const Point3& q = grid.Nodes[static_cast<std::size_t>(grid.NodeId(next, i + 1))];
    const Point3& d = grid.Nodes[static_cast<std::size_t>(grid.NodeId(next, i))];
    return std::min({ PointTriangleDistance(p, a, b, q), PointTriangleDistance(p, a, q, d),
                      PointTriangleDistance(p, a, b, d), PointTriangleDistance(p, b, q, d) });
  });
}

bool FitLeafletSurface(const PointCloud& traced,
                       int circumferentialResolution,
                       int radialResolution,
                       const SurfaceOptions& options,
                       LeafletGrid& grid,
                       std::string* error,
                       const std::function<void(double)>& progress)
{
  if (circumferentialResolution < 3 || radialResolution < 2)
  {
    if (error)
    {
      *error = "the resolution " + std::to_string(circumferentialResolution) + " x " +
               std::to_string(radialResolution) + " is too small (at least 3 x 2 nodes)";
    }
    return false;
  }
  const PointCloud cloud = SmoothPointCloud(traced, options.Smoothing);
  const bool graded = options.Placement == NodePlacement::Graded;
  const int columns = cloud.Columns;
  const int rows = cloud.Rows;
  // Step 1: radial splines, one per input column.
  std::vector<std::vector<Point3>> radial(static_cast<std::size_t>(columns));
  CubicSpline spline;
  for (int c = 0; c < columns; ++c)
  {
    std::vector<Point3> knots(cloud.Points.begin() + c * rows,
                              cloud.Points.begin() + (c + 1) * rows);
    std::string why;
    if (!spline.Fit(knots, CubicSpline::Ends::Natural, &why))
    {
      if (error)
      {
        *error = "radial spline of column " + std::to_string(c) + ": " + why;
      }
      return false;
    }
    radial[static_cast<std::size_t>(c)] =
      graded ? spline.ResampleByLength(radialResolution) : spline.Resample(radialResolution);
  }
  if (progress)
  {
    progress(0.2);
  }
  // Step 2: periodic circumferential splines, one per node row.
  std::vector<CubicSpline> rings(static_cast<std::size_t>(radialResolution));
  std::vector<Point3> knots(static_cast<std::size_t>(columns));
  for (int i = 0; i < radialResolution; ++i)
  {
    for (int c = 0; c < columns; ++c)
    {
      knots[static_cast<std::size_t>(c)] = radial[static_cast<std::size_t>(c)][i];
    }
    std::string why;
    if (!rings[static_cast<std::size_t>(i)].Fit(
          knots, CubicSpline::Ends::Periodic, &why, RowParameters))
    {
      if (error)
      {
        *error = "circumferential spline of node row " + std::to_string(i) + ": " + why;
      }
      return false;
    }
  }
  grid.Columns = circumferentialResolution;
  grid.Rows = radialResolution;
  grid.ColumnKnots.assign(static_cast<std::size_t>(circumferentialResolution), 0.0);
  if (graded)
  {
    grid.ColumnKnots = GradedColumnKnots(rings, columns, circumferentialResolution);
  }
  else
  {
    for (int j = 0; j < circumferentialResolution; ++j)
    {
      grid.ColumnKnots[static_cast<std::size_t>(j)] =
        static_cast<double>(j) * columns / circumferentialResolution;
    }
  }
  if (progress)
  {
    progress(0.4);
  }
  grid.Nodes.assign(static_cast<std::size_t>(circumferentialResolution) * radialResolution,
                    Point3::Zero());
  for (int i = 0; i < radialResolution; ++i)
  {
    const CubicSpline& ring = rings[static_cast<std::size_t>(i)];
    if (graded)
    {
      for (int j = 0; j < circumferentialResolution; ++j)
      {
        grid.Nodes[static_cast<std::size_t>(grid.NodeId(j, i))] =
          ring.EvaluateAt(grid.ColumnKnots[static_cast<std::size_t>(j)]);
      }
    }
    else
    {
      const std::vector<Point3> samples = ring.Resample(circumferentialResolution);
      for (int j = 0; j < circumferentialResolution; ++j)
      {
        grid.Nodes[static_cast<std::size_t>(grid.NodeId(j, i))] = samples[static_cast<std::size_t>(j)];
      }
    }
    if (progress && (i % 16 == 0))
    {
      progress(0.4 + 0.5 * (i + 1) / radialResolution);
    }
  }
  if (graded)
  {
    // A light optimisation where cells are still poorly shaped (see GridRelaxation.h).
    std::vector<CubicSpline> columnSplines(static_cast<std::size_t>(columns));
    for (int c = 0; c < columns; ++c)
    {
      std::vector<Point3> column(cloud.Points.begin() + c * rows, cloud.Points.begin() + (c + 1) * rows);
      columnSplines[static_cast<std::size_t>(c)].Fit(column, CubicSpline::Ends::Natural);
    }
    std::vector<Point3> across(static_cast<std::size_t>(columns));
    CubicSpline ring;
    const SurfaceMap surface = [&](double t, double s)
    {
      for (int c = 0; c < columns; ++c)
      {
        const CubicSpline& column = columnSplines[static_cast<std::size_t>(c)];
        across[static_cast<std::size_t>(c)] = column.EvaluateAtLength(s * column.GetChordLength());
      }
      ring.Fit(across, CubicSpline::Ends::Periodic, nullptr, RowParameters);
      return ring.EvaluateAt(t);
    };
    std::vector<double> t(grid.Nodes.size());
    std::vector<double> fraction(grid.Nodes.size());
    for (int j = 0; j < circumferentialResolution; ++j)
    {
      for (int i = 0; i < radialResolution; ++i)
      {
        t[static_cast<std::size_t>(grid.NodeId(j, i))] = grid.ColumnKnots[static_cast<std::size_t>(j)];
        fraction[static_cast<std::size_t>(grid.NodeId(j, i))] =
          static_cast<double>(i) / (radialResolution - 1);
      }
    }
    // Relaxing may pull nodes off a sharp feature (a tall, narrow scallop): keep it only if the
    // facets stay as close to the traced points as before, within 0.05 mm.
    if (WorstCellAngle(grid) < RelaxationAngle)
    {
      const LeafletGrid unrelaxed = grid;
      const std::vector<double> tUnrelaxed = t, fractionUnrelaxed = fraction;
      const double residualBefore = GridResidual(grid, cloud);
      if (RelaxGrid(grid, t, fraction, columns, surface, RelaxationAngle, RelaxationSweeps) > 0 &&
          GridResidual(grid, cloud) > residualBefore + 0.05)
      {
        // Averaging pulled the facets off a sharp feature: raise the smallest angles alone,
        // which moves only the nodes that must move, and no farther than they must.
        grid = unrelaxed;
        t = tUnrelaxed;
        fraction = fractionUnrelaxed;
        if (RelaxGrid(
              grid, t, fraction, columns, surface, RelaxationAngle, RelaxationSweeps, false) > 0 &&
            GridResidual(grid, cloud) > residualBefore + 0.05)
        {
          grid = unrelaxed;
        }
      }
    }
  }
  if (progress)
  {
    progress(1.0);
  }
  return true;
}
}
