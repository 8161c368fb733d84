// SPDX-License-Identifier: BSD-3-Clause
#include "SurfaceColumns.h"

#include "AnnulusCurve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

namespace mitral
{
namespace
{
constexpr int AngleSamples = 360;        ///< paths cut to find column 0 and the coaptation line
constexpr int SmoothingSamples = 5;      ///< path lengths are averaged over ±5 samples (±5°)
constexpr double LongPathFraction = 0.9; ///< column 0: the arc of paths this close to the longest
constexpr double ValleyRiseFraction = 0.05; ///< a valley's depth, of the mean annulus radius
constexpr double TraceStepFraction = 0.03;  ///< valley-tracing step, of the mean annulus radius
/// Boundary edges farther than this (of the mean annulus radius) from the annulus curve are the
/// free edge.
constexpr double FreeEdgeFraction = 0.1;
/// A column whose cut passes farther than this fraction of the mean radius beside its end on the
/// covering leaflet's free edge goes the shortest way over the surface instead.
constexpr double ShortcutFraction = 0.05;

bool Fail(std::string* error, const std::string& message)
{
  if (error)
  {
    *error = message;
  }
  return false;
}

std::string Describe(const Point3& p)
{
  std::ostringstream out;
  out.precision(4);
  out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return out.str();
}

std::string Degrees(double radians)
{
  std::ostringstream out;
  out.precision(4);
  out << radians * DegreesPerRadian;
  return out.str();
}

/// Distance from @p p to the closed annulus loop.
double DistanceToLoop(const AnnulusCurve& annulus, const Point3& p)
{
  double nearest = std::numeric_limits<double>::infinity();
  const std::size_t n = annulus.Loop.size();
  for (std::size_t k = 0; k < n; ++k)
  {
    nearest = std::min(nearest, SegmentDistance(p, annulus.Loop[k], annulus.Loop[(k + 1) % n]));
  }
  return nearest;
}

/// A free-edge chain: boundary nodes in order along the boundary, and whether it closes.
struct Chain
{
  std::vector<Point3> Points;
  bool Closed = false;
};

/// The surface's free edge: its boundary edges that lie away from the annulus curve (farther than
/// FreeEdgeFraction of the mean radius), chained in order along the boundary.
std::vector<Chain> FreeEdgeChains(const SurfaceMesh& mesh, const AnnulusCurve& annulus)
{
  const double tolerance = FreeEdgeFraction * annulus.MeanRadius;
  const std::vector<Point3>& nodes = mesh.GetNodes();
  std::vector<std::vector<int>> neighbours(nodes.size());
  for (int e : mesh.GetBoundaryEdges())
  {
    const auto& edge = mesh.GetEdges()[static_cast<std::size_t>(e)];
    const Point3& a = nodes[static_cast<std::size_t>(edge[0])];
    const Point3& b = nodes[static_cast<std::size_t>(edge[1])];
    if (DistanceToLoop(annulus, 0.5 * (a + b)) > tolerance)
    {
      neighbours[static_cast<std::size_t>(edge[0])].push_back(edge[1]);
      neighbours[static_cast<std::size_t>(edge[1])].push_back(edge[0]);
    }
  }
  std::vector<Chain> chains;
  std::vector<bool> used(nodes.size(), false);
  // Open chains start at a node with one free-edge neighbour; what is left are closed loops.
  for (int pass = 0; pass < 2; ++pass)
  {
    for (std::size_t v = 0; v < nodes.size(); ++v)
    {
      const std::size_t degree = neighbours[v].size();
      if (used[v] || degree == 0 || (pass == 0 && degree != 1))
      {
        continue;
      }
      Chain chain;
      int previous = -1;
      int current = static_cast<int>(v);
      while (current >= 0 && !used[static_cast<std::size_t>(current)])
      {
        used[static_cast<std::size_t>(current)] = true;
        chain.Points.push_back(nodes[static_cast<std::size_t>(current)]);
        int next = -1;
        for (int w : neighbours[static_cast<std::size_t>(current)])
        {
          if (w != previous && !used[static_cast<std::size_t>(w)])
          {
            next = w;
            break;
          }
        }
        previous = current;
        current = next;
      }
      chain.Closed = pass == 1;
      if (chain.Points.size() >= 2)
      {
        chains.push_back(std::move(chain));
      }
    }
  }
  return chains;
}

/// Distance from @p p to an open polyline, and the arc length of its nearest point.
double PolylineDistance(const std::vector<Point3>& line, const Point3& p, double* at = nullptr)
{
  double best = std::numeric_limits<double>::infinity();
  double length = 0.0;
  for (std::size_t k = 0; k + 1 < line.size(); ++k)
  {
    const Point3 ab = line[k + 1] - line[k];
    const double piece = ab.norm();
    const double t =
      piece > 0.0 ? std::clamp((p - line[k]).dot(ab) / (piece * piece), 0.0, 1.0) : 0.0;
    const double d = (line[k] + t * ab - p).norm();
    if (d < best)
    {
      best = d;
      if (at)
      {
        *at = length + t * piece;
      }
    }
    length += piece;
  }
  return best;
}

/// The paths of one valve: planes through the axis, and planes toward a point of the
/// coaptation line once it is known.
class ColumnSolver
{
public:
  ColumnSolver(const SurfaceMesh& mesh, const AnnulusCurve& annulus)
    : Mesh(mesh)
    , Valve(annulus)
    , Cutter(mesh, annulus.Normal, annulus.Centre, ValleyRiseFraction * annulus.MeanRadius)
    , FreeEdge(FreeEdgeChains(mesh, annulus))
  {
  }

  /// Whether the surface has a free edge (boundary away from the annulus): the leaflets end
  /// there, and no valley is looked for.
  bool HasFreeEdge() const { return !this->FreeEdge.empty(); }

  /// The path in the plane through the axis at @p theta (not found when the annulus has no
  /// point there or the plane misses the surface boundary).
  SurfacePath AxisPath(double theta)
  {
    const std::optional<Point3> start = this->Valve.At(theta);
    if (!start)
    {
      return SurfacePath();
    }
    const Point3 normal = this->Valve.Normal.cross(this->Valve.Direction(theta)).normalized();
    return this->Cutter.Follow(this->Valve.Centre, normal, *start, !this->HasFreeEdge());
  }

  /// The path at @p theta toward its point of the coaptation line; @p miss is how far it passes
  /// from that point.
  SurfacePath ColumnPath(double theta, bool& matched, double& miss)
  {
    matched = false;
    miss = 0.0;
    if (this->Line.empty())
    {
      return this->AxisPath(theta);
    }
    const std::optional<Point3> start = this->Valve.At(theta);
    if (!start)
    {
      return SurfacePath();
    }
    const Point3 target = this->Target(theta, matched);
    if (this->OwnFreeEdge && !matched)
    {
      // The other leaflet ends on its own free edge, beside the line.
      return this->AxisPath(theta);
    }
    const Point3 normal = this->Valve.Normal.cross(target - *start);
    if (normal.norm() < 1e-9 * this->Valve.MeanRadius)
    {
      return this->AxisPath(theta);
    }
    SurfacePath path = this->Cutter.Follow(*start, normal.normalized(), *start, false);
    if (path.Found)
    {
      // Cut short at its closest approach to its end. On a leaflet that ends on its own free
      // edge every column ends exactly at its end there, so that the ends keep their order.
      const Point3 last = path.Points.back();
      miss = TruncateAt(path.Points, target);
      if (path.End == ColumnEnd::Loop ||
          (path.Points.back() - last).norm() > 1e-3 * this->Valve.MeanRadius)
      {
        path.End = ColumnEnd::Coaptation; // cut short at the line, where the leaflets meet
      }
      if (this->OwnFreeEdge && miss > ShortcutFraction * this->Valve.MeanRadius)
      {
        // The cut passes well beside its end on the free edge: next to a commissure the
        // covering leaflet's free edge runs almost along the planes. The column takes the
        // shortest way over the surface from the annulus to its end instead.
        path.Points = ShortestSurfacePath(this->Mesh, *start, target);
        path.End = ColumnEnd::FreeEdge;
        miss = 0.0;
      }
      else if (this->OwnFreeEdge && miss > 1e-6 * this->Valve.MeanRadius)
      {
        // The cut passes beside its end on the free edge (next to a commissure's tip, where the
        // sheet curls): the column goes on straight from its closest approach to that end.
        path.Points.push_back(target);
        path.End = ColumnEnd::FreeEdge;
      }
    }
    return path;
  }

  /// Builds the coaptation line from the paths at AngleSamples angles when exactly one arc of
  /// them crosses the axis; returns what to warn about (empty when fine).
  std::string BuildCoaptationLine(const std::vector<SurfacePath>& paths)
  {
    const int n = AngleSamples;
    std::vector<bool> crossing(n, false);
    int crossingCount = 0;
    for (int k = 0; k < n; ++k)
    {
      const SurfacePath& path = paths[static_cast<std::size_t>(k)];
      crossing[k] =
        path.Found &&
        (path.Points.back() - this->Valve.Centre).dot(this->Valve.Direction(2.0 * Pi * k / n)) <
          0.0;
      crossingCount += crossing[k] ? 1 : 0;
    }
    int runs = 0;
    int runStart = 0;
    for (int k = 0; k < n; ++k)
    {
      if (crossing[k] && !crossing[static_cast<std::size_t>((k + n - 1) % n)])
      {
        ++runs;
        runStart = k;
      }
    }
    if (crossingCount == 0)
    {
      return std::string();
    }
    if (crossingCount == n)
    {
      return "every path crosses the valve axis before it ends; the columns follow the planes "
             "through the axis";
    }
    if (runs > 1)
    {
      return "the leaflet paths cross the valve axis in " + std::to_string(runs) +
             " separate arcs; the columns follow the planes through the axis";
    }
    int runLength = 0;
    while (crossing[static_cast<std::size_t>((runStart + runLength) % n)])
    {
      ++runLength;
    }
    // Ends of the direct paths, from the end of the crossing arc around to its start.
    std::vector<Point3> direct;
    std::vector<ColumnEnd> kinds;
    for (int j = runStart + runLength; j < runStart + n; ++j)
    {
      const SurfacePath& path = paths[static_cast<std::size_t>(j % n)];
      if (path.Found)
      {
        direct.push_back(path.Points.back());
        kinds.push_back(path.End);
      }
    }
    if (direct.size() < 3)
    {
      return "too few paths end before the valve axis to find the coaptation line; the columns "
             "follow the planes through the axis";
    }
    const long valleys = std::count(kinds.begin(), kinds.end(), ColumnEnd::Coaptation);
    std::vector<Point3> line;
    const SurfacePath& middlePath =
      paths[static_cast<std::size_t>((runStart + runLength / 2) % n)];
    if (this->HasFreeEdge() && middlePath.Found && middlePath.End == ColumnEnd::FreeEdge)
    {
      // The leaflets end at a free edge (a single sheet, or leaflets that only lie close): the
      // line is the free edge of the leaflet that covers the axis, where its middle path ends.
      line = this->CoveringFreeEdge(middlePath.Points.back(),
                                    2.0 * Pi * (runStart + runLength) / n,
                                    2.0 * Pi * runStart / n);
      this->OwnFreeEdge = !line.empty();
    }
    if (!line.empty())
    {
      // Found above.
    }
    else if (2 * valleys <= static_cast<long>(kinds.size()))
    {
      // Separate or joined surfaces: the direct paths end on the coaptation line itself, and
      // the commissures lie where the paths start to cross the axis.
      const std::optional<Point3> first = this->Valve.At(this->Transition(
        2.0 * Pi * (runStart + runLength - 1) / n, 2.0 * Pi * (runStart + runLength) / n));
      const std::optional<Point3> last =
        this->Valve.At(this->Transition(2.0 * Pi * runStart / n, 2.0 * Pi * (runStart - 1) / n));
      if (first)
      {
        line.push_back(*first);
      }
      line.insert(line.end(), direct.begin(), direct.end());
      if (last)
      {
        line.push_back(*last);
      }
    }
    else
    {
      // One merged surface: trace the valley from its deepest point to both commissures.
      std::size_t seed = 0;
      for (std::size_t k = 0; k < direct.size(); ++k)
      {
        if (kinds[k] == ColumnEnd::Coaptation &&
            (kinds[seed] != ColumnEnd::Coaptation ||
             this->Cutter.Height(direct[k]) < this->Cutter.Height(direct[seed])))
        {
          seed = k;
        }
      }
      const std::size_t ahead = std::min(seed + SmoothingSamples, direct.size() - 1);
      const std::size_t behind = seed >= SmoothingSamples ? seed - SmoothingSamples : 0;
      const Point3 along = direct[ahead] - direct[behind];
      if (along.norm() < 1e-9 * this->Valve.MeanRadius)
      {
        return "the coaptation valley has no direction at its deepest point; the columns follow "
               "the planes through the axis";
      }
      std::vector<Point3> backward = this->TraceValley(direct[seed], -along.normalized());
      const std::vector<Point3> forward = this->TraceValley(direct[seed], along.normalized());
      line.assign(backward.rbegin(), backward.rend());
      line.push_back(direct[seed]);
      line.insert(line.end(), forward.begin(), forward.end());
    }
    // The commissures: the line's ends; the crossing arc must lie between them.
    this->FirstCommissure = this->Valve.AngleOf(line.front());
    this->SecondCommissure = this->Valve.AngleOf(line.back());
    const double runMiddle = 2.0 * Pi * (runStart + 0.5 * runLength) / n;
    const double span = WrapTwoPi(this->FirstCommissure - this->SecondCommissure);
    if (!(WrapTwoPi(runMiddle - this->SecondCommissure) < span) || PolylineLength(line) <= 0.0)
    {
      return "the coaptation line found does not bound the leaflet that covers the valve axis; "
             "the columns follow the planes through the axis";
    }
    this->Line = std::move(line);
    this->LineLength = PolylineLength(this->Line);
    return std::string();
  }

  const std::vector<Point3>& GetLine() const { return this->Line; }

private:
  /// The free edge of the leaflet whose middle path ends at @p end, from the commissure nearer
  /// the angle @p first to the one nearer @p second: the free-edge chain through @p end, and on
  /// a closed chain (one sheet, both leaflets' free edges joined at the commissures) its arc
  /// through @p end between the chain's two points farthest apart.
  std::vector<Point3> CoveringFreeEdge(const Point3& end, double first, double second) const
  {
    const Chain* nearest = nullptr;
    double distance = std::numeric_limits<double>::infinity();
    for (const Chain& chain : this->FreeEdge)
    {
      std::vector<Point3> points = chain.Points;
      if (chain.Closed)
      {
        points.push_back(points.front());
      }
      const double d = PolylineDistance(points, end);
      if (d < distance)
      {
        distance = d;
        nearest = &chain;
      }
    }
    if (!nearest || !nearest->Closed || distance > 1e-6 * this->Valve.MeanRadius)
    {
      return std::vector<Point3>();
    }
    // Only a closed free edge (one sheet) is taken; leaflets whose free edges run into the
    // annulus end on each other's ends as before.
    std::vector<Point3> line = nearest->Points;
    {
      const std::size_t count = line.size();
      std::size_t a = 0;
      std::size_t b = 0;
      double widest = -1.0;
      for (std::size_t i = 0; i < count; ++i)
      {
        for (std::size_t j = i + 1; j < count; ++j)
        {
          const double d = (line[i] - line[j]).squaredNorm();
          if (d > widest)
          {
            widest = d;
            a = i;
            b = j;
          }
        }
      }
      std::vector<Point3> inner(line.begin() + static_cast<long>(a),
                                line.begin() + static_cast<long>(b) + 1);
      std::vector<Point3> outer(line.begin() + static_cast<long>(b), line.end());
      outer.insert(outer.end(), line.begin(), line.begin() + static_cast<long>(a) + 1);
      line = PolylineDistance(inner, end) <= PolylineDistance(outer, end) ? inner : outer;
    }
    const auto gap = [this](const Point3& p, double theta)
    { return std::fabs(std::remainder(this->Valve.AngleOf(p) - theta, 2.0 * Pi)); };
    if (gap(line.front(), first) + gap(line.back(), second) >
        gap(line.back(), first) + gap(line.front(), second))
    {
      std::reverse(line.begin(), line.end());
    }
    return line;
  }

  bool CrossesAxis(double theta)
  {
    const SurfacePath path = this->AxisPath(theta);
    return path.Found &&
           (path.Points.back() - this->Valve.Centre).dot(this->Valve.Direction(theta)) < 0.0;
  }

  /// The angle between @p crossing (whose path crosses the axis) and @p direct (whose path does
  /// not) where that changes, by bisection.
  double Transition(double crossing, double direct)
  {
    for (int k = 0; k < 12; ++k)
    {
      const double middle = 0.5 * (crossing + direct);
      (this->CrossesAxis(middle) ? crossing : direct) = middle;
    }
    return 0.5 * (crossing + direct);
  }

  /// The column's end on the coaptation line; @p matched for the leaflet covering the axis.
  Point3 Target(double theta, bool& matched) const
  {
    const double span = WrapTwoPi(this->FirstCommissure - this->SecondCommissure);
    const double along = WrapTwoPi(theta - this->SecondCommissure);
    matched = along < span;
    if (matched)
    {
      return PointAtLength(this->Line, (1.0 - along / span) * this->LineLength);
    }
    // The other leaflet: where the plane through the axis at theta meets the line.
    const Point3 u = this->Valve.Direction(theta);
    const Point3 normal = this->Valve.Normal.cross(u);
    std::optional<Point3> best;
    double farthest = 0.0;
    for (std::size_t k = 0; k + 1 < this->Line.size(); ++k)
    {
      const double a = normal.dot(this->Line[k] - this->Valve.Centre);
      const double b = normal.dot(this->Line[k + 1] - this->Valve.Centre);
      if ((a < 0.0) == (b < 0.0) || a == b)
      {
        continue;
      }
      const Point3 p = this->Line[k] + (a / (a - b)) * (this->Line[k + 1] - this->Line[k]);
      const double radius = u.dot(p - this->Valve.Centre);
      if (radius > farthest)
      {
        farthest = radius;
        best = p;
      }
    }
    if (best)
    {
      return *best;
    }
    // Past the line's ends (a commissure beyond the last path): the nearer commissure.
    const double toFirst = std::fabs(std::remainder(theta - this->FirstCommissure, 2.0 * Pi));
    const double toSecond = std::fabs(std::remainder(theta - this->SecondCommissure, 2.0 * Pi));
    return toFirst < toSecond ? this->Line.front() : this->Line.back();
  }

  /// The valley from @p seed along @p direction: each step the lowest point of the cross-section
  /// perpendicular to the valley, until the annulus, or straight on to it once the valley
  /// flattens out.
  std::vector<Point3> TraceValley(const Point3& seed, Point3 direction)
  {
    const double step = TraceStepFraction * this->Valve.MeanRadius;
    const double window = 4.0 * step;
    const int maximum = static_cast<int>(std::ceil(4.0 * Pi * this->Valve.MeanRadius / step));
    std::vector<Point3> points;
    Point3 p = seed;
    for (int k = 0; k < maximum; ++k)
    {
      const Point3 q = p + step * direction;
      const std::vector<CutPoint> cut = this->Cutter.CutNear(q, direction, window);
      const CutPoint* lowest = nullptr;
      const CutPoint* boundary = nullptr;
      for (const CutPoint& x : cut)
      {
        if (!lowest || this->Cutter.Height(x.Position) < this->Cutter.Height(lowest->Position))
        {
          lowest = &x;
        }
        if (x.OnBoundary &&
            (!boundary || (x.Position - q).norm() < (boundary->Position - q).norm()))
        {
          boundary = &x;
        }
      }
      if (boundary && (boundary->Position - q).norm() < 2.0 * step)
      {
        points.push_back(boundary->Position); // the valley meets the annulus: a commissure
        return points;
      }
      if (!lowest || (lowest->Position - q).norm() > 0.5 * step)
      {
        break; // off the surface, or the valley has flattened out
      }
      const Point3 move = lowest->Position - p;
      if (move.norm() < 0.2 * step || move.normalized().dot(direction) < std::cos(Pi / 6.0))
      {
        break; // stuck, or the lowest point jumped sideways: no valley to follow any more
      }
      direction = (direction + move.normalized()).normalized();
      p = lowest->Position;
      points.push_back(p);
    }
    if (const std::optional<Point3> commissure = this->Valve.Ahead(p, direction))
    {
      points.push_back(*commissure);
    }
    return points;
  }

  const SurfaceMesh& Mesh;
  const AnnulusCurve& Valve;
  PlaneCutter Cutter;
  std::vector<Chain> FreeEdge;
  bool OwnFreeEdge = false; ///< the line is the covering leaflet's own free edge
  std::vector<Point3> Line; ///< from the commissure at the crossing arc's end to its start
  double LineLength = 0.0;
  double FirstCommissure = 0.0;  ///< angle of Line.front()
  double SecondCommissure = 0.0; ///< angle of Line.back()
};

/// Column 0's angle: the middle of the arc around the longest (smoothed) path where the paths
/// are at least LongPathFraction as long, ends interpolated between the samples.
double ColumnZeroAngle(const std::vector<double>& lengths)
{
  const int n = static_cast<int>(lengths.size());
  std::vector<double> smooth(lengths.size(), 0.0);
  for (int k = 0; k < n; ++k)
  {
    for (int j = -SmoothingSamples; j <= SmoothingSamples; ++j)
    {
      smooth[static_cast<std::size_t>(k)] +=
        lengths[static_cast<std::size_t>((k + j + n) % n)] / (2 * SmoothingSamples + 1);
    }
  }
  const int top = static_cast<int>(std::max_element(smooth.begin(), smooth.end()) - smooth.begin());
  const double level = LongPathFraction * smooth[static_cast<std::size_t>(top)];
  const auto at = [&](int k) { return smooth[static_cast<std::size_t>(((k % n) + n) % n)]; };
  // Walk out from the top on both sides to where the smoothed length falls below the level.
  double ends[2] = { 0.0, 0.0 };
  for (int side = 0; side < 2; ++side)
  {
    const int sign = side == 0 ? -1 : 1;
    int k = top;
    while (std::abs(k - top) < n / 2 && at(k + sign) >= level)
    {
      k += sign;
    }
    const double inside = at(k);
    const double outside = at(k + sign);
    const double fraction = inside > outside ? (inside - level) / (inside - outside) : 0.0;
    ends[side] = k + sign * fraction;
  }
  return 2.0 * Pi * 0.5 * (ends[0] + ends[1]) / n;
}
}

bool ComputeSurfaceColumns(const TriangleSurface& surface,
                           const std::vector<Point3>& annulusPoints,
                           const SurfaceColumnsOptions& options,
                           SurfaceColumns& output,
                           std::string* error,
                           const std::function<void(double)>& progress)
{
  output = SurfaceColumns();
  const auto report = [&progress](double fraction)
  {
    if (progress)
    {
      progress(fraction);
    }
  };
  if (options.Columns < 8 || options.Rows < 4)
  {
    std::ostringstream out;
    out << "the cloud needs at least 8 columns and 4 rows; asked for " << options.Columns
        << " columns and " << options.Rows << " rows";
    return Fail(error, out.str());
  }
  if (surface.Triangles.empty())
  {
    return Fail(error, "the surface is empty (no triangles)");
  }
  SurfaceMesh mesh;
  if (!mesh.Build(surface, error))
  {
    return false;
  }
  if (mesh.GetBoundaryEdges().empty())
  {
    std::ostringstream out;
    out << "the surface is closed (" << mesh.GetTriangles().size()
        << " triangles, no boundary edge): a leaflet surface must be open, its boundary the "
           "annulus and the free edge (a segment exported as a closed model needs its atrial "
           "face extracted)";
    return Fail(error, out.str());
  }
  AnnulusCurve annulus;
  if (!annulus.Build(annulusPoints, error))
  {
    return false;
  }

  // The leaflets hang on the ventricular side: the atrium lies away from the surface.
  SurfaceColumns result;
  const Point3 centroid = mesh.AreaCentroid();
  const double depth = annulus.Orient(centroid);
  if (std::fabs(depth) < 1e-3 * annulus.MeanRadius)
  {
    std::ostringstream out;
    out << "the surface lies in the annulus plane (its centroid is " << std::fabs(depth)
        << " mm from it), so which side is the atrium is a guess; the columns may run clockwise";
    result.Warnings.push_back(out.str());
  }
  if (!annulus.Surrounds(centroid))
  {
    return Fail(error,
                "the annulus curve does not surround the surface: the surface's centroid " +
                  Describe(centroid) + " projects outside the annulus (centroid " +
                  Describe(annulus.Centre) + ")");
  }
  for (std::size_t k = 0; k < annulus.Input.size(); ++k)
  {
    const double distance = mesh.DistanceToBoundary(annulus.Input[k]);
    if (distance > result.AnnulusDistance)
    {
      result.AnnulusDistance = distance;
      result.FarthestAnnulusPoint = static_cast<int>(k);
    }
  }
  if (result.AnnulusDistance > options.AnnulusTolerance)
  {
    std::ostringstream out;
    out.precision(4);
    out << "annulus point " << result.FarthestAnnulusPoint << " "
        << Describe(annulus.Input[static_cast<std::size_t>(result.FarthestAnnulusPoint)])
        << " lies " << result.AnnulusDistance << " mm from the surface boundary (tolerance "
        << options.AnnulusTolerance << " mm); the columns start on the boundary nearest the curve";
    result.Warnings.push_back(out.str());
  }
  report(0.05);

  // Paths through the axis at AngleSamples angles; the coaptation line of a closed valve.
  ColumnSolver solver(mesh, annulus);
  std::vector<SurfacePath> paths;
  for (int k = 0; k < AngleSamples; ++k)
  {
    paths.push_back(solver.AxisPath(2.0 * Pi * k / AngleSamples));
    if (k % 30 == 0)
    {
      report(0.05 + 0.35 * k / AngleSamples);
    }
  }
  const std::string lineWarning = solver.BuildCoaptationLine(paths);
  if (!lineWarning.empty())
  {
    result.Warnings.push_back(lineWarning);
  }
  std::vector<double> lengths(AngleSamples, 0.0);
  for (int k = 0; k < AngleSamples; ++k)
  {
    bool matched = false;
    double miss = 0.0;
    const SurfacePath path = solver.GetLine().empty()
                               ? paths[static_cast<std::size_t>(k)]
                               : solver.ColumnPath(2.0 * Pi * k / AngleSamples, matched, miss);
    lengths[static_cast<std::size_t>(k)] = path.Found ? PolylineLength(path.Points) : 0.0;
    if (k % 30 == 0)
    {
      report(0.4 + 0.3 * k / AngleSamples);
    }
  }
  const double theta0 = ColumnZeroAngle(lengths);

  // The columns.
  const int columns = options.Columns;
  const int rows = options.Rows;
  result.Columns = columns;
  result.Rows = rows;
  result.Centre = annulus.Centre;
  result.Atrial = annulus.Normal;
  result.ColumnZero = annulus.Direction(theta0);
  result.CoaptationLine = solver.GetLine();
  for (int c = 0; c < columns; ++c)
  {
    const double theta = theta0 + 2.0 * Pi * c / columns;
    bool matched = false;
    double miss = 0.0;
    const SurfacePath path = solver.ColumnPath(theta, matched, miss);
    if (!path.Found)
    {
      return Fail(error,
                  "column " + std::to_string(c) + " (" + Degrees(theta - theta0) +
                    " degrees from column 0) finds no surface: the annulus curve does not "
                    "surround the surface there");
    }
    if (miss > options.AnnulusTolerance)
    {
      std::ostringstream out;
      out.precision(4);
      out << "column " << c << " passes " << miss << " mm from its end on the coaptation line";
      result.Warnings.push_back(out.str());
    }
    const double length = PolylineLength(path.Points);
    if (length <= 1e-6 * annulus.MeanRadius)
    {
      result.Warnings.push_back("column " + std::to_string(c) + " has zero length at " +
                                Describe(path.Points.front()) +
                                " (a commissure exactly on the column?)");
    }
    const std::vector<Point3> samples = ResampleByLength(path.Points, rows);
    result.Points.insert(result.Points.end(), samples.begin(), samples.end());
    result.ColumnLengths.push_back(length);
    result.Ends.push_back(path.End);
    result.Matched.push_back(matched);
    report(0.7 + 0.3 * (c + 1) / columns);
  }
  output = std::move(result);
  return true;
}
}
