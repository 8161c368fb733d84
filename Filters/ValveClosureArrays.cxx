// SPDX-License-Identifier: BSD-3-Clause
#include "ValveClosureArrays.h"

#include "MitralArrays.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>

namespace
{
vtkSmartPointer<vtkDoubleArray> NewArray(const char* name, int components, vtkIdType tuples)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}
}

namespace mitral
{
std::vector<double> LoadStepPressures(double peak, int steps)
{
  steps = std::max(steps, 1);
  std::vector<double> times(static_cast<std::size_t>(steps) + 1);
  for (int i = 0; i <= steps; ++i)
  {
    times[static_cast<std::size_t>(i)] = peak * i / steps;
  }
  return times;
}

std::size_t LoadStepAt(double time, double peak, int steps, std::size_t last)
{
  const double increment = peak / steps;
  const long wanted = std::lround(std::max(0.0, time) / increment);
  return std::min(last, static_cast<std::size_t>(std::max(0L, wanted)));
}

ClosedValve WriteClosedValve(vtkPointSet* input,
                             const FEModel& model,
                             const ClosureState& state,
                             double thickness,
                             double coaptationTolerance,
                             vtkUnstructuredGrid* output)
{
  ClosedValve valve;
  output->ShallowCopy(input);
  const vtkIdType pointCount = input->GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(pointCount);
  valve.Deformed = model;
  auto displacement = NewArray("Displacement", 3, pointCount);
  for (vtkIdType i = 0; i < pointCount; ++i)
  {
    const Point3& u = state.Displacement[static_cast<std::size_t>(i)];
    const Point3 x = model.Nodes[static_cast<std::size_t>(i)] + u;
    valve.Deformed.Nodes[static_cast<std::size_t>(i)] = x;
    points->SetPoint(i, x.data());
    displacement->SetTuple(i, u.data());
  }
  output->SetPoints(points);
  output->GetPointData()->AddArray(displacement);

  valve.Contact = MapContact(valve.Deformed, thickness, coaptationTolerance);
  auto gap = NewArray("ContactGap", 1, pointCount);
  vtkNew<vtkUnsignedCharArray> coapted;
  coapted->SetName("Coapted");
  coapted->SetNumberOfTuples(pointCount);
  for (vtkIdType i = 0; i < pointCount; ++i)
  {
    // No opposing surface within reach (or not a leaflet node): NaN, not a number that could
    // be taken for a gap.
    const double g = valve.Contact.ContactGap[static_cast<std::size_t>(i)];
    gap->SetValue(i, std::isfinite(g) ? g : std::nan(""));
    coapted->SetValue(i, valve.Contact.Coapted[static_cast<std::size_t>(i)]);
  }
  output->GetPointData()->AddArray(gap);
  output->GetPointData()->AddArray(coapted);

  const vtkIdType cellCount = input->GetNumberOfCells();
  auto stress = NewArray("MembraneStress", 1, cellCount);
  auto strain = NewArray("MembraneStrain", 1, cellCount);
  auto force = NewArray("ChordForce", 1, cellCount);
  for (vtkIdType e = 0; e < cellCount; ++e)
  {
    const std::size_t k = static_cast<std::size_t>(e);
    stress->SetValue(e, state.MembraneStress[k]);
    strain->SetValue(e, state.MembraneStrain[k]);
    force->SetValue(e, state.ChordForce[k]);
    valve.MaxMembraneStress = std::max(valve.MaxMembraneStress, state.MembraneStress[k]);
    valve.MaxChordForce = std::max(valve.MaxChordForce, state.ChordForce[k]);
  }
  output->GetCellData()->AddArray(stress);
  output->GetCellData()->AddArray(strain);
  output->GetCellData()->AddArray(force);

  vtkNew<vtkDoubleArray> pressure;
  pressure->SetName("Pressure");
  pressure->InsertNextValue(state.Pressure);
  vtkNew<vtkFieldData> fields;
  fields->ShallowCopy(input->GetFieldData());
  fields->AddArray(pressure);
  output->SetFieldData(fields);
  return valve;
}

void FillClosureTable(const ClosedValve& valve,
                      const ClosureState& state,
                      const ClosureResult& result,
                      vtkTable* table)
{
  std::vector<ValveMeasure> rows = MeasureClosure(valve.Deformed, valve.Contact);
  rows.insert(rows.end(),
              { { "MaxMembraneStress", valve.MaxMembraneStress, "MPa" },
                { "MaxChordForce", valve.MaxChordForce, "N" },
                { "Pressure", state.Pressure, "mmHg" },
                { "Converged", result.Converged ? 1.0 : 0.0, "" },
                { "PressureReached", result.PressureReached, "mmHg" },
                { "Iterations", static_cast<double>(result.Iterations), "" },
                { "ResidualNorm", state.ResidualNorm, "" },
                { "SolveTime", result.SolveTime, "s" } });
  FillMeasureTable(table, rows);
}
}
