// SPDX-License-Identifier: BSD-3-Clause
// The whole chain is invariant under a rigid motion of the cloud: three poses of three valves
// (the samples and asymmetric members of the valve family) give rigidly moved nodes and
// papillary tips, the same commissure angles and the same ValveMetrics rows.
#include "FilterTestUtilities.h"
#include "TestHarness.h"
#include "ValveFamily.h"
#include "vtkChordaeGenerator.h"
#include "vtkPointCloudToLeaflet.h"
#include "vtkValveMetrics.h"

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

Chain Run(vtkPolyData* cloud, int columns)
{
  vtkNew<vtkPointCloudToLeaflet> leaflet;
  leaflet->SetInputData(cloud);
  leaflet->SetCircumferentialPoints(columns);
  vtkNew<vtkChordaeGenerator> chordae;
  chordae->SetInputConnection(leaflet->GetOutputPort());
  vtkNew<vtkValveMetrics> metrics;
  metrics->SetInputConnection(chordae->GetOutputPort());
  metrics->Update();
  Chain chain;
  chain.Valve = vtkSmartPointer<vtkUnstructuredGrid>::New();
  chain.Valve->ShallowCopy(chordae->GetOutput());
  vtkTable* table = metrics->GetOutput();
  auto* names = vtkStringArray::SafeDownCast(table->GetColumnByName("Measure"));
  auto* values = vtkDoubleArray::SafeDownCast(table->GetColumnByName("Value"));
  for (vtkIdType r = 0; names && values && r < table->GetNumberOfRows(); ++r)
  {
    chain.Metrics[names->GetValue(r)] = values->GetValue(r);
  }
  return chain;
}

vtkSmartPointer<vtkPolyData> Moved(vtkPolyData* cloud, const Eigen::Isometry3d& pose)
{
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (vtkIdType k = 0; k < cloud->GetNumberOfPoints(); ++k)
  {
    Eigen::Vector3d p;
    cloud->GetPoint(k, p.data());
    const Eigen::Vector3d q = pose * p;
    points->InsertNextPoint(q.data());
  }
  moved->SetPoints(points);
  return moved;
}

void CheckPose(const std::string& name, vtkPolyData* cloud, int columns, int seed)
{
  const Chain reference = Run(cloud, columns);
  CHECK(reference.Valve->GetNumberOfPoints() > 0);
  CHECK(!reference.Metrics.empty());
  // A pose from the seed: rotation about a tilted axis and a translation of up to ~100 mm.
  const double a = 0.7 + 1.3 * seed;
  const Eigen::Vector3d axis = Eigen::Vector3d(std::sin(a), std::cos(2.0 * a), 0.5 + seed).normalized();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(0.9 + 1.7 * seed, axis));
  pose.pretranslate(Eigen::Vector3d(40.0 * std::cos(a), -60.0 + 25.0 * seed, 80.0 * std::sin(a)));
  const Chain moved = Run(Moved(cloud, pose), columns);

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
  };
  std::vector<Case> cases = { { dataDir + "/normal_valve.csv", 36 },
                              { dataDir + "/p2_prolapse.csv", 36 } };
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
      cases.push_back({ valve->Csv, valve->Columns });
    }
  }
  CHECK(cases.size() == 4);
  for (const Case& c : cases)
  {
    vtkSmartPointer<vtkPolyData> cloud = mitraltest::ReadCloudCsv(c.Path);
    CHECK(cloud->GetNumberOfPoints() > 0);
    for (int seed = 0; seed < 3; ++seed)
    {
      CheckPose(c.Path, cloud, c.Columns, seed);
    }
  }
  return mitraltest::Finish("TestRigidMotion");
}
