// SPDX-License-Identifier: BSD-3-Clause
// Helpers for the filter tests: capture error and warning messages, read sample clouds.
#ifndef MitralKit_FilterTestUtilities_h
#define MitralKit_FilterTestUtilities_h

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "vtkStaticCellLocator.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace mitraltest
{
/// The points of @p cloud moved rigidly by @p pose (a cloud's points only, as a tracer gives it).
inline vtkSmartPointer<vtkPolyData> MovedCloud(vtkPolyData* cloud, const Eigen::Isometry3d& pose)
{
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (vtkIdType k = 0; k < cloud->GetNumberOfPoints(); ++k)
  {
    Eigen::Vector3d p;
    cloud->GetPoint(k, p.data());
    const Eigen::Vector3d q = pose * p;
    points->InsertNextPoint(q.data());
  }
  moved->SetPoints(points);
  return moved;
}

/// Records the errors and warnings an observed object emits (instead of printing them), each
/// kind appended in order.
class MessageCatcher : public vtkCommand
{
public:
  static MessageCatcher* New() { return new MessageCatcher; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    (event == vtkCommand::ErrorEvent ? this->Error : this->Warning) += text;
  }
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  void Clear()
  {
    this->Error.clear();
    this->Warning.clear();
  }
  bool ErrorHas(const std::string& text) const
  {
    return this->Error.find(text) != std::string::npos;
  }
  bool WarningHas(const std::string& text) const
  {
    return this->Warning.find(text) != std::string::npos;
  }
  std::string Error;
  std::string Warning;
};

/// Reads an `x,y,z` CSV into a vtkPolyData of points (no cells), in file order.
inline vtkSmartPointer<vtkPolyData> ReadCloudCsv(const std::string& path)
{
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  std::ifstream in(path);
  std::string line;
  std::getline(in, line); // header
  while (std::getline(in, line))
  {
    if (line.empty())
    {
      continue;
    }
    for (char& ch : line)
    {
      ch = ch == ',' ? ' ' : ch;
    }
    std::istringstream fields(line);
    double x[3];
    fields >> x[0] >> x[1] >> x[2];
    points->InsertNextPoint(x);
  }
  cloud->SetPoints(points);
  return cloud;
}

/// Number of tuples equal to 1 in a set array (0 when the array is missing).
inline long CountMembers(vtkDataSetAttributes* attributes, const char* name)
{
  vtkDataArray* array = attributes->GetArray(name);
  long count = 0;
  for (vtkIdType k = 0; array && k < array->GetNumberOfTuples(); ++k)
  {
    count += array->GetComponent(k, 0) == 1.0;
  }
  return array ? count : -1;
}

/// Largest distance from the points of @p from to the surface @p to.
inline double WorstDistance(vtkDataSet* from, vtkDataSet* to)
{
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(to);
  locator->BuildLocator();
  double worst = 0.0;
  for (vtkIdType k = 0; k < from->GetNumberOfPoints(); ++k)
  {
    double closest[3];
    double distance2 = 0.0;
    vtkIdType cell = -1;
    int sub = 0;
    locator->FindClosestPoint(from->GetPoint(k), closest, cell, sub, distance2);
    worst = std::max(worst, std::sqrt(distance2));
  }
  return worst;
}

inline double FieldValue(vtkDataSet* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetComponent(0, 0) : -1.0;
}
}

#endif
