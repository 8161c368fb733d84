// SPDX-License-Identifier: BSD-3-Clause
// Leaflet spline surface and mesh core: exact refinement, annulus accuracy, segments,
// normals, fibre axes, quality and input validation; the whole leaflet step from raw points
// (BuildLeafletFromPoints: the column count read from the order, the same leaflet as with the
// count given, refusals as sentences).
#include "AnalyticValve.h"
#include "LeafletBuilder.h"
#include "LeafletMesh.h"
#include "LeafletSurface.h"
#include "MeshQuality.h"
#include "TestHarness.h"
#include "TraceNoise.h"
#include "ValveFrame.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

using namespace mitral;
using mitraltest::AnalyticValve;

namespace
{
/// The frame of the grid with a fixed 120° anterior arc centred on column 0.
ValveLandmarks FixedArcLandmarks(const LeafletGrid& grid)
{
  std::vector<Point3> ring;
  Point3 below = Point3::Zero();
  for (int j = 0; j < grid.Columns; ++j)
  {
    ring.push_back(grid.Nodes[grid.NodeId(j, 0)]);
    below += grid.Nodes[grid.NodeId(j, grid.Rows - 1)] / grid.Columns;
  }
  return LocateValveLandmarks(ring, {}, {}, below, false, 120.0);
}

LeafletMesh Build(const AnalyticValve& valve,
                  int columns,
                  int rows,
                  int around,
                  int down,
                  ElementShape shape = ElementShape::Triangle)
{
  PointCloud cloud;
  std::string error;
  CHECK(MakePointCloud(valve.Cloud(columns, rows), columns, cloud, &error));
  LeafletGrid grid;
  SurfaceOptions options;
  options.Placement = NodePlacement::TracedPoints;
  CHECK(FitLeafletSurface(cloud, around, down, options, grid, &error));
  return BuildLeafletMesh(std::move(grid), shape, FixedArcLandmarks(grid));
}

void TestExactRefinement(int columns, int rows, int k, int m)
{
  const AnalyticValve valve;
  const std::vector<Point3> cloud = valve.Cloud(columns, rows);
  const LeafletMesh mesh = Build(valve, columns, rows, k * columns, m * (rows - 1) + 1);
  CHECK(mesh.Grid.Nodes.size() == std::size_t(k * columns) * (m * (rows - 1) + 1));
  double worst = 0.0;
  for (int c = 0; c < columns; ++c)
  {
    for (int r = 0; r < rows; ++r)
    {
      const Point3& node = mesh.Grid.Nodes[mesh.Grid.NodeId(c * k, r * m)];
      worst = std::max(worst, (node - cloud[c * rows + r]).norm());
    }
  }
  std::cout << columns << "x" << rows << " refined " << k << "x" << m
            << ": max distance of input points to their nodes " << worst << " mm\n";
  CHECK(worst <= 1e-9);
}

void TestAnnulusPerimeter(int columns, int rows)
{
  const AnalyticValve valve;
  const double truth = valve.TrueAnnulusPerimeter();
  const LeafletMesh mesh = Build(valve, columns, rows, 120, 15);
  const LeafletMeasures measures = MeasureLeaflet(mesh);
  const double relative = std::fabs(measures.AnnulusPerimeter - truth) / truth;
  std::cout << columns << "x" << rows << ": annulus perimeter " << measures.AnnulusPerimeter
            << " mm vs analytic " << truth << " mm, error " << 100.0 * relative << " %\n";
  CHECK(relative < 5e-4);
  CHECK(measures.FreeEdgePerimeter > 0.0 && measures.FreeEdgePerimeter < measures.AnnulusPerimeter);
  CHECK(measures.Area > 1000.0 && measures.Area < 3000.0);
}

void TestSegmentsAndSets()
{
  ValveLandmarks symmetric;
  symmetric.CommissureAngles = { { 60.0, 300.0 } };
  CHECK(symmetric.SegmentAt(0.0) == Segment::A2);
  CHECK(symmetric.SegmentAt(30.0) == Segment::A1);
  CHECK(symmetric.SegmentAt(-30.0) == Segment::A3);
  CHECK(symmetric.SegmentAt(330.0) == Segment::A3);
  CHECK(symmetric.SegmentAt(90.0) == Segment::P1);
  CHECK(symmetric.SegmentAt(180.0) == Segment::P2);
  CHECK(symmetric.SegmentAt(270.0) == Segment::P3);
  CHECK(symmetric.SegmentAt(-100.0) == Segment::P3);
  // Asymmetric commissures (anterior arc 77° .. 283°, 154°): thirds of each arc.
  ValveLandmarks wide;
  wide.CommissureAngles = { { 77.0, 283.0 } };
  CHECK(wide.SegmentAt(0.0) == Segment::A2);
  CHECK(wide.SegmentAt(70.0) == Segment::A1);
  CHECK(wide.SegmentAt(290.0) == Segment::A3);
  CHECK(wide.SegmentAt(100.0) == Segment::P1);
  CHECK(wide.SegmentAt(180.0) == Segment::P2);
  CHECK(wide.SegmentAt(260.0) == Segment::P3);

  const LeafletMesh mesh = Build(AnalyticValve(), 36, 10, 120, 15);
  CHECK(mesh.GetNumberOfElements() == 2 * 120 * 14);
  int perSegment[SegmentCount] = {};
  for (Segment s : mesh.Segments)
  {
    ++perSegment[static_cast<int>(s)];
  }
  // Each node column belongs to the segment at the polar angle of the middle of its annulus
  // edge (the analytic valve is centred on the origin with column 0 on +x): 120° anterior
  // arc centred on 0°, each leaflet's arc in thirds.
  int columnsPerSegment[SegmentCount] = {};
  for (int j = 0; j < 120; ++j)
  {
    const Point3 middle =
      0.5 * (mesh.Grid.Nodes[mesh.Grid.NodeId(j, 0)] + mesh.Grid.Nodes[mesh.Grid.NodeId((j + 1) % 120, 0)]);
    const double theta = WrapDegrees(std::atan2(middle.y(), middle.x()) * DegreesPerRadian);
    const int segment = theta < 20.0 || theta >= 340.0 ? 1
                        : theta < 60.0                 ? 0
                        : theta < 140.0                ? 3
                        : theta < 220.0                ? 4
                        : theta < 300.0                ? 5
                                                       : 2;
    ++columnsPerSegment[segment];
  }
  for (int s = 0; s < SegmentCount; ++s)
  {
    CHECK(perSegment[s] == 2 * 14 * columnsPerSegment[s]);
    CHECK(columnsPerSegment[s] >= 12);
  }
  int annulus = 0;
  int freeEdge = 0;
  for (int id = 0; id < static_cast<int>(mesh.Grid.Nodes.size()); ++id)
  {
    annulus += mesh.IsAnnulusNode(id);
    freeEdge += mesh.IsFreeEdgeNode(id);
  }
  CHECK(annulus == 120 && freeEdge == 120);
}

void TestNormalsAndFibres(ElementShape shape)
{
  const LeafletMesh mesh = Build(AnalyticValve(), 36, 10, 120, 15, shape);
  const int n = mesh.NodesPerElement;
  int inward = 0;
  double worstOrthogonality = 0.0;
  for (int e = 0; e < mesh.GetNumberOfElements(); ++e)
  {
    Point3 corners[4];
    Point3 centroid = Point3::Zero();
    for (int k = 0; k < n; ++k)
    {
      corners[k] = mesh.Grid.Nodes[mesh.Connectivity[e * n + k]];
      centroid += corners[k] / n;
    }
    const Point3 normal = PolygonNormal(corners, n);
    const Point3 outward(centroid.x(), centroid.y(), 0.0);
    inward += normal.dot(outward) <= 0.0;
    const Point3& fiber = mesh.FiberDirection[e];
    const Point3& cross = mesh.CrossFiberDirection[e];
    CHECK_NEAR(fiber.norm(), 1.0, 1e-12);
    CHECK_NEAR(cross.norm(), 1.0, 1e-12);
    worstOrthogonality = std::max({ worstOrthogonality,
                                    std::fabs(fiber.dot(normal)),
                                    std::fabs(cross.dot(normal)),
                                    std::fabs(cross.dot(fiber)) });
    // Fibre runs counter-clockwise about +z, cross-fibre from annulus toward the free edge (-z).
    const Point3 counterClockwise(-centroid.y(), centroid.x(), 0.0);
    CHECK(fiber.dot(counterClockwise) > 0.0);
    CHECK(cross.z() < 0.0);
  }
  CHECK(inward == 0);
  CHECK(worstOrthogonality < 1e-3);
}

void TestQuality()
{
  const LeafletMesh mesh = Build(AnalyticValve(), 36, 10, 120, 15);
  QualitySummary quality;
  for (int e = 0; e < mesh.GetNumberOfElements(); ++e)
  {
    Point3 corners[3];
    for (int k = 0; k < 3; ++k)
    {
      corners[k] = mesh.Grid.Nodes[mesh.Connectivity[e * 3 + k]];
    }
    quality.Add(corners, 3);
  }
  std::cout << "analytic valve 120x15: min angle " << quality.MinimumAngle
            << " deg, max aspect ratio " << quality.MaximumAspectRatio << "\n";
  CHECK(quality.MinimumAngle > 15.0);
  CHECK(quality.MaximumAspectRatio < 5.0);
  const Point3 equilateral[3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, std::sqrt(0.75), 0 } };
  CHECK_NEAR(MinimumAngleDegrees(equilateral, 3), 60.0, 1e-9);
  CHECK_NEAR(AspectRatio(equilateral, 3), 1.0, 1e-12);
}

void TestBadClouds()
{
  const AnalyticValve valve;
  PointCloud cloud;
  std::string error;
  CHECK(!MakePointCloud({}, 36, cloud, &error));
  CHECK(error.find("empty") != std::string::npos);
  CHECK(!MakePointCloud(valve.Cloud(36, 10), 7, cloud, &error));
  CHECK(error.find("CircumferentialPoints is 7") != std::string::npos);
  std::vector<Point3> odd = valve.Cloud(36, 10);
  odd.pop_back();
  CHECK(!MakePointCloud(odd, 36, cloud, &error));
  CHECK(error.find("359") != std::string::npos);
  CHECK(!MakePointCloud(valve.Cloud(36, 3), 36, cloud, &error));
  CHECK(error.find("3 points per column") != std::string::npos);
  std::vector<Point3> bad = valve.Cloud(36, 10);
  bad[42].y() = std::nan("");
  CHECK(!MakePointCloud(bad, 36, cloud, &error));
  CHECK(error.find("point 42") != std::string::npos);
  bad = valve.Cloud(36, 10);
  bad[13] = bad[12];
  CHECK(!MakePointCloud(bad, 36, cloud, &error));
  CHECK(error.find("point 12 (column 1, row 2)") != std::string::npos);
  bad = valve.Cloud(36, 10);
  bad[10 + 4] = bad[4];
  CHECK(!MakePointCloud(bad, 36, cloud, &error));
  CHECK(error.find("around the annulus") != std::string::npos);
  CHECK(MakePointCloud(valve.Cloud(8, 4), 8, cloud, &error));
  LeafletGrid grid;
  CHECK(!FitLeafletSurface(cloud, 2, 15, SurfaceOptions(), grid, &error));
}
}

void TestBuildFromPoints(int columns, int rows)
{
  const AnalyticValve valve;
  std::vector<Point3> points = valve.Cloud(columns, rows);
  // A rigid motion of the cloud: the order, and so the inferred shape, does not change.
  const Eigen::Matrix3d turn =
    Eigen::AngleAxisd(1.1, Point3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  for (Point3& p : points)
  {
    p = turn * p + Point3(-20.0, 45.0, 7.0);
  }
  LeafletParameters parameters;
  parameters.CircumferentialResolution = 2 * columns;
  parameters.RadialResolution = rows + 2;
  Leaflet inferred;
  std::string error;
  std::vector<double> progress;
  CHECK(BuildLeafletFromPoints(
    points, 0, parameters, inferred, &error, [&](double f) { progress.push_back(f); }));
  CHECK(inferred.Shape.Columns == columns && inferred.Shape.Rows == rows);
  CHECK(inferred.Shape.JumpRatio >= ClearJumpRatio);
  CHECK(!progress.empty() && progress.back() <= 1.0);
  for (std::size_t k = 1; k < progress.size(); ++k)
  {
    CHECK(progress[k] >= progress[k - 1]);
  }
  // The same leaflet, bit for bit, as the count given, and as the steps taken one by one.
  Leaflet given;
  CHECK(BuildLeafletFromPoints(points, columns, parameters, given, &error));
  CHECK(given.Shape.Columns == 0);
  PointCloud cloud;
  Leaflet stepwise;
  CHECK(MakePointCloud(points, columns, cloud, &error));
  CHECK(BuildLeaflet(cloud, parameters, stepwise, &error));
  for (const Leaflet* other : { &given, &stepwise })
  {
    CHECK(other->Mesh.Grid.Nodes == inferred.Mesh.Grid.Nodes);
    CHECK(other->Mesh.Connectivity == inferred.Mesh.Connectivity);
    CHECK(other->Mesh.Segments == inferred.Mesh.Segments);
    CHECK(other->TraceResidual == inferred.TraceResidual);
  }
  CHECK(inferred.Mesh.Grid.Nodes.size() ==
        static_cast<std::size_t>(parameters.CircumferentialResolution) *
          static_cast<std::size_t>(parameters.RadialResolution));
  // The spline interpolates the traced points; the mesh's flat elements stay within a fraction
  // of a millimetre of them.
  CHECK(inferred.TraceResidual >= 0.0 && inferred.TraceResidual < 0.5);
  std::cout << "BuildLeafletFromPoints " << columns << " x " << rows << ": inferred, jump ratio "
            << inferred.Shape.JumpRatio << ", trace residual " << inferred.TraceResidual << " mm\n";
}

void TestBuildFromPointsRefusals()
{
  const AnalyticValve valve;
  Leaflet leaflet;
  std::string error;
  std::vector<Point3> points = valve.Cloud(36, 10);
  points.resize(37);
  CHECK(!BuildLeafletFromPoints(points, 0, LeafletParameters(), leaflet, &error));
  CHECK(error.find("Cannot build a leaflet with CircumferentialPoints = 0 (Auto): the cloud has "
                   "37 points") == 0);
  CHECK(!BuildLeafletFromPoints(valve.Cloud(36, 10), 5, LeafletParameters(), leaflet, &error));
  CHECK(error.find("Cannot build a leaflet: CircumferentialPoints is 5") == 0);
  LeafletParameters coarse;
  coarse.CircumferentialResolution = 2;
  CHECK(!BuildLeafletFromPoints(valve.Cloud(36, 10), 0, coarse, leaflet, &error));
  CHECK(error == "Cannot build a leaflet: CircumferentialResolution (2) must be at least 3 and "
                 "RadialResolution (15) at least 2.");
}

/// A column's length: every segment of a smooth one, a fold at the free edge passed over.
void TestColumnHeight()
{
  // Two columns of 6 points 1 mm apart down -z, the second starting at index 6.
  std::vector<Point3> points;
  for (int c = 0; c < 2; ++c)
  {
    for (int r = 0; r < 6; ++r)
    {
      points.emplace_back(10.0 * c, 0.0, -static_cast<double>(r));
    }
  }
  CHECK_NEAR(ColumnHeight(points, 0, 6), 5.0, 1e-12);
  CHECK_NEAR(ColumnHeight(points, 6, 6), 5.0, 1e-12);
  CHECK_NEAR(ColumnHeight(points, 6, 1), 0.0, 1e-12);
  // A bend of 60° (a billow) is part of the column and counts in full.
  std::vector<Point3> bent = points;
  bent[5] = bent[4] + Point3(std::sin(M_PI / 3.0), 0.0, -std::cos(M_PI / 3.0));
  CHECK_NEAR(ColumnHeight(bent, 0, 6), 5.0, 1e-12);
  // The tracer overshot the free edge at row 4 by 2 mm and came back to row 5: the column runs
  // from row 3 straight to row 5 (2 mm), not 3 + 2 mm for the overshoot and the way back.
  std::vector<Point3> folded = points;
  folded[4] = Point3(0.0, 0.0, -7.0);
  CHECK_NEAR(ColumnHeight(folded, 0, 6), 5.0, 1e-12);
  double plain = 0.0;
  for (int r = 0; r < 5; ++r)
  {
    plain += (folded[r + 1] - folded[r]).norm();
  }
  CHECK_NEAR(plain, 9.0, 1e-12);
  // Smoothing spreads the fold: the turns are judged on the traced points, the length measured
  // on the smoothed ones (here shifted sideways by 0.1 mm, so the length is unchanged).
  std::vector<Point3> smoothed = folded;
  for (Point3& p : smoothed)
  {
    p.x() += 0.1;
  }
  smoothed[4] = Point3(0.1, 0.0, -4.5); // no longer turns back by itself
  CHECK_NEAR(ColumnHeight(smoothed, 0, 6, &folded), 5.0, 1e-12);
  CHECK_NEAR(ColumnHeight(smoothed, 0, 6), 5.0, 1e-12);
  smoothed[4] = Point3(0.4, 0.0, -4.9); // a turn of about 80°: counted in full
  CHECK_NEAR(ColumnHeight(smoothed, 0, 6), 3.0 + std::sqrt(3.7) + std::sqrt(0.1), 1e-12);
  CHECK_NEAR(ColumnHeight(smoothed, 0, 6, &folded), 5.0, 1e-12);
}

/// The tracing noise read from the cloud: nearly none on the analytic valve, the noise added
/// to it within 15 %, and a narrow bump (a real feature) not taken for noise; the builder asks
/// for Smoothing only where the noise is above a tenth of the point spacing.
void TestTraceNoise()
{
  const AnalyticValve valve;
  PointCloud cloud;
  CHECK(MakePointCloud(valve.Cloud(36, 10), 36, cloud, nullptr));
  const TraceNoiseEstimate clean = EstimateTraceNoise(cloud);
  CHECK(clean.Spacing > 1.0 && clean.Spacing < 4.0);
  CHECK(clean.Noise < 0.02);

  // A bump 4 mm high over three columns, on rows 2-5: its third differences are large, but few.
  PointCloud bumped = cloud;
  for (int c = 4; c <= 6; ++c)
  {
    for (int r = 2; r <= 5; ++r)
    {
      bumped.Points[static_cast<std::size_t>(c * 10 + r)] += (c == 5 ? 4.0 : 2.0) * Point3::UnitZ();
    }
  }
  CHECK(EstimateTraceNoise(bumped).Noise < 0.05);

  // Gaussian noise (a fixed linear congruential sequence and the Box–Muller transform).
  std::uint64_t state = 12345;
  auto uniform = [&]()
  {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (static_cast<double>(state >> 11) + 0.5) / 9007199254740992.0;
  };
  for (const double sigma : { 0.1, 0.3 })
  {
    PointCloud noisy = cloud;
    for (Point3& p : noisy.Points)
    {
      for (int k = 0; k < 3; ++k)
      {
        p[k] += sigma * std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * Pi * uniform());
      }
    }
    const TraceNoiseEstimate estimate = EstimateTraceNoise(noisy);
    std::cout << "trace noise " << sigma << " mm: estimated " << estimate.Noise << " mm, spacing "
              << estimate.Spacing << " mm\n";
    CHECK(std::fabs(estimate.Noise - sigma) < 0.15 * sigma);

    LeafletParameters parameters;
    Leaflet leaflet;
    std::string error;
    CHECK(BuildLeaflet(noisy, parameters, leaflet, &error));
    CHECK(leaflet.TraceNoise.Noise == estimate.Noise);
    bool asked = false;
    for (const std::string& warning : leaflet.Warnings)
    {
      asked = asked || warning.find("The trace looks noisy") != std::string::npos;
    }
    CHECK(asked == (estimate.Ratio() > NoisyTraceRatio));
    CHECK(asked == (sigma > 0.2)); // 0.1 mm is 5 % of this cloud's spacing, 0.3 mm 14 %
    parameters.Surface.Smoothing = 0.6;
    CHECK(BuildLeaflet(noisy, parameters, leaflet, &error));
    for (const std::string& warning : leaflet.Warnings)
    {
      CHECK(warning.find("The trace looks noisy") == std::string::npos);
    }
  }
  CHECK(EstimateTraceNoise(PointCloud()).Noise == 0.0);
}

int main()
{
  TestTraceNoise();
  TestColumnHeight();
  TestExactRefinement(36, 10, 4, 2);
  TestExactRefinement(48, 12, 3, 4);
  TestExactRefinement(8, 4, 1, 1);
  TestAnnulusPerimeter(36, 10);
  TestAnnulusPerimeter(48, 12);
  TestSegmentsAndSets();
  TestNormalsAndFibres(ElementShape::Triangle);
  TestNormalsAndFibres(ElementShape::Quad);
  TestQuality();
  TestBadClouds();
  TestBuildFromPoints(36, 10);
  TestBuildFromPoints(24, 6);
  TestBuildFromPointsRefusals();
  return mitraltest::Finish("TestLeafletSurface");
}
