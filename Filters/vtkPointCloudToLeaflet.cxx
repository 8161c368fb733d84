// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPointCloudToLeaflet.h"

#include "LeafletBuilder.h"
#include "MitralArrays.h"
#include "MitralParallel.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <string>
#include <vector>

vtkStandardNewMacro(vtkPointCloudToLeaflet);

vtkPointCloudToLeaflet::vtkPointCloudToLeaflet() = default;

void vtkPointCloudToLeaflet::SetElementType(int type)
{
  if (type != TRIANGLE && type != QUAD)
  {
    vtkErrorMacro(<< "ElementType " << type << " is not one of 0 (Triangle) and 1 (Quad); it stays "
                  << this->ElementType << ".");
    return;
  }
  if (type != this->ElementType)
  {
    this->ElementType = type;
    this->Modified();
  }
}

void vtkPointCloudToLeaflet::SetNodePlacement(int placement)
{
  if (placement != GRADED && placement != TRACED_POINTS)
  {
    vtkErrorMacro(<< "NodePlacement " << placement
                  << " is not one of 0 (Graded) and 1 (TracedPoints); it stays "
                  << this->NodePlacement << ".");
    return;
  }
  if (placement != this->NodePlacement)
  {
    this->NodePlacement = placement;
    this->Modified();
  }
}

int vtkPointCloudToLeaflet::FillInputPortInformation(int, vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  return 1;
}

int vtkPointCloudToLeaflet::RequestData(vtkInformation*,
                                        vtkInformationVector** inputVector,
                                        vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->Initialize();

  std::vector<mitral::Point3> points;
  std::string error;
  if (!mitral::ReadCloudPoints(input, points, error))
  {
    vtkErrorMacro(<< "Cannot build a leaflet: " << error << ".");
    return 1;
  }
  if (points.empty() && mitral::RunsInParallel())
  {
    return 1; // this rank holds no piece of the cloud
  }
  mitral::LeafletParameters parameters;
  parameters.CircumferentialResolution = this->CircumferentialResolution;
  parameters.RadialResolution = this->RadialResolution;
  parameters.Shape =
    this->ElementType == QUAD ? mitral::ElementShape::Quad : mitral::ElementShape::Triangle;
  parameters.Surface.Smoothing = this->Smoothing;
  parameters.Surface.Placement = this->NodePlacement == TRACED_POINTS
    ? mitral::NodePlacement::TracedPoints
    : mitral::NodePlacement::Graded;
  parameters.DetectCommissures = this->CommissureDetection;
  parameters.AnteriorArc = this->AnteriorArc;
  mitral::Leaflet leaflet;
  auto progress = [this](double fraction) { this->UpdateProgress(0.8 * fraction); };
  if (!mitral::BuildLeafletFromPoints(
        std::move(points), this->CircumferentialPoints, parameters, leaflet, &error, progress))
  {
    vtkErrorMacro(<< error);
    return 1;
  }
  const mitral::CloudShape& shape = leaflet.Shape;
  if (shape.Columns > 0)
  {
    vtkDebugMacro(<< "CircumferentialPoints Auto: the cloud of " << shape.Columns * shape.Rows
                  << " points is " << shape.Columns << " columns x " << shape.Rows
                  << " rows (between-column jumps at least " << shape.JumpRatio
                  << " times the longest step inside a column).");
  }
  for (const std::string& warning : leaflet.Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  const mitral::LeafletMesh& mesh = leaflet.Mesh;
  const mitral::LeafletGrid& g = mesh.Grid;

  // Nodes and node sets.
  const vtkIdType nodeCount = static_cast<vtkIdType>(g.Nodes.size());
  vtkNew<vtkPoints> nodes;
  nodes->SetDataTypeToDouble();
  nodes->SetNumberOfPoints(nodeCount);
  std::vector<char> annulus(g.Nodes.size()), freeEdge(g.Nodes.size());
  for (vtkIdType id = 0; id < nodeCount; ++id)
  {
    nodes->SetPoint(id, g.Nodes[static_cast<std::size_t>(id)].data());
    annulus[static_cast<std::size_t>(id)] = mesh.IsAnnulusNode(static_cast<int>(id));
    freeEdge[static_cast<std::size_t>(id)] = mesh.IsFreeEdgeNode(static_cast<int>(id));
  }
  output->SetPoints(nodes);
  output->GetPointData()->AddArray(mitral::NewSetArray("NSET_ANNULUS", annulus));
  output->GetPointData()->AddArray(mitral::NewSetArray("NSET_FREE_EDGE", freeEdge));
  this->UpdateProgress(0.85);

  // Elements.
  const int n = mesh.NodesPerElement;
  const vtkIdType elementCount = mesh.GetNumberOfElements();
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(elementCount + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(mesh.Connectivity.size()));
  for (vtkIdType e = 0; e <= elementCount; ++e)
  {
    offsets->SetValue(e, e * n);
  }
  for (std::size_t k = 0; k < mesh.Connectivity.size(); ++k)
  {
    connectivity->SetValue(static_cast<vtkIdType>(k), mesh.Connectivity[k]);
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  output->SetCells(n == 3 ? VTK_TRIANGLE : VTK_QUAD, cells);

  // Element sets and material axes.
  vtkCellData* cellData = output->GetCellData();
  auto anterior = mitral::NewSetArray("ELSET_ANTERIOR", elementCount);
  auto posterior = mitral::NewSetArray("ELSET_POSTERIOR", elementCount);
  vtkSmartPointer<vtkUnsignedCharArray> segments[mitral::SegmentCount];
  for (int s = 0; s < mitral::SegmentCount; ++s)
  {
    segments[s] = mitral::NewSetArray(
      std::string("ELSET_") + mitral::SegmentName(static_cast<mitral::Segment>(s)), elementCount);
  }
  for (vtkIdType e = 0; e < elementCount; ++e)
  {
    const mitral::Segment segment = mesh.Segments[static_cast<std::size_t>(e)];
    (mitral::IsAnterior(segment) ? anterior : posterior)->SetValue(e, 1);
    segments[static_cast<int>(segment)]->SetValue(e, 1);
  }
  cellData->AddArray(anterior);
  cellData->AddArray(posterior);
  for (const auto& segment : segments)
  {
    cellData->AddArray(segment);
  }
  cellData->AddArray(mitral::NewVectorArray("FiberDirection", mesh.FiberDirection));
  cellData->AddArray(mitral::NewVectorArray("CrossFiberDirection", mesh.CrossFiberDirection));

  // Frame, landmarks and measures.
  const mitral::LeafletMeasures& measures = leaflet.Measures;
  vtkFieldData* fieldData = output->GetFieldData();
  mitral::SetValveLandmarks(fieldData, leaflet.Landmarks);
  if (shape.Columns > 0)
  {
    mitral::SetFieldValue(fieldData, "InferredColumns", shape.Columns);
    mitral::SetFieldValue(fieldData, "InferredRows", shape.Rows);
    mitral::SetFieldValue(fieldData, "ColumnJumpRatio", shape.JumpRatio);
  }
  mitral::SetFieldValue(fieldData, "TraceResidual", leaflet.TraceResidual);
  mitral::SetFieldValue(fieldData, "TraceNoise", leaflet.TraceNoise.Noise);
  mitral::SetFieldValue(fieldData, "AnnulusPerimeter", measures.AnnulusPerimeter);
  mitral::SetFieldValue(fieldData, "FreeEdgePerimeter", measures.FreeEdgePerimeter);
  mitral::SetFieldValue(fieldData, "LeafletArea", measures.Area);
  mitral::SetFieldValue(fieldData, "MinimumAngle", leaflet.Quality.MinimumAngle);
  mitral::SetFieldValue(fieldData, "MaximumAspectRatio", leaflet.Quality.MaximumAspectRatio);
  output->Squeeze();
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPointCloudToLeaflet::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CircumferentialPoints: " << this->CircumferentialPoints
     << (this->CircumferentialPoints == AUTO ? " (Auto)" : "") << "\n";
  os << indent << "CircumferentialResolution: " << this->CircumferentialResolution << "\n";
  os << indent << "RadialResolution: " << this->RadialResolution << "\n";
  os << indent << "ElementType: " << (this->ElementType == QUAD ? "Quad" : "Triangle") << "\n";
  os << indent << "AnteriorArc: " << this->AnteriorArc << "\n";
  os << indent << "CommissureDetection: " << this->CommissureDetection << "\n";
  os << indent << "Smoothing: " << this->Smoothing << "\n";
  os << indent << "NodePlacement: " << (this->NodePlacement == TRACED_POINTS ? "TracedPoints" : "Graded")
     << "\n";
}
