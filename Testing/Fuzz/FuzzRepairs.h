// SPDX-License-Identifier: BSD-3-Clause
// The fuzz target's later steps, on the FE model the chain made: the closure solve and its
// measures, and the Slicer import (the leaflet surface and its annulus turned back into an
// ordered cloud). The input's last byte chooses them (see README.md):
//   bit 0 closure   1 Yeoh law   2 traced chordae   3 no tension field   4 options from the input
//   bit 5 surface import
// Each step must either refuse with a message or return finite results of the documented size.
#ifndef MitralKit_FuzzRepairs_h
#define MitralKit_FuzzRepairs_h

#include "ClosureMeasures.h"
#include "ClosureSolver.h"
#include "FEModel.h"
#include "SurfaceColumns.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace fuzzrepairs
{
constexpr unsigned Closure = 1u << 0;
constexpr unsigned YeohLaw = 1u << 1;
constexpr unsigned TracedChordae = 1u << 2;
constexpr unsigned NoTensionField = 1u << 3;
constexpr unsigned OptionsFromInput = 1u << 4;
constexpr unsigned SurfaceImport = 1u << 5;

/// A contract violation: the caller's Require aborts with @p what.
using RequireFunction = void (*)(bool, const char*);

inline bool Finite(const mitral::Point3& p)
{
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

/// Closure of @p model with few, short load steps (the fuzzer looks for crashes and broken
/// contracts, not for equilibria); @p next yields further input doubles for the options.
template <class NextDouble>
void FuzzClosure(const mitral::FEModel& model,
                 unsigned control,
                 NextDouble next,
                 RequireFunction require)
{
  mitral::ClosureOptions options;
  options.LoadSteps = 1;
  options.MaximumIterations = 30;
  options.Law = (control & YeohLaw) ? mitral::ClosureLaw::Yeoh : mitral::ClosureLaw::Fung;
  options.ChordaeLength = (control & TracedChordae) ? mitral::ChordaeRestLength::Traced
                                                    : mitral::ChordaeRestLength::Systolic;
  options.TensionField = !(control & NoTensionField);
  if (control & OptionsFromInput)
  {
    options.PeakPressure = next();
    options.Materials.LeafletThickness = next();
    options.Tolerance = next();
    options.ContactStiffness = next();
    options.BendingStiffness = next();
  }
  int calls = 0;
  const mitral::ClosureResult result =
    mitral::SolveClosure(model, options, [&calls](double) { return ++calls < 200; });
  if (!result.Error.empty())
  {
    require(result.States.empty(), "SolveClosure reported an error and returned states");
    return;
  }
  require(!result.States.empty(), "SolveClosure returned neither an error nor a state");
  for (const mitral::ClosureState& state : result.States)
  {
    require(state.Displacement.size() == model.Nodes.size(),
            "SolveClosure: a state's displacements do not match the nodes");
    require(std::isfinite(state.Pressure) && std::isfinite(state.ResidualNorm),
            "SolveClosure: a non-finite pressure or residual");
    for (const mitral::Point3& u : state.Displacement)
    {
      require(Finite(u), "SolveClosure: a non-finite displacement");
    }
  }
  require(!result.Converged || result.PressureReached == result.States.back().Pressure,
          "SolveClosure: converged, but the pressure reached is not the last state's");
  mitral::FEModel deformed = model;
  for (std::size_t k = 0; k < deformed.Nodes.size(); ++k)
  {
    deformed.Nodes[k] += result.States.back().Displacement[k];
  }
  const mitral::ClosureMap map = mitral::MapContact(deformed, options.Materials.LeafletThickness);
  require(map.ContactGap.size() == deformed.Nodes.size() &&
            map.Coapted.size() == deformed.Nodes.size(),
          "MapContact: the map does not have one entry per node");
  for (const mitral::ValveMeasure& measure : mitral::MeasureClosure(deformed, map))
  {
    require(!measure.Name.empty(), "MeasureClosure returned an unnamed measure");
  }
}

/// The leaflet shells of @p model as triangles and its ANNULUS nodes as the annulus curve,
/// turned back into an ordered cloud of @p columns × @p rows.
inline void FuzzSurfaceImport(const mitral::FEModel& model,
                              int columns,
                              int rows,
                              RequireFunction require)
{
  mitral::TriangleSurface surface;
  surface.Nodes = model.Nodes;
  for (int e = 0; e < model.GetNumberOfElements(); ++e)
  {
    if (!mitral::IsLeafletKind(model.Kinds[static_cast<std::size_t>(e)]))
    {
      continue;
    }
    const int begin = model.Offsets[static_cast<std::size_t>(e)];
    const int count = model.Offsets[static_cast<std::size_t>(e) + 1] - begin;
    for (int k = 1; k + 1 < count; ++k)
    {
      surface.Triangles.push_back({ model.Connectivity[static_cast<std::size_t>(begin)],
                                    model.Connectivity[static_cast<std::size_t>(begin + k)],
                                    model.Connectivity[static_cast<std::size_t>(begin + k + 1)] });
    }
  }
  std::vector<mitral::Point3> annulus;
  if (const std::vector<int>* ids = mitral::FEModel::FindSet(model.NodeSets, "ANNULUS"))
  {
    for (int id : *ids)
    {
      annulus.push_back(model.Nodes[static_cast<std::size_t>(id)]);
    }
  }
  mitral::SurfaceColumnsOptions options;
  options.Columns = columns;
  options.Rows = rows;
  mitral::SurfaceColumns cloud;
  std::string error;
  if (!mitral::ComputeSurfaceColumns(surface, annulus, options, cloud, &error))
  {
    require(!error.empty(), "ComputeSurfaceColumns failed without a message");
    return;
  }
  require(cloud.Points.size() == static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows),
          "ComputeSurfaceColumns: the cloud is not columns x rows");
  for (const mitral::Point3& p : cloud.Points)
  {
    require(Finite(p), "ComputeSurfaceColumns: a non-finite cloud point");
  }
}
}

#endif
