// SPDX-License-Identifier: BSD-3-Clause
#include "vtkScallopClefts.h"

#include "MeshTransfer.h"
#include "MitralArrays.h"
#include "MitralParallel.h"
#include "ScallopClefts.h"

#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <numeric>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkScallopClefts);

int vtkScallopClefts::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkScallopClefts::RequestData(vtkInformation*,
                                  vtkInformationVector** inputVector,
                                  vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->Initialize();
  if (!input || input->GetNumberOfPoints() == 0 || input->GetNumberOfCells() == 0)
  {
    if (!mitral::RunsInParallel()) // an empty piece on the other ranks is normal
    {
      vtkErrorMacro(<< "Cannot cut the scallop clefts: the input leaflet is empty.");
    }
    return 1;
  }
  mitral::CleftMesh mesh;
  mesh.Nodes = mitral::NodesOf(input);
  vtkCellData* inCD = input->GetCellData();
  vtkDataArray* scallops[3] = { inCD->GetArray("ELSET_P1"),
                                inCD->GetArray("ELSET_P2"),
                                inCD->GetArray("ELSET_P3") };
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    input->GetCellPoints(c, ids);
    mesh.Elements.emplace_back(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfIds());
    mesh.Shell.push_back(mitral::IsShellCell(input->GetCellType(c)) ? 1 : 0);
    int scallop = 0;
    for (int s = 0; s < 3; ++s)
    {
      scallop = mitral::InSet(scallops[s], c) ? s + 1 : scallop;
    }
    mesh.PosteriorScallop.push_back(scallop);
  }
  vtkDataArray* freeEdge = input->GetPointData()->GetArray("NSET_FREE_EDGE");
  if (!freeEdge)
  {
    vtkErrorMacro(<< "Cannot cut the scallop clefts: the input has no NSET_FREE_EDGE point set "
                     "(a leaflet from Point Cloud To Leaflet has one).");
    return 1;
  }
  mesh.FreeEdge = mitral::SetMembers(freeEdge, mesh.Nodes.size());
  this->UpdateProgress(0.3);

  mitral::CleftResult cut;
  std::string error;
  if (!mitral::CutScallopClefts(mesh, this->CleftDepth, cut, &error))
  {
    vtkErrorMacro(<< "Cannot cut the scallop clefts: " << error << ".");
    return 1;
  }

  // The input's nodes, then the copies with their originals' arrays.
  const vtkIdType pointCount = input->GetNumberOfPoints();
  std::vector<vtkIdType> sources(static_cast<std::size_t>(pointCount));
  std::iota(sources.begin(), sources.end(), vtkIdType(0));
  sources.insert(sources.end(), cut.Source.begin(), cut.Source.end());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(sources.size()));
  for (std::size_t p = 0; p < sources.size(); ++p)
  {
    points->SetPoint(static_cast<vtkIdType>(p), input->GetPoint(sources[p]));
  }
  output->SetPoints(points);
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyFieldOff("NSET_CLEFT");
  mitral::CopyTuples(input->GetPointData(), sources, outPD);
  outPD->AddArray(mitral::NewSetArray("NSET_CLEFT", cut.CleftNode));

  output->Allocate(input->GetNumberOfCells());
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const std::vector<int>& corners = cut.Elements[static_cast<std::size_t>(c)];
    ids->SetNumberOfIds(static_cast<vtkIdType>(corners.size()));
    for (std::size_t k = 0; k < corners.size(); ++k)
    {
      ids->SetId(static_cast<vtkIdType>(k), corners[k]);
    }
    output->InsertNextCell(input->GetCellType(c), ids);
  }
  output->GetCellData()->ShallowCopy(inCD);

  vtkFieldData* fieldData = output->GetFieldData();
  fieldData->ShallowCopy(input->GetFieldData());
  double length = 0.0;
  for (double l : cut.Length)
  {
    length += l / static_cast<double>(cut.Length.size());
  }
  mitral::SetFieldValue(fieldData, "CleftCount", cut.CleftCount);
  mitral::SetFieldValue(fieldData, "CleftLength", length);
  mitral::SetFieldValue(fieldData, "CleftDepth", this->CleftDepth);
  mitral::SetFieldValue(fieldData, "CleftNodeCount", static_cast<double>(cut.Source.size()));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkScallopClefts::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CleftDepth: " << this->CleftDepth << "\n";
}
