// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ValveClosureArrays.h
 * @brief vtkValveClosure's conversions between the pipeline and the closure solver: the load
 *        steps as pipeline time steps, one solved state as the closed valve's points and arrays,
 *        and its measures as the table.
 */
#ifndef MitralKit_ValveClosureArrays_h
#define MitralKit_ValveClosureArrays_h

#include "ClosureMeasures.h"
#include "ClosureSolver.h"

#include <cstddef>
#include <vector>

class vtkPointSet;
class vtkTable;
class vtkUnstructuredGrid;

namespace mitral
{
/// The pipeline time of each load step 0..@p steps: its pressure, @p peak × i / @p steps (mmHg).
std::vector<double> LoadStepPressures(double peak, int steps);

/// The state shown at pipeline time @p time: the load step whose pressure is nearest, at most
/// @p last (the last state kept; later steps show it), 0 for a negative time.
std::size_t LoadStepAt(double time, double peak, int steps, std::size_t last);

/// One state of the closure on the pipeline's side: the deformed model and its contact map,
/// the largest membrane stress and chord force.
struct ClosedValve
{
  FEModel Deformed;
  ClosureMap Contact;
  double MaxMembraneStress = 0.0; ///< MPa, 0 when no element is in tension
  double MaxChordForce = 0.0;     ///< N
};

/// Fills @p output with @p input (cells, arrays, field data) at @p state of the solve of
/// @p model: points moved, point arrays Displacement, ContactGap (NaN where no opposing
/// surface is within reach) and Coapted (MapContact with @p thickness and
/// @p coaptationTolerance), cell arrays MembraneStress, MembraneStrain and ChordForce, field
/// data Pressure.
ClosedValve WriteClosedValve(vtkPointSet* input,
                             const FEModel& model,
                             const ClosureState& state,
                             double thickness,
                             double coaptationTolerance,
                             vtkUnstructuredGrid* output);

/// Fills @p table with the closure measures of @p valve (MeasureClosure) and the solver's rows:
/// MaxMembraneStress, MaxChordForce, Pressure, Converged, PressureReached, Iterations,
/// ResidualNorm, SolveTime.
void FillClosureTable(const ClosedValve& valve,
                      const ClosureState& state,
                      const ClosureResult& result,
                      vtkTable* table);
}

#endif
