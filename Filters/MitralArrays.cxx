// SPDX-License-Identifier: BSD-3-Clause
#include "MitralArrays.h"

#include "vtkTable.h"

#include "vtkStringArray.h"

#include "vtkCellData.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkFieldData.h"
#include "vtkPoints.h"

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
