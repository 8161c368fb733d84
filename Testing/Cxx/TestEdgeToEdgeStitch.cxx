// SPDX-License-Identifier: BSD-3-Clause
// mitral::PlaceEdgeToEdgeStitch on an analytic conical valve whose anterior leaflet has finer
// nodes than its posterior one: the position's fraction, pairing order and count, the inserted
// nodes, a conforming mesh, the displacements, and the stitches that cannot be placed; the
// closure measures' split of the orifice at a stitch, against the circle's segments; the whole
// step (StitchLeaflets: clip devices, a picked point, the displacements, the smallest angle
// before and after, progress and refusals).
#include "ClosureMeasures.h"
#include "EdgeToEdgeStitch.h"
#include "MeshQuality.h"
#include "TestHarness.h"

#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <vector>

using mitral::Point3;

namespace
{
constexpr double FreeEdgeRadius = 10.0;

/// A cone from the annulus (radius 15, z = 0) to the free edge (radius 10, z = -5), 6 rows; the
/// anterior leaflet (θ in (-90, 90)) has 60 columns, the posterior 40, commissures at ±90.
struct Cone
{
  mitral::SurfaceCut Mesh;
  std::vector<char> FreeEdge;
  std::vector<mitral::LeafletSide> Side;
  mitral::ValveLandmarks Landmarks;
};

Cone MakeCone()
{
  Cone cone;
  std::vector<double> angles;
  for (int k = 0; k < 60; ++k)
  {
    angles.push_back(-90.0 + 3.0 * k);
  }
  for (int k = 0; k < 40; ++k)
  {
    angles.push_back(90.0 + 4.5 * k);
  }
  const int columns = static_cast<int>(angles.size());
  const int rows = 6;
  for (int c = 0; c < columns; ++c)
  {
    const double t = angles[static_cast<std::size_t>(c)] / mitral::DegreesPerRadian;
    for (int r = 0; r < rows; ++r)
    {
      const double radius = 15.0 - (15.0 - FreeEdgeRadius) * r / (rows - 1.0);
      cone.Mesh.Nodes.emplace_back(
        radius * std::cos(t), radius * std::sin(t), -5.0 * r / (rows - 1.0));
      cone.FreeEdge.push_back(r == rows - 1);
    }
  }
  for (int c = 0; c < columns; ++c)
  {
    const int d = (c + 1) % columns;
    const bool anterior = c < 60;
    for (int r = 0; r + 1 < rows; ++r)
    {
      const int a = c * rows + r, b = d * rows + r;
      for (const std::vector<int>& tri :
           { std::vector<int>{ a, b, b + 1 }, std::vector<int>{ a, b + 1, a + 1 } })
      {
        cone.Mesh.Kept.push_back({ static_cast<int>(cone.Mesh.Kept.size()), true, tri });
        cone.Side.push_back(anterior ? mitral::LeafletSide::Anterior
                                     : mitral::LeafletSide::Posterior);
      }
    }
  }
  cone.Mesh.InputNodeCount = static_cast<int>(cone.Mesh.Nodes.size());
  cone.Mesh.OnPlane.assign(cone.Mesh.Nodes.size(), 0u);
  cone.Landmarks.CommissureAngles = { { 90.0, 270.0 } };
  return cone;
}

double Angle(const Point3& p)
{
  return std::atan2(p.y(), p.x()) * mitral::DegreesPerRadian;
}

std::map<std::pair<int, int>, int> EdgeUses(const mitral::SurfaceCut& mesh)
{
  std::map<std::pair<int, int>, int> uses;
  for (const mitral::CutFace& face : mesh.Kept)
  {
    for (std::size_t k = 0; k < face.Nodes.size(); ++k)
    {
      const int a = face.Nodes[k], b = face.Nodes[(k + 1) % face.Nodes.size()];
      ++uses[{ std::min(a, b), std::max(a, b) }];
    }
  }
  return uses;
}

double Area(const mitral::SurfaceCut& mesh)
{
  double area = 0.0;
  for (const mitral::CutFace& face : mesh.Kept)
  {
    const Point3& a = mesh.Nodes[static_cast<std::size_t>(face.Nodes[0])];
    const Point3& b = mesh.Nodes[static_cast<std::size_t>(face.Nodes[1])];
    const Point3& c = mesh.Nodes[static_cast<std::size_t>(face.Nodes[2])];
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

double WorstAngle(const mitral::SurfaceCut& mesh)
{
  mitral::QualitySummary quality;
  for (const mitral::CutFace& face : mesh.Kept)
  {
    std::vector<Point3> corners;
    for (int id : face.Nodes)
    {
      corners.push_back(mesh.Nodes[static_cast<std::size_t>(id)]);
    }
    quality.Add(corners.data(), static_cast<int>(corners.size()));
  }
  return quality.MinimumAngle;
}

void TestFraction()
{
  mitral::ValveLandmarks landmarks;
  landmarks.CommissureAngles = { { 90.0, 270.0 } };
  double f = -1.0;
  CHECK(mitral::StitchFraction(landmarks, 0.0, f));
  CHECK_NEAR(f, 0.5, 1e-12);
  CHECK(mitral::StitchFraction(landmarks, 45.0, f));
  CHECK_NEAR(f, 0.25, 1e-12);
  CHECK(mitral::StitchFraction(landmarks, -45.0, f));
  CHECK_NEAR(f, 0.75, 1e-12);
  CHECK(mitral::StitchFraction(landmarks, 315.0, f));
  CHECK_NEAR(f, 0.75, 1e-12);
  CHECK(!mitral::StitchFraction(landmarks, 90.0, f));
  CHECK(!mitral::StitchFraction(landmarks, 180.0, f));
  CHECK(!mitral::StitchFraction(landmarks, std::nan(""), f));
  // Asymmetric commissures: the anterior arc from 280 through 0 to 70 degrees (150 degrees).
  landmarks.CommissureAngles = { { 70.0, 280.0 } };
  CHECK(mitral::StitchFraction(landmarks, 0.0, f));
  CHECK_NEAR(f, 70.0 / 150.0, 1e-12);
}

void TestPairing(double position)
{
  Cone cone = MakeCone();
  const auto before = EdgeUses(cone.Mesh);
  const double areaBefore = Area(cone.Mesh);
  const double angleBefore = WorstAngle(cone.Mesh);
  const std::size_t facesBefore = cone.Mesh.Kept.size();
  mitral::StitchPlacement stitch;
  std::string why;
  const double width = 6.0;
  CHECK(mitral::PlaceEdgeToEdgeStitch(
    cone.Mesh, cone.FreeEdge, cone.Side, cone.Landmarks, position, width, stitch, &why));
  CHECK(why.empty());
  // Counts: the anterior spacing is 0.524 mm, the posterior 0.785 mm: 11-12 anterior nodes in
  // 6 mm, 7-8 posterior ones, so 4-5 nodes are inserted on the posterior side.
  std::cout << "position " << position << ": " << stitch.Anterior.size() << " pairs, "
            << cone.Mesh.NewNodes.size() << " nodes inserted\n";
  CHECK(stitch.Anterior.size() == stitch.Posterior.size());
  CHECK(stitch.Anterior.size() >= 11 && stitch.Anterior.size() <= 12);
  CHECK(cone.Mesh.NewNodes.size() == stitch.Anterior.size() - 7 ||
        cone.Mesh.NewNodes.size() == stitch.Anterior.size() - 8);
  CHECK_NEAR(stitch.Fraction, (90.0 - position) / 180.0, 1e-12);
  const double length = FreeEdgeRadius * mitral::Pi;
  CHECK_NEAR(stitch.AnteriorEdgeLength, length, 0.02 * length);
  CHECK_NEAR(stitch.PosteriorEdgeLength, length, 0.02 * length);
  CHECK(stitch.AnteriorSpan <= width + 1e-9 && stitch.AnteriorSpan > width - 2 * 0.53);
  CHECK(stitch.PosteriorSpan <= width + 1e-9 && stitch.PosteriorSpan > width - 2 * 0.79);
  // Order: from the anterolateral commissure, the anterior angle falls and the posterior rises;
  // the cone is symmetric about the y axis, so partners mirror each other (θ_A + θ_P = 180°) to
  // within the coarser spacing.
  for (std::size_t k = 0; k < stitch.Anterior.size(); ++k)
  {
    const Point3& a = cone.Mesh.Nodes[static_cast<std::size_t>(stitch.Anterior[k])];
    const Point3& p = cone.Mesh.Nodes[static_cast<std::size_t>(stitch.Posterior[k])];
    CHECK_NEAR(a.z(), -5.0, 1e-9);
    CHECK_NEAR(p.z(), -5.0, 1e-9);
    double sum = Angle(a) + Angle(p);
    sum += sum < 0.0 ? 360.0 : 0.0;
    CHECK_NEAR(sum, 180.0, 4.5);
    if (k > 0)
    {
      CHECK(Angle(a) < Angle(cone.Mesh.Nodes[static_cast<std::size_t>(stitch.Anterior[k - 1])]));
      double now = Angle(p),
             then = Angle(cone.Mesh.Nodes[static_cast<std::size_t>(stitch.Posterior[k - 1])]);
      now += now < 0.0 ? 360.0 : 0.0;
      then += then < 0.0 ? 360.0 : 0.0;
      CHECK(now > then);
    }
  }
  // Centre: the middle of the anterior stitch lies at the fraction's angle.
  const Point3 first = cone.Mesh.Nodes[static_cast<std::size_t>(stitch.Anterior.front())];
  const Point3 last = cone.Mesh.Nodes[static_cast<std::size_t>(stitch.Anterior.back())];
  CHECK_NEAR(0.5 * (Angle(first) + Angle(last)), position, 3.0);
  // Conforming: every inserted node splits one free-edge (boundary) edge; no edge is used more
  // than twice; the new boundary edges run along the free edge; the area is unchanged.
  const auto after = EdgeUses(cone.Mesh);
  int boundaryBefore = 0, boundaryAfter = 0;
  for (const auto& entry : before)
  {
    boundaryBefore += entry.second == 1;
  }
  for (const auto& entry : after)
  {
    CHECK(entry.second <= 2);
    if (entry.second == 1)
    {
      ++boundaryAfter;
      for (int id : { entry.first.first, entry.first.second })
      {
        const bool onEdge = id >= cone.Mesh.InputNodeCount ||
                            cone.FreeEdge[static_cast<std::size_t>(id)] ||
                            cone.Mesh.Nodes[static_cast<std::size_t>(id)].z() > -1e-9;
        CHECK(onEdge);
      }
    }
  }
  CHECK(boundaryAfter == boundaryBefore + static_cast<int>(cone.Mesh.NewNodes.size()));
  CHECK(cone.Mesh.Kept.size() == facesBefore + cone.Mesh.NewNodes.size());
  CHECK_NEAR(Area(cone.Mesh), areaBefore, 1e-9 * areaBefore);
  const double angleAfter = WorstAngle(cone.Mesh);
  std::cout << "  smallest angle " << angleBefore << " -> " << angleAfter << " degrees\n";
  CHECK(angleAfter > 0.5 * angleBefore);
  // Displacements: each pair meets at its midpoint; every other node stays.
  const std::vector<Point3> motion = mitral::StitchDisplacements(cone.Mesh.Nodes, stitch);
  std::vector<char> stitched(cone.Mesh.Nodes.size(), 0);
  for (std::size_t k = 0; k < stitch.Anterior.size(); ++k)
  {
    const auto a = static_cast<std::size_t>(stitch.Anterior[k]);
    const auto p = static_cast<std::size_t>(stitch.Posterior[k]);
    stitched[a] = stitched[p] = 1;
    CHECK(((cone.Mesh.Nodes[a] + motion[a]) - (cone.Mesh.Nodes[p] + motion[p])).norm() < 1e-12);
    CHECK_NEAR(motion[a].norm(), 0.5 * (cone.Mesh.Nodes[a] - cone.Mesh.Nodes[p]).norm(), 1e-12);
  }
  for (std::size_t n = 0; n < motion.size(); ++n)
  {
    CHECK(stitched[n] || motion[n].norm() == 0.0);
  }
}

void TestBad()
{
  std::string why;
  mitral::StitchPlacement stitch;
  {
    Cone cone = MakeCone();
    CHECK(!mitral::PlaceEdgeToEdgeStitch(
      cone.Mesh, cone.FreeEdge, cone.Side, cone.Landmarks, 0.0, 40.0, stitch, &why));
    CHECK(why.find("StitchWidth 40 mm is wider than the anterior free edge") != std::string::npos);
    CHECK(cone.Mesh.NewNodes.empty());
  }
  {
    Cone cone = MakeCone();
    CHECK(!mitral::PlaceEdgeToEdgeStitch(
      cone.Mesh, cone.FreeEdge, cone.Side, cone.Landmarks, 80.0, 6.0, stitch, &why));
    CHECK(why.find("runs past the commissure") != std::string::npos);
  }
  {
    Cone cone = MakeCone();
    CHECK(!mitral::PlaceEdgeToEdgeStitch(
      cone.Mesh, cone.FreeEdge, cone.Side, cone.Landmarks, 180.0, 6.0, stitch, &why));
    CHECK(why.find("Position 180 degrees is not on the coaptation line") != std::string::npos);
  }
  {
    Cone cone = MakeCone();
    std::fill(cone.FreeEdge.begin(), cone.FreeEdge.end(), 0);
    CHECK(!mitral::PlaceEdgeToEdgeStitch(
      cone.Mesh, cone.FreeEdge, cone.Side, cone.Landmarks, 0.0, 6.0, stitch, &why));
    CHECK(why.find("anterior leaflet has no free edge") != std::string::npos);
  }
  {
    Cone cone = MakeCone();
    CHECK(!mitral::PlaceEdgeToEdgeStitch(
      cone.Mesh, cone.FreeEdge, cone.Side, cone.Landmarks, 0.0, 0.3, stitch, &why));
    CHECK(why.find("at least 2 on each leaflet") != std::string::npos);
    CHECK(!mitral::PlaceEdgeToEdgeStitch(
      cone.Mesh, cone.FreeEdge, cone.Side, cone.Landmarks, 0.0, -1.0, stitch, &why));
    CHECK(why.find("StitchWidth -1 mm is not a positive length") != std::string::npos);
  }
}

void TestDevices()
{
  const mitral::ClipDevice* devices = mitral::ClipDevices();
  for (int k = 0; k < mitral::ClipDeviceCount; ++k)
  {
    CHECK(devices[k].GraspWidth >= 4.0 && devices[k].GraspWidth <= 10.0);
    CHECK(devices[k].ArmLength >= 9.0 && devices[k].ArmLength <= 12.0);
  }
  CHECK(std::string(devices[3].Name) == "MitraClip G4 NTW" && devices[3].GraspWidth == 6.0);
  CHECK(std::string(devices[6].Name) == "PASCAL" && devices[6].GraspWidth == 10.0);
}

void TestStitchLeaflets()
{
  const Cone cone = MakeCone();
  mitral::StitchValve valve;
  valve.Surface = cone.Mesh;
  valve.FreeEdge = cone.FreeEdge;
  valve.Sides = cone.Side;
  valve.Landmarks = cone.Landmarks;
  mitral::StitchOptions options; // custom 6 mm stitch at A2-P2
  mitral::StitchedLeaflets result;
  std::string error;
  std::vector<double> progress;
  CHECK(mitral::StitchLeaflets(
    valve, options, result, &error, [&](double f) { progress.push_back(f); }));
  CHECK(progress == std::vector<double>({ 0.3, 0.6 }));
  CHECK(result.Width == 6.0 && result.ArmLength == 0.0 && result.Position == 0.0);
  // The same placement as PlaceEdgeToEdgeStitch on its own.
  mitral::SurfaceCut direct = cone.Mesh;
  mitral::StitchPlacement placement;
  std::string why;
  CHECK(mitral::PlaceEdgeToEdgeStitch(
    direct, cone.FreeEdge, cone.Side, cone.Landmarks, 0.0, 6.0, placement, &why));
  CHECK(result.Placement.Anterior == placement.Anterior);
  CHECK(result.Placement.Posterior == placement.Posterior);
  CHECK(result.Mesh.Nodes.size() == direct.Nodes.size() &&
        result.Mesh.Kept.size() == direct.Kept.size());
  CHECK_NEAR(result.Placement.Fraction, 0.5, 1e-12);
  // Each pair meets at its midpoint; every other node stays.
  CHECK(result.Displacement.size() == result.Mesh.Nodes.size());
  std::vector<char> stitched(result.Mesh.Nodes.size(), 0);
  for (std::size_t k = 0; k < placement.Anterior.size(); ++k)
  {
    const auto a = static_cast<std::size_t>(placement.Anterior[k]);
    const auto b = static_cast<std::size_t>(placement.Posterior[k]);
    const Point3 middle = 0.5 * (result.Mesh.Nodes[a] + result.Mesh.Nodes[b]);
    CHECK_NEAR((result.Mesh.Nodes[a] + result.Displacement[a] - middle).norm(), 0.0, 1e-12);
    CHECK_NEAR((result.Mesh.Nodes[b] + result.Displacement[b] - middle).norm(), 0.0, 1e-12);
    stitched[a] = stitched[b] = 1;
  }
  for (std::size_t p = 0; p < stitched.size(); ++p)
  {
    CHECK(stitched[p] || result.Displacement[p].norm() == 0.0);
  }
  // The smallest angles, and the warning exactly when the inserted nodes lowered it.
  CHECK_NEAR(result.MinimumAngleBefore, WorstAngle(cone.Mesh), 1e-12);
  CHECK_NEAR(result.MinimumAngleAfter, WorstAngle(direct), 1e-12);
  CHECK(result.MinimumAngleAfter <= result.MinimumAngleBefore);
  const bool lowered = result.MinimumAngleAfter < result.MinimumAngleBefore - 1e-9;
  CHECK(result.Warnings.size() == (lowered ? 1u : 0u));
  if (lowered)
  {
    CHECK(result.Warnings[0].find("lowered the leaflet's smallest angle") != std::string::npos);
  }
  std::cout << "StitchLeaflets: " << placement.Anterior.size() << " pairs, "
            << result.Mesh.NewNodes.size() << " nodes inserted, smallest angle "
            << result.MinimumAngleBefore << " -> " << result.MinimumAngleAfter << " degrees\n";

  // A clip device sets the width and the arm length; the PASCAL grasps 10 mm.
  options.Device = 7;
  CHECK(mitral::StitchLeaflets(valve, options, result, &error));
  CHECK(result.Width == 10.0 && result.ArmLength == mitral::ClipDevices()[6].ArmLength);
  CHECK(result.Placement.Anterior.size() > placement.Anterior.size());

  // A picked point on the anterior free edge at 30 degrees places the stitch at 30 degrees.
  options = mitral::StitchOptions();
  options.UseStitchPoint = true;
  options.Position = -50.0; // ignored
  const double t = 30.0 / mitral::DegreesPerRadian;
  options.StitchPoint = Point3(FreeEdgeRadius * std::cos(t), FreeEdgeRadius * std::sin(t), -5.0);
  CHECK(mitral::StitchLeaflets(valve, options, result, &error));
  CHECK_NEAR(result.Position, 30.0, 1e-9);
  mitral::StitchOptions at30;
  at30.Position = 30.0;
  mitral::StitchedLeaflets expected;
  CHECK(mitral::StitchLeaflets(valve, at30, expected, &error));
  CHECK(result.Placement.Anterior == expected.Placement.Anterior);
  CHECK_NEAR(result.Placement.Fraction, expected.Placement.Fraction, 1e-9);
  CHECK_NEAR(expected.Placement.Fraction, (90.0 - 30.0) / 180.0, 1e-12);

  // Refusals: whole sentences naming the value.
  options = mitral::StitchOptions();
  options.Device = 9;
  CHECK(!mitral::StitchLeaflets(valve, options, result, &error));
  CHECK(error == "Cannot stitch: Device 9 is neither 0 (Custom) nor one of the clips 1-8.");
  options.Device = 0;
  options.Width = 40.0;
  CHECK(!mitral::StitchLeaflets(valve, options, result, &error));
  CHECK(error.find("Cannot stitch: StitchWidth 40 mm is wider than the anterior free edge") == 0);
  CHECK(error.back() == '.');
}
}

/// An open annulus (a circle of radius 10, no leaflet over it) with stitch nodes whose centre
/// lies at y = 2: the orifice splits into the circle's segments above and below y = 2.
void TestOrificeSplit()
{
  mitral::FEModel model;
  std::vector<int> annulus;
  const int around = 256;
  for (int k = 0; k < around; ++k)
  {
    const double t = 2.0 * mitral::Pi * k / around;
    model.Nodes.emplace_back(10.0 * std::cos(t), 10.0 * std::sin(t), 0.0);
    annulus.push_back(k);
  }
  // One leaflet triangle outside the annulus, so that the model has a shell.
  const int t0 = static_cast<int>(model.Nodes.size());
  model.Nodes.emplace_back(30.0, 0.0, -1.0);
  model.Nodes.emplace_back(31.0, 0.0, -1.0);
  model.Nodes.emplace_back(30.0, 1.0, -1.0);
  model.AddElement(mitral::ElementKind::Triangle, { t0, t0 + 1, t0 + 2 });
  model.NodeSets.push_back({ "ANNULUS", annulus });
  model.HasLandmarks = true;
  model.Landmarks.CommissureAngles = { { 90.0, 270.0 } }; // the lateral side is +y
  auto rows = [&]()
  {
    std::map<std::string, double> values;
    for (const mitral::ValveMeasure& row : mitral::MeasureClosure(model, 0.5))
    {
      values[row.Name] = row.Value;
    }
    return values;
  };
  const std::map<std::string, double> plain = rows();
  CHECK(plain.count("RegurgitantOrificeArea") == 1);
  CHECK(plain.count("OrificeAreaLateral") == 0);
  const int s0 = static_cast<int>(model.Nodes.size());
  model.Nodes.emplace_back(3.0, 1.0, 0.0);
  model.Nodes.emplace_back(-3.0, 3.0, 0.0);
  model.NodeSets.push_back({ "STITCH_ANTERIOR", { s0 } });
  model.NodeSets.push_back({ "STITCH_POSTERIOR", { s0 + 1 } });
  const std::map<std::string, double> split = rows();
  const double polygon = 0.5 * around * 100.0 * std::sin(2.0 * mitral::Pi / around);
  const double lateral = 100.0 * std::acos(0.2) - 2.0 * std::sqrt(96.0);
  std::cout << "orifice " << split.at("RegurgitantOrificeArea") << " mm2 (polygon " << polygon
            << "), lateral " << split.at("OrificeAreaLateral") << " (segment " << lateral
            << "), medial " << split.at("OrificeAreaMedial") << "\n";
  CHECK_NEAR(split.at("RegurgitantOrificeArea"), polygon, 0.005 * polygon);
  CHECK_NEAR(split.at("OrificeAreaLateral"), lateral, 0.01 * lateral);
  CHECK_NEAR(split.at("OrificeAreaMedial"), polygon - lateral, 0.01 * (polygon - lateral));
  CHECK_NEAR(split.at("OrificeAreaLateral") + split.at("OrificeAreaMedial"),
             split.at("RegurgitantOrificeArea"),
             1e-9);
}

int main()
{
  TestOrificeSplit();
  TestFraction();
  TestPairing(0.0);
  TestPairing(30.0);
  TestPairing(-50.0);
  TestBad();
  TestDevices();
  TestStitchLeaflets();
  return mitraltest::Finish("TestEdgeToEdgeStitch");
}
