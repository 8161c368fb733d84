// SPDX-License-Identifier: BSD-3-Clause
#include "MitralArrays.h"

#include "vtkTable.h"

#include "vtkStringArray.h"

#include "vtkCellData.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace mitral
{
vtkSmartPointer<vtkUnsignedCharArray> NewSetArray(const std::string& name, vtkIdType count)
{
  auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  array->SetName(name.c_str());
  array->SetNumberOfTuples(count);
  array->Fill(0);
  return array;
}

vtkSmartPointer<vtkUnsignedCharArray> NewSetArray(const std::string& name,
                                                  const std::vector<char>& members)
{
  auto array = NewSetArray(name, static_cast<vtkIdType>(members.size()));
  for (std::size_t k = 0; k < members.size(); ++k)
  {
    array->SetValue(static_cast<vtkIdType>(k), members[k] ? 1 : 0);
  }
  return array;
}

vtkSmartPointer<vtkDoubleArray> NewVectorArray(const std::string& name,
                                               const std::vector<Point3>& vectors)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name.c_str());
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(vectors.size()));
  for (std::size_t k = 0; k < vectors.size(); ++k)
  {
    array->SetTypedTuple(static_cast<vtkIdType>(k), vectors[k].data());
  }
  return array;
}

namespace
{
vtkDataArray* FindColumn(vtkTable* table, char wanted)
{
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    const char* name = table->GetColumnName(c);
    if (name && std::string(name).size() == 1 &&
        std::tolower(static_cast<unsigned char>(name[0])) == wanted)
    {
      return vtkDataArray::SafeDownCast(table->GetColumn(c));
    }
  }
  return nullptr;
}
}

bool ReadCloudPoints(vtkDataObject* input, std::vector<Point3>& points, std::string& error)
{
  if (auto* pointSet = vtkPointSet::SafeDownCast(input))
  {
    points = NodesOf(pointSet);
    return true;
  }
  auto* table = vtkTable::SafeDownCast(input);
  if (!table)
  {
    error = std::string("the input is a ") + (input ? input->GetClassName() : "null object") +
            "; a point set or a table with x, y, z columns is needed";
    return false;
  }
  if (table->GetNumberOfRows() == 0)
  {
    return true; // an empty cloud (e.g. this rank's piece); the caller decides
  }
  vtkDataArray* columns[3] = { FindColumn(table, 'x'),
                               FindColumn(table, 'y'),
                               FindColumn(table, 'z') };
  if (!columns[0] || !columns[1] || !columns[2])
  {
    error = "the input table needs numeric columns named x, y and z; it has";
    for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
    {
      const char* name = table->GetColumnName(c);
      error += std::string(c ? ", '" : " '") + (name ? name : "") + "'";
    }
    if (table->GetNumberOfColumns() == 0)
    {
      error += " no columns";
    }
    return false;
  }
  points.resize(static_cast<std::size_t>(table->GetNumberOfRows()));
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    for (int a = 0; a < 3; ++a)
    {
      points[k][a] = columns[a]->GetComponent(static_cast<vtkIdType>(k), 0);
    }
  }
  return true;
}

void SetFieldValue(vtkFieldData* fieldData, const char* name, double value)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(1);
  array->SetValue(0, value);
  fieldData->RemoveArray(name);
  fieldData->AddArray(array);
}

void SetFieldVector(vtkFieldData* fieldData, const char* name, const double value[3])
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(1);
  array->SetTypedTuple(0, value);
  fieldData->RemoveArray(name);
  fieldData->AddArray(array);
}

void SetFieldValues(vtkFieldData* fieldData, const char* name, const double* values, int count)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(count);
  for (int k = 0; k < count; ++k)
  {
    array->SetValue(k, values[k]);
  }
  fieldData->RemoveArray(name);
  fieldData->AddArray(array);
}

void SetValveLandmarks(vtkFieldData* fieldData, const ValveLandmarks& landmarks)
{
  const std::array<double, 16> matrix = landmarks.Frame.Matrix();
  SetFieldValues(fieldData, "ValveFrame", matrix.data(), 16);
  SetFieldValues(fieldData, "CommissureAngles", landmarks.CommissureAngles.data(), 2);
  SetFieldValue(fieldData, "AnteriorArcDegrees", landmarks.AnteriorArcDegrees);
}

bool GetValveLandmarks(vtkFieldData* fieldData, ValveLandmarks& landmarks)
{
  vtkDataArray* frame = fieldData ? fieldData->GetArray("ValveFrame") : nullptr;
  vtkDataArray* angles = fieldData ? fieldData->GetArray("CommissureAngles") : nullptr;
  if (!frame || !angles || frame->GetNumberOfValues() != 16 || angles->GetNumberOfValues() != 2)
  {
    return false;
  }
  double matrix[16];
  for (int k = 0; k < 16; ++k)
  {
    matrix[k] = frame->GetComponent(k / frame->GetNumberOfComponents(), k % frame->GetNumberOfComponents());
  }
  if (!ValveFrame::FromMatrix(matrix, landmarks.Frame))
  {
    return false;
  }
  for (int k = 0; k < 2; ++k)
  {
    landmarks.CommissureAngles[static_cast<std::size_t>(k)] =
      angles->GetComponent(k / angles->GetNumberOfComponents(), k % angles->GetNumberOfComponents());
  }
  landmarks.AnteriorArcDegrees =
    WrapDegrees(landmarks.CommissureAngles[0] - landmarks.CommissureAngles[1]);
  landmarks.CommissuresDetected = true;
  return true;
}

ValveLandmarks LandmarksOf(vtkDataSet* mesh)
{
  // The sets in plain form, for the one core rule (LandmarksOfSets).
  vtkDataArray* annulusSet = mesh->GetPointData()->GetArray("NSET_ANNULUS");
  vtkDataArray* freeEdgeSet = mesh->GetPointData()->GetArray("NSET_FREE_EDGE");
  vtkDataArray* anteriorSet = mesh->GetCellData()->GetArray("ELSET_ANTERIOR");
  std::vector<Point3> nodes(static_cast<std::size_t>(mesh->GetNumberOfPoints()));
  std::vector<int> annulus;
  std::vector<int> freeEdge;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    mesh->GetPoint(p, nodes[static_cast<std::size_t>(p)].data());
    if (InSet(annulusSet, p))
    {
      annulus.push_back(static_cast<int>(p));
    }
    if (InSet(freeEdgeSet, p))
    {
      freeEdge.push_back(static_cast<int>(p));
    }
  }
  ValveLandmarks carried;
  if (GetValveLandmarks(mesh->GetFieldData(), carried))
  {
    return LandmarksOfSets(nodes, annulus, {}, freeEdge, &carried);
  }
  std::vector<char> onAnterior;
  if (anteriorSet)
  {
    onAnterior.assign(nodes.size(), 0);
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      if (InSet(anteriorSet, c))
      {
        mesh->GetCellPoints(c, ids);
        for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
        {
          onAnterior[static_cast<std::size_t>(ids->GetId(k))] = 1;
        }
      }
    }
  }
  return LandmarksOfSets(nodes, annulus, onAnterior, freeEdge);
}

std::vector<char> SetMembers(vtkDataArray* set, std::size_t count)
{
  std::vector<char> members;
  if (set)
  {
    members.resize(count);
    for (std::size_t k = 0; k < count; ++k)
    {
      members[k] = InSet(set, static_cast<vtkIdType>(k)) ? 1 : 0;
    }
  }
  return members;
}

std::vector<Point3> NodesOf(vtkPointSet* data)
{
  std::vector<Point3> nodes(static_cast<std::size_t>(data->GetNumberOfPoints()));
  for (std::size_t p = 0; p < nodes.size(); ++p)
  {
    data->GetPoint(static_cast<vtkIdType>(p), nodes[p].data());
  }
  return nodes;
}

void InterpolateCutPointData(vtkPointData* in, const SurfaceCut& cut, vtkPointData* out)
{
  const vtkIdType inputCount = cut.InputNodeCount;
  out->CopyAllocate(in, static_cast<vtkIdType>(cut.Nodes.size()));
  for (vtkIdType p = 0; p < inputCount; ++p)
  {
    out->CopyData(in, p, p);
  }
  for (std::size_t k = 0; k < cut.NewNodes.size(); ++k)
  {
    const EdgePoint& e = cut.NewNodes[k];
    const vtkIdType id = inputCount + static_cast<vtkIdType>(k);
    for (int a = 0; a < out->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* array = out->GetArray(a);
      if (!array)
      {
        continue;
      }
      const bool isSet =
        std::string(array->GetName() ? array->GetName() : "").rfind("NSET_", 0) == 0;
      array->InsertTuple(id, array->GetTuple(e.A)); // grows the array to this node
      for (int c = 0; c < array->GetNumberOfComponents(); ++c)
      {
        const double va = array->GetComponent(e.A, c);
        const double vb = array->GetComponent(e.B, c);
        array->SetComponent(id, c, isSet ? std::min(va, vb) : (1.0 - e.T) * va + e.T * vb);
      }
    }
  }
}

vtkIdType FirstNonFinitePoint(vtkPoints* points)
{
  for (vtkIdType p = 0; points && p < points->GetNumberOfPoints(); ++p)
  {
    const double* x = points->GetPoint(p);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      return p;
    }
  }
  return -1;
}
}

namespace mitral
{
void FillMeasureTable(vtkTable* table, const std::vector<ValveMeasure>& rows)
{
  vtkNew<vtkStringArray> names;
  names->SetName("Measure");
  vtkNew<vtkDoubleArray> values;
  values->SetName("Value");
  vtkNew<vtkStringArray> units;
  units->SetName("Unit");
  for (const ValveMeasure& row : rows)
  {
    names->InsertNextValue(row.Name);
    values->InsertNextValue(row.Value);
    units->InsertNextValue(row.Unit);
  }
  table->Initialize();
  table->AddColumn(names);
  table->AddColumn(values);
  table->AddColumn(units);
}

std::vector<ValveMeasure> RepairMeasures(vtkDataObject* mesh)
{
  struct Figure
  {
    const char* Name;
    const char* Unit;
  };
  static const Figure figures[] = {
    { "RingSize", "mm" },
    { "RingAnteroposteriorDiameter", "mm" },
    { "MaximumAnnulusDisplacement", "mm" },
    { "AnnulusPerimeterAfterRing", "mm" },
    { "AnteroposteriorDiameterAfterRing", "mm" },
    { "CommissuralDiameterAfterRing", "mm" },
    { "StitchPosition", "deg" },
    { "StitchWidth", "mm" },
    { "StitchPairCount", "" },
    { "CutChordCount", "" },
    { "NeochordCount", "" },
    { "NeochordLength", "mm" },
    { "NeochordDiameter", "mm" },
    { "NeochordModulus", "MPa" },
    { "CleftCount", "" },
    { "CleftLength", "mm" },
    { "CleftDepth", "" },
    { "CleftNodeCount", "" },
  };
  std::vector<ValveMeasure> rows;
  vtkFieldData* field = mesh ? mesh->GetFieldData() : nullptr;
  for (const Figure& figure : figures)
  {
    vtkDataArray* array = field ? field->GetArray(figure.Name) : nullptr;
    if (array && array->GetNumberOfTuples() > 0)
    {
      rows.push_back({ figure.Name, array->GetComponent(0, 0), figure.Unit });
    }
  }
  return rows;
}
}
