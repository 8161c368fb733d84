// SPDX-License-Identifier: BSD-3-Clause
// The annuloplasty ring: labels, proportions (AP = 3/4 of the size, saddle height 15 %, the
// straight intertrigonal side), its centroid on the frame's origin, the annulus nodes mapped
// onto it by arc length (on the ring, in order, commissure onto commissure), the posterior band,
// a rigidly moved frame and the automatic size on a valve of known dimensions; the whole step
// (PlaceRing: size, ring, mapping, largest motion and its warning, refusals) and the annulus
// measured after the ring (MeasureAfterRing).
#include "TestHarness.h"

#include "AnnuloplastyRing.h"

#include <Eigen/Geometry>

#include <cmath>
#include <iostream>
#include <string>

using mitral::Point3;

namespace
{
/// An elliptic annulus of @p count nodes (semi-axes @p ax along x and @p ay along y, a saddle of
/// @p saddle mm) in valve coordinates, starting at angle @p offset degrees.
std::vector<Point3> EllipticAnnulus(int count, double ax, double ay, double saddle, double offset)
{
  std::vector<Point3> nodes;
  for (int k = 0; k < count; ++k)
  {
    const double t = (offset + 360.0 * k / count) * mitral::Pi / 180.0;
    nodes.emplace_back(ax * std::cos(t), ay * std::sin(t), 0.5 * saddle * std::cos(2.0 * t));
  }
  return nodes;
}

std::vector<Point3> Closed(std::vector<Point3> loop)
{
  loop.push_back(loop.front());
  return loop;
}

void CheckLabels()
{
  std::string error;
  for (double size : { 24.0, 26.0, 32.0, 40.0 })
  {
    CHECK(mitral::IsRingSize(size, &error));
  }
  CHECK(!mitral::IsRingSize(22.0, &error));
  CHECK(error.find("22") != std::string::npos && error.find("24-40") != std::string::npos);
  CHECK(!mitral::IsRingSize(42.0, &error));
  CHECK(!mitral::IsRingSize(31.0, &error));
  CHECK(error.find("2 mm steps") != std::string::npos);
  CHECK(!mitral::IsRingSize(std::nan(""), &error));
}

void CheckShape(double size)
{
  const mitral::AnnuloplastyRing ring =
    mitral::MakeAnnuloplastyRing(size, mitral::RingShape::Saddle);
  const std::vector<Point3> loop = ring.CentreLine(mitral::RingType::Complete);
  double lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL };
  double hi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  Point3 centroid = Point3::Zero();
  double length = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], loop[k][a]);
      hi[a] = std::max(hi[a], loop[k][a]);
    }
    const Point3& b = loop[(k + 1) % loop.size()];
    centroid += 0.5 * (b - loop[k]).norm() * (b + loop[k]);
    length += (b - loop[k]).norm();
  }
  centroid /= length;
  CHECK_NEAR(hi[0] - lo[0], 0.75 * size, 1e-9); // AP
  CHECK_NEAR(hi[1] - lo[1], size, 1e-9);        // transverse = label
  CHECK_NEAR(hi[2] - lo[2], 0.15 * size, 1e-9); // saddle height
  CHECK_NEAR(ring.Anteroposterior, 0.75 * size, 1e-12);
  CHECK_NEAR(centroid.norm(), 0.0, 1e-9);
  // Commissures: the ends of the arcs, on the transverse extremes and at the saddle's low.
  CHECK_NEAR(ring.Anterior.front().y(), -0.5 * size, 1e-12);
  CHECK_NEAR(ring.Anterior.back().y(), 0.5 * size, 1e-12);
  CHECK_NEAR(ring.Anterior.back().z(), lo[2], 1e-9);
  CHECK((ring.Posterior.front() - ring.Anterior.back()).norm() == 0.0);
  CHECK((ring.Posterior.back() - ring.Anterior.front()).norm() == 0.0);
  // A2 (the anterior extreme) and P2 (the posterior one) at the saddle's high.
  const Point3 a2 = mitral::PointAtArcFraction(ring.Anterior, 0.5);
  const Point3 p2 = mitral::PointAtArcFraction(ring.Posterior, 0.5);
  CHECK_NEAR(a2.x(), hi[0], 1e-9);
  CHECK_NEAR(p2.x(), lo[0], 1e-9);
  CHECK_NEAR(a2.z(), hi[2], 1e-9);
  CHECK_NEAR(p2.z(), hi[2], 1e-9);
  // The straight intertrigonal side: every point within the trigones has the same x.
  double straightness = 0.0;
  for (const Point3& p : ring.Anterior)
  {
    if (std::fabs(p.y()) <= 0.5 * mitral::RingIntertrigonalRatio * size)
    {
      straightness = std::max(straightness, std::fabs(p.x() - hi[0]));
    }
  }
  CHECK_NEAR(straightness, 0.0, 1e-9);
  // The band is the posterior arc; a flat ring has no height.
  CHECK(ring.CentreLine(mitral::RingType::PosteriorBand).size() == ring.Posterior.size());
  const mitral::AnnuloplastyRing flat = mitral::MakeAnnuloplastyRing(size, mitral::RingShape::Flat);
  double height = 0.0;
  for (const Point3& p : flat.CentreLine(mitral::RingType::Complete))
  {
    height = std::max(height, std::fabs(p.z()));
  }
  CHECK_NEAR(height, 0.0, 1e-12);
  std::cout << "ring " << size << ": AP " << hi[0] - lo[0] << " mm, width " << hi[1] - lo[1]
            << " mm, saddle " << hi[2] - lo[2] << " mm, centre line " << length << " mm\n";
}

/// Maps an annulus in a frame posed by @p pose; checks every covered node lands on the ring, in
/// order, and returns the displacements (in the pose's coordinates).
std::vector<Point3> CheckMapping(const Eigen::Isometry3d& pose, mitral::RingType type)
{
  const double commissures[2] = { 62.0, 293.0 };
  // Nodes exactly at both commissures (offset 2 degrees, 45 nodes 8 degrees apart: 62 and 293
  // are not on that grid, so add them).
  std::vector<Point3> valve = EllipticAnnulus(45, 19.0, 21.0, 3.0, 2.0);
  auto onEllipse = [](double degrees) // the ellipse's point at polar angle @p degrees
  {
    const double t = degrees * mitral::Pi / 180.0;
    const double r = 1.0 / std::hypot(std::cos(t) / 19.0, std::sin(t) / 21.0);
    return Point3(r * std::cos(t), r * std::sin(t), 1.5 * std::cos(2.0 * t));
  };
  valve.push_back(onEllipse(commissures[0]));
  valve.push_back(onEllipse(commissures[1]));
  mitral::ValveFrame frame;
  frame.Axes = pose.linear().transpose();
  frame.Origin = pose.translation();
  std::vector<Point3> input;
  for (const Point3& v : valve)
  {
    input.push_back(frame.ToInput(v));
  }
  const mitral::AnnuloplastyRing ring =
    mitral::MakeAnnuloplastyRing(28.0, mitral::RingShape::Saddle);
  mitral::AnnulusOnRing mapped;
  std::string error;
  CHECK(mitral::MapAnnulusOntoRing(
    frame, { { commissures[0], commissures[1] } }, input, ring, type, mapped, &error));
  CHECK(mapped.Displacement.size() == input.size());
  std::vector<Point3> line = ring.CentreLine(type);
  if (type == mitral::RingType::Complete)
  {
    line = Closed(line);
  }
  double worst = 0.0;
  int covered = 0;
  int anterior = 0;
  for (std::size_t k = 0; k < input.size(); ++k)
  {
    const double theta = frame.AngleDegrees(input[k]);
    const bool onCommissure = k >= 45; // the two nodes added at the commissures
    const bool isAnterior = !onCommissure && (theta < commissures[0] || theta > commissures[1]);
    CHECK(static_cast<bool>(mapped.Anterior[k]) == isAnterior);
    anterior += isAnterior;
    if (type == mitral::RingType::PosteriorBand && isAnterior)
    {
      CHECK(!mapped.Covered[k]);
      CHECK(mapped.Displacement[k].norm() == 0.0);
      continue;
    }
    CHECK(mapped.Covered[k]);
    covered += mapped.Covered[k];
    worst = std::max(
      worst, mitral::DistanceToPolyline(frame.ToValve(input[k] + mapped.Displacement[k]), line));
  }
  CHECK(worst < 1e-9);
  CHECK(anterior > 10 && anterior < 30);
  // The commissure nodes land on the ring's commissures.
  const Point3 lateral = frame.ToValve(input[45] + mapped.Displacement[45]);
  CHECK_NEAR((lateral - ring.Anterior.back()).norm(), 0.0, 1e-9);
  if (type == mitral::RingType::Complete)
  {
    const Point3 medial = frame.ToValve(input[46] + mapped.Displacement[46]);
    CHECK_NEAR((medial - ring.Anterior.front()).norm(), 0.0, 1e-9);
  }
  std::cout << "mapping: " << covered << " nodes covered, " << anterior
            << " anterior, worst distance to the ring " << worst << " mm\n";
  // Bad input.
  CHECK(!mitral::MapAnnulusOntoRing(
    frame, { { 62.0, 293.0 } }, { input[0], input[1] }, ring, type, mapped, &error));
  CHECK(error.find("2 nodes") != std::string::npos);
  return mapped.Displacement;
}

void CheckRigidMotion()
{
  const std::vector<Point3> reference =
    CheckMapping(Eigen::Isometry3d::Identity(), mitral::RingType::Complete);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -0.8, 0.5).normalized()));
  pose.pretranslate(Eigen::Vector3d(-35.0, 72.0, 14.0));
  const std::vector<Point3> moved = CheckMapping(pose, mitral::RingType::Complete);
  double worst = 0.0;
  for (std::size_t k = 0; k < reference.size(); ++k)
  {
    worst = std::max(worst, (pose.linear() * reference[k] - moved[k]).norm());
  }
  std::cout << "rigid motion: displacements rotate with the valve within " << worst << " mm\n";
  CHECK(worst < 1e-9);
  CheckMapping(pose, mitral::RingType::PosteriorBand);
}

void CheckSizing()
{
  // A circular annulus of radius 16 mm, anterior arc 120 degrees centred on +x, and a free edge
  // of radius 6 mm, 12 mm below: the trigones span 120 · 76/121 degrees.
  mitral::ValveFrame frame;
  const std::vector<Point3> annulus = EllipticAnnulus(72, 16.0, 16.0, 0.0, 0.0);
  std::vector<Point3> freeEdge = EllipticAnnulus(72, 6.0, 6.0, 0.0, 0.0);
  for (Point3& p : freeEdge)
  {
    p.z() = -12.0;
  }
  mitral::RingSizing sizing;
  std::string error;
  CHECK(mitral::ChooseRingSize(frame, { { 60.0, 300.0 } }, annulus, freeEdge, sizing, &error));
  const double half = 0.5 * 120.0 * mitral::TrigoneArcFraction * mitral::Pi / 180.0;
  // The loop between nodes 5 degrees apart is a chord: allow for its sagitta.
  CHECK_NEAR(sizing.IntertrigonalDistance, 2.0 * 16.0 * std::sin(half), 0.02);
  CHECK_NEAR(sizing.AnteriorLeafletHeight, std::hypot(10.0, 12.0), 1e-9);
  CHECK_NEAR(sizing.SizeByTrigones, sizing.IntertrigonalDistance / 0.64, 1e-12);
  CHECK_NEAR(sizing.SizeByLeaflet, sizing.AnteriorLeafletHeight / 0.75, 1e-12);
  // ITD ≈ 19.55 mm → 30.5 mm; height 15.62 mm → 20.8 mm: the smaller, clamped to 24.
  CHECK(sizing.Size == mitral::SmallestRingSize);
  std::cout << "sizing: intertrigonal " << sizing.IntertrigonalDistance << " mm, anterior leaflet "
            << sizing.AnteriorLeafletHeight << " mm -> sizes " << sizing.SizeByTrigones << " / "
            << sizing.SizeByLeaflet << " -> " << sizing.Size << "\n";
  // A taller anterior leaflet (free edge of radius 2 mm, 20 mm below: 24.4 mm → 32.6 mm):
  // the trigones decide, 30.5 mm → label 30.
  for (Point3& p : freeEdge)
  {
    p = Point3(p.x() / 3.0, p.y() / 3.0, -20.0);
  }
  CHECK(mitral::ChooseRingSize(frame, { { 60.0, 300.0 } }, annulus, freeEdge, sizing, &error));
  CHECK_NEAR(sizing.AnteriorLeafletHeight, std::hypot(14.0, 20.0), 1e-9);
  CHECK(sizing.Size == 30);
  // Clamped to the labels.
  const std::vector<Point3> huge = EllipticAnnulus(72, 40.0, 40.0, 0.0, 0.0);
  CHECK(mitral::ChooseRingSize(frame, { { 60.0, 300.0 } }, huge, freeEdge, sizing, &error));
  CHECK(sizing.Size == mitral::LargestRingSize);
  CHECK(!mitral::ChooseRingSize(frame, { { 60.0, 300.0 } }, annulus, {}, sizing, &error));
  CHECK(error.find("0 nodes") != std::string::npos);
}

/// Length of the closed loop @p loop.
double LoopLength(const std::vector<Point3>& loop)
{
  double length = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k)
  {
    length += (loop[(k + 1) % loop.size()] - loop[k]).norm();
  }
  return length;
}

void CheckPlaceRing()
{
  // The valve of CheckSizing, moved: frame origin (5, -3, 2), axes rotated about a tilted axis.
  mitral::RingValve valve;
  const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(0.8, Eigen::Vector3d(0.2, 0.4, 0.9).normalized()).toRotationMatrix();
  valve.Landmarks.Frame.Origin = Point3(5.0, -3.0, 2.0);
  valve.Landmarks.Frame.Axes = rotation.transpose(); // rows: the frame's axes in input space
  const mitral::ValveFrame& frame = valve.Landmarks.Frame;
  for (const Point3& p : EllipticAnnulus(72, 16.0, 16.0, 0.0, 0.0))
  {
    valve.Annulus.push_back(frame.ToInput(p));
    valve.AnnulusNodes.push_back(100 + static_cast<int>(valve.AnnulusNodes.size()));
  }
  for (const Point3& p : EllipticAnnulus(72, 6.0, 6.0, 0.0, 0.0))
  {
    valve.FreeEdge.push_back(frame.ToInput(Point3(p.x(), p.y(), -12.0)));
  }
  mitral::RingOptions options; // automatic size, complete saddle ring
  mitral::RingPlacement placement;
  std::string error;
  CHECK(mitral::PlaceRing(valve, options, placement, &error));
  CHECK(placement.Size == 24.0 && placement.Sizing.Size == 24);
  CHECK_NEAR(placement.Sizing.AnteriorLeafletHeight, std::hypot(10.0, 12.0), 1e-9);
  CHECK_NEAR(placement.Ring.Anteroposterior, 18.0, 1e-12);
  CHECK(placement.Closed && placement.Warnings.empty());
  // The mapping is MapAnnulusOntoRing's; the largest motion its largest covered displacement.
  mitral::AnnulusOnRing mapped;
  CHECK(mitral::MapAnnulusOntoRing(frame,
                                   valve.Landmarks.CommissureAngles,
                                   valve.Annulus,
                                   placement.Ring,
                                   mitral::RingType::Complete,
                                   mapped,
                                   &error));
  double largest = 0.0;
  int largestNode = -1;
  for (std::size_t k = 0; k < valve.Annulus.size(); ++k)
  {
    CHECK(placement.Mapped.Covered[k] == 1);
    CHECK_NEAR((placement.Mapped.Displacement[k] - mapped.Displacement[k]).norm(), 0.0, 1e-12);
    if (mapped.Displacement[k].norm() > largest)
    {
      largest = mapped.Displacement[k].norm();
      largestNode = 100 + static_cast<int>(k);
    }
  }
  CHECK_NEAR(placement.MaximumDisplacement, largest, 1e-12);
  CHECK(placement.MaximumDisplacementNode == largestNode);
  // Every node lands on the ring (in valve coordinates); the commissural nodes of this 32 mm
  // wide annulus must come in to a ring 24 mm wide, 16 - 12 = 4 mm.
  const std::vector<Point3> loop = Closed(placement.Ring.CentreLine(mitral::RingType::Complete));
  for (std::size_t k = 0; k < valve.Annulus.size(); ++k)
  {
    const Point3 landed = frame.ToValve(valve.Annulus[k] + placement.Mapped.Displacement[k]);
    CHECK(mitral::DistanceToPolyline(landed, loop) < 1e-9);
  }
  CHECK(largest >= 4.0);
  // The centre line, in input coordinates.
  const std::vector<Point3> line = placement.Ring.CentreLine(mitral::RingType::Complete);
  CHECK(placement.CentreLine.size() == line.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < line.size(); ++k)
  {
    worst = std::max(worst, (placement.CentreLine[k] - frame.ToInput(line[k])).norm());
  }
  CHECK(worst < 1e-12);
  std::cout << "PlaceRing: size " << placement.Size << " mm, largest annulus motion " << largest
            << " mm (node " << largestNode << ")\n";

  // The annulus after the ring: a fan of triangles over the annulus and its centre.
  mitral::FEModel model;
  model.Nodes.assign(100, frame.Origin);
  model.Nodes.insert(model.Nodes.end(), valve.Annulus.begin(), valve.Annulus.end());
  std::vector<int> annulusIds;
  for (int k = 0; k < 72; ++k)
  {
    model.AddElement(mitral::ElementKind::Triangle, { 0, 100 + k, 100 + (k + 1) % 72 });
    annulusIds.push_back(100 + k);
  }
  model.NodeSets.push_back({ "ANNULUS", annulusIds });
  const double before = mitral::FindMeasure(mitral::MeasureValve(model), "AnnulusPerimeter");
  const std::vector<mitral::ValveMeasure> after = mitral::MeasureAfterRing(model, valve, placement);
  std::vector<Point3> moved;
  for (std::size_t k = 0; k < valve.Annulus.size(); ++k)
  {
    moved.push_back(valve.Annulus[k] + placement.Mapped.Displacement[k]);
  }
  CHECK_NEAR(before, LoopLength(valve.Annulus), 1e-9);
  CHECK_NEAR(mitral::FindMeasure(after, "AnnulusPerimeter"), LoopLength(moved), 1e-9);
  CHECK_NEAR(
    mitral::FindMeasure(after, "AnnulusPerimeter"), LoopLength(line), 0.01 * LoopLength(line));
  std::cout << "MeasureAfterRing: annulus perimeter " << before << " -> "
            << mitral::FindMeasure(after, "AnnulusPerimeter") << " mm (ring " << LoopLength(line)
            << " mm)\n";

  // A posterior band covers the posterior nodes only; its centre line is open.
  options.Type = mitral::RingType::PosteriorBand;
  options.AutoSize = false;
  options.Size = 32.0;
  CHECK(mitral::PlaceRing(valve, options, placement, &error));
  CHECK(!placement.Closed && placement.Size == 32.0);
  int covered = 0;
  for (std::size_t k = 0; k < valve.Annulus.size(); ++k)
  {
    covered += placement.Mapped.Covered[k];
    CHECK(!placement.Mapped.Covered[k] || !placement.Mapped.Anterior[k]);
  }
  CHECK(covered > 0 && covered < 72);

  // A 24 mm ring on a 40 mm radius annulus moves nodes farther than LargeAnnulusMotion.
  mitral::RingValve wide = valve;
  wide.Annulus.clear();
  for (const Point3& p : EllipticAnnulus(72, 40.0, 40.0, 0.0, 0.0))
  {
    wide.Annulus.push_back(frame.ToInput(p));
  }
  options = mitral::RingOptions();
  options.AutoSize = false;
  options.Size = 24.0;
  CHECK(mitral::PlaceRing(wide, options, placement, &error));
  CHECK(placement.MaximumDisplacement > mitral::LargeAnnulusMotion);
  CHECK(placement.Warnings.size() == 1u &&
        placement.Warnings[0].find("The 24 mm ring moves annulus node") == 0);

  // Refusals.
  options.Size = 31.0;
  CHECK(!mitral::PlaceRing(valve, options, placement, &error));
  CHECK(error.find("Cannot place a ring: ") == 0 && error.find("31") != std::string::npos);
  mitral::RingValve small = valve;
  small.Annulus.resize(2);
  small.AnnulusNodes.resize(2);
  CHECK(!mitral::PlaceRing(small, mitral::RingOptions(), placement, &error));
  CHECK(error.find("the input has 2 NSET_ANNULUS nodes") != std::string::npos);
  small.Annulus.clear();
  small.HasAnnulusSet = false;
  CHECK(!mitral::PlaceRing(small, mitral::RingOptions(), placement, &error));
  CHECK(error.find("the input has no NSET_ANNULUS set") != std::string::npos);
  mitral::RingValve noFreeEdge = valve;
  noFreeEdge.FreeEdge.clear();
  CHECK(!mitral::PlaceRing(noFreeEdge, mitral::RingOptions(), placement, &error));
  CHECK(error.find("Cannot size the ring: ") == 0 &&
        error.find("turn AutoSize off and set RingSize.") != std::string::npos);
}
}

int main()
{
  CheckLabels();
  for (double size : { 24.0, 32.0, 40.0 })
  {
    CheckShape(size);
  }
  CheckRigidMotion();
  CheckSizing();
  CheckPlaceRing();
  return mitraltest::Finish("TestAnnuloplastyRing");
}
