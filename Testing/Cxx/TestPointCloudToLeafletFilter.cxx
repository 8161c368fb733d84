// SPDX-License-Identifier: BSD-3-Clause
// vtkPointCloudToLeaflet on the sample valves: counts, sets, surface accuracy, normals,
// table input, quads, and every bad input of its contract.
#include "AnalyticValve.h"
#include "FilterTestUtilities.h"
#include "TestHarness.h"
#include "vtkPointCloudToLeaflet.h"

#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkPointData.h"
#include "vtkPolygon.h"
#include "vtkStaticCellLocator.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <limits>
#include <string>

using mitraltest::CountMembers;
using mitraltest::FieldValue;

namespace
{
std::string DataDir;
const char* const Cases[] = { "normal_valve", "dilated_annulus", "p2_prolapse" };

vtkSmartPointer<vtkUnstructuredGrid> Run(vtkDataObject* cloud,
                                         int around = 120,
                                         int down = 15,
                                         int columns = 36,
                                         mitraltest::MessageCatcher* catcher = nullptr,
                                         int elementType = 0,
                                         int placement = vtkPointCloudToLeaflet::GRADED,
                                         bool detectCommissures = true)
{
  vtkNew<vtkPointCloudToLeaflet> filter;
  if (catcher)
  {
    catcher->Watch(filter);
  }
  filter->SetInputData(cloud);
  filter->SetCircumferentialPoints(columns);
  filter->SetCircumferentialResolution(around);
  filter->SetRadialResolution(down);
  filter->SetElementType(elementType);
  filter->SetNodePlacement(placement);
  filter->SetCommissureDetection(detectCommissures);
  filter->Update();
  auto output = vtkSmartPointer<vtkUnstructuredGrid>::New();
  output->ShallowCopy(filter->GetOutput());
  return output;
}

using mitraltest::WorstDistance;

void TestSampleValve(const std::string& name)
{
  vtkSmartPointer<vtkPolyData> cloud = mitraltest::ReadCloudCsv(DataDir + "/" + name + ".csv");
  CHECK(cloud->GetNumberOfPoints() == 360);
  vtkSmartPointer<vtkUnstructuredGrid> mesh = Run(cloud);
  CHECK(mesh->GetNumberOfPoints() == 1800);
  CHECK(mesh->GetNumberOfCells() == 3360);
  CHECK(mesh->GetCellType(0) == VTK_TRIANGLE);
  CHECK(CountMembers(mesh->GetPointData(), "NSET_ANNULUS") == 120);
  CHECK(CountMembers(mesh->GetPointData(), "NSET_FREE_EDGE") == 120);
  const long anterior = CountMembers(mesh->GetCellData(), "ELSET_ANTERIOR");
  const long posterior = CountMembers(mesh->GetCellData(), "ELSET_POSTERIOR");
  // The samples' commissural notches are at θ = ±90°: detected, the anterior arc is 180°.
  vtkDataArray* commissures = mesh->GetFieldData()->GetArray("CommissureAngles");
  CHECK(commissures && commissures->GetNumberOfValues() == 2);
  CHECK_NEAR(commissures->GetComponent(0, 0), 90.0, 1.0);
  CHECK_NEAR(commissures->GetComponent(1, 0), 270.0, 1.0);
  CHECK_NEAR(FieldValue(mesh, "AnteriorArcDegrees"), 180.0, 2.0);
  std::cout << name << ": " << anterior << " anterior and " << posterior
            << " posterior elements\n";
  CHECK(anterior + posterior == 3360 && anterior > 0 && posterior > 0);
  // With detection off, AnteriorArc (120°) centred on column 0, in the cloud's index space.
  vtkSmartPointer<vtkUnstructuredGrid> fixedArc =
    Run(cloud, 120, 15, 36, nullptr, 0, vtkPointCloudToLeaflet::TRACED_POINTS, false);
  CHECK(CountMembers(fixedArc->GetCellData(), "ELSET_ANTERIOR") == 40 * 28);
  CHECK(CountMembers(fixedArc->GetCellData(), "ELSET_POSTERIOR") == 80 * 28);
  CHECK_NEAR(FieldValue(fixedArc, "AnteriorArcDegrees"), 120.0, 1e-9);
  long segments = 0;
  for (const char* s : { "ELSET_A1", "ELSET_A2", "ELSET_A3", "ELSET_P1", "ELSET_P2", "ELSET_P3" })
  {
    const long count = CountMembers(mesh->GetCellData(), s);
    CHECK(count > 0);
    segments += count;
  }
  CHECK(segments == 3360);

  // Surface accuracy at default, fine and exactly refined resolutions.
  const double atDefault = WorstDistance(cloud, mesh);
  vtkSmartPointer<vtkUnstructuredGrid> fine = Run(cloud, 360, 46);
  const double atFine = WorstDistance(cloud, fine);
  vtkSmartPointer<vtkUnstructuredGrid> exact =
    Run(cloud, 144, 19, 36, nullptr, 0, vtkPointCloudToLeaflet::TRACED_POINTS);
  double atExact = 0.0;
  for (vtkIdType c = 0; c < 36; ++c)
  {
    for (vtkIdType r = 0; r < 10; ++r)
    {
      double node[3];
      double input[3];
      exact->GetPoint((4 * c) * 19 + 2 * r, node);
      cloud->GetPoint(c * 10 + r, input);
      atExact = std::max(atExact, std::sqrt(vtkMath::Distance2BetweenPoints(node, input)));
    }
  }
  const double minAngle = FieldValue(mesh, "MinimumAngle");
  const double maxAspect = FieldValue(mesh, "MaximumAspectRatio");
  std::cout << name << ": max input-to-surface distance " << atDefault << " mm (120x15), " << atFine
            << " mm (360x46), " << atExact << " mm (144x19); min angle " << minAngle
            << " deg, max aspect " << maxAspect << "; annulus "
            << FieldValue(mesh, "AnnulusPerimeter") << " mm, free edge "
            << FieldValue(mesh, "FreeEdgePerimeter") << " mm, area "
            << FieldValue(mesh, "LeafletArea") << " mm2\n";
  CHECK(atDefault < 0.1);
  CHECK(atFine < 0.01);
  CHECK(atExact < 1e-6);
  CHECK(minAngle >= 15.0);
  CHECK(maxAspect <= 5.0);
  CHECK(FieldValue(mesh, "TraceResidual") <= atDefault + 1e-9);
  CHECK(FieldValue(mesh, "TraceResidual") >= atDefault - 1e-6);

  // Normals toward the ventricular side: away from the valve axis, for every element.
  double centre[3] = { 0, 0, 0 };
  for (vtkIdType k = 0; k < 1800; k += 15)
  {
    double p[3];
    mesh->GetPoint(k, p);
    for (int a = 0; a < 3; ++a)
    {
      centre[a] += p[a] / 120.0;
    }
  }
  vtkDataArray* fiber = mesh->GetCellData()->GetArray("FiberDirection");
  vtkDataArray* cross = mesh->GetCellData()->GetArray("CrossFiberDirection");
  CHECK(fiber && cross && fiber->GetNumberOfComponents() == 3);
  int inward = 0;
  for (vtkIdType e = 0; e < mesh->GetNumberOfCells(); ++e)
  {
    vtkCell* cell = mesh->GetCell(e);
    double normal[3];
    vtkPolygon::ComputeNormal(cell->GetPoints(), normal);
    double centroid[3] = { 0, 0, 0 };
    for (int k = 0; k < 3; ++k)
    {
      for (int a = 0; a < 3; ++a)
      {
        centroid[a] += cell->GetPoints()->GetPoint(k)[a] / 3.0;
      }
    }
    const double outward[3] = { centroid[0] - centre[0], centroid[1] - centre[1], 0.0 };
    inward += vtkMath::Dot(normal, outward) <= 0.0;
    CHECK_NEAR(vtkMath::Dot(fiber->GetTuple3(e), normal), 0.0, 1e-6);
  }
  CHECK(inward == 0);
}

void TestTableInputAndQuads()
{
  vtkSmartPointer<vtkPolyData> cloud = mitraltest::ReadCloudCsv(DataDir + "/normal_valve.csv");
  vtkNew<vtkTable> table;
  for (int a = 0; a < 3; ++a)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(a == 0 ? "x" : a == 1 ? "y" : "z");
    column->SetNumberOfTuples(cloud->GetNumberOfPoints());
    for (vtkIdType k = 0; k < cloud->GetNumberOfPoints(); ++k)
    {
      column->SetValue(k, cloud->GetPoint(k)[a]);
    }
    table->AddColumn(column);
  }
  vtkSmartPointer<vtkUnstructuredGrid> fromTable = Run(table);
  vtkSmartPointer<vtkUnstructuredGrid> fromPoints = Run(cloud);
  CHECK(fromTable->GetNumberOfPoints() == 1800);
  double a[3], b[3];
  fromTable->GetPoint(777, a);
  fromPoints->GetPoint(777, b);
  CHECK(vtkMath::Distance2BetweenPoints(a, b) == 0.0);

  vtkSmartPointer<vtkUnstructuredGrid> quads = Run(cloud, 120, 15, 36, nullptr, 1);
  CHECK(quads->GetNumberOfCells() == 120 * 14);
  CHECK(quads->GetCellType(0) == VTK_QUAD);
  CHECK_NEAR(
    FieldValue(quads, "AnnulusPerimeter"), FieldValue(fromPoints, "AnnulusPerimeter"), 1e-9);
}

void TestOtherGrid()
{
  // A 48 x 12 analytic cloud at another resolution.
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> points;
  for (const mitral::Point3& p : mitraltest::AnalyticValve().Cloud(48, 12))
  {
    points->InsertNextPoint(p.data());
  }
  cloud->SetPoints(points);
  vtkSmartPointer<vtkUnstructuredGrid> mesh =
    Run(cloud, 96, 23, 48, nullptr, 0, vtkPointCloudToLeaflet::TRACED_POINTS);
  CHECK(mesh->GetNumberOfPoints() == 96 * 23);
  CHECK(mesh->GetNumberOfCells() == 2 * 96 * 22);
  CHECK(WorstDistance(cloud, mesh) < 1e-6); // 96 = 2 x 48 and 23 = 2 x 11 + 1
}

void TestBadInput()
{
  vtkSmartPointer<vtkPolyData> valve = mitraltest::ReadCloudCsv(DataDir + "/normal_valve.csv");
  vtkNew<mitraltest::MessageCatcher> catcher;
  auto runBad = [&](vtkDataObject* input, int columns, const std::string& expected)
  {
    catcher->Clear();
    vtkSmartPointer<vtkUnstructuredGrid> out = Run(input, 120, 15, columns, catcher);
    CHECK(out->GetNumberOfPoints() == 0 && out->GetNumberOfCells() == 0);
    if (!catcher->ErrorHas(expected))
    {
      std::cerr << "expected error with '" << expected << "', got '" << catcher->Error << "'\n";
      CHECK(false);
    }
  };
  auto copy = [&](vtkPolyData* from)
  {
    auto to = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    points->DeepCopy(from->GetPoints());
    to->SetPoints(points);
    return to;
  };
  runBad(valve, 35, "not a multiple of CircumferentialPoints = 35");
  runBad(valve, 4, "CircumferentialPoints is 4");
  runBad(valve, 120, "3 points per column");
  vtkNew<vtkPolyData> empty;
  runBad(empty, 36, "empty");
  auto withNan = copy(valve);
  withNan->GetPoints()->SetPoint(100, 0.0, std::numeric_limits<double>::quiet_NaN(), 0.0);
  runBad(withNan, 36, "point 100 has a non-finite coordinate");
  auto withInf = copy(valve);
  withInf->GetPoints()->SetPoint(7, std::numeric_limits<double>::infinity(), 0.0, 0.0);
  runBad(withInf, 36, "point 7 has a non-finite coordinate");
  auto coincident = copy(valve);
  coincident->GetPoints()->SetPoint(21, coincident->GetPoint(20));
  runBad(coincident, 36, "zero-length spline interval");
  vtkNew<vtkTable> wrongColumns;
  for (const char* name : { "a", "b", "c" })
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name);
    column->SetNumberOfTuples(360);
    column->Fill(1.0);
    wrongColumns->AddColumn(column);
  }
  runBad(wrongColumns, 36, "columns named x, y and z; it has 'a', 'b', 'c'");
  vtkNew<vtkTable> emptyTable;
  runBad(emptyTable, 36, "empty");

  // Flat leaflet heights (a cone: every column as long as the next): no commissure can be
  // told from the data, so a warning says so and AnteriorArc takes over.
  {
    vtkNew<vtkPolyData> cone;
    vtkNew<vtkPoints> points;
    for (int c = 0; c < 36; ++c)
    {
      const double theta = 2.0 * mitral::Pi * c / 36.0;
      for (int r = 0; r < 10; ++r)
      {
        const double radius = 15.0 - 0.6 * r;
        points->InsertNextPoint(radius * std::cos(theta), radius * std::sin(theta), -1.5 * r);
      }
    }
    cone->SetPoints(points);
    catcher->Clear();
    vtkSmartPointer<vtkUnstructuredGrid> flat = Run(cone, 120, 15, 36, catcher);
    CHECK(flat->GetNumberOfCells() == 3360);
    CHECK(catcher->WarningHas("No commissures could be located from the data"));
    CHECK(catcher->WarningHas("AnteriorArc = 120"));
    CHECK_NEAR(FieldValue(flat, "AnteriorArcDegrees"), 120.0, 1e-9);
    vtkDataArray* angles = flat->GetFieldData()->GetArray("CommissureAngles");
    CHECK(angles && std::fabs(angles->GetComponent(0, 0) - 60.0) < 1e-9 &&
          std::fabs(angles->GetComponent(1, 0) - 300.0) < 1e-9);
    CHECK(catcher->Error.empty());
  }

  // Smoothing must be 0 or more; an unknown NodePlacement is refused and reported.
  {
    vtkNew<vtkPointCloudToLeaflet> filter;
    catcher->Clear();
    catcher->Watch(filter);
    filter->SetInputData(valve);
    filter->SetSmoothing(-1.0);
    filter->Update();
    CHECK(filter->GetOutput()->GetNumberOfCells() == 0);
    CHECK(catcher->ErrorHas("Smoothing is -1"));
    catcher->Clear();
    filter->SetNodePlacement(7);
    CHECK(catcher->ErrorHas("NodePlacement 7 is not one of"));
    CHECK(filter->GetNodePlacement() == vtkPointCloudToLeaflet::GRADED);
  }

  // A cloud in metres still meshes, with a warning about the units.
  auto metres = copy(valve);
  for (vtkIdType k = 0; k < metres->GetNumberOfPoints(); ++k)
  {
    double p[3];
    metres->GetPoint(k, p);
    metres->GetPoints()->SetPoint(k, p[0] / 1000.0, p[1] / 1000.0, p[2] / 1000.0);
  }
  catcher->Clear();
  vtkSmartPointer<vtkUnstructuredGrid> small = Run(metres, 120, 15, 36, catcher);
  CHECK(small->GetNumberOfCells() == 3360);
  CHECK(catcher->WarningHas("units look like metres"));
  CHECK(catcher->Error.empty());
}
}

int main(int argc, char* argv[])
{
  DataDir = argc > 1 ? argv[1] : "Data";
  for (const char* name : Cases)
  {
    TestSampleValve(name);
  }
  TestTableInputAndQuads();
  TestOtherGrid();
  TestBadInput();
  return mitraltest::Finish("TestPointCloudToLeafletFilter");
}
