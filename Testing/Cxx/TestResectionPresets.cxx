// SPDX-License-Identifier: BSD-3-Clause
// Segment presets of the resection: arcs that follow asymmetric commissures, a quadrangular strip
// of the asked width on the segment's side only, a wedge whose base spans the free edge, all
// moving rigidly with the valve, and bad input.
#include "ResectionPresets.h"
#include "TestHarness.h"

#include <cmath>
#include <string>

using namespace mitral;

namespace
{
/// A valve in its own frame: annulus radius 15 mm at z = 0, free edge radius 6 mm at z = -12,
/// commissures at 80 and 280 degrees (anterior arc 160 degrees), moved by @p motion.
struct TestValve
{
  ValveLandmarks Landmarks;
  std::vector<Point3> Annulus, FreeEdge;
};

TestValve MakeValve(const Eigen::Isometry3d& motion)
{
  TestValve valve;
  for (int i = 0; i < 120; ++i)
  {
    const double t = 2.0 * Pi * i / 120.0;
    valve.Annulus.push_back(motion * Point3(15.0 * std::cos(t), 15.0 * std::sin(t), 0.0));
    valve.FreeEdge.push_back(motion * Point3(6.0 * std::cos(t), 6.0 * std::sin(t), -12.0));
  }
  ValveFrame& frame = valve.Landmarks.Frame;
  frame.Origin = motion.translation();
  frame.Axes = motion.linear().transpose();
  valve.Landmarks.CommissureAngles = { { 80.0, 280.0 } };
  valve.Landmarks.AnteriorArcDegrees = 160.0;
  valve.Landmarks.CommissuresDetected = true;
  return valve;
}

bool Removed(const SegmentResection& placed, const Point3& x)
{
  for (const HalfSpace& h : placed.Region)
  {
    if (!(h.Value(x) > 0.0))
    {
      return false;
    }
  }
  return true;
}

void TestArcs()
{
  const TestValve valve = MakeValve(Eigen::Isometry3d::Identity());
  const char* names[] = { "A1", "A2", "A3", "P1", "P2", "P3" };
  double total = 0.0;
  for (int s = 0; s < SegmentCount; ++s)
  {
    const auto segment = static_cast<Segment>(s);
    const std::pair<double, double> arc = SegmentArcDegrees(valve.Landmarks, segment);
    const double middle = 0.5 * (arc.first + arc.second);
    CHECK(valve.Landmarks.SegmentAt(WrapDegrees(middle)) == segment);
    CHECK(valve.Landmarks.SegmentAt(WrapDegrees(arc.first + 0.01)) == segment);
    CHECK(valve.Landmarks.SegmentAt(WrapDegrees(arc.second - 0.01)) == segment);
    CHECK_NEAR(arc.second - arc.first, IsAnterior(segment) ? 160.0 / 3.0 : 200.0 / 3.0, 1e-9);
    total += arc.second - arc.first;
    std::cout << names[s] << ": " << arc.first << " to " << arc.second << " degrees\n";
  }
  CHECK_NEAR(total, 360.0, 1e-9);
  // A2 is centred on the anterior midpoint (0 degrees), P2 across it.
  const auto a2 = SegmentArcDegrees(valve.Landmarks, Segment::A2);
  CHECK_NEAR(WrapDegrees(0.5 * (a2.first + a2.second) + 180.0) - 180.0, 0.0, 1e-9);
  const auto p2 = SegmentArcDegrees(valve.Landmarks, Segment::P2);
  CHECK_NEAR(WrapDegrees(0.5 * (p2.first + p2.second)), 180.0, 1e-9);
}

void TestQuadrangular(const Eigen::Isometry3d& motion)
{
  const TestValve valve = MakeValve(motion);
  SegmentResection placed;
  std::string error;
  CHECK(PlaceSegmentResection(valve.Landmarks, valve.Annulus, valve.FreeEdge, Segment::P2,
                              ResectionShape::Quadrangular, 8.0, placed, &error));
  CHECK_NEAR(placed.MiddleDegrees, 180.0, 1e-9);
  CHECK_NEAR(placed.Width, 8.0, 0.0);
  // In the valve frame the strip is |y| < 4 on the x < 0 side, from annulus to free edge.
  for (const double y : { -3.9, 0.0, 3.9 })
  {
    CHECK(Removed(placed, motion * Point3(-14.0, y, 0.0)));
    CHECK(Removed(placed, motion * Point3(-5.0, y, -12.0)));
    CHECK(!Removed(placed, motion * Point3(14.0, y, 0.0))); // the anterior leaflet across
  }
  CHECK(!Removed(placed, motion * Point3(-14.0, 4.1, 0.0)));
  CHECK(!Removed(placed, motion * Point3(-14.0, -4.1, 0.0)));

  // Width 0: half the segment's annulus arc, 15 mm × (200 / 3) degrees / 2.
  CHECK(PlaceSegmentResection(valve.Landmarks, valve.Annulus, valve.FreeEdge, Segment::P2,
                              ResectionShape::Quadrangular, 0.0, placed, &error));
  const double arc = 15.0 * (200.0 / 3.0) / DegreesPerRadian;
  CHECK_NEAR(placed.Width, 0.5 * arc, 0.01 * arc);
}

void TestTriangular(const Eigen::Isometry3d& motion)
{
  const TestValve valve = MakeValve(motion);
  SegmentResection placed;
  std::string error;
  CHECK(PlaceSegmentResection(valve.Landmarks, valve.Annulus, valve.FreeEdge, Segment::A2,
                              ResectionShape::Triangular, 6.0, placed, &error));
  CHECK_NEAR(placed.MiddleDegrees, 0.0, 1e-9);
  // The apex a quarter of the way down the leaflet, the base 6 mm across the free edge.
  const Point3 rim(15.0, 0.0, 0.0), edge(6.0, 0.0, -12.0);
  const Point3 apex = rim + 0.25 * (edge - rim);
  CHECK(Removed(placed, motion * (edge + Point3(0.0, 2.9, 0.0))));
  CHECK(Removed(placed, motion * (edge + Point3(0.0, -2.9, 0.0))));
  CHECK(!Removed(placed, motion * (edge + Point3(0.0, 3.1, 0.0))));
  CHECK(!Removed(placed, motion * (edge + Point3(0.0, -3.1, 0.0))));
  CHECK(Removed(placed, motion * (apex + 0.05 * (edge - apex))));
  CHECK(!Removed(placed, motion * (apex - 0.05 * (edge - apex)))); // above the apex: kept
  CHECK(!Removed(placed, motion * Point3(-6.0, 0.0, -12.0)));       // the posterior free edge

  // Given the leaflet's nodes, the apex moves to the nearest one: both planes pass through it.
  const Point3 node = apex + Point3(0.3, 0.2, -0.1);
  const std::vector<Point3> nodes = { motion * rim, motion * node, motion * edge };
  CHECK(PlaceSegmentResection(valve.Landmarks,
                              valve.Annulus,
                              valve.FreeEdge,
                              Segment::A2,
                              ResectionShape::Triangular,
                              6.0,
                              placed,
                              &error,
                              nodes));
  int through = 0;
  for (const HalfSpace& h : placed.Region)
  {
    through += std::fabs(h.Value(motion * node)) < 1e-9;
  }
  CHECK(through == 2);
  CHECK(Removed(placed, motion * (edge + Point3(0.0, 2.9, 0.0))));
  CHECK(!Removed(placed, motion * (edge + Point3(0.0, 3.1, 0.0))));
}

void TestBadInput()
{
  const TestValve valve = MakeValve(Eigen::Isometry3d::Identity());
  SegmentResection placed;
  std::string error;
  CHECK(!PlaceSegmentResection(valve.Landmarks, {}, valve.FreeEdge, Segment::P2,
                               ResectionShape::Quadrangular, 0.0, placed, &error));
  CHECK(error.find("NSET_ANNULUS") != std::string::npos);
  CHECK(!PlaceSegmentResection(valve.Landmarks, valve.Annulus, valve.FreeEdge, Segment::P2,
                               ResectionShape::Quadrangular, -1.0, placed, &error));
  CHECK(error.find("-1") != std::string::npos);
  CHECK(!PlaceSegmentResection(valve.Landmarks, valve.Annulus, valve.FreeEdge, Segment::P2,
                               ResectionShape::Quadrangular, std::nan(""), placed, &error));
}
}

int main()
{
  TestArcs();
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.rotate(Eigen::AngleAxisd(0.7, Point3(0.3, -0.8, 0.5).normalized()));
  moved.pretranslate(Point3(40.0, -25.0, 110.0));
  for (const Eigen::Isometry3d& motion : { Eigen::Isometry3d(Eigen::Isometry3d::Identity()), moved })
  {
    TestQuadrangular(motion);
    TestTriangular(motion);
  }
  TestBadInput();
  return mitraltest::Finish("TestResectionPresets");
}
