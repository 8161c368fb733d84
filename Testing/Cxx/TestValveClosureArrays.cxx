// SPDX-License-Identifier: BSD-3-Clause
// ValveClosure's pipeline conversions on hand-built values: the load steps as time steps and
// the step shown at a time, and one solved state of a two-triangle, one-chord model written as
// the closed valve (moved points, displacements, contact gap and coaptation, stresses, strains,
// chord forces, pressure, the input's arrays passed through) and as the measure table.
#include "TestHarness.h"
#include "ValveClosureArrays.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <vector>

using mitral::Point3;

namespace
{
void TestLoadSteps()
{
  const std::vector<double> times = mitral::LoadStepPressures(120.0, 20);
  CHECK(times.size() == 21);
  CHECK(times.front() == 0.0 && times[1] == 6.0 && times[10] == 60.0 && times.back() == 120.0);
  CHECK((mitral::LoadStepPressures(80.0, 0) == std::vector<double>{ 0.0, 80.0 }));
  CHECK((mitral::LoadStepPressures(90.0, 3) == std::vector<double>{ 0.0, 30.0, 60.0, 90.0 }));

  // The nearest step, never past the last state kept, 0 before the start.
  CHECK(mitral::LoadStepAt(59.0, 120.0, 20, 20) == 10); // 59 / 6 = 9.83
  CHECK(mitral::LoadStepAt(8.9, 120.0, 20, 20) == 1);   // 1.48
  CHECK(mitral::LoadStepAt(9.1, 120.0, 20, 20) == 2);   // 1.52
  CHECK(mitral::LoadStepAt(-5.0, 120.0, 20, 20) == 0);
  CHECK(mitral::LoadStepAt(1000.0, 120.0, 20, 20) == 20);
  CHECK(mitral::LoadStepAt(120.0, 120.0, 20, 7) == 7); // the solve stopped at step 7
}

void TestClosedValve()
{
  // Two triangles 1 mm apart, the upper one pushed down to 0.55 mm, and a chord off the leaflets.
  mitral::FEModel model;
  model.Nodes = { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 }, { 0, 0, 1 },
                  { 2, 0, 1 }, { 0, 2, 1 }, { 5, 5, 0 }, { 5, 5, 3 } };
  model.AddElement(mitral::ElementKind::Triangle, { 0, 1, 2 });
  model.AddElement(mitral::ElementKind::Triangle, { 3, 4, 5 });
  model.AddElement(mitral::ElementKind::Truss, { 6, 7 });

  vtkNew<vtkUnstructuredGrid> input;
  vtkNew<vtkPoints> points;
  for (const Point3& x : model.Nodes)
  {
    points->InsertNextPoint(x.data());
  }
  input->SetPoints(points);
  const vtkIdType first[3] = { 0, 1, 2 }, second[3] = { 3, 4, 5 }, chord[2] = { 6, 7 };
  input->InsertNextCell(VTK_TRIANGLE, 3, first);
  input->InsertNextCell(VTK_TRIANGLE, 3, second);
  input->InsertNextCell(VTK_LINE, 2, chord);
  vtkNew<vtkIntArray> annulus;
  annulus->SetName("NSET_ANNULUS");
  for (int i = 0; i < 8; ++i)
  {
    annulus->InsertNextValue(i < 3 ? 1 : 0);
  }
  input->GetPointData()->AddArray(annulus);
  vtkNew<vtkStringArray> note;
  note->SetName("ValveName");
  note->InsertNextValue("two triangles");
  input->GetFieldData()->AddArray(note);

  mitral::ClosureState state;
  state.Pressure = 60.0;
  state.Displacement.assign(8, Point3::Zero());
  for (int i = 3; i < 6; ++i)
  {
    state.Displacement[static_cast<std::size_t>(i)] = Point3(0.0, 0.0, -0.45);
  }
  state.Displacement[6] = state.Displacement[7] = Point3(1.0, 0.0, 0.0);
  state.MembraneStress = { 0.2, 0.35, 0.0 };
  state.MembraneStrain = { 0.1, 0.12, 0.0 };
  state.ChordForce = { 0.0, 0.0, 0.7 };
  state.ResidualNorm = 2e-4;
  mitral::ClosureResult result;
  result.Converged = true;
  result.PressureReached = 120.0;
  result.Iterations = 345;
  result.SolveTime = 1.5;

  vtkNew<vtkUnstructuredGrid> output;
  const mitral::ClosedValve valve = mitral::WriteClosedValve(input, model, state, 0.5, 0.1, output);

  CHECK(output->GetNumberOfPoints() == 8 && output->GetNumberOfCells() == 3);
  double x[3];
  output->GetPoint(4, x);
  CHECK_NEAR(x[0], 2.0, 1e-15);
  CHECK_NEAR(x[2], 0.55, 1e-15);
  output->GetPoint(7, x);
  CHECK(x[0] == 6.0 && x[1] == 5.0 && x[2] == 3.0);
  CHECK_NEAR(valve.Deformed.Nodes[5].z(), 0.55, 1e-15);
  CHECK(input->GetPoints()->GetPoint(4)[2] == 1.0); // the input is not moved

  vtkDataArray* displacement = output->GetPointData()->GetArray("Displacement");
  CHECK(displacement && displacement->GetNumberOfComponents() == 3);
  CHECK(displacement && displacement->GetComponent(3, 2) == -0.45 &&
        displacement->GetComponent(6, 0) == 1.0 && displacement->GetComponent(0, 2) == 0.0);

  // Every leaflet node is 0.55 mm from the other triangle: gap 0.55 - 0.5, coapted (<= 0.1);
  // the chord's nodes are off the leaflets: NaN, not coapted.
  vtkDataArray* gap = output->GetPointData()->GetArray("ContactGap");
  auto* coapted =
    vtkUnsignedCharArray::SafeDownCast(output->GetPointData()->GetAbstractArray("Coapted"));
  CHECK(gap && coapted && gap->GetNumberOfTuples() == 8 && coapted->GetNumberOfTuples() == 8);
  for (vtkIdType i = 0; gap && coapted && i < 8; ++i)
  {
    if (i < 6)
    {
      CHECK_NEAR(gap->GetComponent(i, 0), 0.05, 1e-12);
      CHECK(coapted->GetValue(i) == 1);
    }
    else
    {
      CHECK(std::isnan(gap->GetComponent(i, 0)));
      CHECK(coapted->GetValue(i) == 0);
    }
  }
  CHECK(std::isinf(valve.Contact.ContactGap[7])); // the map itself keeps +infinity

  vtkDataArray* stress = output->GetCellData()->GetArray("MembraneStress");
  vtkDataArray* strain = output->GetCellData()->GetArray("MembraneStrain");
  vtkDataArray* force = output->GetCellData()->GetArray("ChordForce");
  CHECK(stress && strain && force);
  CHECK(stress && stress->GetComponent(1, 0) == 0.35 && stress->GetComponent(2, 0) == 0.0);
  CHECK(strain && strain->GetComponent(0, 0) == 0.1);
  CHECK(force && force->GetComponent(2, 0) == 0.7 && force->GetComponent(0, 0) == 0.0);
  CHECK(valve.MaxMembraneStress == 0.35 && valve.MaxChordForce == 0.7);

  // The input's arrays pass through; the pressure joins its field data.
  CHECK(output->GetPointData()->GetArray("NSET_ANNULUS") != nullptr);
  CHECK(output->GetFieldData()->GetAbstractArray("ValveName") != nullptr);
  vtkDataArray* pressure = output->GetFieldData()->GetArray("Pressure");
  CHECK(pressure && pressure->GetComponent(0, 0) == 60.0);
  CHECK(input->GetFieldData()->GetArray("Pressure") == nullptr);

  // The table: the closure measures, then the solver's eight rows.
  vtkNew<vtkTable> table;
  mitral::FillClosureTable(valve, state, result, table);
  const std::size_t measures = mitral::MeasureClosure(valve.Deformed, valve.Contact).size();
  CHECK(static_cast<std::size_t>(table->GetNumberOfRows()) == measures + 8);
  auto* names = vtkStringArray::SafeDownCast(table->GetColumnByName("Measure"));
  auto* values = vtkDoubleArray::SafeDownCast(table->GetColumnByName("Value"));
  auto* units = vtkStringArray::SafeDownCast(table->GetColumnByName("Unit"));
  CHECK(names && values && units);
  const struct
  {
    const char* Name;
    double Value;
    const char* Unit;
  } expected[] = { { "MaxMembraneStress", 0.35, "MPa" }, { "MaxChordForce", 0.7, "N" },
                   { "Pressure", 60.0, "mmHg" },         { "Converged", 1.0, "" },
                   { "PressureReached", 120.0, "mmHg" }, { "Iterations", 345.0, "" },
                   { "ResidualNorm", 2e-4, "" },         { "SolveTime", 1.5, "s" } };
  for (std::size_t k = 0; names && values && units && k < 8; ++k)
  {
    const vtkIdType row = static_cast<vtkIdType>(measures + k);
    CHECK(names->GetValue(row) == expected[k].Name);
    CHECK(values->GetValue(row) == expected[k].Value);
    CHECK(units->GetValue(row) == expected[k].Unit);
  }
}
}

int main()
{
  TestLoadSteps();
  TestClosedValve();
  return mitraltest::Finish("TestValveClosureArrays");
}
