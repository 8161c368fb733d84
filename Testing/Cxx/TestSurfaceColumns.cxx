// SPDX-License-Identifier: BSD-3-Clause
// SurfaceColumns core: a triangle surface and an annulus curve give the ordered cloud of the
// conventions (order, column 0, points on the surface, arc-length spacing), the same cloud moved
// rigidly with the input, the closed-valve rules (coaptation valley, junction, separate
// surfaces), and every bad input of its contract.
#include "SurfaceColumns.h"
#include "SurfaceValves.h"
#include "TestHarness.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

using namespace mitral;
using mitraltest::ClosedValve;

namespace
{
double DistanceToSurface(const Point3& p, const TriangleSurface& surface)
{
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : surface.Triangles)
  {
    best = std::min(best,
                    PointTriangleDistance(p,
                                          surface.Nodes[static_cast<std::size_t>(t[0])],
                                          surface.Nodes[static_cast<std::size_t>(t[1])],
                                          surface.Nodes[static_cast<std::size_t>(t[2])]));
  }
  return best;
}

/// Distance from @p p to the polyline through @p points (closed when @p closed).
double DistanceToPolyline(const Point3& p, const std::vector<Point3>& points, bool closed)
{
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = points.size();
  for (std::size_t k = 0; k + (closed ? 0 : 1) < n; ++k)
  {
    const Point3& a = points[k];
    const Point3 ab = points[(k + 1) % n] - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

SurfaceColumns Run(const TriangleSurface& surface,
                   const std::vector<Point3>& annulus,
                   int columns = 36,
                   int rows = 10,
                   std::string* error = nullptr)
{
  SurfaceColumnsOptions options;
  options.Columns = columns;
  options.Rows = rows;
  SurfaceColumns result;
  std::string message;
  const bool ok = ComputeSurfaceColumns(surface, annulus, options, result, &message);
  if (error)
  {
    *error = ok ? std::string() : message;
  }
  else if (!ok)
  {
    std::cerr << "unexpected error: " << message << "\n";
    CHECK(ok);
  }
  return result;
}

/// Angle of @p p about the result's axis, from its column 0 direction (radians, [0, 2π)).
double ColumnAngle(const SurfaceColumns& r, const Point3& p)
{
  const Point3 d = p - r.Centre;
  const Point3 e2 = r.Atrial.cross(r.ColumnZero);
  const double angle = std::atan2(d.dot(e2), d.dot(r.ColumnZero));
  return angle < 0.0 ? angle + 2.0 * Pi : angle;
}

void TestOpenValve()
{
  const TriangleSurface surface = mitraltest::OpenValveSurface();
  const std::vector<Point3> annulus = mitraltest::OpenValveAnnulus(48);
  const SurfaceColumns r = Run(surface, annulus);
  CHECK(r.Points.size() == 360);
  CHECK(r.Columns == 36 && r.Rows == 10);
  CHECK(r.Atrial.z() > 0.999);                          // the leaflets hang below: +z is atrial
  CHECK(r.ColumnZero.x() > std::cos(0.1 * Pi / 180.0)); // the tall (anterior) side is +x
  CHECK(r.Warnings.empty());
  CHECK(r.AnnulusDistance < 0.05);

  std::vector<Point3> freeEdge;
  std::vector<Point3> fineAnnulus;
  for (int c = 0; c < 180; ++c)
  {
    freeEdge.push_back(surface.Nodes[static_cast<std::size_t>(c * 31 + 30)]);
    fineAnnulus.push_back(mitraltest::AnalyticValve().Annulus(2.0 * Pi * c / 180));
  }
  double offSurface = 0.0;
  double offAnnulus = 0.0;
  double offFreeEdge = 0.0;
  double angleError = 0.0;
  double spacing = 0.0;
  for (int c = 0; c < 36; ++c)
  {
    CHECK(r.Ends[static_cast<std::size_t>(c)] == ColumnEnd::FreeEdge);
    CHECK(!r.Matched[static_cast<std::size_t>(c)]);
    const Point3& first = r.Points[static_cast<std::size_t>(c * 10)];
    const Point3& last = r.Points[static_cast<std::size_t>(c * 10 + 9)];
    offAnnulus = std::max(offAnnulus, DistanceToPolyline(first, fineAnnulus, true));
    offFreeEdge = std::max(offFreeEdge, DistanceToPolyline(last, freeEdge, true));
    angleError = std::max(
      angleError, std::fabs(std::remainder(ColumnAngle(r, first) - 2.0 * Pi * c / 36, 2.0 * Pi)));
    double shortest = 1e300;
    double longest = 0.0;
    for (int k = 0; k < 10; ++k)
    {
      const Point3& p = r.Points[static_cast<std::size_t>(c * 10 + k)];
      offSurface = std::max(offSurface, DistanceToSurface(p, surface));
      if (k > 0)
      {
        const double step = (p - r.Points[static_cast<std::size_t>(c * 10 + k - 1)]).norm();
        shortest = std::min(shortest, step);
        longest = std::max(longest, step);
      }
    }
    spacing = std::max(spacing, longest / shortest - 1.0);
  }
  std::cout << "open valve: points off the surface " << offSurface << " mm, r=0 off the annulus "
            << offAnnulus << " mm, r=R-1 off the free edge " << offFreeEdge
            << " mm, column angle error " << angleError << " rad, spacing spread " << spacing
            << "; column lengths " << r.ColumnLengths[0] << " (c=0), " << r.ColumnLengths[18]
            << " (c=18), " << r.ColumnLengths[9] << " (c=9) mm\n";
  CHECK(offSurface < 1e-9);
  CHECK(offAnnulus < 0.02); // the mesh's annulus is a 180-gon of the analytic curve
  CHECK(offFreeEdge < 1e-9);
  CHECK(angleError < 1e-6); // columns evenly spaced counter-clockwise from column 0
  CHECK(spacing < 0.02);    // evenly spaced by arc length along a smooth path
  CHECK(r.ColumnLengths[0] > r.ColumnLengths[18] && r.ColumnLengths[18] > r.ColumnLengths[9]);

  // The same cloud, moved rigidly with its input; and with the annulus given clockwise.
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(0.7, Point3(1, 2, 3).normalized()) *
                                    Eigen::AngleAxisd(-2.1, Point3::UnitZ()))
                                     .toRotationMatrix();
  const Point3 shift(40.0, -25.0, 110.0);
  TriangleSurface moved = surface;
  for (Point3& p : moved.Nodes)
  {
    p = rotation * p + shift;
  }
  std::vector<Point3> movedAnnulus;
  for (const Point3& p : annulus)
  {
    movedAnnulus.push_back(rotation * p + shift);
  }
  const SurfaceColumns m = Run(moved, movedAnnulus);
  double motion = 0.0;
  for (std::size_t k = 0; k < m.Points.size() && k < r.Points.size(); ++k)
  {
    motion = std::max(motion, (m.Points[k] - (rotation * r.Points[k] + shift)).norm());
  }
  std::vector<Point3> clockwise(annulus.rbegin(), annulus.rend());
  std::rotate(clockwise.begin(), clockwise.end() - 1, clockwise.end()); // still starts at +x
  const SurfaceColumns w = Run(surface, clockwise);
  double reversed = 0.0;
  for (std::size_t k = 0; k < w.Points.size() && k < r.Points.size(); ++k)
  {
    reversed = std::max(reversed, (w.Points[k] - r.Points[k]).norm());
  }
  std::cout << "rigid motion changes the cloud by " << motion << " mm, a clockwise annulus by "
            << reversed << " mm\n";
  CHECK(m.Points.size() == 360 && motion < 1e-6);
  CHECK(w.Points.size() == 360 && reversed < 1e-6);

  // Other sizes, and a coarse annulus traced with 12 points (chords off the surface boundary).
  CHECK(Run(surface, annulus, 8, 4).Points.size() == 32);
  CHECK(Run(surface, annulus, 48, 12).Points.size() == 576);
  const SurfaceColumns coarse = Run(surface, mitraltest::OpenValveAnnulus(12));
  double coarseOff = 0.0;
  for (int c = 0; c < 36; ++c)
  {
    coarseOff = std::max(
      coarseOff,
      DistanceToPolyline(coarse.Points[static_cast<std::size_t>(c * 10)], fineAnnulus, true));
  }
  std::cout << "12-point annulus: farthest annulus point " << coarse.AnnulusDistance
            << " mm from the boundary; r=0 points off the annulus " << coarseOff << " mm\n";
  CHECK(coarse.Points.size() == 360 && coarseOff < 0.02 && coarse.Warnings.empty());
}

void CheckClosedValve(const char* name,
                      const TriangleSurface& surface,
                      ColumnEnd expectedEnd,
                      double tolerance)
{
  const ClosedValve valve;
  const SurfaceColumns r = Run(surface, valve.AnnulusPoints(40));
  CHECK(r.Points.size() == 360);
  CHECK(r.ColumnZero.x() > std::cos(0.1 * Pi / 180.0));
  CHECK(r.Atrial.z() > 0.99);
  double offLine = 0.0;
  double offSurface = 0.0;
  int matched = 0;
  int ends = 0;
  double shortest = 1e300;
  for (int c = 0; c < 36; ++c)
  {
    offLine =
      std::max(offLine, valve.DistanceToCoaptation(r.Points[static_cast<std::size_t>(c * 10 + 9)]));
    for (int k = 0; k < 10; ++k)
    {
      offSurface = std::max(
        offSurface, DistanceToSurface(r.Points[static_cast<std::size_t>(c * 10 + k)], surface));
    }
    matched += r.Matched[static_cast<std::size_t>(c)] ? 1 : 0;
    ends += r.Ends[static_cast<std::size_t>(c)] == expectedEnd ? 1 : 0;
    shortest = std::min(shortest, r.ColumnLengths[static_cast<std::size_t>(c)]);
    // Anterior columns (|theta| < 65 degrees) are the matched ones.
    const double theta = 2.0 * Pi * c / 36;
    const bool anterior = theta < valve.Commissure() || theta > 2.0 * Pi - valve.Commissure();
    CHECK(r.Matched[static_cast<std::size_t>(c)] == anterior);
  }
  std::cout << name << ": free-edge row off the coaptation line " << offLine
            << " mm, points off the surface " << offSurface << " mm, " << matched
            << " matched columns, " << ends << " columns ending as expected, shortest column "
            << shortest << " mm, longest "
            << *std::max_element(r.ColumnLengths.begin(), r.ColumnLengths.end()) << " mm; "
            << r.Warnings.size() << " warnings\n";
  for (const std::string& warning : r.Warnings)
  {
    std::cout << "  warning: " << warning << "\n";
  }
  CHECK(offLine < tolerance);
  CHECK(offSurface < 1e-9);
  CHECK(r.CoaptationLine.size() > 2);
  const Point3 commissure = valve.Annulus(valve.Commissure());
  const double toCommissure = std::min((r.CoaptationLine.front() - commissure).norm(),
                                       (r.CoaptationLine.back() - commissure).norm());
  std::cout << "  commissure found " << toCommissure << " mm from the true one\n";
  CHECK(toCommissure < 0.1);
  CHECK(matched == 13);
  CHECK(ends == 36);
  CHECK(shortest > 0.5);
  CHECK(r.Warnings.empty());
}

void TestClosedValves()
{
  const ClosedValve valve;
  CheckClosedValve("closed valve, one surface", valve.MergedSurface(), ColumnEnd::Coaptation, 0.05);
  CheckClosedValve(
    "closed valve, two surfaces", valve.SeparateSurfaces(), ColumnEnd::FreeEdge, 0.05);
  CheckClosedValve("closed valve, coapted tips below the line",
                   valve.SurfaceWithTail(3.0),
                   ColumnEnd::Junction,
                   0.05);
}

void ExpectError(const std::string& name,
                 const TriangleSurface& surface,
                 const std::vector<Point3>& annulus,
                 const std::string& text,
                 int columns = 36,
                 int rows = 10)
{
  std::string error;
  const SurfaceColumns r = Run(surface, annulus, columns, rows, &error);
  const bool ok = error.find(text) != std::string::npos && r.Points.empty();
  if (!ok)
  {
    std::cerr << name << ": expected an error with '" << text << "', got '" << error << "'\n";
  }
  CHECK(ok);
}

void TestBadInput()
{
  const TriangleSurface surface = mitraltest::OpenValveSurface(90, 16);
  const std::vector<Point3> annulus = mitraltest::OpenValveAnnulus(36);
  ExpectError("few columns", surface, annulus, "asked for 7 columns", 7, 10);
  ExpectError("few rows", surface, annulus, "and 3 rows", 36, 3);
  ExpectError("empty surface", TriangleSurface(), annulus, "the surface is empty");
  TriangleSurface flat;
  flat.Nodes = { Point3(0, 0, 0), Point3(1, 0, 0), Point3(2, 0, 0) };
  flat.Triangles = { { 0, 1, 2 } };
  ExpectError("zero-area surface", flat, annulus, "no triangles with a non-zero area");
  TriangleSurface closed; // a tetrahedron
  closed.Nodes = { Point3(0, 0, -5), Point3(10, 0, -5), Point3(0, 10, -5), Point3(0, 0, -15) };
  closed.Triangles = { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 } };
  ExpectError("closed surface", closed, annulus, "the surface is closed (4 triangles");
  TriangleSurface bad = surface;
  bad.Nodes[5].y() = std::numeric_limits<double>::quiet_NaN();
  ExpectError("NaN node", bad, annulus, "surface node 5 is not finite");
  TriangleSurface badIndex = surface;
  badIndex.Triangles[3][1] = 100000;
  ExpectError("bad index", badIndex, annulus, "names node 100000");
  ExpectError("two annulus points", surface, { annulus[0], annulus[9] }, "2 distinct points");
  ExpectError("repeated annulus points",
              surface,
              { annulus[0], annulus[0], annulus[9], annulus[0] },
              "2 distinct points");
  ExpectError("collinear annulus",
              surface,
              { Point3(0, 0, 0), Point3(1, 1, 1), Point3(2, 2, 2) },
              "collinear");
  std::vector<Point3> nanAnnulus = annulus;
  nanAnnulus[4].x() = std::numeric_limits<double>::infinity();
  ExpectError("infinite annulus point", surface, nanAnnulus, "annulus point 4 is not finite");
  std::vector<Point3> aside = annulus;
  for (Point3& p : aside)
  {
    p.x() += 60.0;
  }
  ExpectError("annulus beside the surface", surface, aside, "does not surround the surface");
  // Half a valve: the columns on the other side find nothing.
  TriangleSurface half;
  half.Nodes = surface.Nodes;
  for (const auto& t : surface.Triangles)
  {
    if (surface.Nodes[static_cast<std::size_t>(t[0])].x() > 1.0)
    {
      half.Triangles.push_back(t);
    }
  }
  ExpectError("half a valve", half, annulus, "finds no surface");

  // An annulus traced 4 mm above the surface: a warning with the distance, and a valid cloud.
  std::vector<Point3> lifted = annulus;
  for (Point3& p : lifted)
  {
    p.z() += 4.0;
  }
  const SurfaceColumns r = Run(surface, lifted);
  CHECK(r.Points.size() == 360);
  CHECK(std::fabs(r.AnnulusDistance - 4.0) < 0.05);
  CHECK(r.Warnings.size() == 1 && r.Warnings[0].find("lies 4") != std::string::npos &&
        r.Warnings[0].find("tolerance 2 mm") != std::string::npos);
  const SurfaceColumns reference = Run(surface, annulus);
  double shift = 0.0;
  for (std::size_t k = 0; k < r.Points.size() && k < reference.Points.size(); ++k)
  {
    shift = std::max(shift, (r.Points[k] - reference.Points[k]).norm());
  }
  std::cout << "annulus 4 mm above the surface: warning '"
            << (r.Warnings.empty() ? "" : r.Warnings[0]) << "'; cloud moves " << shift << " mm\n";
  CHECK(shift < 0.5);
}
}

/// The shortest way over a half cylinder (radius 10 mm, 60 x 40 quads split in two) between two
/// points on it: it keeps both ends exactly, stays on the surface, and is about as long as the
/// helix between them, the true geodesic; a disconnected surface gives the two points alone.
void TestShortestSurfacePath()
{
  constexpr double Radius = 10.0;
  constexpr int Around = 60, Along = 40;
  TriangleSurface surface;
  for (int i = 0; i <= Around; ++i)
  {
    for (int j = 0; j <= Along; ++j)
    {
      const double phi = mitral::Pi * i / Around;
      surface.Nodes.emplace_back(Radius * std::cos(phi), Radius * std::sin(phi), 0.5 * j);
    }
  }
  const auto id = [](int i, int j) { return i * (Along + 1) + j; };
  for (int i = 0; i < Around; ++i)
  {
    for (int j = 0; j < Along; ++j)
    {
      surface.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      surface.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  SurfaceMesh mesh;
  std::string error;
  CHECK(mesh.Build(surface, &error));
  const Point3 from(Radius, 0.0, 1.3);
  const Point3 to(Radius * std::cos(2.0), Radius * std::sin(2.0), 17.9);
  const std::vector<Point3> path = ShortestSurfacePath(mesh, from, to);
  CHECK(path.size() > 10);
  CHECK(path.front() == from && path.back() == to);
  double offSurface = 0.0;
  for (const Point3& p : path)
  {
    offSurface = std::max(offSurface, std::fabs(std::hypot(p.x(), p.y()) - Radius));
  }
  // The facets lie within R (1 - cos(pi / 120)) = 3.4e-3 mm inside the cylinder.
  CHECK(offSurface < 4e-3);
  const double helix = std::hypot(Radius * 2.0, 17.9 - 1.3);
  const double length = PolylineLength(path);
  std::printf("shortest surface path: %zu points, %.3f mm (helix %.3f mm), at most %.4f mm off "
              "the cylinder\n",
              path.size(),
              length,
              helix,
              offSurface);
  CHECK(length >= helix - 0.05 && length <= 1.02 * helix);

  TriangleSurface two = surface;
  const int offset = static_cast<int>(two.Nodes.size());
  two.Nodes.emplace_back(0, 0, 100);
  two.Nodes.emplace_back(1, 0, 100);
  two.Nodes.emplace_back(0, 1, 100);
  two.Triangles.push_back({ offset, offset + 1, offset + 2 });
  SurfaceMesh apart;
  CHECK(apart.Build(two, &error));
  const std::vector<Point3> none = ShortestSurfacePath(apart, from, Point3(0.2, 0.2, 100));
  CHECK(none.size() == 2 && none.front() == from);
}

int main()
{
  TestOpenValve();
  TestClosedValves();
  TestBadInput();
  TestShortestSurfacePath();
  return mitraltest::Finish("TestSurfaceColumns");
}
