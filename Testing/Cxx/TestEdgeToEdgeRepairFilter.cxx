// SPDX-License-Identifier: BSD-3-Clause
// vtkEdgeToEdgeRepair on the sample valves (with chordae, after a resection), on every member of
// the varied-valve family and in a moved pose: pairs, widths, a conforming mesh, the arrays passed
// through, the displacements, the device presets and bad input.
#include "FilterTestUtilities.h"
#include "MitralArrays.h"
#include "TestHarness.h"
#include "ValveFamily.h"
#include "vtkChordaeGenerator.h"
#include "vtkEdgeToEdgeRepair.h"
#include "vtkPointCloudToLeaflet.h"
#include "vtkResectionClip.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <Eigen/Geometry>

#include <cmath>
#include <map>

using mitral::Point3;
using mitraltest::CountMembers;
using mitraltest::FieldValue;

namespace
{
std::string DataDir;

vtkSmartPointer<vtkUnstructuredGrid> Leaflet(vtkPolyData* cloud,
                                             int columns = 36,
                                             double smoothing = 0.0)
{
  vtkNew<vtkPointCloudToLeaflet> leaflet;
  leaflet->SetInputData(cloud);
  leaflet->SetCircumferentialPoints(columns);
  leaflet->SetSmoothing(smoothing);
  leaflet->Update();
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(leaflet->GetOutput());
  return out;
}

vtkSmartPointer<vtkUnstructuredGrid> WithChordae(vtkUnstructuredGrid* mesh)
{
  vtkNew<vtkChordaeGenerator> chordae;
  chordae->SetInputData(mesh);
  chordae->Update();
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(chordae->GetOutput());
  return out;
}

vtkSmartPointer<vtkUnstructuredGrid> Stitch(vtkDataSet* mesh,
                                            double position = 0.0,
                                            double width = 6.0,
                                            int device = 0,
                                            mitraltest::MessageCatcher* catcher = nullptr)
{
  vtkNew<vtkEdgeToEdgeRepair> stitch;
  if (catcher)
  {
    catcher->Watch(stitch);
  }
  stitch->SetInputData(mesh);
  stitch->SetPosition(position);
  stitch->SetStitchWidth(width);
  stitch->SetDevice(device);
  stitch->Update();
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(stitch->GetOutput());
  return out;
}

/// Boundary edges of the shell elements (used by one shell), as node pairs.
std::vector<std::pair<vtkIdType, vtkIdType>> BoundaryEdges(vtkUnstructuredGrid* mesh)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> uses;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    const int type = mesh->GetCellType(c);
    if (type != VTK_TRIANGLE && type != VTK_QUAD)
    {
      continue;
    }
    mesh->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % ids->GetNumberOfIds());
      ++uses[{ std::min(a, b), std::max(a, b) }];
    }
  }
  std::vector<std::pair<vtkIdType, vtkIdType>> edges;
  for (const auto& entry : uses)
  {
    CHECK(entry.second <= 2);
    if (entry.second == 1)
    {
      edges.push_back(entry.first);
    }
  }
  return edges;
}

/// Boundary edges with a node off both the free edge and the annulus (e.g. cut edges).
int OtherBoundaryEdges(vtkUnstructuredGrid* mesh)
{
  vtkDataArray* freeEdge = mesh->GetPointData()->GetArray("NSET_FREE_EDGE");
  vtkDataArray* annulus = mesh->GetPointData()->GetArray("NSET_ANNULUS");
  int count = 0;
  for (const auto& [a, b] : BoundaryEdges(mesh))
  {
    const bool onFree = mitral::InSet(freeEdge, a) && mitral::InSet(freeEdge, b);
    const bool onAnnulus = mitral::InSet(annulus, a) && mitral::InSet(annulus, b);
    count += !onFree && !onAnnulus;
  }
  return count;
}

double ShellArea(vtkUnstructuredGrid* mesh)
{
  double area = 0.0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    const int type = mesh->GetCellType(c);
    if (type != VTK_TRIANGLE && type != VTK_QUAD)
    {
      continue;
    }
    mesh->GetCellPoints(c, ids);
    Point3 p0, p1, p2;
    mesh->GetPoint(ids->GetId(0), p0.data());
    for (vtkIdType k = 1; k + 1 < ids->GetNumberOfIds(); ++k)
    {
      mesh->GetPoint(ids->GetId(k), p1.data());
      mesh->GetPoint(ids->GetId(k + 1), p2.data());
      area += 0.5 * (p1 - p0).cross(p2 - p0).norm();
    }
  }
  return area;
}

std::vector<vtkIdType> Members(vtkUnstructuredGrid* mesh, const char* name)
{
  std::vector<vtkIdType> ids;
  vtkDataArray* set = mesh->GetPointData()->GetArray(name);
  for (vtkIdType p = 0; set && p < mesh->GetNumberOfPoints(); ++p)
  {
    if (mitral::InSet(set, p))
    {
      ids.push_back(p);
    }
  }
  return ids;
}

struct Checked
{
  int Pairs = 0;
  double SpanA = 0.0, SpanP = 0.0;
  double AngleBefore = 0.0, AngleAfter = 0.0;
};

/// The checks every stitched valve must pass; @p width is the requested width (mm).
Checked CheckStitched(const std::string& name,
                      vtkUnstructuredGrid* in,
                      vtkUnstructuredGrid* out,
                      double width)
{
  Checked result;
  CHECK(out->GetNumberOfPoints() >= in->GetNumberOfPoints());
  const vtkIdType inserted = out->GetNumberOfPoints() - in->GetNumberOfPoints();
  // Every array passes through; the input nodes keep their place and values.
  for (int a = 0; a < in->GetPointData()->GetNumberOfArrays(); ++a)
  {
    CHECK(out->GetPointData()->GetArray(in->GetPointData()->GetArrayName(a)) != nullptr);
  }
  for (int a = 0; a < in->GetCellData()->GetNumberOfArrays(); ++a)
  {
    CHECK(out->GetCellData()->GetArray(in->GetCellData()->GetArrayName(a)) != nullptr);
  }
  for (int a = 0; a < in->GetFieldData()->GetNumberOfArrays(); ++a)
  {
    CHECK(out->GetFieldData()->GetArray(in->GetFieldData()->GetArrayName(a)) != nullptr);
  }
  double moved = 0.0;
  for (vtkIdType p = 0; p < in->GetNumberOfPoints(); ++p)
  {
    Point3 x, y;
    in->GetPoint(p, x.data());
    out->GetPoint(p, y.data());
    moved = std::max(moved, (x - y).norm());
  }
  CHECK(moved == 0.0);
  // Each inserted node splits one free-edge element into two; elements of other kinds stay.
  CHECK(out->GetNumberOfCells() == in->GetNumberOfCells() + inserted);
  CHECK(CountMembers(out->GetPointData(), "NSET_FREE_EDGE") ==
        CountMembers(in->GetPointData(), "NSET_FREE_EDGE") + inserted);
  CHECK_NEAR(ShellArea(out), ShellArea(in), 1e-9 * ShellArea(in));
  // Conforming: no boundary edge beyond the free edge and the annulus (or those the input had).
  CHECK(OtherBoundaryEdges(out) == OtherBoundaryEdges(in));
  CHECK(BoundaryEdges(out).size() == BoundaryEdges(in).size() + static_cast<std::size_t>(inserted));

  // Pairs in count and order, inside the width, each meeting its partner at the midpoint.
  const std::vector<vtkIdType> anterior = Members(out, "NSET_STITCH_ANTERIOR");
  const std::vector<vtkIdType> posterior = Members(out, "NSET_STITCH_POSTERIOR");
  result.Pairs = static_cast<int>(FieldValue(out, "StitchPairCount"));
  CHECK(static_cast<int>(anterior.size()) == result.Pairs);
  CHECK(static_cast<int>(posterior.size()) == result.Pairs);
  CHECK(result.Pairs >= 3);
  vtkDataArray* motion = out->GetPointData()->GetArray("StitchDisplacement");
  CHECK(motion && motion->GetNumberOfComponents() == 3);
  if (!motion)
  {
    return result;
  }
  vtkDataArray* freeEdge = out->GetPointData()->GetArray("NSET_FREE_EDGE");
  std::vector<Point3> targetsA, targetsP;
  for (const std::vector<vtkIdType>* side : { &anterior, &posterior })
  {
    for (vtkIdType id : *side)
    {
      CHECK(mitral::InSet(freeEdge, id));
      Point3 x, d;
      out->GetPoint(id, x.data());
      motion->GetTuple(id, d.data());
      (side == &anterior ? targetsA : targetsP).push_back(x + d);
    }
  }
  // The displaced stitch nodes coincide in pairs: every anterior target has one posterior target
  // on it (the pairing itself is checked in order by the core test).
  for (const Point3& a : targetsA)
  {
    double nearest = 1e300;
    for (const Point3& p : targetsP)
    {
      nearest = std::min(nearest, (a - p).norm());
    }
    CHECK(nearest < 1e-9);
  }
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    double d[3];
    motion->GetTuple(p, d);
    const bool stitched = mitral::InSet(out->GetPointData()->GetArray("NSET_STITCH_ANTERIOR"), p) ||
                          mitral::InSet(out->GetPointData()->GetArray("NSET_STITCH_POSTERIOR"), p);
    CHECK(stitched || (d[0] == 0.0 && d[1] == 0.0 && d[2] == 0.0));
  }
  // Width: the stitch nodes of each side span at most the width along the free edge (each
  // consecutive pair is a free-edge element edge, so the straight chord sum is the arc).
  auto span = [&](const std::vector<vtkIdType>& side)
  {
    // Order the side along the chain of boundary edges between its members.
    std::map<vtkIdType, std::vector<vtkIdType>> next;
    std::map<vtkIdType, bool> member;
    for (vtkIdType id : side)
    {
      member[id] = true;
    }
    for (const auto& [a, b] : BoundaryEdges(out))
    {
      if (member.count(a) && member.count(b))
      {
        next[a].push_back(b);
        next[b].push_back(a);
      }
    }
    double length = 0.0;
    int links = 0;
    for (const auto& [a, list] : next)
    {
      for (vtkIdType b : list)
      {
        Point3 x, y;
        out->GetPoint(a, x.data());
        out->GetPoint(b, y.data());
        length += 0.5 * (x - y).norm();
        ++links;
      }
    }
    CHECK(links == 2 * (static_cast<int>(side.size()) - 1)); // one chain through all members
    return length;
  };
  result.SpanA = span(anterior);
  result.SpanP = span(posterior);
  CHECK(result.SpanA <= width + 1e-9);
  CHECK(result.SpanP <= width + 1e-9);
  CHECK(result.SpanA > 0.5 * width);
  CHECK(result.SpanP > 0.5 * width);
  CHECK_NEAR(FieldValue(out, "StitchWidth"), width, 1e-12);
  result.AngleBefore = FieldValue(in, "MinimumAngle");
  result.AngleAfter = FieldValue(out, "MinimumAngle");
  std::cout << name << ": " << result.Pairs << " pairs, " << inserted << " nodes inserted, spans "
            << result.SpanA << " / " << result.SpanP << " mm, smallest angle " << result.AngleBefore
            << " -> " << result.AngleAfter << " degrees\n";
  return result;
}

void TestSamples()
{
  for (const char* sample : { "normal_valve", "p2_prolapse", "dilated_annulus" })
  {
    auto valve = WithChordae(Leaflet(mitraltest::ReadCloudCsv(DataDir + "/" + sample + ".csv")));
    mitraltest::MessageCatcher* catcher = mitraltest::MessageCatcher::New();
    auto stitched = Stitch(valve, 0.0, 6.0, 0, catcher);
    CHECK(catcher->Error.empty());
    const Checked c = CheckStitched(sample, valve, stitched, 6.0);
    CHECK_NEAR(FieldValue(stitched, "StitchPosition"), 0.0, 1e-12);
    CHECK_NEAR(FieldValue(stitched, "StitchFraction"), 0.5, 0.02); // commissures at 90 / 270
    // The smallest angle: the split free-edge elements may lower it, and then say so.
    if (c.AngleAfter < c.AngleBefore - 1e-9)
    {
      CHECK(catcher->WarningHas("lowered the leaflet's smallest angle"));
    }
    CHECK(c.AngleAfter > 10.0);
    // The A2-P2 stitch lies about the valve frame's +x: anterior nodes at x > 0 near y = 0.
    for (vtkIdType id : Members(stitched, "NSET_STITCH_ANTERIOR"))
    {
      const double* x = stitched->GetPoint(id);
      CHECK(x[0] > 0.0 && std::fabs(x[1]) < 6.0);
    }
    for (vtkIdType id : Members(stitched, "NSET_STITCH_POSTERIOR"))
    {
      const double* x = stitched->GetPoint(id);
      CHECK(x[0] < 0.0 && std::fabs(x[1]) < 6.0);
    }
    catcher->Delete();
  }
  auto normal = WithChordae(Leaflet(mitraltest::ReadCloudCsv(DataDir + "/normal_valve.csv")));
  // Off-centre: Position 40 degrees lies on the anterolateral (+y) side.
  auto lateral = Stitch(normal, 40.0);
  CheckStitched("normal, Position 40", normal, lateral, 6.0);
  CHECK_NEAR(FieldValue(lateral, "StitchFraction"), 50.0 / 180.0, 0.02);
  for (vtkIdType id : Members(lateral, "NSET_STITCH_ANTERIOR"))
  {
    CHECK(lateral->GetPoint(id)[1] > 0.0);
  }
  // Devices set the width.
  auto ntw = Stitch(normal, 0.0, 2.0, vtkEdgeToEdgeRepair::MITRACLIP_G4_NTW);
  CheckStitched("MitraClip G4 NTW", normal, ntw, 6.0);
  CHECK_NEAR(FieldValue(ntw, "StitchArmLength"), 9.0, 1e-12);
  auto pascal = Stitch(normal, 0.0, 2.0, vtkEdgeToEdgeRepair::PASCAL);
  const Checked wide = CheckStitched("PASCAL", normal, pascal, 10.0);
  auto xt = Stitch(normal, 0.0, 2.0, vtkEdgeToEdgeRepair::MITRACLIP_G4_XT);
  const Checked narrow = CheckStitched("MitraClip G4 XT", normal, xt, 4.0);
  CHECK(wide.Pairs > narrow.Pairs);
  // The stitch point's angle replaces Position.
  {
    vtkNew<vtkEdgeToEdgeRepair> stitch;
    stitch->SetInputData(normal);
    stitch->SetPosition(-60.0);
    stitch->SetStitchPoint(20.0 * std::cos(0.7), 20.0 * std::sin(0.7), -3.0); // 40.1 degrees
    stitch->UseStitchPointOn();
    stitch->Update();
    // The point's angle in the valve frame (whose axis is the sample's z to within a few tenths
    // of a degree).
    const double angle = FieldValue(stitch->GetOutput(), "StitchPosition");
    CHECK_NEAR(angle, 0.7 * mitral::DegreesPerRadian, 0.1);
    auto same = Stitch(normal, angle);
    CHECK(stitch->GetOutput()->GetNumberOfPoints() == same->GetNumberOfPoints());
    CHECK(Members(stitch->GetOutput(), "NSET_STITCH_ANTERIOR") ==
          Members(same, "NSET_STITCH_ANTERIOR"));
  }
}

void TestAfterResection()
{
  auto leaflet = Leaflet(mitraltest::ReadCloudCsv(DataDir + "/p2_prolapse.csv"));
  vtkNew<vtkResectionClip> clip;
  clip->SetInputData(leaflet);
  clip->SetSegment(vtkResectionClip::SEGMENT_P2);
  clip->Update();
  auto repaired = WithChordae(clip->GetOutput());
  // The P2 strip's gap lies on the A2-P2 midline: a stitch there would span it.
  mitraltest::MessageCatcher* catcher = mitraltest::MessageCatcher::New();
  auto across = Stitch(repaired, 0.0, 6.0, 0, catcher);
  CHECK(across->GetNumberOfPoints() == 0);
  CHECK(catcher->ErrorHas("spans a gap in the posterior free edge"));
  // Beside it, at A1-P1: the cut edges stay as they were, the suture arrays pass through.
  catcher->Clear();
  auto beside = Stitch(repaired, 50.0, 4.0, 0, catcher);
  CHECK(catcher->Error.empty());
  CheckStitched("P2 resection, Position 50", repaired, beside, 4.0);
  CHECK(CountMembers(beside->GetPointData(), "NSET_CUT_EDGE_1") ==
        CountMembers(repaired->GetPointData(), "NSET_CUT_EDGE_1"));
  CHECK(beside->GetPointData()->GetArray("SutureDisplacement") != nullptr);
  catcher->Delete();
}

void TestBadInput()
{
  auto normal = Leaflet(mitraltest::ReadCloudCsv(DataDir + "/normal_valve.csv"));
  mitraltest::MessageCatcher* catcher = mitraltest::MessageCatcher::New();
  struct Case
  {
    const char* What;
    double Position, Width;
    const char* Message;
  };
  for (const Case& bad :
       { Case{ "too wide", 0.0, 200.0, "StitchWidth 200 mm is wider than the" },
         Case{ "posterior", 180.0, 6.0, "Position 180 degrees is not on the coaptation line" },
         Case{ "commissure", 89.0, 6.0, "runs past the commissure" },
         Case{ "zero width", 0.0, 0.0, "StitchWidth 0 mm is not a positive length" },
         Case{ "NaN", std::nan(""), 6.0, "Position nan degrees" } })
  {
    catcher->Clear();
    auto out = Stitch(normal, bad.Position, bad.Width, 0, catcher);
    std::cout << bad.What << ": " << catcher->Error;
    CHECK(catcher->ErrorHas(bad.Message));
    CHECK(out->GetNumberOfPoints() == 0 && out->GetNumberOfCells() == 0);
  }
  // No FREE_EDGE set.
  auto bare = vtkSmartPointer<vtkUnstructuredGrid>::New();
  bare->DeepCopy(normal);
  bare->GetPointData()->RemoveArray("NSET_FREE_EDGE");
  catcher->Clear();
  auto out = Stitch(bare, 0.0, 6.0, 0, catcher);
  CHECK(catcher->ErrorHas("has no NSET_FREE_EDGE array"));
  CHECK(out->GetNumberOfPoints() == 0);
  // An empty FREE_EDGE set.
  bare->DeepCopy(normal);
  vtkDataArray* set = bare->GetPointData()->GetArray("NSET_FREE_EDGE");
  set->Fill(0.0);
  catcher->Clear();
  out = Stitch(bare, 0.0, 6.0, 0, catcher);
  CHECK(catcher->ErrorHas("leaflet has no free edge"));
  CHECK(out->GetNumberOfPoints() == 0);
  // Empty input.
  vtkNew<vtkUnstructuredGrid> empty;
  catcher->Clear();
  out = Stitch(empty, 0.0, 6.0, 0, catcher);
  CHECK(catcher->ErrorHas("the input mesh has no elements"));
  CHECK(out->GetNumberOfPoints() == 0);
  // An unknown device is reported and ignored.
  vtkNew<vtkEdgeToEdgeRepair> stitch;
  catcher->Clear();
  catcher->Watch(stitch);
  stitch->SetDevice(42);
  CHECK(catcher->ErrorHas("Device 42 is neither 0 (Custom) nor one of the clips 1-8"));
  CHECK(stitch->GetDevice() == vtkEdgeToEdgeRepair::CUSTOM);
  catcher->Delete();
}

void TestFamily(const std::string& directory)
{
  const std::vector<mitraltest::FamilyValve> family = mitraltest::ReadFamily(directory);
  CHECK(family.size() >= 20);
  int stitched = 0;
  for (const mitraltest::FamilyValve& valve : family)
  {
    auto leaflet =
      Leaflet(mitraltest::ReadCloudCsv(valve.Csv), valve.Columns, valve.Smooth ? 0.0 : 0.3);
    if (leaflet->GetNumberOfCells() == 0)
    {
      CHECK(leaflet->GetNumberOfCells() > 0);
      continue;
    }
    mitraltest::MessageCatcher* catcher = mitraltest::MessageCatcher::New();
    auto out = Stitch(leaflet, 0.0, 6.0, 0, catcher);
    CHECK(catcher->Error.empty());
    if (out->GetNumberOfPoints() > 0)
    {
      CheckStitched(valve.Name, leaflet, out, 6.0);
      ++stitched;
    }
    else
    {
      std::cout << valve.Name << ": " << catcher->Error;
    }
    catcher->Delete();
  }
  CHECK(stitched == static_cast<int>(family.size()));
}

void TestMoved()
{
  auto cloud = mitraltest::ReadCloudCsv(DataDir + "/p2_prolapse.csv");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -0.8, 0.5).normalized()));
  pose.pretranslate(Eigen::Vector3d(35.0, -70.0, 12.0));
  vtkSmartPointer<vtkPolyData> moved = mitraltest::MovedCloud(cloud, pose);
  for (double position : { 0.0, 35.0, -40.0 })
  {
    auto reference = Stitch(Leaflet(cloud), position);
    auto other = Stitch(Leaflet(moved), position);
    CHECK(reference->GetNumberOfPoints() == other->GetNumberOfPoints());
    CHECK(reference->GetNumberOfPoints() > 0);
    if (reference->GetNumberOfPoints() != other->GetNumberOfPoints())
    {
      continue;
    }
    double worst = 0.0, worstMotion = 0.0;
    vtkDataArray* a = reference->GetPointData()->GetArray("StitchDisplacement");
    vtkDataArray* b = other->GetPointData()->GetArray("StitchDisplacement");
    for (vtkIdType p = 0; p < reference->GetNumberOfPoints(); ++p)
    {
      Eigen::Vector3d x, y, u, v;
      reference->GetPoint(p, x.data());
      other->GetPoint(p, y.data());
      a->GetTuple(p, u.data());
      b->GetTuple(p, v.data());
      worst = std::max(worst, (pose * x - y).norm());
      worstMotion = std::max(worstMotion, (pose.linear() * u - v).norm());
      CHECK(mitral::InSet(reference->GetPointData()->GetArray("NSET_STITCH_ANTERIOR"), p) ==
            mitral::InSet(other->GetPointData()->GetArray("NSET_STITCH_ANTERIOR"), p));
      CHECK(mitral::InSet(reference->GetPointData()->GetArray("NSET_STITCH_POSTERIOR"), p) ==
            mitral::InSet(other->GetPointData()->GetArray("NSET_STITCH_POSTERIOR"), p));
    }
    std::cout << "moved pose, Position " << position << ": nodes " << worst << " mm, displacements "
              << worstMotion << " mm\n";
    CHECK(worst < 1e-9);
    CHECK(worstMotion < 1e-9);
    CHECK_NEAR(FieldValue(reference, "StitchFraction"), FieldValue(other, "StitchFraction"), 1e-9);
  }
}
}

int main(int argc, char* argv[])
{
  DataDir = argc > 1 ? argv[1] : "Data";
  TestSamples();
  TestAfterResection();
  TestBadInput();
  TestMoved();
  if (argc > 2)
  {
    TestFamily(argv[2]);
  }
  return mitraltest::Finish("TestEdgeToEdgeRepairFilter");
}
