// SPDX-License-Identifier: BSD-3-Clause
#include "vtkChordaeEdit.h"

#include "MeshTransfer.h"

#include "ChordaeEditing.h"
#include "MitralArrays.h"
#include "MitralDeckModel.h"
#include "MitralParallel.h"
#include "SystolicChordLength.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkChordaeEdit);

namespace
{
/// Per input node: 1 when a selected point is it (by its vtkOriginalPointIds, or, without
/// them, by coinciding with it).
std::vector<char> SelectedNodes(vtkDataSet* selection, vtkPointSet* input)
{
  std::vector<char> selected(static_cast<std::size_t>(input->GetNumberOfPoints()), 0);
  vtkDataArray* original =
    selection ? selection->GetPointData()->GetArray("vtkOriginalPointIds") : nullptr;
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(input);
  const double tolerance = 1e-6 * (1.0 + input->GetLength());
  for (vtkIdType p = 0; selection && p < selection->GetNumberOfPoints(); ++p)
  {
    vtkIdType id = original ? static_cast<vtkIdType>(original->GetComponent(p, 0)) : -1;
    if (!original)
    {
      double distance2 = 0.0;
      id = locator->FindClosestPointWithinRadius(tolerance, selection->GetPoint(p), distance2);
    }
    if (id >= 0 && id < input->GetNumberOfPoints())
    {
      selected[static_cast<std::size_t>(id)] = 1;
    }
  }
  return selected;
}

/// The valve as mitral::EditChordae reads it.
mitral::ChordaeValve ReadValve(vtkPointSet* input, vtkDataSet* selection)
{
  mitral::ChordaeValve valve;
  vtkPointData* pointData = input->GetPointData();
  vtkCellData* cellData = input->GetCellData();
  valve.Nodes = mitral::NodesOf(input);
  vtkDataArray* mainSet = cellData->GetArray("ELSET_CHORDAE_MAIN");
  vtkDataArray* subSet = cellData->GetArray("ELSET_CHORDAE_SUB");
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    input->GetCellPoints(c, ids);
    valve.Elements.emplace_back(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfIds());
    valve.Line.push_back(input->GetCellType(c) == VTK_LINE);
    valve.Chord.push_back(mitral::InSet(mainSet, c) || mitral::InSet(subSet, c));
  }
  valve.FreeEdge = mitral::SetMembers(pointData->GetArray("NSET_FREE_EDGE"), valve.Nodes.size());
  for (int s = 0; s < mitral::SegmentCount; ++s)
  {
    const std::string name = mitral::SegmentName(static_cast<mitral::Segment>(s));
    valve.SegmentSets[static_cast<std::size_t>(s)] =
      mitral::SetMembers(cellData->GetArray(("ELSET_" + name).c_str()), valve.Elements.size());
  }
  valve.Selected = SelectedNodes(selection, input);
  valve.SelectedCount = selection ? static_cast<int>(selection->GetNumberOfPoints()) : 0;
  for (int k = 0; k < 2; ++k)
  {
    const std::vector<char> tip = mitral::SetMembers(
      pointData->GetArray(k == 0 ? "NSET_PAPILLARY_1" : "NSET_PAPILLARY_2"), valve.Nodes.size());
    const auto first = std::find(tip.begin(), tip.end(), 1);
    valve.Tips[static_cast<std::size_t>(k)] =
      first == tip.end() ? -1 : static_cast<int>(first - tip.begin());
  }
  valve.Neochord =
    mitral::SetMembers(cellData->GetArray("ELSET_NEOCHORDAE"), valve.Elements.size());
  if (vtkDataArray* rest = cellData->GetArray("RestLength"))
  {
    for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
    {
      valve.RestLength.push_back(rest->GetComponent(c, 0));
    }
  }
  valve.Landmarks = mitral::LandmarksOf(input);
  valve.SystolicPositions = [input, frame = valve.Landmarks.Frame]()
  {
    mitral::FEModel model;
    return mitral::MakeDeckModel(input, model, nullptr)
             ? mitral::EstimateSystolicPositions(model, frame)
             : std::vector<mitral::Point3>();
  };
  return valve;
}
}

vtkChordaeEdit::vtkChordaeEdit()
{
  this->SetNumberOfInputPorts(2);
}

int vtkChordaeEdit::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkPointSet" : "vtkDataSet");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkChordaeEdit::RequestData(vtkInformation*,
                                vtkInformationVector** inputVector,
                                vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkDataSet* selection = vtkDataSet::GetData(inputVector[1], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->Initialize();
  if (!input || input->GetNumberOfPoints() == 0)
  {
    if (!mitral::RunsInParallel()) // an empty piece on the other ranks is normal
    {
      vtkErrorMacro(<< "Cannot edit the chordae: the input valve is empty.");
    }
    return 1;
  }
  mitral::ChordaeEditOptions options;
  options.CutChordae = this->CutChordae;
  options.AddNeochordae = this->AddNeochordae;
  options.Selection = static_cast<mitral::ChordSelection>(this->Selection);
  options.SegmentName = this->Segment;
  options.Arc = { { this->AngleRange[0], this->AngleRange[1] } };
  options.Tip = static_cast<mitral::NeochordTip>(this->PapillaryTip);
  options.NeochordCount = this->NeochordCount;
  options.NeochordLength = this->NeochordLength;
  options.NeochordMaterial = this->NeochordMaterial;
  mitral::ChordaeEditResult edit;
  std::string error;
  auto progress = [this](double fraction) { this->UpdateProgress(fraction); };
  if (!mitral::EditChordae(ReadValve(input, selection), options, edit, &error, progress))
  {
    vtkErrorMacro(<< error);
    return 1;
  }
  for (const std::string& warning : edit.Warnings)
  {
    vtkWarningMacro(<< warning);
  }

  // Kept nodes and elements, then the neochordae; the arrays pass through (zero on new ones).
  const vtkIdType pointCount = input->GetNumberOfPoints();
  const vtkIdType cellCount = input->GetNumberOfCells();
  vtkPointData* inPD = input->GetPointData();
  vtkCellData* inCD = input->GetCellData();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  std::vector<vtkIdType> keptNodes, keptCells;
  for (vtkIdType p = 0; p < pointCount; ++p)
  {
    if (edit.NewNodeId[static_cast<std::size_t>(p)] >= 0)
    {
      keptNodes.push_back(p);
      points->InsertNextPoint(input->GetPoint(p));
    }
  }
  for (const mitral::Point3& node : edit.AddedNodes)
  {
    points->InsertNextPoint(node.data());
  }
  vtkPointData* outPD = output->GetPointData();
  mitral::CopyTuples(inPD, keptNodes, outPD);
  mitral::AppendNullTuples(outPD, static_cast<vtkIdType>(edit.AddedNodes.size()));
  output->SetPoints(points);
  output->Allocate(cellCount);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < cellCount; ++c)
  {
    if (edit.KeepElement[static_cast<std::size_t>(c)])
    {
      input->GetCellPoints(c, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        ids->SetId(k, edit.NewNodeId[static_cast<std::size_t>(ids->GetId(k))]);
      }
      output->InsertNextCell(input->GetCellType(c), ids);
      keptCells.push_back(c);
    }
  }
  for (const auto& line : edit.AddedLines)
  {
    const vtkIdType ends[2] = { line[0], line[1] };
    output->InsertNextCell(VTK_LINE, 2, ends);
  }
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyFieldOff("ELSET_NEOCHORDAE");
  outCD->CopyFieldOff("RestLength");
  mitral::CopyTuples(inCD, keptCells, outCD);
  mitral::AppendNullTuples(outCD, static_cast<vtkIdType>(edit.AddedLines.size()));
  vtkNew<vtkDoubleArray> restLength;
  restLength->SetName("RestLength");
  restLength->SetNumberOfValues(output->GetNumberOfCells());
  std::copy(edit.RestLength.begin(), edit.RestLength.end(), restLength->GetPointer(0));
  outCD->AddArray(mitral::NewSetArray("ELSET_NEOCHORDAE", edit.Neochord));
  outCD->AddArray(restLength);

  vtkFieldData* fieldData = output->GetFieldData();
  fieldData->ShallowCopy(input->GetFieldData());
  mitral::SetFieldValue(fieldData, "CutChordCount", edit.CutChordCount);
  mitral::SetFieldValue(fieldData, "NeochordCount", edit.NeochordCount);
  mitral::SetFieldValue(fieldData, "NeochordLength", edit.NeochordLength);
  if (this->AddNeochordae)
  {
    const mitral::NeochordMaterial& material =
      mitral::NeochordMaterials()[static_cast<std::size_t>(this->NeochordMaterial)];
    mitral::SetFieldValue(fieldData, "NeochordDiameter", material.Diameter);
    mitral::SetFieldValue(fieldData, "NeochordModulus", material.Modulus);
  }
  output->Squeeze();
  this->UpdateProgress(1.0);
  return 1;
}

void vtkChordaeEdit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CutChordae: " << this->CutChordae << "\n";
  os << indent << "AddNeochordae: " << this->AddNeochordae << "\n";
  os << indent << "Selection: " << this->Selection << "\n";
  os << indent << "Segment: " << this->Segment << "\n";
  os << indent << "AngleRange: " << this->AngleRange[0] << " " << this->AngleRange[1] << "\n";
  os << indent << "PapillaryTip: " << this->PapillaryTip << "\n";
  os << indent << "NeochordCount: " << this->NeochordCount << "\n";
  os << indent << "NeochordLength: " << this->NeochordLength << "\n";
  os << indent << "NeochordMaterial: " << this->NeochordMaterial << "\n";
}
