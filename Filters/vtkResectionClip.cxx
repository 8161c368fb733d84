// SPDX-License-Identifier: BSD-3-Clause
#include "vtkResectionClip.h"

#include "MitralArrays.h"
#include "MitralParallel.h"
#include "Resection.h"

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
#include "vtkUnstructuredGrid.h"

#include <algorithm>

vtkStandardNewMacro(vtkResectionClip);

namespace
{
using mitral::Point3;
const char* const SutureArrays[] = { "NSET_CUT_EDGE_1", "NSET_CUT_EDGE_2", "SutureDisplacement" };

Point3 ToPoint(const double p[3])
{
  return { p[0], p[1], p[2] };
}

/// Point data over the input nodes and the nodes the cut made: copies the input's tuples and
/// gives each new node the value mitral::ValueAtCutNode takes from its edge's ends.
void BuildAllPointData(vtkPointData* in, const mitral::SurfaceCut& cut, vtkPointData* all)
{
  for (const char* name : SutureArrays)
  {
    all->CopyFieldOff(name);
  }
  all->CopyAllocate(in, static_cast<vtkIdType>(cut.Nodes.size()));
  for (vtkIdType p = 0; p < cut.InputNodeCount; ++p)
  {
    all->CopyData(in, p, p);
  }
  for (std::size_t k = 0; k < cut.NewNodes.size(); ++k)
  {
    const mitral::EdgePoint& e = cut.NewNodes[k];
    const vtkIdType id = cut.InputNodeCount + static_cast<vtkIdType>(k);
    for (int a = 0; a < all->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* array = all->GetArray(a);
      if (!array)
      {
        continue;
      }
      const bool isSet = array->GetName() && std::string(array->GetName()).rfind("NSET_", 0) == 0;
      array->InsertTuple(id, array->GetTuple(e.A)); // grows the array to this node
      for (int c = 0; c < array->GetNumberOfComponents(); ++c)
      {
        array->SetComponent(id,
                            c,
                            mitral::ValueAtCutNode(
                              e, array->GetComponent(e.A, c), array->GetComponent(e.B, c), isSet));
      }
    }
  }
}

/// Membership values of node set @p name over the nodes of @p input; empty when absent.
std::vector<double> SetValues(vtkPointSet* input, const char* name)
{
  vtkDataArray* set = input->GetPointData()->GetArray(name);
  std::vector<double> values;
  for (vtkIdType p = 0; set && p < input->GetNumberOfPoints(); ++p)
  {
    values.push_back(set->GetComponent(p, 0));
  }
  return values;
}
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
  mitral::ResectionInput mesh;
  std::vector<vtkIdType> cells[2]; // input ids of the shell and of the other elements
  vtkNew<vtkIdList> ids;
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    mesh.Nodes.push_back(ToPoint(input->GetPoint(p)));
  }
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const int type = input->GetCellType(c);
    const bool shell = type == VTK_TRIANGLE || type == VTK_QUAD || type == VTK_POLYGON;
    std::vector<int>& connectivity = shell ? mesh.ShellConnectivity : mesh.OtherConnectivity;
    input->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      connectivity.push_back(static_cast<int>(ids->GetId(k)));
    }
    (shell ? mesh.ShellOffsets : mesh.OtherOffsets)
      .push_back(static_cast<int>(connectivity.size()));
    cells[shell ? 0 : 1].push_back(c);
  }
  mesh.Annulus = SetValues(input, "NSET_ANNULUS");
  mesh.FreeEdge = SetValues(input, "NSET_FREE_EDGE");
  mesh.Papillary1 = SetValues(input, "NSET_PAPILLARY_1");
  mesh.Papillary2 = SetValues(input, "NSET_PAPILLARY_2");
  mitral::ValveLandmarks landmarks;
  if (mitral::GetValveLandmarks(input->GetFieldData(), landmarks))
  {
    mesh.HasFrame = true;
    mesh.FrameOrigin = landmarks.Frame.Origin;
    mesh.FrameAxis = landmarks.Frame.Z();
  }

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
  request.BoxCenter = ToPoint(this->BoxCenter);
  request.BoxSize = ToPoint(this->BoxSize);
  request.BoxRotation = ToPoint(this->BoxRotation);
  request.Plane1Origin = ToPoint(this->Plane1Origin);
  request.Plane1Normal = ToPoint(this->Plane1Normal);
  request.Plane2Origin = ToPoint(this->Plane2Origin);
  request.Plane2Normal = ToPoint(this->Plane2Normal);
  std::string why;
  mitral::MakeResectionRegion(request,
                              mesh,
                              request.UseSegment ? mitral::LandmarksOf(input)
                                                 : mitral::ValveLandmarks(),
                              options.Region,
                              &why);
  if (options.Region.empty())
  {
    vtkErrorMacro(<< "Cannot resect: " << why << ".");
    return 1;
  }
  if (cells[0].empty())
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
    vtkErrorMacro(<< "The resection region removes the whole leaflet (" << cells[0].size()
                  << " elements); shrink the " << (box ? "box" : "wedge") << ".");
    return 1;
  }
  if (!result.Paired)
  {
    vtkWarningMacro(<< "No suture pairs: " << result.NoPairReason << ".");
  }
  vtkNew<vtkPointData> allPD;
  BuildAllPointData(input->GetPointData(), cut, allPD);

  // Output 0: the kept nodes in their order, the kept shells, the kept other elements.
  std::vector<vtkIdType> outId(cut.Nodes.size(), -1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(allPD, static_cast<vtkIdType>(cut.Nodes.size()));
  for (std::size_t p = 0; p < cut.Nodes.size(); ++p)
  {
    if (result.KeptNode[p])
    {
      outId[p] = points->InsertNextPoint(cut.Nodes[p].data());
      outPD->CopyData(allPD, static_cast<vtkIdType>(p), outId[p]);
    }
  }
  output->SetPoints(points);
  vtkCellData* inCD = input->GetCellData();
  auto copyFaces = [&](const std::vector<mitral::CutFace>& faces,
                       vtkUnstructuredGrid* to,
                       std::vector<vtkIdType>& toId,
                       vtkPoints* toPoints,
                       vtkPointData* toPD)
  {
    vtkNew<vtkIdList> corners;
    for (const mitral::CutFace& face : faces)
    {
      corners->SetNumberOfIds(static_cast<vtkIdType>(face.Nodes.size()));
      for (std::size_t k = 0; k < face.Nodes.size(); ++k)
      {
        vtkIdType& id = toId[static_cast<std::size_t>(face.Nodes[k])];
        if (id < 0) // a node of the removed tissue, met for the first time
        {
          id = toPoints->InsertNextPoint(cut.Nodes[static_cast<std::size_t>(face.Nodes[k])].data());
          toPD->CopyData(allPD, face.Nodes[k], id);
        }
        corners->SetId(static_cast<vtkIdType>(k), id);
      }
      const vtkIdType parent = cells[0][static_cast<std::size_t>(face.Parent)];
      const int type = face.Original ? input->GetCellType(parent) : VTK_TRIANGLE;
      to->GetCellData()->CopyData(inCD, parent, to->InsertNextCell(type, corners));
    }
  };
  const auto outCells = static_cast<vtkIdType>(cut.Kept.size() + result.KeptOtherElements.size());
  output->GetCellData()->CopyAllocate(inCD, outCells);
  output->Allocate(outCells);
  copyFaces(cut.Kept, output, outId, points, outPD);
  for (int e : result.KeptOtherElements)
  {
    const vtkIdType c = cells[1][static_cast<std::size_t>(e)];
    input->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      ids->SetId(k, outId[static_cast<std::size_t>(ids->GetId(k))]);
    }
    output->GetCellData()->CopyData(inCD, c, output->InsertNextCell(input->GetCellType(c), ids));
  }

  // Suture sets and displacements.
  const vtkIdType outPoints = points->GetNumberOfPoints();
  auto edge1 = mitral::NewSetArray("NSET_CUT_EDGE_1", outPoints);
  auto edge2 = mitral::NewSetArray("NSET_CUT_EDGE_2", outPoints);
  vtkNew<vtkDoubleArray> displacement;
  displacement->SetName("SutureDisplacement");
  displacement->SetNumberOfComponents(3);
  displacement->SetNumberOfTuples(outPoints);
  for (std::size_t p = 0; p < cut.Nodes.size(); ++p)
  {
    if (outId[p] >= 0)
    {
      edge1->SetValue(outId[p], static_cast<unsigned char>(result.CutEdge1[p]));
      edge2->SetValue(outId[p], static_cast<unsigned char>(result.CutEdge2[p]));
      displacement->SetTypedTuple(outId[p], result.SutureDisplacement[p].data());
    }
  }
  outPD->AddArray(edge1);
  outPD->AddArray(edge2);
  outPD->AddArray(displacement);

  // Removed tissue (output 1), for display.
  std::vector<vtkIdType> removedId(cut.Nodes.size(), -1);
  vtkNew<vtkPoints> removedPoints;
  removedPoints->SetDataTypeToDouble();
  removedOutput->GetPointData()->CopyAllocate(allPD);
  removedOutput->SetPoints(removedPoints);
  removedOutput->Allocate(static_cast<vtkIdType>(cut.Removed.size()));
  removedOutput->GetCellData()->CopyAllocate(inCD, static_cast<vtkIdType>(cut.Removed.size()));
  copyFaces(cut.Removed, removedOutput, removedId, removedPoints, removedOutput->GetPointData());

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
