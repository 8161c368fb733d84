// SPDX-License-Identifier: BSD-3-Clause
#include "vtkEdgeToEdgeRepair.h"

#include "EdgeToEdgeStitch.h"
#include "MeshTransfer.h"
#include "MitralArrays.h"
#include "MitralParallel.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkEdgeToEdgeRepair);

namespace
{
using mitral::Point3;
const char* const StitchArrays[] = { "NSET_STITCH_ANTERIOR",
                                     "NSET_STITCH_POSTERIOR",
                                     "StitchDisplacement" };

bool IsLeafletCell(int type)
{
  return type == VTK_TRIANGLE || type == VTK_QUAD || type == VTK_POLYGON;
}
}

void vtkEdgeToEdgeRepair::SetDevice(int device)
{
  if (device < CUSTOM || device > mitral::ClipDeviceCount)
  {
    vtkErrorMacro(<< "Device " << device << " is neither 0 (Custom) nor one of the clips 1-"
                  << mitral::ClipDeviceCount << "; it stays " << this->Device << ".");
    return;
  }
  if (device != this->Device)
  {
    this->Device = device;
    this->Modified();
  }
}

int vtkEdgeToEdgeRepair::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkEdgeToEdgeRepair::RequestData(vtkInformation*,
                                     vtkInformationVector** inputVector,
                                     vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->Initialize();
  if (!input || input->GetNumberOfCells() == 0)
  {
    if (!mitral::RunsInParallel())
    {
      vtkErrorMacro(<< "Cannot stitch: the input mesh has no elements.");
    }
    return 1;
  }
  const vtkIdType badPoint = mitral::FirstNonFinitePoint(input->GetPoints());
  if (badPoint >= 0)
  {
    vtkErrorMacro(<< "Cannot stitch: node " << badPoint << " has a non-finite coordinate.");
    return 1;
  }
  vtkPointData* inPD = input->GetPointData();
  vtkCellData* inCD = input->GetCellData();
  vtkDataArray* freeEdgeSet = inPD->GetArray("NSET_FREE_EDGE");
  vtkDataArray* anteriorSet = inCD->GetArray("ELSET_ANTERIOR");
  vtkDataArray* posteriorSet = inCD->GetArray("ELSET_POSTERIOR");
  if (!freeEdgeSet || !anteriorSet || !posteriorSet)
  {
    vtkErrorMacro(<< "Cannot stitch: the input has no "
                  << (!freeEdgeSet ? "NSET_FREE_EDGE"
                                   : (!anteriorSet ? "ELSET_ANTERIOR" : "ELSET_POSTERIOR"))
                  << " array; apply Point Cloud To Leaflet first.");
    return 1;
  }

  // The leaflet surface, each face's parent its input element.
  mitral::StitchValve valve;
  const vtkIdType inPoints = input->GetNumberOfPoints();
  valve.Surface.InputNodeCount = static_cast<int>(inPoints);
  valve.Surface.Nodes = mitral::NodesOf(input);
  valve.Surface.OnPlane.assign(static_cast<std::size_t>(inPoints), 0u);
  valve.FreeEdge = mitral::SetMembers(freeEdgeSet, static_cast<std::size_t>(inPoints));
  std::vector<vtkIdType> leafletCell, otherCells;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    if (!IsLeafletCell(input->GetCellType(c)))
    {
      otherCells.push_back(c);
      continue;
    }
    input->GetCellPoints(c, ids);
    mitral::CutFace face;
    face.Parent = static_cast<int>(leafletCell.size());
    face.Original = true;
    face.Nodes.assign(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfIds());
    valve.Surface.Kept.push_back(face);
    leafletCell.push_back(c);
    valve.Sides.push_back(mitral::InSet(anteriorSet, c)    ? mitral::LeafletSide::Anterior
                          : mitral::InSet(posteriorSet, c) ? mitral::LeafletSide::Posterior
                                                           : mitral::LeafletSide::None);
  }
  valve.Landmarks = mitral::LandmarksOf(input);
  mitral::StitchOptions options;
  options.Position = this->Position;
  options.UseStitchPoint = this->UseStitchPoint;
  options.StitchPoint = Point3(this->StitchPoint[0], this->StitchPoint[1], this->StitchPoint[2]);
  options.Width = this->StitchWidth;
  options.Device = this->Device;
  mitral::StitchedLeaflets stitched;
  std::string error;
  auto progress = [this](double fraction) { this->UpdateProgress(fraction); };
  if (!mitral::StitchLeaflets(valve, options, stitched, &error, progress))
  {
    vtkErrorMacro(<< error);
    return 1;
  }
  const mitral::SurfaceCut& mesh = stitched.Mesh;

  // Points: the input's, then the inserted ones (their data interpolated along their edge).
  const vtkIdType total = static_cast<vtkIdType>(mesh.Nodes.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(total);
  for (vtkIdType p = 0; p < total; ++p)
  {
    points->SetPoint(p, mesh.Nodes[static_cast<std::size_t>(p)].data());
  }
  output->SetPoints(points);
  vtkPointData* outPD = output->GetPointData();
  for (const char* name : StitchArrays)
  {
    outPD->CopyFieldOff(name);
  }
  mitral::InterpolateCutPointData(inPD, mesh, outPD);
  auto anteriorOut = mitral::NewSetArray("NSET_STITCH_ANTERIOR", total);
  auto posteriorOut = mitral::NewSetArray("NSET_STITCH_POSTERIOR", total);
  for (int id : stitched.Placement.Anterior)
  {
    anteriorOut->SetValue(id, 1);
  }
  for (int id : stitched.Placement.Posterior)
  {
    posteriorOut->SetValue(id, 1);
  }
  outPD->AddArray(anteriorOut);
  outPD->AddArray(posteriorOut);
  outPD->AddArray(mitral::NewVectorArray("StitchDisplacement", stitched.Displacement));

  // Cells: the leaflet faces (split ones as triangles), then the other elements unchanged.
  const vtkIdType cells = static_cast<vtkIdType>(mesh.Kept.size() + otherCells.size());
  std::vector<vtkIdType> sources;
  sources.reserve(static_cast<std::size_t>(cells));
  output->Allocate(cells);
  for (const mitral::CutFace& face : mesh.Kept)
  {
    const vtkIdType parent = leafletCell[static_cast<std::size_t>(face.Parent)];
    ids->SetNumberOfIds(static_cast<vtkIdType>(face.Nodes.size()));
    std::copy(face.Nodes.begin(), face.Nodes.end(), ids->GetPointer(0));
    output->InsertNextCell(face.Original ? input->GetCellType(parent) : VTK_TRIANGLE, ids);
    sources.push_back(parent);
  }
  for (vtkIdType c : otherCells)
  {
    input->GetCellPoints(c, ids);
    output->InsertNextCell(input->GetCellType(c), ids);
    sources.push_back(c);
  }
  mitral::CopyTuples(inCD, sources, output->GetCellData());
  this->UpdateProgress(0.9);

  vtkFieldData* fieldData = output->GetFieldData();
  fieldData->ShallowCopy(input->GetFieldData());
  mitral::SetFieldValue(fieldData, "StitchWidth", stitched.Width);
  mitral::SetFieldValue(
    fieldData, "StitchPairCount", static_cast<double>(stitched.Placement.Anterior.size()));
  mitral::SetFieldValue(fieldData, "StitchPosition", stitched.Position);
  mitral::SetFieldValue(fieldData, "StitchFraction", stitched.Placement.Fraction);
  mitral::SetFieldValue(fieldData, "StitchArmLength", stitched.ArmLength);
  mitral::SetFieldValue(fieldData, "MinimumAngle", stitched.MinimumAngleAfter);
  for (const std::string& warning : stitched.Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  output->Squeeze();
  this->UpdateProgress(1.0);
  return 1;
}

void vtkEdgeToEdgeRepair::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Position: " << this->Position << " degrees\n";
  os << indent << "StitchPoint: " << this->StitchPoint[0] << " " << this->StitchPoint[1] << " "
     << this->StitchPoint[2] << "\n";
  os << indent << "UseStitchPoint: " << (this->UseStitchPoint ? "on" : "off") << "\n";
  os << indent << "StitchWidth: " << this->StitchWidth << " mm\n";
  os << indent << "Device: "
     << (this->Device == CUSTOM ? "Custom" : mitral::ClipDevices()[this->Device - 1].Name) << "\n";
}
