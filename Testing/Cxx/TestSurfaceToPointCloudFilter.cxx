// SPDX-License-Identifier: BSD-3-Clause
// vtkSurfaceToPointCloud: the round trip from a known leaflet (Point Cloud To Leaflet on the
// normal sample, as given and moved rigidly) written as STL or legacy VTK with its annulus as a
// Slicer .mrk.json in RAS or LPS, read back, sampled into a cloud and meshed again; two
// separate leaflet surfaces; a closed valve as one surface and as two; every bad input.
#include "FilterTestUtilities.h"
#include "MarkupsTestFiles.h"
#include "SurfaceValves.h"
#include "TestHarness.h"
#include "vtkPointCloudToLeaflet.h"
#include "vtkSlicerMarkupsReader.h"
#include "vtkSurfaceToPointCloud.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkExecutive.h"
#include "vtkGenericCell.h"
#include "vtkPointData.h"
#include "vtkSTLReader.h"
#include "vtkSTLWriter.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridReader.h"
#include "vtkUnstructuredGridWriter.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

using mitral::Point3;

namespace
{
std::string DataDir;
std::string Scratch;

struct Pose
{
  const char* Name;
  Eigen::Matrix3d Rotation;
  Point3 Shift;
  Point3 Apply(const Point3& p) const { return this->Rotation * p + this->Shift; }
};

vtkSmartPointer<vtkPolyData> Points(const std::vector<Point3>& points)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  for (const Point3& x : points)
  {
    p->InsertNextPoint(x.data());
  }
  data->SetPoints(p);
  return data;
}

vtkSmartPointer<vtkPolyData> ToPolyData(const mitral::TriangleSurface& surface)
{
  vtkSmartPointer<vtkPolyData> data = Points(surface.Nodes);
  vtkNew<vtkCellArray> triangles;
  for (const auto& t : surface.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    triangles->InsertNextCell(3, ids);
  }
  data->SetPolys(triangles);
  return data;
}

/// The triangles of @p mesh whose cell array @p set is @p member (all when @p set is null).
vtkSmartPointer<vtkPolyData> Triangles(vtkDataSet* mesh,
                                       const char* set = nullptr,
                                       bool member = true)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh->GetNumberOfPoints());
  for (vtkIdType k = 0; k < mesh->GetNumberOfPoints(); ++k)
  {
    points->SetPoint(k, mesh->GetPoint(k));
  }
  data->SetPoints(points);
  vtkDataArray* flags = set ? mesh->GetCellData()->GetArray(set) : nullptr;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    if (flags && (flags->GetComponent(c, 0) != 0.0) != member)
    {
      continue;
    }
    mesh->GetCellPoints(c, ids);
    polys->InsertNextCell(ids);
  }
  data->SetPolys(polys);
  return data;
}

using mitraltest::WorstDistance;

vtkSmartPointer<vtkUnstructuredGrid> Leaflet(vtkDataObject* cloud,
                                             mitraltest::MessageCatcher* catcher)
{
  vtkNew<vtkPointCloudToLeaflet> filter;
  catcher->Watch(filter);
  filter->SetInputData(cloud);
  filter->Update();
  auto mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
  mesh->ShallowCopy(filter->GetOutput());
  return mesh;
}

struct Outcome
{
  vtkSmartPointer<vtkPolyData> Cloud;
  std::string Error;
  std::string Warning;
};

Outcome Sample(const std::vector<vtkDataObject*>& surfaces,
               vtkAlgorithmOutput* annulusPort,
               vtkDataObject* annulusData,
               int columns = 36,
               int rows = 10)
{
  vtkNew<vtkSurfaceToPointCloud> filter;
  vtkNew<mitraltest::MessageCatcher> catcher;
  catcher->Watch(filter);
  catcher->Watch(filter->GetExecutive());
  for (vtkDataObject* surface : surfaces)
  {
    filter->AddInputDataObject(0, surface);
  }
  if (annulusPort)
  {
    filter->SetAnnulusConnection(annulusPort);
  }
  else if (annulusData)
  {
    filter->SetAnnulusData(annulusData);
  }
  filter->SetCircumferentialPoints(columns);
  filter->SetRadialPoints(rows);
  filter->Update();
  Outcome outcome;
  outcome.Cloud = vtkSmartPointer<vtkPolyData>::New();
  outcome.Cloud->ShallowCopy(filter->GetOutput());
  outcome.Error = catcher->Error;
  outcome.Warning = catcher->Warning;
  return outcome;
}

/// Annulus nodes of a leaflet mesh in ring order, every @p step-th.
std::vector<Point3> AnnulusRing(vtkUnstructuredGrid* mesh, int step)
{
  vtkDataArray* annulus = mesh->GetPointData()->GetArray("NSET_ANNULUS");
  std::vector<Point3> ring;
  int k = 0;
  for (vtkIdType id = 0; annulus && id < mesh->GetNumberOfPoints(); ++id)
  {
    if (annulus->GetComponent(id, 0) != 0.0 && k++ % step == 0)
    {
      double x[3];
      mesh->GetPoint(id, x);
      ring.emplace_back(x[0], x[1], x[2]);
    }
  }
  return ring;
}

std::string WriteAnnulus(const std::string& name, const std::vector<Point3>& lps, bool ras)
{
  std::vector<mitraltest::MarkupPoint> points;
  for (std::size_t k = 0; k < lps.size(); ++k)
  {
    points.push_back({ lps[k].x(), lps[k].y(), lps[k].z(), "CC-" + std::to_string(k + 1) });
  }
  const std::string path = Scratch + "/" + name;
  mitraltest::WriteText(
    path, mitraltest::MarkupsFileJson({ mitraltest::MarkupJson("ClosedCurve", points, ras) }));
  return path;
}

void TestRoundTrip(const Pose& pose, bool stl, bool ras)
{
  const std::string tag =
    std::string(pose.Name) + (stl ? "_stl" : "_vtk") + (ras ? "_ras" : "_lps");
  vtkSmartPointer<vtkPolyData> cloud = mitraltest::ReadCloudCsv(DataDir + "/normal_valve.csv");
  for (vtkIdType k = 0; k < cloud->GetNumberOfPoints(); ++k)
  {
    double x[3];
    cloud->GetPoint(k, x);
    const Point3 moved = pose.Apply(Point3(x[0], x[1], x[2]));
    cloud->GetPoints()->SetPoint(k, moved.data());
  }
  vtkNew<mitraltest::MessageCatcher> leafletMessages;
  vtkSmartPointer<vtkUnstructuredGrid> original = Leaflet(cloud, leafletMessages);
  CHECK(original->GetNumberOfCells() == 3360 && leafletMessages->Error.empty());

  // Export as Slicer would: the surface (STL, or a legacy VTK grid) and the annulus curve.
  const std::string surfacePath = Scratch + "/" + tag + (stl ? ".stl" : ".vtk");
  if (stl)
  {
    vtkNew<vtkSTLWriter> writer;
    writer->SetInputData(Triangles(original));
    writer->SetFileName(surfacePath.c_str());
    writer->SetFileTypeToBinary();
    CHECK(writer->Write() == 1);
  }
  else
  {
    vtkNew<vtkUnstructuredGridWriter> writer;
    writer->SetInputData(original);
    writer->SetFileName(surfacePath.c_str());
    writer->SetFileTypeToBinary();
    CHECK(writer->Write() == 1);
  }
  const std::vector<Point3> annulus = AnnulusRing(original, 5);
  CHECK(annulus.size() == 24);
  const std::string annulusPath = WriteAnnulus(tag + ".mrk.json", annulus, ras);

  // Read both back and sample the surface.
  vtkNew<vtkSlicerMarkupsReader> curve;
  curve->SetFileName(annulusPath.c_str());
  curve->Update();
  double annulusError = 0.0;
  for (std::size_t k = 0; k < annulus.size(); ++k)
  {
    double x[3];
    curve->GetOutput()->GetPoint(static_cast<vtkIdType>(k), x);
    annulusError = std::max(annulusError, (Point3(x[0], x[1], x[2]) - annulus[k]).norm());
  }
  CHECK(curve->GetOutput()->GetNumberOfPoints() == 24 && annulusError < 1e-9);
  vtkSmartPointer<vtkDataSet> surface;
  if (stl)
  {
    vtkNew<vtkSTLReader> reader;
    reader->SetFileName(surfacePath.c_str());
    reader->Update();
    surface = reader->GetOutput();
  }
  else
  {
    vtkNew<vtkUnstructuredGridReader> reader;
    reader->SetFileName(surfacePath.c_str());
    reader->Update();
    surface = reader->GetOutput();
  }
  CHECK(surface->GetNumberOfCells() == 3360);
  const Outcome sampled = Sample({ surface }, curve->GetOutputPort(), nullptr);
  CHECK(sampled.Error.empty() && sampled.Warning.empty());
  CHECK(sampled.Cloud->GetNumberOfPoints() == 360 && sampled.Cloud->GetNumberOfVerts() == 360);

  // Mesh the new cloud and compare the two leaflets.
  vtkNew<mitraltest::MessageCatcher> rebuiltMessages;
  vtkSmartPointer<vtkUnstructuredGrid> rebuilt = Leaflet(sampled.Cloud, rebuiltMessages);
  CHECK(rebuilt->GetNumberOfCells() == 3360);
  CHECK(rebuiltMessages->Error.empty() && rebuiltMessages->Warning.empty());
  const double onSurface = WorstDistance(sampled.Cloud, original);
  const double rebuiltToOriginal = WorstDistance(rebuilt, original);
  const double originalToRebuilt = WorstDistance(original, rebuilt);
  double toTraced = 0.0;
  for (vtkIdType k = 0; k < 360 && sampled.Cloud->GetNumberOfPoints() == 360; ++k)
  {
    toTraced = std::max(
      toTraced,
      std::sqrt(vtkMath::Distance2BetweenPoints(sampled.Cloud->GetPoint(k), cloud->GetPoint(k))));
  }
  std::cout << tag << ": cloud points off the original surface " << onSurface
            << " mm; rebuilt nodes to the original surface " << rebuiltToOriginal
            << " mm, original nodes to the rebuilt surface " << originalToRebuilt
            << " mm; cloud point c*R+r to the traced point c*R+r " << toTraced << " mm\n";
  CHECK(onSurface < 1e-4); // STL stores single precision
  CHECK(rebuiltToOriginal < 0.1);
  CHECK(originalToRebuilt < 0.1);
  // The same order and column 0 as the traced cloud: point for point within the mesh's own
  // faceting (its nodes are not the traced points).
  CHECK(toTraced < 0.25);
}

/// The leaflet split into its anterior and posterior elements, as two surfaces.
void TestTwoSurfaces()
{
  vtkSmartPointer<vtkPolyData> cloud = mitraltest::ReadCloudCsv(DataDir + "/normal_valve.csv");
  vtkNew<mitraltest::MessageCatcher> messages;
  vtkSmartPointer<vtkUnstructuredGrid> leaflet = Leaflet(cloud, messages);
  vtkSmartPointer<vtkPolyData> anterior = Triangles(leaflet, "ELSET_ANTERIOR", true);
  vtkSmartPointer<vtkPolyData> posterior = Triangles(leaflet, "ELSET_ANTERIOR", false);
  CHECK(anterior->GetNumberOfCells() > 0 && posterior->GetNumberOfCells() > 0);
  vtkSmartPointer<vtkPolyData> curve = Points(AnnulusRing(leaflet, 4));
  const Outcome one = Sample({ leaflet }, nullptr, curve);
  const Outcome two = Sample({ anterior, posterior }, nullptr, curve);
  CHECK(one.Error.empty() && two.Error.empty() && two.Warning.empty());
  CHECK(two.Cloud->GetNumberOfPoints() == 360);
  double difference = 0.0;
  for (vtkIdType k = 0; k < 360 && two.Cloud->GetNumberOfPoints() == 360; ++k)
  {
    difference = std::max(
      difference,
      std::sqrt(vtkMath::Distance2BetweenPoints(one.Cloud->GetPoint(k), two.Cloud->GetPoint(k))));
  }
  std::cout << "two surfaces (anterior, posterior) vs one: clouds differ by " << difference
            << " mm\n";
  CHECK(difference < 1e-9);
}

void TestClosedValve(const char* name, const mitral::TriangleSurface& soup, double bound)
{
  const mitraltest::ClosedValve valve;
  vtkSmartPointer<vtkPolyData> surface = ToPolyData(soup);
  const std::string annulusPath =
    WriteAnnulus(std::string(name) + ".mrk.json", valve.AnnulusPoints(40), true);
  vtkNew<vtkSlicerMarkupsReader> curve;
  curve->SetFileName(annulusPath.c_str());
  const Outcome sampled = Sample({ surface }, curve->GetOutputPort(), nullptr);
  CHECK(sampled.Error.empty() && sampled.Warning.empty());
  CHECK(sampled.Cloud->GetNumberOfPoints() == 360);
  double offLine = 0.0;
  for (vtkIdType c = 0; c < 36 && sampled.Cloud->GetNumberOfPoints() == 360; ++c)
  {
    double x[3];
    sampled.Cloud->GetPoint(c * 10 + 9, x);
    offLine = std::max(offLine, valve.DistanceToCoaptation(Point3(x[0], x[1], x[2])));
  }
  double first[3] = { 0, 0, 0 };
  if (sampled.Cloud->GetNumberOfPoints() == 360)
  {
    sampled.Cloud->GetPoint(0, first);
  }
  vtkNew<mitraltest::MessageCatcher> messages;
  vtkSmartPointer<vtkUnstructuredGrid> rebuilt = Leaflet(sampled.Cloud, messages);
  const double rebuiltToOriginal = WorstDistance(rebuilt, surface);
  const double originalToRebuilt = WorstDistance(surface, rebuilt);
  std::cout << name << ": free-edge row off the coaptation line " << offLine
            << " mm; rebuilt nodes to the original surface " << rebuiltToOriginal
            << " mm, original nodes to the rebuilt surface " << originalToRebuilt << " mm; "
            << (messages->Warning.empty() ? "no warning" : messages->Warning) << "\n";
  CHECK(offLine < 0.05);
  CHECK(std::fabs(first[1]) < 1e-6 && first[0] > 13.9); // column 0 at the anterior midpoint (A2)
  CHECK(messages->Error.empty());
  CHECK(rebuilt->GetNumberOfCells() == 3360);
  CHECK(rebuiltToOriginal < bound);
}

void ExpectError(const std::string& name, const Outcome& outcome, const std::string& text)
{
  const bool ok = outcome.Error.find(text) != std::string::npos &&
                  outcome.Cloud->GetNumberOfPoints() == 0 && outcome.Cloud->GetNumberOfCells() == 0;
  if (!ok)
  {
    std::cerr << name << ": expected an error with '" << text << "' and an empty output, got '"
              << outcome.Error << "' and " << outcome.Cloud->GetNumberOfPoints() << " points\n";
  }
  CHECK(ok);
}

void TestBadInput()
{
  vtkSmartPointer<vtkPolyData> surface = ToPolyData(mitraltest::OpenValveSurface(90, 16));
  const std::vector<Point3> ring = mitraltest::OpenValveAnnulus(36);
  vtkSmartPointer<vtkPolyData> curve = Points(ring);
  CHECK(Sample({ surface }, nullptr, curve).Cloud->GetNumberOfPoints() == 360);

  ExpectError("no annulus", Sample({ surface }, nullptr, nullptr), "No annulus curve");
  ExpectError("two annulus points",
              Sample({ surface }, nullptr, Points({ ring[0], ring[9] })),
              "The annulus curve has 2 distinct points; at least 3 are needed");
  vtkNew<vtkPolyData> noCells;
  noCells->SetPoints(surface->GetPoints());
  ExpectError("no triangles",
              Sample({ noCells }, nullptr, curve),
              "The leaflet surface is empty: its 1 input(s) hold 1440 points and 0 cells");
  mitral::TriangleSurface tetra;
  tetra.Nodes = { Point3(0, 0, -5), Point3(10, 0, -5), Point3(0, 10, -5), Point3(0, 0, -15) };
  tetra.Triangles = { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 } };
  ExpectError("closed surface",
              Sample({ ToPolyData(tetra) }, nullptr, curve),
              "the surface is closed (4 triangles, no boundary edge)");
  vtkNew<vtkUnstructuredGrid> volume; // a solid: its outer surface is closed
  volume->SetPoints(ToPolyData(tetra)->GetPoints());
  const vtkIdType cell[4] = { 0, 1, 2, 3 };
  volume->InsertNextCell(VTK_TETRA, 4, cell);
  ExpectError("volume mesh", Sample({ volume }, nullptr, curve), "the surface is closed");
  std::vector<Point3> aside = ring;
  for (Point3& p : aside)
  {
    p.y() += 80.0;
  }
  ExpectError("curve beside the surface",
              Sample({ surface }, nullptr, Points(aside)),
              "the annulus curve does not surround the surface");
  mitral::TriangleSurface half = mitraltest::OpenValveSurface(90, 16);
  half.Triangles.erase(std::remove_if(half.Triangles.begin(),
                                      half.Triangles.end(),
                                      [&](const std::array<int, 3>& t) {
                                        return half.Nodes[static_cast<std::size_t>(t[0])].x() < 1.0;
                                      }),
                       half.Triangles.end());
  ExpectError("half a valve", Sample({ ToPolyData(half) }, nullptr, curve), "finds no surface");
  ExpectError("too few columns",
              Sample({ surface }, nullptr, curve, 4, 10),
              "at least 8 columns and 4 rows; asked for 4 columns");
  vtkSmartPointer<vtkPolyData> broken = ToPolyData(mitraltest::OpenValveSurface(90, 16));
  broken->GetPoints()->SetPoint(7, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  ExpectError(
    "NaN on the surface", Sample({ broken }, nullptr, curve), "surface node 7 is not finite");
  std::vector<Point3> infinite = ring;
  infinite[3].z() = std::numeric_limits<double>::infinity();
  ExpectError("infinite annulus point",
              Sample({ surface }, nullptr, Points(infinite)),
              "annulus point 3 is not finite");

  // An annulus traced 4 mm above the surface: a warning naming the distance, and a cloud.
  std::vector<Point3> lifted = ring;
  for (Point3& p : lifted)
  {
    p.z() += 4.0;
  }
  const Outcome far = Sample({ surface }, nullptr, Points(lifted));
  std::cout << "annulus 4 mm off: " << far.Warning << "\n";
  CHECK(far.Error.empty() && far.Cloud->GetNumberOfPoints() == 360);
  CHECK(far.Warning.find("lies 4") != std::string::npos &&
        far.Warning.find("mm from the surface boundary (tolerance 2 mm)") != std::string::npos);
}
}

int main(int argc, char* argv[])
{
  DataDir = argc > 1 ? argv[1] : "Data";
  Scratch = argc > 2 ? argv[2] : "TestSurfaceToPointCloudFilter.files";
  std::filesystem::create_directories(Scratch);
  const Pose identity{ "normal", Eigen::Matrix3d::Identity(), Point3::Zero() };
  const Pose moved{ "moved",
                    (Eigen::AngleAxisd(1.1, Point3(0.3, -0.5, 0.8).normalized()) *
                     Eigen::AngleAxisd(2.4, Point3::UnitZ()))
                      .toRotationMatrix(),
                    Point3(-61.5, 143.25, 88.0) };
  for (const Pose* pose : { &identity, &moved })
  {
    TestRoundTrip(*pose, true, true);
    TestRoundTrip(*pose, false, false);
  }
  TestTwoSurfaces();
  const mitraltest::ClosedValve valve;
  TestClosedValve("closed_valve_one_surface", valve.MergedSurface(), 0.1);
  TestClosedValve("closed_valve_two_surfaces", valve.SeparateSurfaces(), 0.1);
  TestBadInput();
  return mitraltest::Finish("TestSurfaceToPointCloudFilter");
}
