// SPDX-License-Identifier: BSD-3-Clause
#include "vtkChordaeGenerator.h"

#include "ChordaeBuilder.h"
#include "MeshTransfer.h"
#include "MitralArrays.h"
#include "MitralParallel.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <vector>

vtkStandardNewMacro(vtkChordaeGenerator);

namespace
{
const char* const GeneratedPointSets[] = { "NSET_PAPILLARY_1", "NSET_PAPILLARY_2" };
const char* const GeneratedCellSets[] = { "ELSET_CHORDAE_MAIN", "ELSET_CHORDAE_SUB" };

/// One flag a tuple of set @p first (or of @p second); empty when neither array is there.
std::vector<char> SetFlags(vtkDataArray* first, vtkDataArray* second, vtkIdType count)
{
  std::vector<char> flags;
  if (first || second)
  {
    flags.resize(static_cast<std::size_t>(count));
    for (vtkIdType k = 0; k < count; ++k)
    {
      flags[static_cast<std::size_t>(k)] = mitral::InSet(first, k) || mitral::InSet(second, k);
    }
  }
  return flags;
}

/// The mesh and its sets in the core's form. A shell is a polygon with its corners in order
/// (a pixel's are reordered); other cells, lines included, are no shells.
mitral::ChordaeInput CoreInput(vtkPointSet* input)
{
  mitral::ChordaeInput mesh;
  const vtkIdType points = input->GetNumberOfPoints();
  const vtkIdType cells = input->GetNumberOfCells();
  mesh.Nodes.resize(static_cast<std::size_t>(points));
  for (vtkIdType p = 0; p < points; ++p)
  {
    input->GetPoint(p, mesh.Nodes[static_cast<std::size_t>(p)].data());
  }
  vtkNew<vtkIdList> scratch;
  std::vector<int> corners;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    input->GetCellPoints(c, count, ids, scratch);
    corners.assign(ids, ids + count);
    const int type = input->GetCellType(c);
    if (type == VTK_PIXEL && corners.size() == 4)
    {
      std::swap(corners[2], corners[3]);
    }
    mesh.AddCell(corners,
                 type == VTK_TRIANGLE || type == VTK_QUAD || type == VTK_POLYGON ||
                   type == VTK_PIXEL);
  }
  vtkPointData* pd = input->GetPointData();
  vtkCellData* cd = input->GetCellData();
  mesh.FreeEdge = SetFlags(pd->GetArray("NSET_FREE_EDGE"), nullptr, points);
  mesh.Annulus = SetFlags(pd->GetArray("NSET_ANNULUS"), nullptr, points);
  mesh.Anterior = SetFlags(cd->GetArray("ELSET_ANTERIOR"), nullptr, cells);
  mesh.OldChord =
    SetFlags(cd->GetArray(GeneratedCellSets[0]), cd->GetArray(GeneratedCellSets[1]), cells);
  mesh.OldTip =
    SetFlags(pd->GetArray(GeneratedPointSets[0]), pd->GetArray(GeneratedPointSets[1]), points);
  mitral::ValveLandmarks carried;
  if (mitral::GetValveLandmarks(input->GetFieldData(), carried))
  {
    mesh.Carried = carried;
  }
  return mesh;
}
}

vtkChordaeGenerator::vtkChordaeGenerator() = default;

int vtkChordaeGenerator::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkChordaeGenerator::RequestData(vtkInformation*,
                                     vtkInformationVector** inputVector,
                                     vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->Initialize();
  if (!input || input->GetNumberOfPoints() == 0)
  {
    if (!mitral::RunsInParallel())
    {
      vtkErrorMacro(<< "Cannot add chordae: the input mesh is empty.");
    }
    return 1;
  }
  mitral::ChordaeParameters parameters;
  parameters.AutoPlacePapillaryMuscles = this->AutoPlacePapillaryMuscles;
  parameters.PapillaryTips = { mitral::Point3(this->PapillaryMuscle1),
                               mitral::Point3(this->PapillaryMuscle2) };
  parameters.MainChordGroupSize = this->MainChordGroupSize;
  parameters.ElementsPerChord = this->ElementsPerChord;
  parameters.BranchFraction = this->BranchFraction;
  const mitral::ChordaeResult result = mitral::AddChordae(
    CoreInput(input), parameters, [this](double done) { this->UpdateProgress(done); });
  if (!result.Ok())
  {
    vtkErrorMacro(<< result.Error);
    return 1;
  }
  for (const std::string& warning : result.Warnings)
  {
    vtkWarningMacro(<< warning);
  }

  // The kept leaflet, renumbered, with its point and cell data.
  vtkPointData* inPD = input->GetPointData();
  vtkCellData* inCD = input->GetCellData();
  vtkPointData* outPD = output->GetPointData();
  vtkCellData* outCD = output->GetCellData();
  for (const char* name : GeneratedPointSets)
  {
    outPD->CopyFieldOff(name);
  }
  for (const char* name : GeneratedCellSets)
  {
    outCD->CopyFieldOff(name);
  }
  const vtkIdType inPoints = input->GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  std::vector<vtkIdType> keptNodes;
  for (vtkIdType p = 0; p < inPoints; ++p)
  {
    const int id = result.NodeMap[static_cast<std::size_t>(p)];
    if (id >= 0)
    {
      points->InsertNextPoint(result.Nodes[static_cast<std::size_t>(id)].data());
      keptNodes.push_back(p);
    }
  }
  output->SetPoints(points);
  mitral::CopyTuples(inPD, keptNodes, outPD);
  output->Allocate(input->GetNumberOfCells());
  vtkNew<vtkIdList> scratch;
  std::vector<vtkIdType> keptCells;
  std::vector<vtkIdType> corners;
  for (const int c : result.KeptCells)
  {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    input->GetCellPoints(c, count, ids, scratch);
    corners.resize(static_cast<std::size_t>(count));
    for (vtkIdType k = 0; k < count; ++k)
    {
      corners[static_cast<std::size_t>(k)] = result.NodeMap[static_cast<std::size_t>(ids[k])];
    }
    output->InsertNextCell(input->GetCellType(c), count, corners.data());
    keptCells.push_back(c);
  }
  mitral::CopyTuples(inCD, keptCells, outCD);

  // The chordae: new nodes and truss elements, every other array nulled on them, and their sets.
  for (const mitral::Point3& p : result.Chordae.NewNodes)
  {
    points->InsertNextPoint(p.data());
  }
  mitral::AppendNullTuples(outPD, static_cast<vtkIdType>(result.Chordae.NewNodes.size()));
  for (int k = 0; k < 2; ++k)
  {
    auto tip = mitral::NewSetArray(GeneratedPointSets[k], points->GetNumberOfPoints());
    tip->SetValue(result.Chordae.TipNodes[static_cast<std::size_t>(k)], 1);
    outPD->AddArray(tip);
  }
  const vtkIdType leafletCells = output->GetNumberOfCells();
  for (const std::array<int, 2>& element : result.Elements)
  {
    const vtkIdType line[2] = { element[0], element[1] };
    output->InsertNextCell(VTK_LINE, 2, line);
  }
  mitral::AppendNullTuples(outCD, static_cast<vtkIdType>(result.Elements.size()));
  const vtkIdType cellCount = output->GetNumberOfCells();
  auto mainSet = mitral::NewSetArray(GeneratedCellSets[0], cellCount);
  auto subSet = mitral::NewSetArray(GeneratedCellSets[1], cellCount);
  for (std::size_t k = 0; k < result.MainElement.size(); ++k)
  {
    (result.MainElement[k] ? mainSet : subSet)
      ->SetValue(leafletCells + static_cast<vtkIdType>(k), 1);
  }
  outCD->AddArray(mainSet);
  outCD->AddArray(subSet);

  vtkFieldData* fieldData = output->GetFieldData();
  fieldData->ShallowCopy(input->GetFieldData());
  const mitral::ChordaeFigures& figures = result.Figures;
  mitral::SetFieldValue(fieldData, "ChordCount", figures.ChordCount);
  mitral::SetFieldValue(fieldData, "CrossingChordCount", figures.CrossingChordCount);
  mitral::SetFieldValue(fieldData, "MainChordCount", figures.MainChordCount);
  mitral::SetFieldValue(fieldData, "SubChordCount", figures.SubChordCount);
  mitral::SetFieldValue(fieldData, "ChordLengthMin", figures.ChordLengthMin);
  mitral::SetFieldValue(fieldData, "ChordLengthMean", figures.ChordLengthMean);
  mitral::SetFieldValue(fieldData, "ChordLengthMax", figures.ChordLengthMax);
  mitral::SetFieldValue(fieldData, "MainChordLengthMin", figures.MainChordLengthMin);
  mitral::SetFieldValue(fieldData, "MainChordLengthMax", figures.MainChordLengthMax);
  mitral::SetFieldVector(fieldData, "PapillaryTip1", result.Parameters.PapillaryTips[0].data());
  mitral::SetFieldVector(fieldData, "PapillaryTip2", result.Parameters.PapillaryTips[1].data());
  output->Squeeze();
  this->UpdateProgress(1.0);
  return 1;
}

void vtkChordaeGenerator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PapillaryMuscle1: " << this->PapillaryMuscle1[0] << " "
     << this->PapillaryMuscle1[1] << " " << this->PapillaryMuscle1[2] << "\n";
  os << indent << "PapillaryMuscle2: " << this->PapillaryMuscle2[0] << " "
     << this->PapillaryMuscle2[1] << " " << this->PapillaryMuscle2[2] << "\n";
  os << indent << "AutoPlacePapillaryMuscles: " << this->AutoPlacePapillaryMuscles << "\n";
  os << indent << "MainChordGroupSize: " << this->MainChordGroupSize << "\n";
  os << indent << "ElementsPerChord: " << this->ElementsPerChord << "\n";
  os << indent << "BranchFraction: " << this->BranchFraction << "\n";
}
