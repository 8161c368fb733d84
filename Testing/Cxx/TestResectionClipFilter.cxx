// SPDX-License-Identifier: BSD-3-Clause
// vtkResectionClip on the sample valves: a P2 quadrangular and an A2 triangular resection,
// straight cuts, areas, suture pairs, chordae afterwards, and bad input.
#include "FamilySmoothing.h"
#include "FilterTestUtilities.h"
#include "MitralArrays.h"
#include "ShellTopology.h"
#include "SurfaceCut.h"
#include "TestHarness.h"
#include "ValveFamily.h"
#include "vtkChordaeGenerator.h"
#include "vtkPointCloudToLeaflet.h"
#include "vtkResectionClip.h"

#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <set>

using mitral::Point3;
using mitraltest::CountMembers;
using mitraltest::FieldValue;

namespace
{
std::string DataDir;

vtkSmartPointer<vtkUnstructuredGrid> Leaflet(const std::string& name,
                                             int around = 120,
                                             int down = 15,
                                             int placement = vtkPointCloudToLeaflet::GRADED)
{
  vtkNew<vtkPointCloudToLeaflet> leaflet;
  leaflet->SetInputData(mitraltest::ReadCloudCsv(DataDir + "/" + name + ".csv"));
  leaflet->SetCircumferentialResolution(around);
  leaflet->SetRadialResolution(down);
  leaflet->SetNodePlacement(placement);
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

Point3 NodeAt(vtkUnstructuredGrid* leaflet, int column, int row, int rows = 15)
{
  const double* p = leaflet->GetPoint(column * rows + row);
  return { p[0], p[1], p[2] };
}

/// A P2 box spanning the leaflet from beyond the annulus to beyond the free edge, 8 mm wide.
void SetP2Box(vtkResectionClip* clip, vtkUnstructuredGrid* leaflet)
{
  const Point3 annulus = NodeAt(leaflet, 60, 0);
  const Point3 freeEdge = NodeAt(leaflet, 60, 14);
  const Point3 centre = 0.5 * (annulus + freeEdge);
  clip->SetTechniqueToQuadrangular();
  clip->SetBoxCenter(centre.x(), 0.0, centre.z());
  clip->SetBoxSize(std::fabs(annulus.x() - freeEdge.x()) + 10.0,
                   8.0,
                   std::fabs(annulus.z() - freeEdge.z()) + 10.0);
  clip->SetBoxRotation(0.0, 0.0, 0.0);
}

/// An A2 wedge: apex on the anterior leaflet at 60 % of its height, opening to the free edge.
void SetA2Wedge(vtkResectionClip* clip,
                vtkUnstructuredGrid* leaflet,
                double halfAngleDegrees = 20.0)
{
  const Point3 apex = NodeAt(leaflet, 0, 8);
  const Point3 d = Point3(1.0, 0.0, 0.5).normalized();
  Point3 w = -Point3::UnitZ();
  w = (w - w.dot(d) * d).normalized();
  const Point3 l = Point3::UnitY();
  const double a = halfAngleDegrees * mitral::Pi / 180.0;
  const Point3 n1 = -l * std::cos(a) + w * std::sin(a);
  const Point3 n2 = l * std::cos(a) + w * std::sin(a);
  clip->SetTechniqueToTriangular();
  clip->SetPlane1Origin(apex.data());
  clip->SetPlane1Normal(n1.data());
  clip->SetPlane2Origin(apex.data());
  clip->SetPlane2Normal(n2.data());
}

std::vector<mitral::HalfSpace> Region(vtkResectionClip* clip)
{
  if (clip->GetTechnique() == vtkResectionClip::QUADRANGULAR)
  {
    return mitral::BoxRegion(
      Point3(clip->GetBoxCenter()), Point3(clip->GetBoxSize()), Point3(clip->GetBoxRotation()));
  }
  return { { Point3(clip->GetPlane1Origin()), Point3(clip->GetPlane1Normal()).normalized() },
           { Point3(clip->GetPlane2Origin()), Point3(clip->GetPlane2Normal()).normalized() } };
}

bool Inside(const std::vector<mitral::HalfSpace>& region, const Point3& x, double margin)
{
  for (const auto& h : region)
  {
    if (h.Value(x) <= margin)
    {
      return false;
    }
  }
  return true;
}

/// Area of the leaflet inside the region, measured independently on a very fine mesh.
double ReferenceRemovedArea(const std::string& name, const std::vector<mitral::HalfSpace>& region)
{
  // A uniform fine grid: elements about 0.07 x 0.1 mm everywhere.
  vtkSmartPointer<vtkUnstructuredGrid> fine =
    Leaflet(name, 1440, 169, vtkPointCloudToLeaflet::TRACED_POINTS);
  double area = 0.0;
  for (vtkIdType c = 0; c < fine->GetNumberOfCells(); ++c)
  {
    vtkCell* cell = fine->GetCell(c);
    Point3 p[3];
    for (int k = 0; k < 3; ++k)
    {
      p[k] = Point3(cell->GetPoints()->GetPoint(k));
    }
    if (Inside(region, (p[0] + p[1] + p[2]) / 3.0, 0.0))
    {
      area += 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    }
  }
  return area;
}

/// Length of the boundary edges of @p mesh's shells with both ends in node set @p set.
double BoundaryLengthOfSet(vtkUnstructuredGrid* mesh, const std::string& set)
{
  vtkDataArray* member = mesh->GetPointData()->GetArray(("NSET_" + set).c_str());
  mitral::ShellTopology topology;
  vtkNew<vtkIdList> ids;
  std::vector<Point3> nodes;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    nodes.emplace_back(mesh->GetPoint(p));
  }
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    if (mesh->GetCell(c)->GetCellDimension() == 2)
    {
      mesh->GetCellPoints(c, ids);
      std::vector<int> corners(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfIds());
      topology.AddFace(corners.data(), corners.size());
    }
  }
  topology.Finish();
  return mitral::ShellTopology::Length(
    topology.BoundaryEdgesWithin([member](int id) { return member->GetComponent(id, 0) == 1; }),
    nodes);
}

void CheckResection(const std::string& name,
                    vtkResectionClip* clip,
                    vtkUnstructuredGrid* input,
                    bool wedge)
{
  vtkNew<mitraltest::MessageCatcher> catcher;
  catcher->Watch(clip);
  clip->SetInputData(input);
  clip->Update();
  vtkUnstructuredGrid* out = clip->GetOutput(0);
  auto* removed = vtkUnstructuredGrid::SafeDownCast(clip->GetOutputDataObject(1));
  const std::vector<mitral::HalfSpace> region = Region(clip);
  CHECK(catcher->Error.empty());
  CHECK(out->GetNumberOfCells() > 0 && removed->GetNumberOfCells() > 0);

  // No remaining leaflet element inside the removed region; no removed element outside.
  int inside = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    vtkCell* cell = out->GetCell(c);
    if (cell->GetCellDimension() != 2)
    {
      continue;
    }
    Point3 centroid = Point3::Zero();
    for (vtkIdType k = 0; k < cell->GetNumberOfPoints(); ++k)
    {
      centroid += Point3(cell->GetPoints()->GetPoint(k)) / double(cell->GetNumberOfPoints());
    }
    inside += Inside(region, centroid, 1e-9);
  }
  CHECK(inside == 0);

  // Cut-edge nodes on their faces; equal counts; pairs meet after the suture displacement.
  vtkDataArray* e1 = out->GetPointData()->GetArray("NSET_CUT_EDGE_1");
  vtkDataArray* e2 = out->GetPointData()->GetArray("NSET_CUT_EDGE_2");
  vtkDataArray* u = out->GetPointData()->GetArray("SutureDisplacement");
  // The suture arrays cover every output node: two unsigned-char sets and a vector.
  const vtkIdType outNodes = out->GetNumberOfPoints();
  const bool sutureArrays = e1 && e2 && u && e1->GetDataType() == VTK_UNSIGNED_CHAR &&
                            e2->GetDataType() == VTK_UNSIGNED_CHAR &&
                            e1->GetNumberOfTuples() == outNodes &&
                            e2->GetNumberOfTuples() == outNodes &&
                            u->GetNumberOfComponents() == 3 && u->GetNumberOfTuples() == outNodes;
  CHECK(sutureArrays);
  if (!sutureArrays)
  {
    return;
  }
  const long n1 = CountMembers(out->GetPointData(), "NSET_CUT_EDGE_1");
  const long n2 = CountMembers(out->GetPointData(), "NSET_CUT_EDGE_2");
  const double pairs = FieldValue(out, "SuturePairCount");
  // Both sides carry one node per pair. The two cuts of a quadrangular resection share no node;
  // a wedge's sides share at most its apex (none where the planes meet between nodes and the
  // cut edge breaks into two chains there).
  long onBoth = 0;
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    onBoth += e1->GetComponent(p, 0) == 1 && e2->GetComponent(p, 0) == 1;
  }
  CHECK(n1 > 3 && n1 == pairs && n2 == pairs);
  CHECK(onBoth <= (wedge ? 1 : 0));
  double offFace = 0.0;
  std::vector<Point3> moved1;
  std::vector<Point3> moved2;
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    const bool on1 = e1->GetComponent(p, 0) == 1;
    const bool on2 = e2->GetComponent(p, 0) == 1;
    const Point3 x(out->GetPoint(p));
    const Point3 d(u->GetTuple3(p));
    if (on1 || on2)
    {
      double nearest = HUGE_VAL;
      for (const auto& h : region)
      {
        nearest = std::min(nearest, std::fabs(h.Value(x)));
      }
      offFace = std::max(offFace, nearest);
      (on1 ? moved1 : moved2).push_back(x + d);
      if (on1 && on2)
      {
        moved2.push_back(x + d); // the apex of a wedge is on both sides
      }
    }
    else
    {
      CHECK(d.norm() == 0.0);
    }
  }
  CHECK(offFace < 1e-6);
  double gap = 0.0;
  for (const Point3& a : moved1)
  {
    double nearest = HUGE_VAL;
    for (const Point3& b : moved2)
    {
      nearest = std::min(nearest, (a - b).norm());
    }
    gap = std::max(gap, nearest);
  }
  CHECK(gap < 1e-9);

  // Removed area against an independent measure; sets updated; the kept area adds up.
  const double removedArea = FieldValue(out, "RemovedArea");
  const double reference = ReferenceRemovedArea(name, region);
  const double before = FieldValue(input, "LeafletArea");
  std::cout << name << ": removed area " << removedArea << " mm2, fine-mesh reference " << reference
            << " mm2\n";
  CHECK(std::fabs(removedArea - reference) < 0.01 * reference);
  CHECK_NEAR(
    FieldValue(out, "LeafletArea") + removedArea, before, 1e-4 * before); // snapping moves nodes
  CHECK(CountMembers(out->GetPointData(), "NSET_FREE_EDGE") < 120);
  long sets = 0;
  for (const char* s : { "ELSET_A1", "ELSET_A2", "ELSET_A3", "ELSET_P1", "ELSET_P2", "ELSET_P3" })
  {
    sets += CountMembers(out->GetCellData(), s);
  }
  const long leafletCells = CountMembers(out->GetCellData(), "ELSET_ANTERIOR") +
                            CountMembers(out->GetCellData(), "ELSET_POSTERIOR");
  CHECK(sets == leafletCells);
  std::cout << name << (wedge ? " A2 triangular" : " P2 quadrangular") << ": removed "
            << removedArea << " mm2 (reference " << reference << "), cut edges "
            << FieldValue(out, "CutEdge1Length") << " / " << FieldValue(out, "CutEdge2Length")
            << " mm, " << pairs << " suture pairs, " << FieldValue(out, "SnappedNodeCount")
            << " nodes snapped, min angle " << FieldValue(out, "MinimumAngle")
            << " deg, max aspect " << FieldValue(out, "MaximumAspectRatio") << ", annulus "
            << FieldValue(out, "AnnulusPerimeter") << " mm\n";
  CHECK(FieldValue(out, "MinimumAngle") > 10.0);
  // The perimeters are those of the repaired leaflet's own boundary, new nodes included.
  for (const char* set : { "ANNULUS", "FREE_EDGE" })
  {
    const double measured = BoundaryLengthOfSet(out, set);
    CHECK(measured > 40.0);
    CHECK_NEAR(FieldValue(out, set[0] == 'A' ? "AnnulusPerimeter" : "FreeEdgePerimeter"),
               measured,
               1e-9 * measured);
  }

  // Chordae on the repaired leaflet attach to free-edge nodes only.
  vtkSmartPointer<vtkUnstructuredGrid> chordae = WithChordae(out);
  const long freeEdge = CountMembers(chordae->GetPointData(), "NSET_FREE_EDGE");
  CHECK(FieldValue(chordae, "ChordCount") == freeEdge);
  vtkDataArray* free = chordae->GetPointData()->GetArray("NSET_FREE_EDGE");
  std::vector<char> leafletNode(static_cast<std::size_t>(chordae->GetNumberOfPoints()), 0);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < chordae->GetNumberOfCells(); ++c)
  {
    if (chordae->GetCellType(c) != VTK_LINE)
    {
      chordae->GetCellPoints(c, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        leafletNode[static_cast<std::size_t>(ids->GetId(k))] = 1;
      }
    }
  }
  // Every chord end on the leaflet is a free-edge node, and every free-edge node holds one.
  int attachedOffFreeEdge = 0;
  std::set<vtkIdType> attachedFreeEdge;
  for (vtkIdType c = 0; c < chordae->GetNumberOfCells(); ++c)
  {
    if (chordae->GetCellType(c) == VTK_LINE)
    {
      chordae->GetCellPoints(c, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        const vtkIdType p = ids->GetId(k);
        if (leafletNode[static_cast<std::size_t>(p)])
        {
          attachedOffFreeEdge += free->GetComponent(p, 0) != 1;
          attachedFreeEdge.insert(p);
        }
      }
    }
  }
  CHECK(attachedOffFreeEdge == 0);
  CHECK(freeEdge > 0 && static_cast<long>(attachedFreeEdge.size()) == freeEdge);

  // The leaflet's element sets pass through the chordae unchanged: the same shells, and no
  // chordae element among them.
  for (const char* s : { "ELSET_ANTERIOR", "ELSET_POSTERIOR", "ELSET_P2" })
  {
    vtkDataArray* before = out->GetCellData()->GetArray(s);
    vtkDataArray* after = chordae->GetCellData()->GetArray(s);
    CHECK(before && after);
    if (!before || !after)
    {
      continue;
    }
    long moved = 0;
    long onChordae = 0;
    for (vtkIdType c = 0; c < chordae->GetNumberOfCells(); ++c)
    {
      const bool member = after->GetComponent(c, 0) == 1;
      if (chordae->GetCellType(c) == VTK_LINE)
      {
        onChordae += member;
      }
      else
      {
        moved += c >= out->GetNumberOfCells() || member != (before->GetComponent(c, 0) == 1);
      }
    }
    CHECK(moved == 0 && onChordae == 0);
    CHECK(CountMembers(chordae->GetCellData(), s) == CountMembers(out->GetCellData(), s));
  }
}

/// The annular plication of a P2 cut: the posterior annulus beside the cut, not the cut ends
/// and not the anterior annulus, takes a share of the gap, so that with the suture and the
/// plication applied no annulus edge stretches by half.
void CheckPlication(const std::string& name, vtkUnstructuredGrid* out)
{
  // Posterior: strictly between the commissures, in the valve frame the mesh carries.
  const mitral::ValveLandmarks landmarks = mitral::LandmarksOf(out);
  const double anterolateral = landmarks.CommissureAngles[0];
  const double posteromedial = landmarks.CommissureAngles[1];
  vtkPointData* pd = out->GetPointData();
  vtkDataArray* annulus = pd->GetArray("NSET_ANNULUS");
  vtkDataArray* plicated = pd->GetArray("NSET_PLICATION");
  vtkDataArray* plication = pd->GetArray("PlicationDisplacement");
  vtkDataArray* suture = pd->GetArray("SutureDisplacement");
  CHECK(plicated && plication && suture && plication->GetNumberOfComponents() == 3);
  if (!plicated || !plication || !suture)
  {
    return;
  }
  const auto at = [](vtkDataArray* a, vtkIdType p) { return Eigen::Vector3d(a->GetTuple3(p)); };
  int members = 0;
  double largestEnd = 0.0, largestShare = 0.0;
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    const bool member = plicated->GetComponent(p, 0) == 1;
    members += member;
    CHECK(member == (at(plication, p).norm() > 0.0));
    if (member)
    {
      CHECK(annulus->GetComponent(p, 0) == 1 && at(suture, p).norm() == 0.0);
      const double theta = landmarks.Frame.AngleDegrees(Eigen::Vector3d(out->GetPoint(p)));
      CHECK(theta > anterolateral && theta < posteromedial);
      largestShare = std::max(largestShare, at(plication, p).norm());
    }
    if (annulus->GetComponent(p, 0) == 1)
    {
      largestEnd = std::max(largestEnd, at(suture, p).norm());
    }
  }
  std::cout << name << ": " << members << " annulus nodes plicated, shares up to " << largestShare
            << " mm of the cut ends' " << largestEnd << " mm\n";
  CHECK(members >= 10);
  CHECK(largestShare > 0.0 && largestShare < largestEnd);
  double stretch = 0.0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    vtkCell* cell = out->GetCell(c);
    const vtkIdType n = cell->GetNumberOfPoints();
    for (vtkIdType k = 0; n >= 3 && k < n; ++k)
    {
      const vtkIdType a = cell->GetPointId(k), b = cell->GetPointId((k + 1) % n);
      if (annulus->GetComponent(a, 0) == 1 && annulus->GetComponent(b, 0) == 1)
      {
        const Eigen::Vector3d x(out->GetPoint(a)), y(out->GetPoint(b));
        const Eigen::Vector3d u = at(suture, a) + at(plication, a),
                              v = at(suture, b) + at(plication, b);
        stretch = std::max(stretch, ((y + v) - (x + u)).norm() / (y - x).norm());
      }
    }
  }
  std::cout << name << ": largest annulus edge stretch " << stretch << "\n";
  CHECK(stretch > 0.0 && stretch < 1.5);
}

void TestSampleValve(const std::string& name)
{
  vtkSmartPointer<vtkUnstructuredGrid> leaflet = Leaflet(name);
  {
    vtkNew<vtkResectionClip> clip;
    SetP2Box(clip, leaflet);
    CheckResection(name, clip, leaflet, false);
    // The annulus gap closes: each side has an annulus node, paired with the other's.
    vtkUnstructuredGrid* out = clip->GetOutput();
    vtkDataArray* annulus = out->GetPointData()->GetArray("NSET_ANNULUS");
    vtkDataArray* e1 = out->GetPointData()->GetArray("NSET_CUT_EDGE_1");
    int annulusOnCut = 0;
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      annulusOnCut += annulus->GetComponent(p, 0) == 1 && e1->GetComponent(p, 0) == 1;
    }
    CHECK(annulusOnCut == 1);
    CheckPlication(name, out);
  }
  {
    vtkNew<vtkResectionClip> clip;
    SetA2Wedge(clip, leaflet);
    CheckResection(name, clip, leaflet, true);
  }
  {
    // With chordae: those whose group lost an attachment go, the rest stay on kept nodes.
    vtkSmartPointer<vtkUnstructuredGrid> withChordae = WithChordae(leaflet);
    vtkNew<vtkResectionClip> clip;
    SetP2Box(clip, leaflet);
    clip->SetInputData(withChordae);
    clip->Update();
    const long lines = CountMembers(clip->GetOutput()->GetCellData(), "ELSET_CHORDAE_MAIN") +
                       CountMembers(clip->GetOutput()->GetCellData(), "ELSET_CHORDAE_SUB");
    CHECK(lines > 0 && lines < 720 && lines % 6 == 0);
    CHECK(CountMembers(clip->GetOutput()->GetPointData(), "NSET_PAPILLARY_1") == 1);
  }
}

/// The largest ratio, over the kept elements' edges along a cut side, of the edge's length with
/// SutureDisplacement applied to its length before.
double SutureStretch(vtkUnstructuredGrid* out)
{
  vtkPointData* pd = out->GetPointData();
  vtkDataArray* suture = pd->GetArray("SutureDisplacement");
  vtkDataArray* sides[2] = { pd->GetArray("NSET_CUT_EDGE_1"), pd->GetArray("NSET_CUT_EDGE_2") };
  double worst = 0.0;
  for (vtkIdType c = 0; suture && sides[0] && sides[1] && c < out->GetNumberOfCells(); ++c)
  {
    vtkCell* cell = out->GetCell(c);
    const vtkIdType n = cell->GetNumberOfPoints();
    for (vtkIdType k = 0; n >= 3 && k < n; ++k)
    {
      const vtkIdType a = cell->GetPointId(k), b = cell->GetPointId((k + 1) % n);
      bool along = false;
      for (vtkDataArray* side : sides)
      {
        along = along || (side->GetComponent(a, 0) == 1 && side->GetComponent(b, 0) == 1);
      }
      const Eigen::Vector3d x(out->GetPoint(a)), y(out->GetPoint(b));
      if (along && (y - x).norm() > 0.0)
      {
        const Eigen::Vector3d u(suture->GetTuple3(a)), v(suture->GetTuple3(b));
        worst = std::max(worst, ((y + v) - (x + u)).norm() / (y - x).norm());
      }
    }
  }
  return worst;
}

/// The removed elements of @p clip that lie on the anterior leaflet (@p anterior) or on the
/// posterior one.
long RemovedOn(vtkResectionClip* clip, bool anterior)
{
  vtkUnstructuredGrid* removed = clip->GetOutput(1);
  vtkDataArray* set = removed->GetCellData()->GetArray("ELSET_ANTERIOR");
  long count = 0;
  for (vtkIdType c = 0; set && c < removed->GetNumberOfCells(); ++c)
  {
    count += (set->GetComponent(c, 0) == 1) == anterior;
  }
  return count;
}

/// The segment presets (placed in the valve frame) on every member of the valve family, closed
/// valves included, whose leaflets meet off the valve axis: a P2 strip removes posterior tissue
/// only, without a warning, and its plication keeps every annulus edge below 1.5 × its length;
/// an A2 wedge removes anterior tissue only.
void TestFamilyPresets(const std::string& directory)
{
  const std::vector<mitraltest::FamilyValve> family = mitraltest::ReadFamily(directory);
  CHECK(family.size() >= 20);
  int plicated = 0, closed = 0;
  std::vector<double> stretches;
  for (const mitraltest::FamilyValve& valve : family)
  {
    vtkNew<vtkPointCloudToLeaflet> leaflet;
    vtkSmartPointer<vtkPolyData> cloud = mitraltest::ReadCloudCsv(valve.Csv);
    leaflet->SetInputData(cloud);
    leaflet->SetCircumferentialPoints(valve.Columns);
    leaflet->SetSmoothing(mitraltest::AdvisedSmoothing(cloud, valve.Columns));
    for (const bool strip : { true, false })
    {
      vtkNew<mitraltest::MessageCatcher> catcher;
      vtkNew<vtkResectionClip> clip;
      catcher->Watch(clip);
      clip->SetInputConnection(leaflet->GetOutputPort());
      clip->SetTechnique(strip ? vtkResectionClip::QUADRANGULAR : vtkResectionClip::TRIANGULAR);
      clip->SetSegment(strip ? vtkResectionClip::SEGMENT_P2 : vtkResectionClip::SEGMENT_A2);
      clip->Update();
      vtkUnstructuredGrid* out = clip->GetOutput();
      const long wrongLeaflet = RemovedOn(clip, strip);
      const long ownLeaflet = RemovedOn(clip, !strip);
      std::cout << valve.Name << (strip ? " P2 strip" : " A2 wedge") << ": " << ownLeaflet
                << " elements removed from its leaflet, " << wrongLeaflet << " from the other\n";
      CHECK(catcher->Error.empty() && catcher->Warning.empty());
      CHECK(out->GetNumberOfCells() > 0 && ownLeaflet > 0 && wrongLeaflet == 0);
      if (!catcher->Warning.empty() || !catcher->Error.empty())
      {
        std::cout << catcher->Warning << catcher->Error;
      }
      if (strip && out->GetNumberOfCells() > 0)
      {
        stretches.push_back(SutureStretch(out));
        std::cout << valve.Name << ": the suture stretches a cut edge by " << stretches.back()
                  << " at most\n";
        CHECK(stretches.back() > 1.0 && stretches.back() < 2.0);
        CheckPlication(valve.Name, out);
        ++plicated;
        closed += valve.Closed;
      }
    }
  }
  CHECK(plicated == static_cast<int>(family.size()));
  CHECK(closed >= 1);
  // Aligned by arc length, the sides' pairs stretch the cut edges by less than half on most
  // members.
  std::sort(stretches.begin(), stretches.end());
  const double median = stretches.empty() ? 0.0 : stretches[stretches.size() / 2];
  std::cout << "suture stretch: median " << median << " over " << stretches.size() << " valves\n";
  CHECK(median < 1.5);
}

/// The same plication on a rigidly moved P2 sample: the shares turn with the valve, and every
/// annulus edge still stretches by less than half.
void TestMovedPlication()
{
  vtkSmartPointer<vtkPolyData> cloud = mitraltest::ReadCloudCsv(DataDir + "/p2_prolapse.csv");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -0.8, 0.5).normalized()));
  pose.pretranslate(Eigen::Vector3d(35.0, -70.0, 12.0));
  vtkSmartPointer<vtkPolyData> moved = mitraltest::MovedCloud(cloud, pose);
  vtkSmartPointer<vtkUnstructuredGrid> results[2];
  for (int k = 0; k < 2; ++k)
  {
    vtkNew<vtkPointCloudToLeaflet> leaflet;
    leaflet->SetInputData(k == 0 ? cloud : moved);
    vtkNew<vtkResectionClip> clip;
    clip->SetInputConnection(leaflet->GetOutputPort());
    clip->SetTechniqueToQuadrangular();
    clip->SetSegment(vtkResectionClip::SEGMENT_P2);
    clip->Update();
    results[k] = vtkSmartPointer<vtkUnstructuredGrid>::New();
    results[k]->ShallowCopy(clip->GetOutput());
    CheckPlication(k == 0 ? "p2_prolapse (P2 preset)" : "p2_prolapse moved (P2 preset)",
                   results[k]);
  }
  CHECK(results[0]->GetNumberOfPoints() == results[1]->GetNumberOfPoints());
  vtkDataArray* a = results[0]->GetPointData()->GetArray("PlicationDisplacement");
  vtkDataArray* b = results[1]->GetPointData()->GetArray("PlicationDisplacement");
  CHECK(a && b);
  double worst = 0.0;
  for (vtkIdType p = 0;
       a && b && p < results[0]->GetNumberOfPoints() && p < results[1]->GetNumberOfPoints();
       ++p)
  {
    worst = std::max(
      worst,
      (pose.linear() * Eigen::Vector3d(a->GetTuple3(p)) - Eigen::Vector3d(b->GetTuple3(p))).norm());
  }
  std::cout << "moved pose: plication shares differ by " << worst << " mm from the moved ones\n";
  CHECK(worst < 1e-6);
}

void TestBadInput()
{
  vtkSmartPointer<vtkUnstructuredGrid> leaflet = Leaflet("normal_valve");
  vtkNew<mitraltest::MessageCatcher> catcher;
  vtkNew<vtkResectionClip> clip;
  catcher->Watch(clip);
  clip->SetInputData(leaflet);
  auto run = [&]()
  {
    catcher->Clear();
    clip->Modified();
    clip->Update();
    return clip->GetOutput();
  };
  clip->SetBoxCenter(200, 0, 0);
  vtkUnstructuredGrid* out = run();
  CHECK(catcher->WarningHas("removes no tissue"));
  CHECK(out->GetNumberOfCells() == leaflet->GetNumberOfCells());
  CHECK(out->GetPointData()->GetArray("NSET_CUT_EDGE_1") == nullptr);

  clip->SetBoxCenter(0, 0, 0);
  clip->SetBoxSize(200, 200, 200);
  out = run();
  CHECK(catcher->ErrorHas("removes the whole leaflet"));
  CHECK(out->GetNumberOfCells() == 0);

  clip->SetBoxSize(10, 0, 10);
  out = run();
  CHECK(catcher->ErrorHas("degenerate") && catcher->ErrorHas("(10, 0, 10)"));
  CHECK(out->GetNumberOfCells() == 0);

  clip->SetBoxSize(10, std::numeric_limits<double>::quiet_NaN(), 10);
  out = run();
  CHECK(catcher->ErrorHas("finite"));

  clip->SetTechniqueToTriangular();
  clip->SetPlane1Normal(0, 1, 0);
  clip->SetPlane2Normal(0, -2, 0);
  out = run();
  CHECK(catcher->ErrorHas("parallel or coincident"));
  CHECK(out->GetNumberOfCells() == 0);
  clip->SetPlane2Normal(0, 0, 0);
  out = run();
  CHECK(catcher->ErrorHas("Plane2Normal is the zero vector"));

  // A horizontal slab through the whole leaflet leaves two rings: warned, nothing to suture.
  clip->SetTechniqueToQuadrangular();
  clip->SetBoxCenter(0, 0, -6); // below every annulus node, above every free-edge node
  clip->SetBoxSize(80, 80, 1);
  out = run();
  CHECK(catcher->WarningHas("2 disconnected pieces"));
  CHECK(out->GetNumberOfCells() > 0);
  CHECK(CountMembers(out->GetPointData(), "NSET_CUT_EDGE_1") == 0);
}
}

int main(int argc, char* argv[])
{
  DataDir = argc > 1 ? argv[1] : "Data";
  for (const char* name : { "normal_valve", "dilated_annulus", "p2_prolapse" })
  {
    TestSampleValve(name);
  }
  TestMovedPlication();
  if (argc > 2)
  {
    TestFamilyPresets(argv[2]);
  }
  TestBadInput();
  return mitraltest::Finish("TestResectionClipFilter");
}
