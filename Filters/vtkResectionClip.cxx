// SPDX-License-Identifier: BSD-3-Clause
#include "vtkResectionClip.h"

#include "MeshTransfer.h"
#include "MitralArrays.h"
#include "MitralParallel.h"
#include "Resection.h"

#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>

vtkStandardNewMacro(vtkResectionClip);

namespace
{
using mitral::Gathered;
using mitral::Point3;
const char* const SutureArrays[] = { "NSET_CUT_EDGE_1",
                                     "NSET_CUT_EDGE_2",
                                     "SutureDisplacement",
                                     "NSET_PLICATION",
                                     "PlicationDisplacement" };
}

vtkResectionClip::vtkResectionClip()
{
  this->SetNumberOfOutputPorts(2);
}

void vtkResectionClip::SetTechnique(int technique)
{
  if (technique != QUADRANGULAR && technique != TRIANGULAR)
  {
    vtkErrorMacro(<< "Technique " << technique
                  << " is not one of 0 (Quadrangular) and 1 (Triangular); it stays "
                  << this->Technique << ".");
    return;
  }
  if (technique != this->Technique)
  {
    this->Technique = technique;
    this->Modified();
  }
}

int vtkResectionClip::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

void vtkResectionClip::SetSegment(int segment)
{
  if (segment < CUSTOM || segment > SEGMENT_P3)
  {
    vtkErrorMacro(<< "Segment " << segment << " is neither 0 (custom box or planes) nor 1-6 (A1, "
                  << "A2, A3, P1, P2, P3); kept " << this->Segment << ".");
    return;
  }
  if (segment != this->Segment)
  {
    this->Segment = segment;
    this->Modified();
  }
}

int vtkResectionClip::RequestData(vtkInformation*,
                                  vtkInformationVector** inputVector,
                                  vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkUnstructuredGrid* removedOutput = vtkUnstructuredGrid::GetData(outputVector, 1);
  output->Initialize();
  removedOutput->Initialize();
  if (!input || input->GetNumberOfCells() == 0)
  {
    if (!mitral::RunsInParallel())
    {
      vtkErrorMacro(<< "Cannot resect: the input mesh has no elements.");
    }
    return 1;
  }
  const vtkIdType badPoint = mitral::FirstNonFinitePoint(input->GetPoints());
  if (badPoint >= 0)
  {
    const double* x = input->GetPoint(badPoint);
    vtkErrorMacro(<< "Cannot resect: node " << badPoint << " has a non-finite coordinate (" << x[0]
                  << ", " << x[1] << ", " << x[2] << ").");
    return 1;
  }
  // The mesh: shell (leaflet) elements, the rest (chordae and others), the sets the core reads.
  mitral::ShellSplit cells = mitral::SplitShells(input);
  mitral::ResectionInput mesh;
  mesh.Nodes = mitral::NodesOf(input);
  mesh.ShellConnectivity = std::move(cells.ShellConnectivity);
  mesh.ShellOffsets = std::move(cells.ShellOffsets);
  mesh.OtherConnectivity = std::move(cells.OtherConnectivity);
  mesh.OtherOffsets = std::move(cells.OtherOffsets);
  mesh.Annulus = mitral::PointSetValues(input, "NSET_ANNULUS");
  mesh.FreeEdge = mitral::PointSetValues(input, "NSET_FREE_EDGE");
  mesh.Papillary1 = mitral::PointSetValues(input, "NSET_PAPILLARY_1");
  mesh.Papillary2 = mitral::PointSetValues(input, "NSET_PAPILLARY_2");
  if (vtkDataArray* anterior = input->GetCellData()->GetArray("ELSET_ANTERIOR"))
  {
    for (const vtkIdType id : cells.ShellIds)
    {
      mesh.AnteriorShells.push_back(anterior->GetComponent(id, 0));
    }
  }
  mitral::ValveLandmarks landmarks;
  if (mitral::GetValveLandmarks(input->GetFieldData(), landmarks))
  {
    mesh.HasFrame = true;
    mesh.FrameOrigin = landmarks.Frame.Origin;
    mesh.FrameAxis = landmarks.Frame.Z();
  }
  // The commissures, where the annular plication's shares stop, and where a segment preset is
  // placed: the leaflet's own, else found from its annulus as ValveMetrics finds them.
  const mitral::ValveLandmarks valve = mitral::LandmarksOf(input);
  mesh.HasCommissures = true;
  mesh.Frame = valve.Frame;
  mesh.CommissureAngles = valve.CommissureAngles;

  // The region to remove, as half-spaces.
  mitral::ResectionOptions options;
  options.SnapFraction = this->SnapTolerance;
  options.Progress = [this](double fraction) { this->UpdateProgress(fraction); };
  const bool box = this->Technique == QUADRANGULAR;
  mitral::ResectionRegionRequest request;
  request.Shape = box ? mitral::ResectionShape::Quadrangular : mitral::ResectionShape::Triangular;
  request.UseSegment = this->Segment != CUSTOM;
  request.OnSegment = static_cast<mitral::Segment>(std::max(this->Segment - SEGMENT_A1, 0));
  request.SegmentWidth = this->SegmentWidth;
  request.BoxCenter = Point3(this->BoxCenter);
  request.BoxSize = Point3(this->BoxSize);
  request.BoxRotation = Point3(this->BoxRotation);
  request.Plane1Origin = Point3(this->Plane1Origin);
  request.Plane1Normal = Point3(this->Plane1Normal);
  request.Plane2Origin = Point3(this->Plane2Origin);
  request.Plane2Normal = Point3(this->Plane2Normal);
  std::string why;
  mitral::MakeResectionRegion(request,
                              mesh,
                              request.UseSegment ? valve : mitral::ValveLandmarks(),
                              options.Region,
                              options.Removable,
                              &why);
  if (options.Region.empty())
  {
    vtkErrorMacro(<< "Cannot resect: " << why << ".");
    return 1;
  }
  if (cells.ShellIds.empty())
  {
    vtkErrorMacro(<< "Cannot resect: the input has no shell (triangle or quad) elements.");
    return 1;
  }
  this->UpdateProgress(0.1);

  const mitral::ResectionResult result = mitral::Resect(mesh, options);
  const mitral::SurfaceCut& cut = result.Cut;
  if (result.Outcome == mitral::ResectionOutcome::NothingRemoved)
  {
    vtkWarningMacro(
      << "The resection region removes no tissue; the leaflet passes through unchanged "
         "and no cut sets are made. Move the "
      << (box ? "box" : "planes") << " onto the leaflet.");
    output->ShallowCopy(input);
    return 1;
  }
  if (result.Outcome != mitral::ResectionOutcome::Resected)
  {
    vtkErrorMacro(<< "The resection region removes the whole leaflet (" << cells.ShellIds.size()
                  << " elements); shrink the " << (box ? "box" : "wedge") << ".");
    return 1;
  }
  if (!result.Paired)
  {
    vtkWarningMacro(<< "No suture pairs: " << result.NoPairReason << ".");
  }
  // Point data over the input nodes and the nodes the cut made (the suture arrays are remade).
  vtkNew<vtkPointData> allPD;
  for (const char* name : SutureArrays)
  {
    allPD->CopyFieldOff(name);
  }
  mitral::InterpolateCutPointData(input->GetPointData(), cut, allPD);

  // Output 0: the kept nodes in their order, the kept shells, the kept other elements.
  vtkCellData* inCD = input->GetCellData();
  mitral::GridBuilder kept(cut.Nodes.size());
  kept.AddNodes(result.KeptNode);
  kept.AddFaces(cut.Kept, input, cells.ShellIds);
  for (int e : result.KeptOtherElements)
  {
    kept.AddCell(input, cells.OtherIds[static_cast<std::size_t>(e)]);
  }
  kept.Fill(output, cut.Nodes, allPD, inCD);
  vtkPointData* outPD = output->GetPointData();
  outPD->AddArray(mitral::NewSetArray("NSET_CUT_EDGE_1", Gathered(result.CutEdge1, kept.Nodes())));
  outPD->AddArray(mitral::NewSetArray("NSET_CUT_EDGE_2", Gathered(result.CutEdge2, kept.Nodes())));
  outPD->AddArray(mitral::NewVectorArray("SutureDisplacement",
                                         Gathered(result.SutureDisplacement, kept.Nodes())));
  outPD->AddArray(mitral::NewSetArray("NSET_PLICATION", Gathered(result.Plication, kept.Nodes())));
  outPD->AddArray(mitral::NewVectorArray("PlicationDisplacement",
                                         Gathered(result.PlicationDisplacement, kept.Nodes())));

  // Removed tissue (output 1), for display: its nodes in the order its faces meet them.
  mitral::GridBuilder removed(cut.Nodes.size());
  removed.AddFaces(cut.Removed, input, cells.ShellIds);
  removed.Fill(removedOutput, cut.Nodes, allPD, inCD);

  // Measures.
  vtkFieldData* fieldData = output->GetFieldData();
  fieldData->ShallowCopy(input->GetFieldData());
  for (const mitral::ValveMeasure& figure : mitral::ResectionFigures(result.Measures))
  {
    mitral::SetFieldValue(fieldData, figure.Name.c_str(), figure.Value);
  }
  if (result.Measures.Quality.MinimumAngle < 1.0)
  {
    vtkWarningMacro(<< "The cut left a degenerate element: the smallest angle of the repaired "
                       "leaflet is "
                    << result.Measures.Quality.MinimumAngle
                    << " degrees. A solver will reject it; move the cut off the commissure or "
                       "change SnapTolerance ("
                    << this->SnapTolerance << ").");
  }
  removedOutput->GetFieldData()->ShallowCopy(fieldData);
  if (result.Pieces > 1)
  {
    vtkWarningMacro(<< "The resection leaves the leaflet in " << result.Pieces
                    << " disconnected pieces.");
  }
  output->Squeeze();
  this->UpdateProgress(1.0);
  return 1;
}

void vtkResectionClip::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto print = [&](const char* name, const double v[3])
  { os << indent << name << ": " << v[0] << " " << v[1] << " " << v[2] << "\n"; };
  os << indent << "Technique: " << (this->Technique == QUADRANGULAR ? "Quadrangular" : "Triangular")
     << "\n";
  print("BoxCenter", this->BoxCenter);
  print("BoxSize", this->BoxSize);
  print("BoxRotation", this->BoxRotation);
  print("Plane1Origin", this->Plane1Origin);
  print("Plane1Normal", this->Plane1Normal);
  print("Plane2Origin", this->Plane2Origin);
  print("Plane2Normal", this->Plane2Normal);
  os << indent << "SnapTolerance: " << this->SnapTolerance << "\n";
  static const char* const segments[] = { "custom", "A1", "A2", "A3", "P1", "P2", "P3" };
  os << indent << "Segment: " << segments[this->Segment] << "\n";
  os << indent << "SegmentWidth: " << this->SegmentWidth << " mm\n";
}
