// SPDX-License-Identifier: BSD-3-Clause
// The whole chain is invariant under a rigid motion of the cloud: three poses of three valves
// (the samples, with an A2 resection whose wedge moves with them, and an asymmetric and a
// closed member of the valve family) give rigidly moved nodes and papillary tips, the same
// commissure angles and the same ValveMetrics rows.
#include "FilterTestUtilities.h"
#include "TestHarness.h"
#include "ValveFamily.h"

#include "Geometry.h"
#include "vtkChordaeGenerator.h"
#include "vtkPointCloudToLeaflet.h"
#include "vtkResectionClip.h"
#include "vtkValveMetrics.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <string>

using mitraltest::FieldValue;

namespace
{
struct Chain
{
  vtkSmartPointer<vtkUnstructuredGrid> Valve;
  std::map<std::string, double> Metrics;
};

/// Leaflet → (A2 triangular resection with the wedge moved by @p pose, or the resection preset
/// @p segment: a P2 strip or an A2 wedge placed by the filter) → chordae → metrics.
Chain Run(vtkPolyData* cloud, int columns, bool resect, const Eigen::Isometry3d& pose, int segment)
{
  vtkNew<vtkPointCloudToLeaflet> leaflet;
  leaflet->SetInputData(cloud);
  leaflet->SetCircumferentialPoints(columns);
  vtkNew<vtkResectionClip> clip;
  clip->SetInputConnection(leaflet->GetOutputPort());
  clip->SetTechniqueToTriangular();
  if (segment != vtkResectionClip::CUSTOM)
  {
    clip->SetSegment(segment);
    clip->SetTechnique(segment >= vtkResectionClip::SEGMENT_P1 ? vtkResectionClip::QUADRANGULAR
                                                               : vtkResectionClip::TRIANGULAR);
  }
  else
  {
    // The default wedge (made for the samples, given in their valve frame), turned 4 degrees
    // about the valve axis and moved off the A2 meridian so that no plane passes exactly
    // through a node, then moved with the valve.
    vtkNew<vtkResectionClip> defaults;
    Eigen::Vector3d o1, n1, o2, n2;
    defaults->GetPlane1Origin(o1.data());
    defaults->GetPlane1Normal(n1.data());
    defaults->GetPlane2Origin(o2.data());
    defaults->GetPlane2Normal(n2.data());
    const Eigen::AngleAxisd turn(4.0 * mitral::Pi / 180.0, Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d shift(0.0, 0.37, 0.0);
    o1 = pose * (turn * o1 + shift);
    o2 = pose * (turn * o2 + shift);
    n1 = pose.linear() * (turn * n1);
    n2 = pose.linear() * (turn * n2);
    clip->SetPlane1Origin(o1.data());
    clip->SetPlane1Normal(n1.data());
    clip->SetPlane2Origin(o2.data());
    clip->SetPlane2Normal(n2.data());
  }
  vtkNew<vtkChordaeGenerator> chordae;
  chordae->SetInputConnection(resect ? clip->GetOutputPort() : leaflet->GetOutputPort());
  vtkNew<vtkValveMetrics> metrics;
  metrics->SetInputConnection(chordae->GetOutputPort());
  metrics->Update();
  Chain chain;
  chain.Valve = vtkSmartPointer<vtkUnstructuredGrid>::New();
  chain.Valve->ShallowCopy(chordae->GetOutput());
  if (resect && segment != vtkResectionClip::CUSTOM)
  {
    // The preset removes tissue of its own segment only.
    const char* name = segment == vtkResectionClip::SEGMENT_P2 ? "ELSET_P2" : "ELSET_A2";
    vtkUnstructuredGrid* removed = clip->GetOutput(1);
    vtkDataArray* inSegment = removed->GetCellData()->GetArray(name);
    vtkIdType count = 0;
    for (vtkIdType c = 0; inSegment && c < removed->GetNumberOfCells(); ++c)
    {
      count += inSegment->GetTuple1(c) != 0.0 ? 1 : 0;
    }
    chain.Metrics["RemovedInSegmentFraction"] =
      removed->GetNumberOfCells() ? static_cast<double>(count) / removed->GetNumberOfCells() : 0.0;
  }
  vtkTable* table = metrics->GetOutput();
  auto* names = vtkStringArray::SafeDownCast(table->GetColumnByName("Measure"));
  auto* values = vtkDoubleArray::SafeDownCast(table->GetColumnByName("Value"));
  for (vtkIdType r = 0; names && values && r < table->GetNumberOfRows(); ++r)
  {
    chain.Metrics[names->GetValue(r)] = values->GetValue(r);
  }
  return chain;
}

void CheckPose(const std::string& name,
               vtkPolyData* cloud,
               int columns,
               bool resect,
               int segment,
               int seed)
{
  const Chain reference = Run(cloud, columns, resect, Eigen::Isometry3d::Identity(), segment);
  CHECK(reference.Valve->GetNumberOfPoints() > 0);
  CHECK(!reference.Metrics.empty());
  // A pose from the seed: rotation about a tilted axis and a translation of up to ~100 mm.
  const double a = 0.7 + 1.3 * seed;
  const Eigen::Vector3d axis = Eigen::Vector3d(std::sin(a), std::cos(2.0 * a), 0.5 + seed).normalized();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(0.9 + 1.7 * seed, axis));
  pose.pretranslate(Eigen::Vector3d(40.0 * std::cos(a), -60.0 + 25.0 * seed, 80.0 * std::sin(a)));
  const Chain moved = Run(mitraltest::MovedCloud(cloud, pose), columns, resect, pose, segment);
  if (resect)
  {
    CHECK(reference.Metrics.count("CutEdge1Length") && reference.Metrics.count("CutEdge2Length"));
    std::cout << "  cut edges " << reference.Metrics.at("CutEdge1Length") << " / "
              << reference.Metrics.at("CutEdge2Length") << " mm, moved "
              << moved.Metrics.at("CutEdge1Length") << " / " << moved.Metrics.at("CutEdge2Length")
              << " mm\n";
  }
  if (reference.Metrics.count("RemovedInSegmentFraction"))
  {
    std::cout << "  preset " << segment << ": "
              << 100.0 * reference.Metrics.at("RemovedInSegmentFraction")
              << " % of the removed elements in its segment\n";
    CHECK(reference.Metrics.at("RemovedInSegmentFraction") > 0.95);
  }

  // Nodes (leaflet and chordae alike) move rigidly.
  CHECK(moved.Valve->GetNumberOfPoints() == reference.Valve->GetNumberOfPoints());
  CHECK(moved.Valve->GetNumberOfCells() == reference.Valve->GetNumberOfCells());
  double worstNode = 0.0;
  for (vtkIdType p = 0; p < reference.Valve->GetNumberOfPoints() &&
                        p < moved.Valve->GetNumberOfPoints();
       ++p)
  {
    Eigen::Vector3d x, y;
    reference.Valve->GetPoint(p, x.data());
    moved.Valve->GetPoint(p, y.data());
    worstNode = std::max(worstNode, (pose * x - y).norm());
  }
  // The automatic papillary tips move with the valve.
  double worstTip = 0.0;
  for (const char* tip : { "PapillaryTip1", "PapillaryTip2" })
  {
    Eigen::Vector3d x, y;
    reference.Valve->GetFieldData()->GetArray(tip)->GetTuple(0, x.data());
    moved.Valve->GetFieldData()->GetArray(tip)->GetTuple(0, y.data());
    worstTip = std::max(worstTip, (pose * x - y).norm());
  }
  // Every metric is unchanged (angles are in the valve frame).
  double worstMetric = 0.0;
  std::string worstName;
  for (const auto& [measure, value] : reference.Metrics)
  {
    const auto found = moved.Metrics.find(measure);
    CHECK(found != moved.Metrics.end());
    if (found == moved.Metrics.end())
    {
      continue;
    }
    const double relative = std::fabs(found->second - value) / std::max(1.0, std::fabs(value));
    if (relative > worstMetric)
    {
      worstMetric = relative;
      worstName = measure;
    }
  }
  std::cout << name << " pose " << seed << ": nodes " << worstNode << " mm, tips " << worstTip
            << " mm, worst metric " << worstName << " " << worstMetric << " (relative), "
            << reference.Metrics.size() << " rows\n";
  CHECK(worstNode < 1e-6);
  CHECK(worstTip < 1e-6);
  CHECK(worstMetric < 1e-6);
  CHECK(moved.Metrics.size() == reference.Metrics.size());
}
}

int main(int argc, char* argv[])
{
  const std::string dataDir = argc > 1 ? argv[1] : "Data";
  const std::string familyDir = argc > 2 ? argv[2] : "valve_family";
  struct Case
  {
    std::string Path;
    int Columns;
    bool Resect;
    int Segment = vtkResectionClip::CUSTOM;
  };
  // The samples also go through an A2 triangular resection, its wedge moved with the valve.
  std::vector<Case> cases = { { dataDir + "/normal_valve.csv", 36, true },
                              { dataDir + "/p2_prolapse.csv", 36, true } };
  // From the family: the member with the most asymmetric commissures, and a closed valve.
  const std::vector<mitraltest::FamilyValve> family = mitraltest::ReadFamily(familyDir);
  CHECK(!family.empty());
  const mitraltest::FamilyValve* asymmetric = nullptr;
  const mitraltest::FamilyValve* closed = nullptr;
  double mostAsymmetric = -1.0;
  for (const mitraltest::FamilyValve& valve : family)
  {
    if (valve.Closed && !closed)
    {
      closed = &valve;
    }
    const double asymmetry = std::fabs(valve.CommissureAngles[0] + valve.CommissureAngles[1] - 360.0);
    if (!valve.Closed && asymmetry > mostAsymmetric)
    {
      mostAsymmetric = asymmetry;
      asymmetric = &valve;
    }
  }
  for (const mitraltest::FamilyValve* valve : { asymmetric, closed })
  {
    if (valve)
    {
      cases.push_back({ valve->Csv, valve->Columns, false });
    }
  }
  // The resection presets, placed by the filter in the valve frame, on the samples and on the
  // asymmetric valve.
  CHECK(asymmetric != nullptr);
  for (const int segment : { vtkResectionClip::SEGMENT_P2, vtkResectionClip::SEGMENT_A2 })
  {
    cases.push_back({ dataDir + "/p2_prolapse.csv", 36, true, segment });
    if (asymmetric)
    {
      cases.push_back({ asymmetric->Csv, asymmetric->Columns, true, segment });
    }
  }
  CHECK(cases.size() == 8);
  for (const Case& c : cases)
  {
    vtkSmartPointer<vtkPolyData> cloud = mitraltest::ReadCloudCsv(c.Path);
    CHECK(cloud->GetNumberOfPoints() > 0);
    for (int seed = 0; seed < 3; ++seed)
    {
      CheckPose(c.Path, cloud, c.Columns, c.Resect, c.Segment, seed);
    }
  }
  return mitraltest::Finish("TestRigidMotion");
}
