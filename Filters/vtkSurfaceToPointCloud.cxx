// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfaceToPointCloud.h"

#include "MitralParallel.h"
#include "SurfaceColumns.h"

#include "vtkCellArray.h"
#include "vtkGeometryFilter.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"

#include <cctype>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSurfaceToPointCloud);

namespace
{
/// Appends the triangles of @p input (polygons and strips; an unstructured grid's outer surface)
/// to @p surface.
void AddTriangles(vtkDataObject* input, mitral::TriangleSurface& surface)
{
  vtkSmartPointer<vtkPolyData> poly = vtkPolyData::SafeDownCast(input);
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(input))
  {
    vtkNew<vtkGeometryFilter> extract;
    extract->SetInputData(grid);
    extract->Update();
    poly = extract->GetOutput();
  }
  if (!poly || poly->GetNumberOfPolys() + poly->GetNumberOfStrips() == 0)
  {
    return;
  }
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(poly);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  vtkPolyData* triangles = triangulate->GetOutput();
  const int offset = static_cast<int>(surface.Nodes.size());
  for (vtkIdType k = 0; k < triangles->GetNumberOfPoints(); ++k)
  {
    double x[3];
    triangles->GetPoint(k, x);
    surface.Nodes.emplace_back(x[0], x[1], x[2]);
  }
  vtkCellArray* polys = triangles->GetPolys();
  vtkNew<vtkIdList> ids;
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    if (ids->GetNumberOfIds() == 3)
    {
      surface.Triangles.push_back({ offset + static_cast<int>(ids->GetId(0)),
                                    offset + static_cast<int>(ids->GetId(1)),
                                    offset + static_cast<int>(ids->GetId(2)) });
    }
  }
}

/// The annulus points in order: along the polyline with the most points, or the points as
/// stored when there is no line.
std::vector<mitral::Point3> AnnulusPoints(vtkPointSet* curve)
{
  std::vector<mitral::Point3> points;
  vtkNew<vtkIdList> order;
  if (auto* poly = vtkPolyData::SafeDownCast(curve))
  {
    vtkCellArray* lines = poly->GetLines();
    vtkNew<vtkIdList> ids;
    for (lines->InitTraversal(); lines->GetNextCell(ids);)
    {
      if (ids->GetNumberOfIds() > order->GetNumberOfIds())
      {
        order->DeepCopy(ids);
      }
    }
  }
  if (order->GetNumberOfIds() < 2)
  {
    order->SetNumberOfIds(curve->GetNumberOfPoints());
    for (vtkIdType k = 0; k < curve->GetNumberOfPoints(); ++k)
    {
      order->SetId(k, k);
    }
  }
  for (vtkIdType k = 0; k < order->GetNumberOfIds(); ++k)
  {
    double x[3];
    curve->GetPoint(order->GetId(k), x);
    points.emplace_back(x[0], x[1], x[2]);
  }
  return points;
}

/// Number of distinct consecutive points (what the annulus really has).
std::size_t DistinctPoints(const std::vector<mitral::Point3>& points)
{
  std::size_t count = 0;
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    count += (k == 0 || points[k] != points[k - 1]) ? 1 : 0;
  }
  if (count > 1 && points.front() == points.back())
  {
    --count; // a closed polyline repeats its first point
  }
  return count;
}
}

vtkSurfaceToPointCloud::vtkSurfaceToPointCloud()
{
  this->SetNumberOfInputPorts(2);
}

int vtkSurfaceToPointCloud::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  if (port == 0)
  {
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  }
  else
  {
    // Optional for the pipeline, so that a missing annulus gets this filter's own message.
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkSurfaceToPointCloud::RequestData(vtkInformation*,
                                        vtkInformationVector** inputVector,
                                        vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();

  mitral::TriangleSurface surface;
  vtkIdType inputPoints = 0;
  vtkIdType inputCells = 0;
  const int surfaces = inputVector[0]->GetNumberOfInformationObjects();
  for (int k = 0; k < surfaces; ++k)
  {
    if (auto* data = vtkDataSet::GetData(inputVector[0], k))
    {
      inputPoints += data->GetNumberOfPoints();
      inputCells += data->GetNumberOfCells();
      AddTriangles(data, surface);
    }
  }
  if (surface.Triangles.empty())
  {
    if (inputPoints == 0 && mitral::RunsInParallel())
    {
      return 1; // this rank holds no piece of the surface
    }
    vtkErrorMacro(<< "The leaflet surface is empty: its " << surfaces << " input(s) hold "
                  << inputPoints << " points and " << inputCells
                  << " cells but no triangles or polygons.");
    return 1;
  }
  vtkPointSet* curve = inputVector[1]->GetNumberOfInformationObjects() > 0
                         ? vtkPointSet::GetData(inputVector[1], 0)
                         : nullptr;
  if (!curve)
  {
    vtkErrorMacro(<< "No annulus curve: connect the annulus (a curve or ordered points, e.g. a "
                     "Slicer markups curve) to input port 1, Annulus.");
    return 1;
  }
  const std::vector<mitral::Point3> annulus = AnnulusPoints(curve);
  if (DistinctPoints(annulus) < 3)
  {
    vtkErrorMacro(<< "The annulus curve has " << DistinctPoints(annulus)
                  << " distinct points; at least 3 are needed.");
    return 1;
  }
  this->UpdateProgress(0.05);

  mitral::SurfaceColumnsOptions options;
  options.Columns = this->CircumferentialPoints;
  options.Rows = this->RadialPoints;
  options.AnnulusTolerance = this->AnnulusTolerance;
  mitral::SurfaceColumns columns;
  std::string error;
  auto progress = [this](double fraction) { this->UpdateProgress(0.05 + 0.9 * fraction); };
  if (!mitral::ComputeSurfaceColumns(surface, annulus, options, columns, &error, progress))
  {
    vtkErrorMacro(<< "Cannot make the point cloud: " << error << ".");
    return 1;
  }
  for (std::string warning : columns.Warnings)
  {
    warning[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(warning[0])));
    vtkWarningMacro(<< warning << ".");
  }

  const vtkIdType count = static_cast<vtkIdType>(columns.Points.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(count);
  vtkNew<vtkCellArray> vertices;
  vertices->AllocateExact(count, count);
  for (vtkIdType k = 0; k < count; ++k)
  {
    points->SetPoint(k, columns.Points[static_cast<std::size_t>(k)].data());
    vertices->InsertNextCell(1, &k);
  }
  output->SetPoints(points);
  output->SetVerts(vertices);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSurfaceToPointCloud::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CircumferentialPoints: " << this->CircumferentialPoints << "\n";
  os << indent << "RadialPoints: " << this->RadialPoints << "\n";
  os << indent << "AnnulusTolerance: " << this->AnnulusTolerance << "\n";
}
