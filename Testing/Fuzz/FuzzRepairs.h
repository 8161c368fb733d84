// SPDX-License-Identifier: BSD-3-Clause
// The fuzz target's later steps, on the FE model the chain made: the closure solve and its
// measures, the repair procedures (ring, edge-to-edge stitch, chordal cutting and neochordae),
// and the Slicer import (the leaflet surface and its annulus turned back into an ordered
// cloud). The input's last byte chooses the closure and the import, the one before it the
// procedures (see README.md):
//   last:   bit 0 closure   1 Yeoh law   2 traced chordae   3 no tension field
//           4 closure options from the input   5 surface import   6-7 its column count
//   before: bit 0 ring   1 posterior band   2 flat   3 a label size from the input
//           4 stitch (device and position from the input)   5 chordae cut   6 neochordae
//           7 by an angle range from the input instead of a segment
// Each step must either refuse with a message or return finite results of the documented size.
#ifndef MitralKit_FuzzRepairs_h
#define MitralKit_FuzzRepairs_h

#include "AnnuloplastyRing.h"
#include "ChordaeEditing.h"
#include "ClosureMeasures.h"
#include "ClosureSolver.h"
#include "EdgeToEdgeStitch.h"
#include "FEModel.h"
#include "SurfaceColumns.h"
#include "SystolicChordLength.h"
#include "ValveMeasures.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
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
// The procedures byte.
constexpr unsigned Ring = 1u << 0;
constexpr unsigned PosteriorBand = 1u << 1;
constexpr unsigned FlatRing = 1u << 2;
constexpr unsigned LabelSize = 1u << 3;
constexpr unsigned Stitch = 1u << 4;
constexpr unsigned CutChordae = 1u << 5;
constexpr unsigned Neochordae = 1u << 6;
constexpr unsigned ByAngleRange = 1u << 7;

/// A contract violation: the caller's Require aborts with @p what.
using RequireFunction = void (*)(bool, const char*);

/// With FUZZ_TRACE set, each later step says how it ended (to see what a seed reaches).
inline void Trace(const char* step, const std::string& outcome)
{
  if (std::getenv("FUZZ_TRACE"))
  {
    std::fprintf(stderr, "FuzzRepairs: %s: %s\n", step, outcome.empty() ? "done" : outcome.c_str());
  }
}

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
                 RequireFunction require,
                 const std::vector<std::vector<mitral::Point3>>& motions = {})
{
  mitral::ClosureOptions options;
  options.PrescribedMotions = motions;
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
  Trace("SolveClosure", result.Error);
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

/// Per element of @p model: in set @p name.
inline std::vector<char> ElementFlags(const mitral::FEModel& model, const char* name)
{
  std::vector<char> flags;
  if (const std::vector<int>* ids = mitral::FEModel::FindSet(model.ElementSets, name))
  {
    flags.assign(static_cast<std::size_t>(model.GetNumberOfElements()), 0);
    for (int id : *ids)
    {
      flags[static_cast<std::size_t>(id)] = 1;
    }
  }
  return flags;
}

/// Per node of @p model: in set @p name (empty when the model has no such set).
inline std::vector<char> NodeFlags(const mitral::FEModel& model, const char* name)
{
  std::vector<char> flags;
  if (const std::vector<int>* ids = mitral::FEModel::FindSet(model.NodeSets, name))
  {
    flags.assign(model.Nodes.size(), 0);
    for (int id : *ids)
    {
      flags[static_cast<std::size_t>(id)] = 1;
    }
  }
  return flags;
}

inline std::vector<int> CornersOf(const mitral::FEModel& model, int element)
{
  const auto e = static_cast<std::size_t>(element);
  return { model.Connectivity.begin() + model.Offsets[e],
           model.Connectivity.begin() + model.Offsets[e + 1] };
}

/// The ring of @p options on @p model; its annulus motion (one displacement per node) when it
/// was placed, else empty.
inline std::vector<mitral::Point3> FuzzRing(const mitral::FEModel& model,
                                            const mitral::ValveLandmarks& landmarks,
                                            const mitral::RingOptions& options,
                                            RequireFunction require)
{
  mitral::RingValve valve;
  const std::vector<int>* annulus = mitral::FEModel::FindSet(model.NodeSets, "ANNULUS");
  valve.HasAnnulusSet = annulus != nullptr;
  if (annulus)
  {
    for (int id : *annulus)
    {
      valve.AnnulusNodes.push_back(id);
      valve.Annulus.push_back(model.Nodes[static_cast<std::size_t>(id)]);
    }
  }
  if (const std::vector<int>* freeEdge = mitral::FEModel::FindSet(model.NodeSets, "FREE_EDGE"))
  {
    for (int id : *freeEdge)
    {
      valve.FreeEdge.push_back(model.Nodes[static_cast<std::size_t>(id)]);
    }
  }
  valve.Landmarks = landmarks;
  mitral::RingPlacement ring;
  std::string error;
  if (!mitral::PlaceRing(valve, options, ring, &error))
  {
    Trace("PlaceRing", error);
    require(!error.empty(), "PlaceRing failed without a message");
    return {};
  }
  Trace("PlaceRing", "");
  require(ring.Mapped.Covered.size() == valve.Annulus.size() &&
            ring.Mapped.Displacement.size() == valve.Annulus.size(),
          "PlaceRing: the mapping does not cover the annulus nodes");
  require(ring.Size >= mitral::SmallestRingSize && ring.Size <= mitral::LargestRingSize,
          "PlaceRing: a ring size outside the labels");
  std::vector<mitral::Point3> motion(model.Nodes.size(), mitral::Point3::Zero());
  for (std::size_t k = 0; k < valve.Annulus.size(); ++k)
  {
    require(Finite(ring.Mapped.Displacement[k]), "PlaceRing: a non-finite annulus motion");
    if (ring.Mapped.Covered[k])
    {
      motion[static_cast<std::size_t>(valve.AnnulusNodes[k])] = ring.Mapped.Displacement[k];
    }
  }
  for (const mitral::ValveMeasure& measure : mitral::MeasureAfterRing(model, valve, ring))
  {
    require(!measure.Name.empty(), "MeasureAfterRing returned an unnamed measure");
  }
  return motion;
}

/// The stitch of @p options on the leaflet shells of @p model.
inline void FuzzStitch(const mitral::FEModel& model,
                       const mitral::ValveLandmarks& landmarks,
                       const mitral::StitchOptions& options,
                       RequireFunction require)
{
  mitral::StitchValve valve;
  valve.Surface.Nodes = model.Nodes;
  valve.Surface.InputNodeCount = static_cast<int>(model.Nodes.size());
  valve.Surface.OnPlane.assign(model.Nodes.size(), 0u);
  valve.FreeEdge = NodeFlags(model, "FREE_EDGE");
  valve.FreeEdge.resize(model.Nodes.size(), 0);
  const std::vector<char> anterior = ElementFlags(model, "ANTERIOR");
  const std::vector<char> posterior = ElementFlags(model, "POSTERIOR");
  for (int e = 0; e < model.GetNumberOfElements(); ++e)
  {
    if (!mitral::IsLeafletKind(model.Kinds[static_cast<std::size_t>(e)]))
    {
      continue;
    }
    mitral::CutFace face;
    face.Parent = static_cast<int>(valve.Surface.Kept.size());
    face.Original = true;
    face.Nodes = CornersOf(model, e);
    valve.Surface.Kept.push_back(face);
    const auto k = static_cast<std::size_t>(e);
    valve.Sides.push_back(!anterior.empty() && anterior[k]     ? mitral::LeafletSide::Anterior
                          : !posterior.empty() && posterior[k] ? mitral::LeafletSide::Posterior
                                                               : mitral::LeafletSide::None);
  }
  valve.Landmarks = landmarks;
  mitral::StitchedLeaflets stitched;
  std::string error;
  if (!mitral::StitchLeaflets(valve, options, stitched, &error))
  {
    Trace("StitchLeaflets", error);
    require(!error.empty(), "StitchLeaflets failed without a message");
    return;
  }
  Trace("StitchLeaflets", "");
  require(stitched.Displacement.size() == stitched.Mesh.Nodes.size(),
          "StitchLeaflets: the displacements do not match the nodes");
  require(stitched.Placement.Anterior.size() == stitched.Placement.Posterior.size(),
          "StitchLeaflets: the stitch sides differ in length");
  for (const mitral::Point3& u : stitched.Displacement)
  {
    require(Finite(u), "StitchLeaflets: a non-finite stitch displacement");
  }
  for (int id : stitched.Placement.Anterior)
  {
    require(id >= 0 && id < static_cast<int>(stitched.Mesh.Nodes.size()),
            "StitchLeaflets: a stitch node out of range");
  }
}

/// The chordae edit of @p options on @p model.
inline void FuzzChordaeEdit(const mitral::FEModel& model,
                            const mitral::ValveLandmarks& landmarks,
                            const mitral::ChordaeEditOptions& options,
                            RequireFunction require)
{
  mitral::ChordaeValve valve;
  valve.Nodes = model.Nodes;
  valve.Line.assign(static_cast<std::size_t>(model.GetNumberOfElements()), 0);
  for (int e = 0; e < model.GetNumberOfElements(); ++e)
  {
    valve.Elements.push_back(CornersOf(model, e));
    valve.Line[static_cast<std::size_t>(e)] =
      model.Kinds[static_cast<std::size_t>(e)] == mitral::ElementKind::Truss;
  }
  valve.Chord = ElementFlags(model, "CHORDAE_MAIN");
  const std::vector<char> sub = ElementFlags(model, "CHORDAE_SUB");
  valve.Chord.resize(valve.Elements.size(), 0);
  for (std::size_t k = 0; k < sub.size(); ++k)
  {
    valve.Chord[k] = static_cast<char>(valve.Chord[k] || sub[k]);
  }
  valve.FreeEdge = NodeFlags(model, "FREE_EDGE");
  for (int s = 0; s < mitral::SegmentCount; ++s)
  {
    valve.SegmentSets[static_cast<std::size_t>(s)] =
      ElementFlags(model, mitral::SegmentName(static_cast<mitral::Segment>(s)));
  }
  for (int t = 0; t < 2; ++t)
  {
    const std::vector<int>* tip =
      mitral::FEModel::FindSet(model.NodeSets, t == 0 ? "PAPILLARY_1" : "PAPILLARY_2");
    valve.Tips[static_cast<std::size_t>(t)] = tip && !tip->empty() ? tip->front() : -1;
  }
  valve.Landmarks = landmarks;
  valve.SystolicPositions = [&model, &landmarks]()
  { return mitral::EstimateSystolicPositions(model, landmarks.Frame); };
  mitral::ChordaeEditResult edited;
  std::string error;
  if (!mitral::EditChordae(valve, options, edited, &error))
  {
    Trace("EditChordae", error);
    require(!error.empty(), "EditChordae failed without a message");
    return;
  }
  Trace("EditChordae", "");
  require(edited.NewNodeId.size() == valve.Nodes.size() &&
            edited.KeepElement.size() == valve.Elements.size(),
          "EditChordae: the kept flags do not match the input");
  int kept = 0;
  for (int id : edited.NewNodeId)
  {
    kept += id >= 0 ? 1 : 0;
  }
  const int nodes = kept + static_cast<int>(edited.AddedNodes.size());
  for (const auto& line : edited.AddedLines)
  {
    require(line[0] >= 0 && line[0] < nodes && line[1] >= 0 && line[1] < nodes,
            "EditChordae: a neochord element names a node out of range");
  }
  for (const mitral::Point3& p : edited.AddedNodes)
  {
    require(Finite(p), "EditChordae: a non-finite neochord node");
  }
  require(edited.NeochordCount == 0 || std::isfinite(edited.NeochordLength),
          "EditChordae: a non-finite neochord length");
}

/// The procedures @p procedures chooses on @p model (see the file comment); the ring's annulus
/// motion, when one was placed, for the closure to honour.
template <class NextByte>
std::vector<std::vector<mitral::Point3>> FuzzProcedures(const mitral::FEModel& model,
                                                        unsigned procedures,
                                                        NextByte next,
                                                        RequireFunction require)
{
  std::vector<std::vector<mitral::Point3>> motions;
  if (!(procedures & (Ring | Stitch | CutChordae | Neochordae)))
  {
    return motions;
  }
  const std::vector<int>* annulus = mitral::FEModel::FindSet(model.NodeSets, "ANNULUS");
  const mitral::ValveLandmarks landmarks =
    mitral::LandmarksOfModel(model, annulus ? *annulus : std::vector<int>{});
  if (procedures & Ring)
  {
    mitral::RingOptions options;
    options.Type = (procedures & PosteriorBand) ? mitral::RingType::PosteriorBand
                                                : mitral::RingType::Complete;
    options.Shape = (procedures & FlatRing) ? mitral::RingShape::Flat : mitral::RingShape::Saddle;
    options.AutoSize = !(procedures & LabelSize);
    options.Size = static_cast<double>(next()) / 4.0; // labels and non-labels alike
    std::vector<mitral::Point3> motion = FuzzRing(model, landmarks, options, require);
    if (!motion.empty())
    {
      motions.push_back(std::move(motion));
    }
  }
  if (procedures & Stitch)
  {
    mitral::StitchOptions options;
    options.Device = static_cast<int>(next()) % (mitral::ClipDeviceCount + 2); // one unknown
    options.Position = 360.0 * static_cast<double>(next()) / 255.0 - 90.0;
    options.Width = static_cast<double>(next()) / 16.0;
    FuzzStitch(model, landmarks, options, require);
  }
  if (procedures & (CutChordae | Neochordae))
  {
    mitral::ChordaeEditOptions options;
    options.CutChordae = (procedures & CutChordae) != 0;
    options.AddNeochordae = (procedures & Neochordae) != 0;
    const int pick = next();
    options.SegmentName = pick % 7 == 6 ? "X9" : mitral::SegmentName(static_cast<mitral::Segment>(pick % 7));
    if (procedures & ByAngleRange)
    {
      options.Selection = mitral::ChordSelection::AngleRange;
      options.Arc = { { 360.0 * next() / 255.0, 360.0 * next() / 255.0 } };
    }
    options.Tip = static_cast<mitral::NeochordTip>(next() % 3);
    options.NeochordCount = next() % 6;
    options.NeochordLength = static_cast<double>(next()) / 8.0;
    FuzzChordaeEdit(model, landmarks, options, require);
  }
  return motions;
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
    Trace("ComputeSurfaceColumns", error);
    require(!error.empty(), "ComputeSurfaceColumns failed without a message");
    return;
  }
  Trace("ComputeSurfaceColumns", "");
  require(cloud.Points.size() == static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows),
          "ComputeSurfaceColumns: the cloud is not columns x rows");
  for (const mitral::Point3& p : cloud.Points)
  {
    require(Finite(p), "ComputeSurfaceColumns: a non-finite cloud point");
  }
}
}

#endif
