// SPDX-License-Identifier: BSD-3-Clause
#include "MitralDeckModel.h"

#include "DeckModelBuilder.h"
#include "MitralArrays.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkUnsignedCharArray.h"

namespace mitral
{
namespace
{
/// The arrays of @p attributes named @p prefix + NAME, in their order, as 0/1 per tuple.
std::vector<NamedFlags> CopySets(vtkDataSetAttributes* attributes, const std::string& prefix)
{
  std::vector<NamedFlags> sets;
  for (int a = 0; a < attributes->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = attributes->GetArray(a);
    const char* name = array ? array->GetName() : nullptr;
    if (!name || std::string(name).rfind(prefix, 0) != 0)
    {
      continue;
    }
    NamedFlags set{ std::string(name).substr(prefix.size()), {} };
    set.Members.resize(static_cast<std::size_t>(array->GetNumberOfTuples()));
    for (vtkIdType k = 0; k < array->GetNumberOfTuples(); ++k)
    {
      set.Members[static_cast<std::size_t>(k)] = array->GetComponent(k, 0) != 0.0 ? 1 : 0;
    }
    sets.push_back(std::move(set));
  }
  return sets;
}

/// The three-component array @p name of @p attributes appended to @p arrays, when there is one.
void CopyVectors(vtkDataSetAttributes* attributes,
                 const char* name,
                 std::vector<NamedVectors>& arrays)
{
  vtkDataArray* array = attributes->GetArray(name);
  if (!array || array->GetNumberOfComponents() != 3)
  {
    return;
  }
  NamedVectors vectors{ name,
                        std::vector<Point3>(static_cast<std::size_t>(array->GetNumberOfTuples())) };
  for (vtkIdType k = 0; k < array->GetNumberOfTuples(); ++k)
  {
    array->GetTuple(k, vectors.Values[static_cast<std::size_t>(k)].data());
  }
  arrays.push_back(std::move(vectors));
}

/// The first value of the field-data array @p name, 0 when there is none.
double FieldValue(vtkPointSet* mesh, const char* name)
{
  vtkDataArray* array = mesh->GetFieldData() ? mesh->GetFieldData()->GetArray(name) : nullptr;
  return array && array->GetNumberOfTuples() > 0 ? array->GetComponent(0, 0) : 0.0;
}
}

bool MakeDeckModel(vtkPointSet* mesh, FEModel& model, std::string* error)
{
  DeckModelInput input;
  input.HasLandmarks = GetValveLandmarks(mesh->GetFieldData(), input.Landmarks);
  input.Points.resize(static_cast<std::size_t>(mesh->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    mesh->GetPoint(p, input.Points[static_cast<std::size_t>(p)].data());
  }
  input.CellOffsets.push_back(0);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    input.CellTypes.push_back(mesh->GetCellType(c));
    mesh->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      input.CellConnectivity.push_back(ids->GetId(k));
    }
    input.CellOffsets.push_back(static_cast<long long>(input.CellConnectivity.size()));
  }
  // Ghost cells are copies of a neighbouring piece's cells: they are not written twice.
  if (auto* ghosts = vtkUnsignedCharArray::SafeDownCast(
        mesh->GetCellData()->GetAbstractArray(vtkDataSetAttributes::GhostArrayName())))
  {
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      input.DuplicateCells.push_back(
        (ghosts->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL) ? 1 : 0);
    }
  }
  input.NodeSets = CopySets(mesh->GetPointData(), NodeSetArrayPrefix);
  input.ElementSets = CopySets(mesh->GetCellData(), ElementSetArrayPrefix);
  CopyVectors(mesh->GetCellData(), FiberDirectionArray, input.CellVectors);
  CopyVectors(mesh->GetCellData(), CrossFiberDirectionArray, input.CellVectors);
  for (const RepairMotionKind& kind : RepairMotionKinds())
  {
    CopyVectors(mesh->GetPointData(), kind.ArrayName, input.PointVectors);
  }
  input.NeochordModulus = FieldValue(mesh, "NeochordModulus");
  input.NeochordDiameter = FieldValue(mesh, "NeochordDiameter");
  return BuildDeckModel(input, model, error);
}
}
