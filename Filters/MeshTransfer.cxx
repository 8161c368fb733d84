// SPDX-License-Identifier: BSD-3-Clause
#include "MeshTransfer.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVariant.h"

#include <algorithm>

namespace mitral
{
namespace
{
/// Copies tuples @p sources of @p from into @p to (already @p sources.size() tuples) when both
/// are plain arrays of value type T; false otherwise.
template<typename T>
bool CopyPlain(vtkAbstractArray* from, const std::vector<vtkIdType>& sources, vtkAbstractArray* to)
{
  auto* in = vtkAOSDataArrayTemplate<T>::FastDownCast(from);
  auto* out = vtkAOSDataArrayTemplate<T>::FastDownCast(to);
  if (!in || !out || in->GetNumberOfComponents() != out->GetNumberOfComponents())
  {
    return false;
  }
  const int width = in->GetNumberOfComponents();
  const T* source = in->GetPointer(0);
  T* target = out->GetPointer(0);
  for (std::size_t k = 0; k < sources.size(); ++k)
  {
    std::copy_n(source + sources[k] * width, width, target + static_cast<vtkIdType>(k) * width);
  }
  return true;
}

/// Sets values [@p begin, @p end) of @p array to zero when it is a plain array of value type T.
template<typename T>
bool FillPlain(vtkDataArray* array, vtkIdType begin, vtkIdType end)
{
  auto* plain = vtkAOSDataArrayTemplate<T>::FastDownCast(array);
  if (plain)
  {
    std::fill(plain->GetPointer(0) + begin, plain->GetPointer(0) + end, T(0));
  }
  return plain != nullptr;
}
}

void CopyTuples(vtkDataSetAttributes* from,
                const std::vector<vtkIdType>& sources,
                vtkDataSetAttributes* to)
{
  const auto count = static_cast<vtkIdType>(sources.size());
  to->CopyAllocate(from, count);
  if (count == 0)
  {
    return;
  }
  vtkNew<vtkIdList> ids;
  ids->SetNumberOfIds(count);
  std::copy(sources.begin(), sources.end(), ids->GetPointer(0));
  std::vector<vtkAbstractArray*> matching;
  for (int a = 0; a < to->GetNumberOfArrays(); ++a)
  {
    const char* name = to->GetAbstractArray(a)->GetName();
    matching.push_back(name ? from->GetAbstractArray(name) : nullptr);
    if (!matching.back()) // unnamed, or not found by name: VTK's own (slower) mapping
    {
      to->CopyData(from, ids.GetPointer(), vtkIdType{ 0 });
      return;
    }
  }
  for (int a = 0; a < to->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* source = matching[static_cast<std::size_t>(a)];
    vtkAbstractArray* target = to->GetAbstractArray(a);
    target->SetNumberOfTuples(count);
    if (!CopyPlain<unsigned char>(source, sources, target) &&
        !CopyPlain<double>(source, sources, target) && !CopyPlain<float>(source, sources, target) &&
        !CopyPlain<int>(source, sources, target) && !CopyPlain<vtkIdType>(source, sources, target))
    {
      target->InsertTuplesStartingAt(0, ids, source);
    }
  }
}

vtkIdType AppendNullTuples(vtkDataSetAttributes* data, vtkIdType count)
{
  vtkIdType first = -1;
  for (int a = 0; a < data->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = data->GetArray(a); // NullData leaves other arrays alone too
    if (!array)
    {
      continue;
    }
    const vtkIdType start = array->GetNumberOfTuples();
    first = first < 0 ? start : std::min(first, start);
    array->Resize(start + count); // SetNumberOfTuples alone would not keep the values
    array->SetNumberOfTuples(start + count);
    const vtkIdType begin = start * array->GetNumberOfComponents();
    const vtkIdType end = (start + count) * array->GetNumberOfComponents();
    if (!FillPlain<unsigned char>(array, begin, end) && !FillPlain<double>(array, begin, end) &&
        !FillPlain<float>(array, begin, end) && !FillPlain<int>(array, begin, end) &&
        !FillPlain<vtkIdType>(array, begin, end))
    {
      for (vtkIdType k = begin; k < end; ++k)
      {
        array->SetVariantValue(k, vtkVariant(0));
      }
    }
  }
  return first;
}

bool IsShellCell(int type)
{
  return type == VTK_TRIANGLE || type == VTK_QUAD || type == VTK_POLYGON;
}

ShellSplit SplitShells(vtkPointSet* mesh)
{
  ShellSplit split;
  vtkNew<vtkIdList> scratch;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    const bool shell = IsShellCell(mesh->GetCellType(c));
    std::vector<int>& connectivity = shell ? split.ShellConnectivity : split.OtherConnectivity;
    vtkIdType count = 0;
    const vtkIdType* corners = nullptr;
    mesh->GetCellPoints(c, count, corners, scratch);
    connectivity.insert(connectivity.end(), corners, corners + count);
    (shell ? split.ShellOffsets : split.OtherOffsets)
      .push_back(static_cast<int>(connectivity.size()));
    (shell ? split.ShellIds : split.OtherIds).push_back(c);
  }
  return split;
}

std::vector<double> PointSetValues(vtkPointSet* mesh, const char* name)
{
  vtkDataArray* set = mesh->GetPointData()->GetArray(name);
  std::vector<double> values;
  for (vtkIdType p = 0; set && p < mesh->GetNumberOfPoints(); ++p)
  {
    values.push_back(set->GetComponent(p, 0));
  }
  return values;
}

void GridBuilder::AddNodes(const std::vector<char>& keep)
{
  for (std::size_t k = 0; k < keep.size(); ++k)
  {
    if (keep[k])
    {
      this->AddNode(static_cast<vtkIdType>(k));
    }
  }
}

vtkIdType GridBuilder::AddNode(vtkIdType source)
{
  vtkIdType& id = this->OutId[static_cast<std::size_t>(source)];
  if (id < 0)
  {
    id = static_cast<vtkIdType>(this->Sources.size());
    this->Sources.push_back(source);
  }
  return id;
}

void GridBuilder::AddCorners(int type,
                             const vtkIdType* corners,
                             std::size_t count,
                             vtkIdType parent)
{
  for (std::size_t k = 0; k < count; ++k)
  {
    this->Connectivity.push_back(this->AddNode(corners[k]));
  }
  this->Types.push_back(static_cast<unsigned char>(type));
  this->Offsets.push_back(static_cast<vtkIdType>(this->Connectivity.size()));
  this->Parents.push_back(parent);
}

void GridBuilder::AddFaces(const std::vector<CutFace>& faces,
                           vtkPointSet* input,
                           const std::vector<vtkIdType>& shellIds)
{
  std::vector<vtkIdType> corners;
  for (const CutFace& face : faces)
  {
    corners.assign(face.Nodes.begin(), face.Nodes.end());
    const vtkIdType parent = shellIds[static_cast<std::size_t>(face.Parent)];
    this->AddCorners(face.Original ? input->GetCellType(parent) : VTK_TRIANGLE,
                     corners.data(),
                     corners.size(),
                     parent);
  }
}

void GridBuilder::AddCell(vtkPointSet* input, vtkIdType cell)
{
  vtkIdType count = 0;
  const vtkIdType* corners = nullptr;
  input->GetCellPoints(cell, count, corners, this->Scratch);
  this->AddCorners(input->GetCellType(cell), corners, static_cast<std::size_t>(count), cell);
}

void GridBuilder::Fill(vtkUnstructuredGrid* grid,
                       const std::vector<Point3>& positions,
                       vtkDataSetAttributes* pointData,
                       vtkDataSetAttributes* cellData) const
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(this->Sources.size()));
  for (std::size_t k = 0; k < this->Sources.size(); ++k)
  {
    points->SetPoint(static_cast<vtkIdType>(k),
                     positions[static_cast<std::size_t>(this->Sources[k])].data());
  }
  grid->SetPoints(points);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(this->Offsets.size()));
  std::copy(this->Offsets.begin(), this->Offsets.end(), offsets->GetPointer(0));
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(this->Connectivity.size()));
  std::copy(this->Connectivity.begin(), this->Connectivity.end(), connectivity->GetPointer(0));
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  vtkNew<vtkUnsignedCharArray> types;
  types->SetNumberOfValues(static_cast<vtkIdType>(this->Types.size()));
  std::copy(this->Types.begin(), this->Types.end(), types->GetPointer(0));
  grid->SetCells(types, cells);
  CopyTuples(pointData, this->Sources, grid->GetPointData());
  CopyTuples(cellData, this->Parents, grid->GetCellData());
}
}
