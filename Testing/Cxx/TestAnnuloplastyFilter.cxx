// SPDX-License-Identifier: BSD-3-Clause
// Annuloplasty on the samples and on every member of the valve family: the AP diameter after the
// ring is the ring's, every covered annulus node lands on the ring, a posterior band leaves the
// anterior annulus still, the arrays of the chain (SutureDisplacement too) pass through, the ring
// moves rigidly with a rigidly moved valve, a ring far too small for the annulus is warned about,
// and bad input (size, empty mesh, no annulus) gives an error naming the value and an empty
// output.
#include "FilterTestUtilities.h"
#include "TestHarness.h"
#include "ValveFamily.h"

#include "AnnuloplastyRing.h"
#include "vtkAnnuloplasty.h"
#include "vtkChordaeGenerator.h"
#include "vtkPointCloudToLeaflet.h"
#include "vtkResectionClip.h"

#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <Eigen/Geometry>

#include <cmath>
#include <iostream>
#include <string>

using mitral::Point3;
using mitraltest::FieldValue;

namespace
{
bool InSet(vtkDataArray* set, vtkIdType id)
{
  return set && set->GetComponent(id, 0) != 0.0;
}

/// The valve frame the field data ValveFrame holds.
bool FrameOf(vtkDataSet* valve, mitral::ValveFrame& frame)
{
  vtkDataArray* matrix = valve->GetFieldData()->GetArray("ValveFrame");
  if (!matrix || matrix->GetNumberOfTuples() * matrix->GetNumberOfComponents() != 16)
  {
    return false;
  }
  double values[16];
  for (int k = 0; k < 16; ++k)
  {
    values[k] = matrix->GetComponent(k / matrix->GetNumberOfComponents(),
                                     k % matrix->GetNumberOfComponents());
  }
  return mitral::ValveFrame::FromMatrix(values, frame);
}

vtkSmartPointer<vtkUnstructuredGrid> Leaflet(vtkPolyData* cloud, int columns, bool resect)
{
  vtkNew<vtkPointCloudToLeaflet> leaflet;
  leaflet->SetInputData(cloud);
  leaflet->SetCircumferentialPoints(columns);
  vtkNew<vtkResectionClip> clip;
  clip->SetInputConnection(leaflet->GetOutputPort());
  clip->SetSegment(vtkResectionClip::SEGMENT_P2);
  vtkNew<vtkChordaeGenerator> chordae;
  chordae->SetInputConnection(resect ? clip->GetOutputPort() : leaflet->GetOutputPort());
  chordae->Update();
  auto valve = vtkSmartPointer<vtkUnstructuredGrid>::New();
  valve->ShallowCopy(chordae->GetOutput());
  return valve;
}

struct Ringed
{
  vtkSmartPointer<vtkUnstructuredGrid> Valve;
  vtkSmartPointer<vtkPolyData> Tube;
};

Ringed Ring(vtkUnstructuredGrid* valve,
            int type,
            int shape,
            double size,
            mitraltest::MessageCatcher* catcher = nullptr)
{
  vtkNew<vtkAnnuloplasty> ring;
  if (catcher)
  {
    catcher->Watch(ring);
  }
  ring->SetInputData(valve);
  ring->SetRingType(type);
  ring->SetRingShape(shape);
  ring->SetAutoSize(size <= 0.0);
  ring->SetRingSize(size);
  ring->Update();
  Ringed out{ vtkSmartPointer<vtkUnstructuredGrid>::New(), vtkSmartPointer<vtkPolyData>::New() };
  out.Valve->ShallowCopy(ring->GetOutput(0));
  out.Tube->ShallowCopy(ring->GetOutputDataObject(1));
  return out;
}

/// Annulus nodes on elements of one leaflet only: +1 anterior only, -1 posterior only, 0 both.
std::vector<int> LeafletSide(vtkUnstructuredGrid* valve)
{
  std::vector<int> anterior(static_cast<std::size_t>(valve->GetNumberOfPoints()), 0);
  std::vector<int> posterior(anterior.size(), 0);
  vtkDataArray* a = valve->GetCellData()->GetArray("ELSET_ANTERIOR");
  vtkDataArray* p = valve->GetCellData()->GetArray("ELSET_POSTERIOR");
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < valve->GetNumberOfCells(); ++c)
  {
    valve->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      anterior[static_cast<std::size_t>(ids->GetId(k))] |= InSet(a, c);
      posterior[static_cast<std::size_t>(ids->GetId(k))] |= InSet(p, c);
    }
  }
  std::vector<int> side(anterior.size(), 0);
  for (std::size_t k = 0; k < side.size(); ++k)
  {
    side[k] = anterior[k] && !posterior[k] ? 1 : (posterior[k] && !anterior[k] ? -1 : 0);
  }
  return side;
}

/// After a resection the suture line follows the ring: its nodes are cut-edge nodes off the
/// annulus, each moves beyond the suture by no more than the largest ring motion @p largest, and
/// the two sides still meet node for node.
void CheckSutureLine(const std::string& name, vtkUnstructuredGrid* valve, double largest)
{
  vtkPointData* pd = valve->GetPointData();
  vtkDataArray* line = pd->GetArray("NSET_ANNULUS_SUTURE_LINE");
  vtkDataArray* annulus = pd->GetArray("NSET_ANNULUS");
  vtkDataArray* side1 = pd->GetArray("NSET_CUT_EDGE_1");
  vtkDataArray* side2 = pd->GetArray("NSET_CUT_EDGE_2");
  vtkDataArray* suture = pd->GetArray("SutureDisplacement");
  vtkDataArray* ring = pd->GetArray("AnnulusDisplacement");
  CHECK(side1 && side2 && suture && ring);
  if (!side1 || !side2 || !suture || !ring)
  {
    return;
  }
  // Where the repairs leave a node: the ring step's motion where it drives the node, else the
  // suture's.
  const auto final = [&](vtkIdType p) -> Point3
  {
    const bool driven = InSet(line, p) || InSet(annulus, p);
    return Point3(valve->GetPoint(p)) + Point3((driven ? ring : suture)->GetTuple3(p));
  };
  int members = 0;
  double worstGap = 0.0, largestShare = 0.0;
  for (vtkIdType p = 0; p < valve->GetNumberOfPoints(); ++p)
  {
    if (!InSet(line, p))
    {
      continue;
    }
    ++members;
    CHECK((InSet(side1, p) || InSet(side2, p)) && !InSet(annulus, p));
    const double share = (Point3(ring->GetTuple3(p)) - Point3(suture->GetTuple3(p))).norm();
    largestShare = std::max(largestShare, share);
    CHECK(share > 0.0 && share <= largest);
    // Its partner across the cut, on the other side, ends where it does.
    vtkDataArray* other = InSet(side1, p) ? side2 : side1;
    double gap = HUGE_VAL;
    for (vtkIdType q = 0; q < valve->GetNumberOfPoints(); ++q)
    {
      gap = InSet(other, q) ? std::min(gap, (final(q) - final(p)).norm()) : gap;
    }
    worstGap = std::max(worstGap, gap);
  }
  std::cout << name << ": " << members << " suture-line nodes follow the ring by up to "
            << largestShare << " mm; the sides meet within " << worstGap << " mm\n";
  CHECK(members >= 10);
  CHECK(worstGap < 1e-9);
}

/// Checks one ringed valve against the ring rebuilt from its field data; returns the worst
/// distance of a covered node from the ring.
double CheckRinged(const std::string& name,
                   vtkUnstructuredGrid* input,
                   const Ringed& out,
                   int type,
                   int shape)
{
  vtkUnstructuredGrid* valve = out.Valve;
  CHECK(valve->GetNumberOfPoints() == input->GetNumberOfPoints());
  CHECK(valve->GetNumberOfCells() == input->GetNumberOfCells());
  // Every array passes through, and only AnnulusDisplacement is added, with the suture line
  // that follows the ring after a resection.
  vtkDataArray* sutureLine = valve->GetPointData()->GetArray("NSET_ANNULUS_SUTURE_LINE");
  vtkDataArray* suture = input->GetPointData()->GetArray("SutureDisplacement");
  CHECK((sutureLine != nullptr) == (suture != nullptr));
  CHECK(valve->GetPointData()->GetNumberOfArrays() ==
        input->GetPointData()->GetNumberOfArrays() + (sutureLine ? 2 : 1));
  CHECK(valve->GetCellData()->GetNumberOfArrays() == input->GetCellData()->GetNumberOfArrays());
  for (int a = 0; a < input->GetPointData()->GetNumberOfArrays(); ++a)
  {
    const char* arrayName = input->GetPointData()->GetArrayName(a);
    CHECK(valve->GetPointData()->GetArray(arrayName) == input->GetPointData()->GetArray(a));
  }
  for (const char* field : { "ValveFrame", "CommissureAngles" })
  {
    CHECK(valve->GetFieldData()->GetArray(field) != nullptr);
  }
  vtkDataArray* d = valve->GetPointData()->GetArray("AnnulusDisplacement");
  CHECK(d != nullptr && d->GetNumberOfComponents() == 3);
  if (!d)
  {
    return HUGE_VAL;
  }
  const double size = FieldValue(valve, "RingSize");
  CHECK(mitral::IsRingSize(size, nullptr));
  mitral::ValveFrame frame;
  CHECK(FrameOf(valve, frame));
  const auto ringType = type == vtkAnnuloplasty::POSTERIOR_BAND ? mitral::RingType::PosteriorBand
                                                                : mitral::RingType::Complete;
  const mitral::AnnuloplastyRing ring = mitral::MakeAnnuloplastyRing(
    size, shape == vtkAnnuloplasty::FLAT ? mitral::RingShape::Flat : mitral::RingShape::Saddle);
  std::vector<Point3> line = ring.CentreLine(ringType);
  if (ringType == mitral::RingType::Complete)
  {
    line.push_back(line.front());
  }
  vtkDataArray* annulus = valve->GetPointData()->GetArray("NSET_ANNULUS");
  const std::vector<int> side = LeafletSide(valve);
  double worst = 0.0;
  double largest = 0.0;
  int covered = 0;
  int still = 0;
  for (vtkIdType p = 0; p < valve->GetNumberOfPoints(); ++p)
  {
    Point3 x, u;
    valve->GetPoint(p, x.data());
    d->GetTuple(p, u.data());
    largest = std::max(largest, u.norm());
    if (!InSet(annulus, p))
    {
      CHECK(InSet(sutureLine, p) || u.norm() == 0.0);
      continue;
    }
    // A band holds the posterior annulus and leaves the anterior one alone; a node at a
    // commissure (on elements of both leaflets) is held by it or left, but never elsewhere.
    const int leaflet = side[static_cast<std::size_t>(p)];
    if (ringType == mitral::RingType::PosteriorBand &&
        (leaflet == 1 || (leaflet == 0 && u.norm() == 0.0)))
    {
      CHECK(u.norm() == 0.0);
      still += leaflet == 1;
      continue;
    }
    ++covered;
    worst = std::max(worst, mitral::DistanceToPolyline(frame.ToValve(x + u), line));
  }
  if (sutureLine)
  {
    CheckSutureLine(name, valve, largest);
  }
  CHECK_NEAR(FieldValue(valve, "MaximumAnnulusDisplacement"), largest, 1e-12);
  CHECK(worst < 1e-6);
  CHECK(covered >= 4);
  if (ringType == mitral::RingType::PosteriorBand)
  {
    CHECK(still >= 3);
  }
  else
  {
    // The AP diameter after the ring is the ring's.
    CHECK_NEAR(FieldValue(valve, "AnteroposteriorDiameterAfterRing"), 0.75 * size, 0.5);
    CHECK_NEAR(FieldValue(valve, "RingAnteroposteriorDiameter"), 0.75 * size, 1e-12);
  }
  CHECK(FieldValue(valve, "AnnulusPerimeterAfterRing") > 0.0);
  CHECK(FieldValue(valve, "CommissuralDiameterAfterRing") > 0.0);
  // The tube: closed ring or open band, around the ring.
  CHECK(out.Tube->GetNumberOfPoints() > 100 && out.Tube->GetNumberOfCells() > 0);
  CHECK_NEAR(FieldValue(out.Tube, "RingSize"), size, 0.0);
  std::cout << name << (ringType == mitral::RingType::Complete ? " ring " : " band ") << size
            << " mm: AP after " << FieldValue(valve, "AnteroposteriorDiameterAfterRing")
            << " mm (ring " << 0.75 * size << "), commissural after "
            << FieldValue(valve, "CommissuralDiameterAfterRing") << " mm, perimeter after "
            << FieldValue(valve, "AnnulusPerimeterAfterRing") << " mm, largest motion " << largest
            << " mm, " << covered << " nodes on the ring (worst " << worst << " mm), " << still
            << " still\n";
  return worst;
}

void CheckRigidMotion(const std::string& name, vtkPolyData* cloud, int columns)
{
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(1.9, Eigen::Vector3d(0.4, -0.7, 0.6).normalized()));
  pose.pretranslate(Eigen::Vector3d(52.0, -31.0, 77.0));
  auto reference = Leaflet(cloud, columns, false);
  auto moved = Leaflet(mitraltest::MovedCloud(cloud, pose), columns, false);
  for (int type : { vtkAnnuloplasty::COMPLETE, vtkAnnuloplasty::POSTERIOR_BAND })
  {
    const Ringed a = Ring(reference, type, vtkAnnuloplasty::SADDLE, 0.0);
    const Ringed b = Ring(moved, type, vtkAnnuloplasty::SADDLE, 0.0);
    vtkDataArray* da = a.Valve->GetPointData()->GetArray("AnnulusDisplacement");
    vtkDataArray* db = b.Valve->GetPointData()->GetArray("AnnulusDisplacement");
    CHECK(da && db && da->GetNumberOfTuples() == db->GetNumberOfTuples());
    double worst = 0.0;
    for (vtkIdType p = 0; da && db && p < da->GetNumberOfTuples(); ++p)
    {
      Eigen::Vector3d u, v;
      da->GetTuple(p, u.data());
      db->GetTuple(p, v.data());
      worst = std::max(worst, (pose.linear() * u - v).norm());
    }
    CHECK(worst < 1e-6);
    CHECK_NEAR(FieldValue(b.Valve, "RingSize"), FieldValue(a.Valve, "RingSize"), 0.0);
    for (const char* measure : { "AnnulusPerimeterAfterRing",
                                 "AnteroposteriorDiameterAfterRing",
                                 "CommissuralDiameterAfterRing" })
    {
      CHECK_NEAR(FieldValue(b.Valve, measure), FieldValue(a.Valve, measure), 1e-6);
    }
    // The tube moves with the valve.
    CHECK(a.Tube->GetNumberOfPoints() == b.Tube->GetNumberOfPoints());
    double worstTube = 0.0;
    for (vtkIdType p = 0; p < a.Tube->GetNumberOfPoints() && p < b.Tube->GetNumberOfPoints(); ++p)
    {
      Eigen::Vector3d x, y;
      a.Tube->GetPoint(p, x.data());
      b.Tube->GetPoint(p, y.data());
      worstTube = std::max(worstTube, (pose * x - y).norm());
    }
    CHECK(worstTube < 1e-6);
    std::cout << name << " moved rigidly (" << (type ? "band" : "ring")
              << "): displacements rotate with it within " << worst << " mm, the tube within "
              << worstTube << " mm\n";
  }
}

void CheckBadInput(vtkUnstructuredGrid* valve)
{
  vtkNew<mitraltest::MessageCatcher> catcher;
  for (double size : { 22.0, 42.0, 31.0 })
  {
    catcher->Clear();
    const Ringed out =
      Ring(valve, vtkAnnuloplasty::COMPLETE, vtkAnnuloplasty::SADDLE, size, catcher);
    std::ostringstream value;
    value << "RingSize " << size;
    CHECK(catcher->ErrorHas(value.str()));
    CHECK(out.Valve->GetNumberOfPoints() == 0 && out.Tube->GetNumberOfPoints() == 0);
  }
  catcher->Clear();
  vtkNew<vtkUnstructuredGrid> empty;
  const Ringed none =
    Ring(empty, vtkAnnuloplasty::COMPLETE, vtkAnnuloplasty::SADDLE, 30.0, catcher);
  CHECK(catcher->ErrorHas("the input mesh is empty (0 nodes, 0 elements)"));
  CHECK(none.Valve->GetNumberOfPoints() == 0);
  catcher->Clear();
  vtkNew<vtkUnstructuredGrid> noAnnulus;
  noAnnulus->ShallowCopy(valve);
  noAnnulus->GetPointData()->RemoveArray("NSET_ANNULUS");
  const Ringed bare =
    Ring(noAnnulus, vtkAnnuloplasty::COMPLETE, vtkAnnuloplasty::SADDLE, 30.0, catcher);
  CHECK(catcher->ErrorHas("no NSET_ANNULUS set"));
  CHECK(bare.Valve->GetNumberOfPoints() == 0);
  // Enumerations out of range are reported and ignored.
  catcher->Clear();
  vtkNew<vtkAnnuloplasty> ring;
  catcher->Watch(ring);
  ring->SetRingType(2);
  ring->SetRingShape(-1);
  CHECK(catcher->ErrorHas("RingType 2") && catcher->ErrorHas("RingShape -1"));
  CHECK(ring->GetRingType() == vtkAnnuloplasty::COMPLETE &&
        ring->GetRingShape() == vtkAnnuloplasty::SADDLE);
}

/// A ring far too small: the annulus of the valve scaled twice moves by more than 15 mm.
void CheckLargeMotionWarning(vtkPolyData* cloud)
{
  Eigen::Isometry3d twice = Eigen::Isometry3d::Identity();
  twice.linear() *= 2.0;
  auto big = Leaflet(mitraltest::MovedCloud(cloud, twice), 36, false);
  vtkNew<mitraltest::MessageCatcher> catcher;
  const Ringed out = Ring(big, vtkAnnuloplasty::COMPLETE, vtkAnnuloplasty::SADDLE, 24.0, catcher);
  std::cout << "ring 24 on the doubled valve: largest motion "
            << FieldValue(out.Valve, "MaximumAnnulusDisplacement") << " mm\n";
  CHECK(FieldValue(out.Valve, "MaximumAnnulusDisplacement") > 15.0);
  CHECK(catcher->WarningHas("more than 15 mm"));
  CHECK(catcher->Error.empty());
}
}

int main(int argc, char* argv[])
{
  const std::string dataDir = argc > 1 ? argv[1] : "Data";
  const std::string familyDir = argc > 2 ? argv[2] : "valve_family";
  double worst = 0.0;
  for (const char* sample : { "dilated_annulus", "normal_valve", "p2_prolapse" })
  {
    auto cloud = mitraltest::ReadCloudCsv(dataDir + "/" + sample + ".csv");
    for (bool resect : { false, true })
    {
      auto valve = Leaflet(cloud, 36, resect);
      CHECK(valve->GetNumberOfPoints() > 0);
      if (resect)
      {
        CHECK(valve->GetPointData()->GetArray("SutureDisplacement") != nullptr);
      }
      const std::string name = std::string(sample) + (resect ? " (P2 resected)" : "");
      for (int type : { vtkAnnuloplasty::COMPLETE, vtkAnnuloplasty::POSTERIOR_BAND })
      {
        for (int shape : { vtkAnnuloplasty::SADDLE, vtkAnnuloplasty::FLAT })
        {
          const double size = shape == vtkAnnuloplasty::SADDLE ? 0.0 : 28.0; // auto or 28 mm
          worst =
            std::max(worst, CheckRinged(name, valve, Ring(valve, type, shape, size), type, shape));
        }
      }
    }
  }
  auto dilated = mitraltest::ReadCloudCsv(dataDir + "/dilated_annulus.csv");
  CheckRigidMotion("dilated_annulus", dilated, 36);
  CheckBadInput(Leaflet(dilated, 36, false));
  CheckLargeMotionWarning(dilated);

  const std::vector<mitraltest::FamilyValve> family = mitraltest::ReadFamily(familyDir);
  CHECK(!family.empty());
  int members = 0;
  for (const mitraltest::FamilyValve& member : family)
  {
    auto cloud = mitraltest::ReadCloudCsv(member.Csv);
    auto valve = Leaflet(cloud, member.Columns, false);
    if (valve->GetNumberOfPoints() == 0)
    {
      continue;
    }
    ++members;
    for (int type : { vtkAnnuloplasty::COMPLETE, vtkAnnuloplasty::POSTERIOR_BAND })
    {
      worst = std::max(worst,
                       CheckRinged(member.Name,
                                   valve,
                                   Ring(valve, type, vtkAnnuloplasty::SADDLE, 0.0),
                                   type,
                                   vtkAnnuloplasty::SADDLE));
    }
    CheckRigidMotion(member.Name, cloud, member.Columns);
    // After the P2 preset's resection, the suture line follows the automatic ring (closed and
    // asymmetric members included).
    auto resected = Leaflet(cloud, member.Columns, true);
    CHECK(resected->GetPointData()->GetArray("SutureDisplacement") != nullptr);
    worst = std::max(worst,
                     CheckRinged(member.Name + " (P2 resected)",
                                 resected,
                                 Ring(resected, vtkAnnuloplasty::COMPLETE, vtkAnnuloplasty::SADDLE, 0.0),
                                 vtkAnnuloplasty::COMPLETE,
                                 vtkAnnuloplasty::SADDLE));
  }
  CHECK(members == static_cast<int>(family.size()));
  std::cout << members << " family members; worst distance of a covered node from the ring "
            << worst << " mm\n";
  return mitraltest::Finish("TestAnnuloplastyFilter");
}
