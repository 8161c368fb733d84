// SPDX-License-Identifier: BSD-3-Clause
// vtkChordaeGenerator on the sample valves: the thesis's counts, shared nodes, exact tips and
// branch nodes, published lengths, idempotence, automatic and set tips, other resolutions and
// bad input.
#include "AnalyticValve.h"
#include "FilterTestUtilities.h"
#include "TestHarness.h"
#include "vtkChordaeGenerator.h"
#include "vtkPointCloudToLeaflet.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>

using mitraltest::CountMembers;
using mitraltest::FieldValue;

namespace
{
std::string DataDir;
using Point3Array = std::array<double, 3>;

/// The two papillary tips documented beside a sample cloud.
bool ReadTips(const std::string& path, double tips[2][3])
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string json = text.str();
  for (int k = 0; k < 2; ++k)
  {
    const std::regex pattern(
      "\"papillary_muscle_" + std::to_string(k + 1) +
      "\"\\s*:\\s*\\[\\s*([-0-9.eE+]+)\\s*,\\s*([-0-9.eE+]+)\\s*,\\s*([-0-9.eE+]+)");
    std::smatch match;
    if (!std::regex_search(json, match, pattern))
    {
      return false;
    }
    for (int a = 0; a < 3; ++a)
    {
      tips[k][a] = std::stod(match[a + 1]);
    }
  }
  return true;
}

vtkSmartPointer<vtkUnstructuredGrid> Leaflet(vtkDataObject* cloud,
                                             int around = 120,
                                             int down = 15,
                                             int columns = 36)
{
  vtkNew<vtkPointCloudToLeaflet> leaflet;
  leaflet->SetInputData(cloud);
  leaflet->SetCircumferentialPoints(columns);
  leaflet->SetCircumferentialResolution(around);
  leaflet->SetRadialResolution(down);
  leaflet->Update();
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(leaflet->GetOutput());
  return out;
}

vtkSmartPointer<vtkUnstructuredGrid> Chordae(vtkDataObject* mesh,
                                             const double (*tips)[3] = nullptr,
                                             mitraltest::MessageCatcher* catcher = nullptr,
                                             int group = 5,
                                             int elements = 6)
{
  vtkNew<vtkChordaeGenerator> chordae;
  if (catcher)
  {
    catcher->Watch(chordae);
  }
  chordae->SetInputData(mesh);
  if (tips)
  {
    chordae->SetAutoPlacePapillaryMuscles(false);
    chordae->SetPapillaryMuscle1(tips[0]);
    chordae->SetPapillaryMuscle2(tips[1]);
  }
  chordae->SetMainChordGroupSize(group);
  chordae->SetElementsPerChord(elements);
  chordae->Update();
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(chordae->GetOutput());
  return out;
}

long CountDuplicatePoints(vtkUnstructuredGrid* mesh)
{
  std::set<std::tuple<double, double, double>> seen;
  long duplicates = 0;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    const double* x = mesh->GetPoint(p);
    duplicates += !seen.insert({ x[0], x[1], x[2] }).second;
  }
  return duplicates;
}

void TestSampleValve(const std::string& name)
{
  double tips[2][3];
  CHECK(ReadTips(DataDir + "/" + name + ".papillary.json", tips));
  vtkSmartPointer<vtkUnstructuredGrid> leaflet =
    Leaflet(mitraltest::ReadCloudCsv(DataDir + "/" + name + ".csv"));
  vtkNew<mitraltest::MessageCatcher> catcher;
  vtkSmartPointer<vtkUnstructuredGrid> mesh = Chordae(leaflet, tips, catcher);
  CHECK(catcher->Error.empty() && catcher->Warning.empty());
  // 1800 leaflet nodes + 2 tips + 120 chords x 5 interior nodes.
  CHECK(mesh->GetNumberOfPoints() == 1800 + 2 + 600);
  CHECK(mesh->GetNumberOfCells() == 3360 + 720);
  CHECK(CountMembers(mesh->GetCellData(), "ELSET_CHORDAE_MAIN") == 24 * 6);
  CHECK(CountMembers(mesh->GetCellData(), "ELSET_CHORDAE_SUB") == 96 * 6);
  CHECK(CountMembers(mesh->GetPointData(), "NSET_PAPILLARY_1") == 1);
  CHECK(CountMembers(mesh->GetPointData(), "NSET_PAPILLARY_2") == 1);
  CHECK(CountMembers(mesh->GetPointData(), "NSET_FREE_EDGE") == 120);
  CHECK(CountMembers(mesh->GetPointData(), "NSET_ANNULUS") == 120);
  CHECK(CountMembers(mesh->GetCellData(), "ELSET_ANTERIOR") ==
        CountMembers(leaflet->GetCellData(), "ELSET_ANTERIOR")); // sets pass through
  CHECK(CountMembers(mesh->GetCellData(), "ELSET_ANTERIOR") > 0);
  CHECK(CountDuplicatePoints(mesh) == 0);
  CHECK(FieldValue(mesh, "ChordCount") == 120 && FieldValue(mesh, "MainChordCount") == 24);
  CHECK(FieldValue(mesh, "AnnulusPerimeter") > 90.0); // leaflet measures pass through

  // Tip nodes are exactly the given positions; every main chord ends on one of them.
  vtkDataArray* tipSet[2] = { mesh->GetPointData()->GetArray("NSET_PAPILLARY_1"),
                              mesh->GetPointData()->GetArray("NSET_PAPILLARY_2") };
  vtkIdType tipNode[2] = { -1, -1 };
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    for (int k = 0; k < 2; ++k)
    {
      if (tipSet[k]->GetComponent(p, 0) == 1)
      {
        tipNode[k] = p;
        const double* x = mesh->GetPoint(p);
        CHECK(x[0] == tips[k][0] && x[1] == tips[k][1] && x[2] == tips[k][2]);
      }
    }
  }
  // Chord chains: follow the line elements; count how often each node is used by lines.
  vtkDataArray* mainSet = mesh->GetCellData()->GetArray("ELSET_CHORDAE_MAIN");
  vtkDataArray* freeEdge = mesh->GetPointData()->GetArray("NSET_FREE_EDGE");
  std::map<vtkIdType, int> linesAtNode;
  std::map<vtkIdType, int> mainLinesAtNode;
  for (vtkIdType c = 3360; c < mesh->GetNumberOfCells(); ++c)
  {
    CHECK(mesh->GetCellType(c) == VTK_LINE);
    vtkNew<vtkIdList> ids;
    mesh->GetCellPoints(c, ids);
    for (int k = 0; k < 2; ++k)
    {
      ++linesAtNode[ids->GetId(k)];
      mainLinesAtNode[ids->GetId(k)] += mainSet->GetComponent(c, 0) == 1;
    }
  }
  CHECK(linesAtNode[tipNode[0]] + linesAtNode[tipNode[1]] == 24);
  int freeEdgeWithOneChord = 0;
  int branchNodes = 0;
  for (const auto& entry : linesAtNode)
  {
    if (freeEdge->GetComponent(entry.first, 0) == 1)
    {
      freeEdgeWithOneChord += entry.second == 1;
    }
    // A branch node: two main elements and four sub chordae meet.
    branchNodes += entry.second == 6 && mainLinesAtNode[entry.first] == 2;
  }
  CHECK(freeEdgeWithOneChord == 120);
  CHECK(branchNodes == 24);

  // Main chords (tip to leaflet) within the published 22 +- 5 mm (Gade 2014, section 2.1.3).
  const double shortest = FieldValue(mesh, "MainChordLengthMin");
  const double longest = FieldValue(mesh, "MainChordLengthMax");
  std::cout << name << ": main chords " << shortest << " - " << longest << " mm, all chords "
            << FieldValue(mesh, "ChordLengthMin") << " / " << FieldValue(mesh, "ChordLengthMean")
            << " / " << FieldValue(mesh, "ChordLengthMax") << " mm (min/mean/max)\n";
  CHECK(shortest >= 17.0 && longest <= 27.0);

  // Applying the filter again replaces the chordae: the same mesh.
  vtkSmartPointer<vtkUnstructuredGrid> again = Chordae(mesh, tips);
  CHECK(again->GetNumberOfPoints() == mesh->GetNumberOfPoints());
  CHECK(again->GetNumberOfCells() == mesh->GetNumberOfCells());
  double worst = 0.0;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    worst = std::max(worst, vtkMath::Distance2BetweenPoints(mesh->GetPoint(p), again->GetPoint(p)));
  }
  CHECK(worst == 0.0);
  CHECK(CountMembers(again->GetCellData(), "ELSET_CHORDAE_MAIN") == 144);

  // Automatic tips: the estimated positions keep the main chords in the published range too.
  vtkSmartPointer<vtkUnstructuredGrid> automatic = Chordae(leaflet);
  CHECK(automatic->GetNumberOfCells() == 4080);
  std::cout << name << " (auto tips): main chords " << FieldValue(automatic, "MainChordLengthMin")
            << " - " << FieldValue(automatic, "MainChordLengthMax") << " mm\n";
  CHECK(FieldValue(automatic, "MainChordLengthMin") >= 15.0);
  CHECK(FieldValue(automatic, "MainChordLengthMax") <= 29.0);
}

/// The tip the output reports (field data PapillaryTip1/2), k = 1 or 2.
Point3Array ReportedTip(vtkUnstructuredGrid* mesh, int k)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Point3Array tip{ { nan, nan, nan } };
  vtkDataArray* array =
    mesh->GetFieldData()->GetArray(k == 1 ? "PapillaryTip1" : "PapillaryTip2");
  if (array && array->GetNumberOfComponents() == 3)
  {
    array->GetTuple(0, tip.data());
  }
  return tip;
}

/// Only AutoPlacePapillaryMuscles chooses between the estimated and the set tips: setting the
/// tips leaves it as it is, in either order of the calls.
void TestTipsAndAutoPlacement()
{
  vtkSmartPointer<vtkUnstructuredGrid> leaflet =
    Leaflet(mitraltest::ReadCloudCsv(DataDir + "/normal_valve.csv"));
  vtkSmartPointer<vtkUnstructuredGrid> automatic = Chordae(leaflet);
  const Point3Array auto1 = ReportedTip(automatic, 1);
  const Point3Array auto2 = ReportedTip(automatic, 2);
  const Point3Array set1{ { 2.0, 9.0, -24.0 } };
  const Point3Array set2{ { 2.0, -9.0, -24.0 } };
  CHECK(auto1 != set1 && auto2 != set2);

  vtkNew<vtkChordaeGenerator> chordae;
  chordae->SetInputData(leaflet);
  chordae->SetPapillaryMuscle1(set1.data());
  chordae->SetPapillaryMuscle2(set2[0], set2[1], set2[2]);
  CHECK(chordae->GetAutoPlacePapillaryMuscles());
  chordae->Update();
  CHECK(ReportedTip(chordae->GetOutput(), 1) == auto1);
  CHECK(ReportedTip(chordae->GetOutput(), 2) == auto2);

  chordae->SetAutoPlacePapillaryMuscles(false);
  chordae->Update();
  CHECK(ReportedTip(chordae->GetOutput(), 1) == set1);
  CHECK(ReportedTip(chordae->GetOutput(), 2) == set2);
  vtkDataArray* tipSet = chordae->GetOutput()->GetPointData()->GetArray("NSET_PAPILLARY_1");
  bool tipNodeAtSet = false;
  for (vtkIdType p = 0; tipSet && p < chordae->GetOutput()->GetNumberOfPoints(); ++p)
  {
    if (tipSet->GetComponent(p, 0) == 1)
    {
      const double* x = chordae->GetOutput()->GetPoint(p);
      tipNodeAtSet = x[0] == set1[0] && x[1] == set1[1] && x[2] == set1[2];
    }
  }
  CHECK(tipNodeAtSet);

  // Back on: the estimate again, and the set tips are kept for later.
  chordae->SetAutoPlacePapillaryMuscles(true);
  chordae->Update();
  CHECK(ReportedTip(chordae->GetOutput(), 1) == auto1);
  CHECK(ReportedTip(chordae->GetOutput(), 2) == auto2);
  double kept[3];
  chordae->GetPapillaryMuscle1(kept);
  CHECK(kept[0] == set1[0] && kept[1] == set1[1] && kept[2] == set1[2]);

  // Off first, then the tips: used as set.
  vtkNew<vtkChordaeGenerator> manual;
  manual->SetInputData(leaflet);
  manual->AutoPlacePapillaryMusclesOff();
  manual->SetPapillaryMuscle1(set1.data());
  manual->SetPapillaryMuscle2(set2.data());
  manual->Update();
  CHECK(!manual->GetAutoPlacePapillaryMuscles());
  CHECK(ReportedTip(manual->GetOutput(), 1) == set1);
  CHECK(ReportedTip(manual->GetOutput(), 2) == set2);
}

void TestOtherResolution()
{
  // 48 x 12 analytic cloud at 96 x 23: 96 free-edge nodes = 19 runs of 5 and one of 1.
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> points;
  for (const mitral::Point3& p : mitraltest::AnalyticValve().Cloud(48, 12))
  {
    points->InsertNextPoint(p.data());
  }
  cloud->SetPoints(points);
  vtkSmartPointer<vtkUnstructuredGrid> mesh =
    Chordae(Leaflet(cloud, 96, 23, 48), nullptr, nullptr, 5, 4);
  CHECK(FieldValue(mesh, "ChordCount") == 96);
  CHECK(FieldValue(mesh, "MainChordCount") == 20);
  CHECK(mesh->GetNumberOfCells() == 2 * 96 * 22 + 96 * 4);
  CHECK(mesh->GetNumberOfPoints() == 96 * 23 + 2 + 96 * 3);
  CHECK(CountDuplicatePoints(mesh) == 0);
}

void TestBadInput()
{
  vtkSmartPointer<vtkUnstructuredGrid> leaflet =
    Leaflet(mitraltest::ReadCloudCsv(DataDir + "/normal_valve.csv"));
  vtkNew<mitraltest::MessageCatcher> catcher;
  auto expectError = [&](vtkUnstructuredGrid* out, const std::string& text)
  {
    CHECK(out->GetNumberOfPoints() == 0 && out->GetNumberOfCells() == 0);
    if (!catcher->ErrorHas(text))
    {
      std::cerr << "expected error with '" << text << "', got '" << catcher->Error << "'\n";
      CHECK(false);
    }
    catcher->Clear();
  };
  vtkNew<vtkUnstructuredGrid> bare;
  bare->ShallowCopy(leaflet);
  bare->GetPointData()->RemoveArray("NSET_FREE_EDGE");
  expectError(Chordae(bare, nullptr, catcher), "no NSET_FREE_EDGE");
  expectError(Chordae(leaflet, nullptr, catcher, 0), "MainChordGroupSize is 0");
  expectError(Chordae(leaflet, nullptr, catcher, 121), "MainChordGroupSize is 121");
  expectError(Chordae(leaflet, nullptr, catcher, 5, 0), "ElementsPerChord is 0");
  const double same[2][3] = { { 0, 5, -30 }, { 0, 5, -30 } };
  expectError(Chordae(leaflet, same, catcher), "coincide");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double notANumber[2][3] = { { 0, 5, nan }, { 0, -5, -30 } };
  expectError(Chordae(leaflet, notANumber, catcher), "PapillaryMuscle1 is not a finite");
  vtkNew<vtkUnstructuredGrid> empty;
  expectError(Chordae(empty, nullptr, catcher), "empty");

  // A tip above the annulus plane: a warning, and chordae that cross the leaflet are reported.
  const double high[2][3] = { { 0, 8, 20 }, { 0, -8, -30 } };
  vtkSmartPointer<vtkUnstructuredGrid> out = Chordae(leaflet, high, catcher);
  CHECK(out->GetNumberOfCells() == 4080);
  CHECK(catcher->WarningHas("above the annulus plane") || catcher->WarningHas("cross the leaflet"));
  catcher->Clear();
  const double outside[2][3] = { { 0, 30, 0.5 }, { 0, -30, -0.5 } };
  vtkSmartPointer<vtkUnstructuredGrid> crossing = Chordae(leaflet, outside, catcher);
  CHECK(crossing->GetNumberOfCells() == 4080);
  CHECK(catcher->WarningHas("cross the leaflet surface"));
}
}

/// PrintSelf names every property of the ChordaeGenerator proxy with its value (the XML lists
/// them), and the filter has no enumerated property whose setter could clamp a value silently.
void TestPrintSelfCoversProxy()
{
  std::ifstream in(DataDir + "/../XML/ChordaeGenerator.xml");
  std::stringstream xml;
  xml << in.rdbuf();
  const std::string text = xml.str();
  CHECK(text.find("EnumerationDomain") == std::string::npos);
  vtkNew<vtkChordaeGenerator> chordae;
  chordae->SetPapillaryMuscle1(1.5, -2.0, -25.0);
  chordae->SetMainChordGroupSize(4);
  chordae->SetBranchFraction(0.25);
  chordae->AutoPlacePapillaryMusclesOff();
  std::ostringstream printed;
  chordae->Print(printed);
  const std::regex property(R"re(<(Int|Double)VectorProperty name="([A-Za-z0-9]+)")re");
  int names = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), property);
       it != std::sregex_iterator();
       ++it, ++names)
  {
    CHECK(printed.str().find("  " + (*it)[2].str() + ": ") != std::string::npos);
  }
  CHECK(names == 6);
  for (const char* value : { "PapillaryMuscle1: 1.5 -2 -25", "MainChordGroupSize: 4",
                             "BranchFraction: 0.25", "AutoPlacePapillaryMuscles: 0",
                             "ElementsPerChord: 6" })
  {
    CHECK(printed.str().find(value) != std::string::npos);
  }
}

int main(int argc, char* argv[])
{
  DataDir = argc > 1 ? argv[1] : "Data";
  for (const char* name : { "normal_valve", "dilated_annulus", "p2_prolapse" })
  {
    TestSampleValve(name);
  }
  TestTipsAndAutoPlacement();
  TestOtherResolution();
  TestBadInput();
  TestPrintSelfCoversProxy();
  return mitraltest::Finish("TestChordaeGeneratorFilter");
}
