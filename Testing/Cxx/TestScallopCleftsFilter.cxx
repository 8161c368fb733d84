// SPDX-License-Identifier: BSD-3-Clause
// ScallopClefts on the normal sample's leaflet and valve: the copies (their count, positions,
// arrays and ids after the input's), NSET_CLEFT, the field data, P2's elements on the copies,
// both deck dialects with the cut mesh; then on every member of the valve family; and the
// refusals (an empty input, no ELSET_P3, no NSET_FREE_EDGE), each an error and an empty output.
#include "FilterTestUtilities.h"
#include "TestHarness.h"
#include "ValveFamily.h"
#include "vtkAbaqusWriter.h"
#include "vtkChordaeGenerator.h"
#include "vtkPointCloudToLeaflet.h"
#include "vtkScallopClefts.h"

#include "vtkCellData.h"
#include "vtkIdList.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using mitraltest::FieldValue;

namespace
{
vtkSmartPointer<vtkUnstructuredGrid> Leaflet(const std::string& csv, int columns, double smoothing)
{
  vtkNew<vtkPointCloudToLeaflet> leaflet;
  leaflet->SetInputData(mitraltest::ReadCloudCsv(csv));
  leaflet->SetCircumferentialPoints(columns);
  leaflet->SetSmoothing(smoothing);
  leaflet->Update();
  auto mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
  mesh->ShallowCopy(leaflet->GetOutput());
  return mesh;
}

vtkSmartPointer<vtkUnstructuredGrid> Cut(vtkDataObject* input,
                                         double depth,
                                         mitraltest::MessageCatcher* catcher = nullptr)
{
  vtkNew<vtkScallopClefts> clefts;
  if (catcher)
  {
    catcher->Watch(clefts);
  }
  clefts->SetInputData(input);
  clefts->SetCleftDepth(depth);
  clefts->Update();
  auto mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
  mesh->ShallowCopy(clefts->GetOutput());
  return mesh;
}

/// Copies, arrays and elements of @p cut against its input @p mesh.
void CheckCut(vtkUnstructuredGrid* mesh, vtkUnstructuredGrid* cut, int expectedCopies)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  const int copies = static_cast<int>(cut->GetNumberOfPoints() - n);
  CHECK(copies == expectedCopies);
  CHECK(FieldValue(cut, "CleftNodeCount") == copies);
  CHECK(FieldValue(cut, "CleftCount") == 2.0);
  CHECK(cut->GetNumberOfCells() == mesh->GetNumberOfCells());
  // The input's nodes where they were; each copy on a node of the input, with its arrays.
  for (vtkIdType p = 0; p < n; ++p)
  {
    double a[3], b[3];
    mesh->GetPoint(p, a);
    cut->GetPoint(p, b);
    CHECK(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]);
  }
  vtkDataArray* freeEdge = cut->GetPointData()->GetArray("NSET_FREE_EDGE");
  vtkDataArray* cleft = cut->GetPointData()->GetArray("NSET_CLEFT");
  CHECK(freeEdge && cleft && freeEdge->GetNumberOfTuples() == cut->GetNumberOfPoints());
  // Both sides of two clefts and their apexes.
  using mitraltest::CountMembers;
  CHECK(CountMembers(cut->GetPointData(), "NSET_CLEFT") == 2 * copies + 2);
  CHECK(CountMembers(cut->GetPointData(), "NSET_FREE_EDGE") ==
        CountMembers(mesh->GetPointData(), "NSET_FREE_EDGE") + 2);
  // P2's elements take the copies; no other element does.
  vtkDataArray* p2 = cut->GetCellData()->GetArray("ELSET_P2");
  vtkNew<vtkIdList> ids;
  int onCopies = 0, othersOnCopies = 0;
  for (vtkIdType c = 0; c < cut->GetNumberOfCells(); ++c)
  {
    cut->GetCellPoints(c, ids);
    bool copy = false;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      copy = copy || ids->GetId(k) >= n;
    }
    onCopies += copy && p2->GetComponent(c, 0) != 0.0 ? 1 : 0;
    othersOnCopies += copy && p2->GetComponent(c, 0) == 0.0 ? 1 : 0;
  }
  CHECK(onCopies > 0 && othersOnCopies == 0);
  CHECK(FieldValue(cut, "CleftLength") > 0.0);
}

std::string Slurp(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}
}

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : "Data";
  const std::string familyDir = argc > 2 ? argv[2] : "valve_family";
  // The normal sample at the default 120 x 15 mesh: 14 edges from the free edge to the annulus
  // along each boundary, so half the height is 7 of them: 7 copies per cleft.
  auto leaflet = Leaflet(data + "/normal_valve.csv", 36, 0.0);
  auto cut = Cut(leaflet, 0.5);
  CheckCut(leaflet, cut, 14);
  const double length = FieldValue(cut, "CleftLength");
  std::cout << "normal valve: 2 clefts, 14 copied nodes, " << length << " mm long\n";
  CHECK(length > 4.0 && length < 8.0); // half of a posterior leaflet 12.5 mm high at P2
  CHECK(Cut(leaflet, 0.25)->GetNumberOfPoints() == leaflet->GetNumberOfPoints() + 8);
  // On a valve with chordae: the chordae keep their nodes.
  vtkNew<vtkChordaeGenerator> chordae;
  chordae->SetInputData(leaflet);
  chordae->Update();
  auto valve = Cut(chordae->GetOutput(), 0.5);
  CheckCut(chordae->GetOutput(), valve, 14);
  // Chordae on the cut leaflet; both deck dialects carry the copies and the set.
  vtkNew<vtkChordaeGenerator> after;
  after->SetInputData(cut);
  after->Update();
  CHECK(after->GetOutput()->GetNumberOfPoints() > cut->GetNumberOfPoints());
  const std::filesystem::path folder =
    std::filesystem::temp_directory_path() / "mitralkit_scallop_clefts";
  std::filesystem::create_directories(folder);
  for (int dialect : { vtkAbaqusWriter::ABAQUS, vtkAbaqusWriter::CALCULIX })
  {
    const std::string path = (folder / (dialect ? "clefts_ccx.inp" : "clefts.inp")).string();
    vtkNew<vtkAbaqusWriter> writer;
    writer->SetInputData(valve);
    writer->SetFileName(path.c_str());
    writer->SetDialect(dialect);
    CHECK(writer->Write() == 1);
    const std::string deck = Slurp(path);
    CHECK(deck.find("NSET=CLEFT") != std::string::npos);
    CHECK(deck.find("\n" + std::to_string(valve->GetNumberOfPoints()) + ",") != std::string::npos);
  }
  std::filesystem::remove_all(folder);

  // Every member of the family, as TestValveFamily meshes it.
  int members = 0;
  for (const mitraltest::FamilyValve& member : mitraltest::ReadFamily(familyDir))
  {
    auto mesh = Leaflet(member.Csv, member.Columns, member.Smooth ? 0.0 : 0.3);
    auto memberCut = Cut(mesh, 0.5);
    CheckCut(mesh, memberCut, 14);
    std::cout << member.Name << ": clefts " << FieldValue(memberCut, "CleftLength") << " mm long\n";
    ++members;
  }
  CHECK(members >= 20);

  // Refusals: an error naming the problem, an empty output.
  auto expectError = [](vtkDataObject* input, const char* text)
  {
    vtkNew<mitraltest::MessageCatcher> catcher;
    auto out = Cut(input, 0.5, catcher);
    CHECK(out->GetNumberOfPoints() == 0 && out->GetNumberOfCells() == 0);
    CHECK(catcher->ErrorHas(text));
    if (!catcher->ErrorHas(text))
    {
      std::cerr << "expected '" << text << "', got '" << catcher->Error << "'\n";
    }
  };
  vtkNew<vtkUnstructuredGrid> empty;
  expectError(empty, "empty");
  vtkNew<vtkUnstructuredGrid> noP3;
  noP3->DeepCopy(leaflet);
  noP3->GetCellData()->RemoveArray("ELSET_P3");
  expectError(noP3, "ELSET_P3");
  vtkNew<vtkUnstructuredGrid> noFreeEdge;
  noFreeEdge->DeepCopy(leaflet);
  noFreeEdge->GetPointData()->RemoveArray("NSET_FREE_EDGE");
  expectError(noFreeEdge, "NSET_FREE_EDGE");
  return mitraltest::Finish("TestScallopCleftsFilter");
}
