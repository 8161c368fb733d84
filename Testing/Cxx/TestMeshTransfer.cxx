// SPDX-License-Identifier: BSD-3-Clause
// The bulk output helpers of the filters: tuples copied by id map (plain arrays, a string array,
// an array switched off), zero tuples appended, and a cut grid assembled node by node.
#include "MeshTransfer.h"
#include "TestHarness.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

int main()
{
  // A strip of two quads: nodes 0-1-2 along the bottom, 3-4-5 along the top.
  vtkNew<vtkUnstructuredGrid> strip;
  vtkNew<vtkPoints> points;
  for (int k = 0; k < 6; ++k)
  {
    points->InsertNextPoint(k % 3, k / 3, 0.0);
  }
  strip->SetPoints(points);
  const vtkIdType left[4] = { 0, 1, 4, 3 };
  const vtkIdType right[4] = { 1, 2, 5, 4 };
  const vtkIdType chord[2] = { 2, 5 };
  strip->InsertNextCell(VTK_QUAD, 4, left);
  strip->InsertNextCell(VTK_QUAD, 4, right);
  strip->InsertNextCell(VTK_LINE, 2, chord);
  vtkNew<vtkUnsignedCharArray> set;
  set->SetName("NSET_ANNULUS");
  vtkNew<vtkDoubleArray> vector;
  vector->SetName("Fibre");
  vector->SetNumberOfComponents(3);
  vtkNew<vtkStringArray> label;
  label->SetName("Label");
  vtkNew<vtkIntArray> dropped;
  dropped->SetName("Dropped");
  for (int k = 0; k < 6; ++k)
  {
    set->InsertNextValue(k < 3 ? 1 : 0);
    vector->InsertNextTuple3(k, 10 * k, 100 * k);
    label->InsertNextValue("node " + std::to_string(k));
    dropped->InsertNextValue(k);
  }
  strip->GetPointData()->AddArray(set);
  strip->GetPointData()->AddArray(vector);
  strip->GetPointData()->AddArray(label);
  strip->GetPointData()->AddArray(dropped);
  vtkNew<vtkIntArray> element;
  element->SetName("ElementId");
  for (int c = 0; c < 3; ++c)
  {
    element->InsertNextValue(7 + c);
  }
  strip->GetCellData()->AddArray(element);

  // CopyTuples: tuple k of the copy is tuple sources[k] of the input, for every array but the
  // one switched off.
  vtkNew<vtkPointData> copy;
  copy->CopyFieldOff("Dropped");
  mitral::CopyTuples(strip->GetPointData(), { 5, 0, 3 }, copy);
  CHECK(copy->GetNumberOfArrays() == 3);
  CHECK(copy->GetArray("Dropped") == nullptr);
  vtkDataArray* copiedSet = copy->GetArray("NSET_ANNULUS");
  vtkDataArray* copiedVector = copy->GetArray("Fibre");
  auto* copiedLabel = vtkStringArray::SafeDownCast(copy->GetAbstractArray("Label"));
  CHECK(copiedSet && copiedVector && copiedLabel);
  CHECK(copiedSet->GetNumberOfTuples() == 3 && copiedVector->GetNumberOfTuples() == 3);
  CHECK(copiedSet->GetComponent(0, 0) == 0.0 && copiedSet->GetComponent(1, 0) == 1.0);
  CHECK(copiedVector->GetComponent(0, 1) == 50.0 && copiedVector->GetComponent(2, 2) == 300.0);
  CHECK(copiedLabel->GetNumberOfValues() == 3 && copiedLabel->GetValue(0) == "node 5");

  // AppendNullTuples: zeros after the values already there, which stay.
  CHECK(mitral::AppendNullTuples(copy, 2) == 3);
  CHECK(copiedSet->GetNumberOfTuples() == 5 && copiedVector->GetNumberOfTuples() == 5);
  CHECK(copiedSet->GetComponent(1, 0) == 1.0 && copiedVector->GetComponent(2, 2) == 300.0);
  CHECK(copiedSet->GetComponent(4, 0) == 0.0 && copiedVector->GetComponent(3, 1) == 0.0);

  // SplitShells and PointSetValues.
  const mitral::ShellSplit split = mitral::SplitShells(strip);
  CHECK(split.ShellIds.size() == 2 && split.OtherIds.size() == 1 && split.OtherIds[0] == 2);
  CHECK(split.ShellOffsets.size() == 3 && split.ShellOffsets[2] == 8);
  CHECK(split.OtherConnectivity.size() == 2 && split.OtherConnectivity[1] == 5);
  const std::vector<double> annulus = mitral::PointSetValues(strip, "NSET_ANNULUS");
  CHECK(annulus.size() == 6 && annulus[2] == 1.0 && annulus[3] == 0.0);
  CHECK(mitral::PointSetValues(strip, "NSET_NONE").empty());

  // GridBuilder: the right quad kept whole, the left one cut into a triangle that uses a new
  // node 6 (the midpoint of 0-1), and the chord; nodes numbered as they are met.
  std::vector<mitral::Point3> all;
  for (int k = 0; k < 6; ++k)
  {
    all.emplace_back(k % 3, k / 3, 0.0);
  }
  all.emplace_back(0.5, 0.0, 0.0);
  std::vector<mitral::CutFace> faces(2);
  faces[0].Nodes = { 1, 2, 5, 4 };
  faces[0].Parent = 1;
  faces[0].Original = true;
  faces[1].Nodes = { 6, 1, 4 };
  faces[1].Parent = 0;
  faces[1].Original = false;
  mitral::GridBuilder builder(all.size());
  builder.AddNodes({ 0, 1, 1, 0, 0, 0, 0 });
  builder.AddFaces(faces, strip, split.ShellIds);
  builder.AddCell(strip, 2);
  CHECK((builder.Nodes() == std::vector<vtkIdType>{ 1, 2, 5, 4, 6 }));
  vtkNew<vtkPointData> allData;
  mitral::CopyTuples(strip->GetPointData(), { 0, 1, 2, 3, 4, 5, 0 }, allData);
  vtkNew<vtkUnstructuredGrid> grid;
  builder.Fill(grid, all, allData, strip->GetCellData());
  CHECK(grid->GetNumberOfPoints() == 5 && grid->GetNumberOfCells() == 3);
  CHECK(grid->GetCellType(0) == VTK_QUAD && grid->GetCellType(1) == VTK_TRIANGLE &&
        grid->GetCellType(2) == VTK_LINE);
  CHECK_NEAR(grid->GetPoint(4)[0], 0.5, 1e-15);
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  grid->GetCellPoints(2, count, ids);
  CHECK(count == 2 && ids[0] == 1 && ids[1] == 2); // the chord 2-5, renumbered
  vtkDataArray* elementIds = grid->GetCellData()->GetArray("ElementId");
  CHECK(elementIds && elementIds->GetComponent(0, 0) == 8.0 &&
        elementIds->GetComponent(1, 0) == 7.0 && elementIds->GetComponent(2, 0) == 9.0);
  CHECK(grid->GetPointData()->GetArray("Fibre")->GetComponent(2, 0) == 5.0);
  return mitraltest::Finish("TestMeshTransfer");
}
