// SPDX-License-Identifier: BSD-3-Clause
// ValveClosure at its defaults on the varied-valve family (23 of its 28 members, all with --all;
// and on the three samples when their folder is given): PointCloudToLeaflet, ChordaeGenerator,
// ValveClosure. Asserted on every valve: full pressure reached (Converged, PressureReached = 120
// mmHg), every point finite, no leaflet node closer to an opposing leaflet mid-surface than 0.85 ×
// the thickness h (ContactGap ≥ −0.15 h; those below 0.9 h are printed) and every solver array
// present. The closed (end-systolic) members c01–c04 coapt and leave an orifice of at most 0.5 mm².
// On the members the generator made prolapse, that scallop has the highest ProlapseHeight, above
// 2 mm.
// A table per valve: iterations, solve time, coaptation, orifice, highest prolapse. With --digest
// every closure measure is printed to 12 digits (all but the solve time), the figures a refactor of
// the solver must leave unchanged.
#include "FamilySmoothing.h"
#include "FilterTestUtilities.h"
#include "TestHarness.h"
#include "ValveFamily.h"
#include "vtkChordaeGenerator.h"
#include "vtkPointCloudToLeaflet.h"
#include "vtkValveClosure.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace
{
/// Penetration allowed: a node may come this fraction of the thickness closer to an opposing
/// mid-surface than one thickness. The penalty costs 2 % of h where the contact pressure equals
/// the peak pressure; where a free edge is pinched between the other leaflet and its chordae the
/// contact pressure is several times the peak. Measured on the family: at most 0.14 h (0.86 h
/// left between mid-surfaces); 0.9 h is met on all but four members, printed below.
constexpr double PenetrationAllowance = 0.15;
constexpr double TargetGap = 0.9;
/// A closed member's residual orifice: at most 0.5 mm², 50 cells of the measures' 0.1 mm raster
/// and a twentieth of the smallest orifice echocardiography grades (trace, 10 mm²); the pvpython
/// sample test calls a valve closed below the same figure.
constexpr double ClosedOrifice = 0.5;
/// Clinical prolapse: a scallop more than 2 mm above the annulus.
constexpr double ProlapseThreshold = 2.0;
/// Members that do not reach full pressure, with what limits them; measured and printed (at a
/// lower iteration cap, to keep the test short), not asserted.
/// None at present: every member reaches full pressure (p02, whose noisy A2 hump was meshed with
/// 1.8-degree cells and stalled in the first load step, closes since the leaflet grid's smallest
/// angles are raised directly, GridRelaxation.h).
const std::map<std::string, std::string> KnownShortfalls = {};
/// Iteration cap of a known shortfall (it stops in the first load step either way).
constexpr int ShortfallIterations = 4000;
/// Left out of the default run to keep it near 5 minutes on two busy cores (--all runs them):
/// open normal valves whose shape the kept normal members (n01, n03, n06, n07, n10) bracket.
const std::set<std::string> LeftOut = { "n02_dshape_24x8",
                                        "n04_saddle10_40x10",
                                        "n05_small_tilt10_30x9",
                                        "n08_tall_48x14",
                                        "n09_short_36x8" };

bool Digest = false;
int Valves = 0;

std::map<std::string, double> Rows(vtkValveClosure* closure)
{
  std::map<std::string, double> rows;
  auto* table = vtkTable::SafeDownCast(closure->GetOutputDataObject(1));
  auto* names = table ? vtkStringArray::SafeDownCast(table->GetColumnByName("Measure")) : nullptr;
  auto* values = table ? vtkDoubleArray::SafeDownCast(table->GetColumnByName("Value")) : nullptr;
  for (vtkIdType r = 0; names && values && r < table->GetNumberOfRows(); ++r)
  {
    rows[names->GetValue(r)] = values->GetValue(r);
  }
  return rows;
}

double Row(const std::map<std::string, double>& rows, const std::string& name)
{
  const auto found = rows.find(name);
  return found == rows.end() ? std::nan("") : found->second;
}

/// Closes one valve and checks it; @p columns 0 lets PointCloudToLeaflet count them.
void CloseValve(const std::string& name,
                const std::string& csv,
                int columns,
                double smoothing,
                bool closedValve,
                const std::string& prolapseSegment = std::string())
{
  vtkSmartPointer<vtkPolyData> cloud = mitraltest::ReadCloudCsv(csv);
  vtkNew<mitraltest::MessageCatcher> catcher;
  vtkNew<vtkPointCloudToLeaflet> leaflet;
  leaflet->SetInputData(cloud);
  if (columns > 0)
  {
    leaflet->SetCircumferentialPoints(columns);
  }
  leaflet->SetSmoothing(smoothing);
  vtkNew<vtkChordaeGenerator> chordae;
  chordae->SetInputConnection(leaflet->GetOutputPort());
  vtkNew<vtkValveClosure> closure;
  catcher->Watch(closure);
  const auto shortfall = KnownShortfalls.find(name);
  const bool known = shortfall != KnownShortfalls.end();
  if (known)
  {
    closure->SetMaximumIterations(ShortfallIterations);
  }
  closure->SetInputConnection(chordae->GetOutputPort());
  const auto start = std::chrono::steady_clock::now();
  closure->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++Valves;

  vtkUnstructuredGrid* out = closure->GetOutput();
  const std::map<std::string, double> rows = Rows(closure);
  const double thickness = closure->GetLeafletThickness();
  bool finite = out->GetNumberOfPoints() > 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    const double* p = out->GetPoint(i);
    finite = finite && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
  }
  vtkDataArray* gap = out->GetPointData()->GetArray("ContactGap");
  double closest = HUGE_VAL;
  for (vtkIdType i = 0; gap && i < gap->GetNumberOfTuples(); ++i)
  {
    const double g = gap->GetComponent(i, 0);
    closest = std::isfinite(g) ? std::min(closest, g) : closest; // NaN: nothing within reach
  }
  double prolapse = -HUGE_VAL;
  std::string worst = "-";
  for (const auto& [measure, value] : rows)
  {
    if (measure.rfind("ProlapseHeight", 0) == 0 && measure.size() > 14 && value > prolapse)
    {
      prolapse = value;
      worst = measure.substr(14);
    }
  }
  std::printf("| %-28s | %6.0f | %6.0f | %5.2f | %6.2f | %7.2f | %6.2f | %5.2f %-2s |\n",
              name.c_str(),
              Row(rows, "PressureReached"),
              Row(rows, "Iterations"),
              seconds,
              Row(rows, "CoaptationArea"),
              Row(rows, "RegurgitantOrificeArea"),
              1.0 + closest / thickness,
              prolapse,
              worst.c_str());
  if (Digest)
  {
    std::printf("digest %s", name.c_str());
    for (const auto& [measure, value] : rows)
    {
      if (measure != "SolveTime")
      {
        std::printf(" %s=%.12g", measure.c_str(), value);
      }
    }
    double sum = 0.0, worstDisplacement = 0.0;
    vtkDataArray* displacement = out->GetPointData()->GetArray("Displacement");
    for (vtkIdType i = 0; displacement && i < displacement->GetNumberOfTuples(); ++i)
    {
      const double* u = displacement->GetTuple3(i);
      const double length = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      sum += length;
      worstDisplacement = std::max(worstDisplacement, length);
    }
    std::printf(" DisplacementSum=%.12g DisplacementMax=%.12g\n", sum, worstDisplacement);
  }

  const bool reached = Row(rows, "Converged") == 1.0 && Row(rows, "PressureReached") == 120.0;
  if (known)
  {
    std::printf("  KNOWN SHORTFALL %s (%s): %s at %.1f mmHg (cap %d iterations)\n",
                name.c_str(),
                shortfall->second.c_str(),
                reached ? "now reaches full pressure" : "stopped",
                Row(rows, "PressureReached"),
                ShortfallIterations);
    return;
  }
  if (!reached)
  {
    std::printf("  FAILED %s: stopped at %.1f mmHg: %s\n",
                name.c_str(),
                Row(rows, "PressureReached"),
                catcher->Warning.c_str());
  }
  CHECK(reached);
  CHECK(catcher->Error.empty());
  CHECK(finite);
  CHECK(gap != nullptr);
  for (const char* array : { "Displacement", "ContactGap", "Coapted" })
  {
    CHECK(out->GetPointData()->GetArray(array) != nullptr);
  }
  for (const char* array : { "MembraneStress", "MembraneStrain", "ChordForce" })
  {
    CHECK(out->GetCellData()->GetArray(array) != nullptr);
  }
  if (!(closest >= (TargetGap - 1.0) * thickness))
  {
    std::printf("  %s %s: a node %.3f mm (%.2f h) from an opposing mid-surface\n",
                closest >= -PenetrationAllowance * thickness ? "below 0.9 h" : "FAILED",
                name.c_str(),
                closest + thickness,
                1.0 + closest / thickness);
  }
  CHECK(closest >= -PenetrationAllowance * thickness);
  if (!prolapseSegment.empty())
  {
    // Where the generator made a scallop prolapse, that scallop rises highest above the
    // annulus (its long-axis hinge chord), and by more than the clinical 2 mm.
    if (worst != prolapseSegment || !(prolapse > ProlapseThreshold))
    {
      std::printf("  FAILED %s: the highest segment is %s (%.2f mm), not the prolapsed %s\n",
                  name.c_str(),
                  worst.c_str(),
                  prolapse,
                  prolapseSegment.c_str());
    }
    CHECK(worst == prolapseSegment);
    CHECK(prolapse > ProlapseThreshold);
  }
  if (closedValve)
  {
    // Traced closed, the free edges 1.1–1.6 mm apart: under pressure they must meet along
    // the coaptation line and leave no orifice to speak of.
    CHECK(Row(rows, "CoaptationArea") > 0.0);
    CHECK(Row(rows, "RegurgitantOrificeArea") <= ClosedOrifice);
  }
}

void Header(const char* what)
{
  std::printf("\n%s\n\n", what);
  std::printf("| valve | mmHg | iterations | time s | coaptation mm2 | orifice mm2 | nearest "
              "opposing / h | max prolapse mm |\n|---|---|---|---|---|---|---|---|\n");
}
}

int main(int argc, char* argv[])
{
  std::setvbuf(stdout, nullptr, _IOLBF, 0); // each row as it is measured, among VTK's warnings
  const std::string familyDir = argc > 1 ? argv[1] : "valve_family";
  std::string dataDir;
  bool all = false;
  for (int k = 2; k < argc; ++k)
  {
    const std::string arg = argv[k];
    if (arg == "--digest")
    {
      Digest = true;
    }
    else if (arg == "--all")
    {
      all = true;
    }
    else
    {
      dataDir = arg;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  if (!dataDir.empty())
  {
    Header(
      "The samples (PointCloudToLeaflet, ChordaeGenerator and ValveClosure at their defaults):");
    for (const char* sample : { "normal_valve", "p2_prolapse", "dilated_annulus" })
    {
      CloseValve(sample, dataDir + "/" + sample + ".csv", 0, 0.0, false);
    }
  }
  const std::vector<mitraltest::FamilyValve> family = mitraltest::ReadFamily(familyDir);
  std::printf("\n%zu valves in %s\n", family.size(), familyDir.c_str());
  CHECK(family.size() == 28);
  Header("The valve family:");
  int closed = 0;
  for (const mitraltest::FamilyValve& valve : family)
  {
    closed += valve.Closed;
    if (!all && LeftOut.count(valve.Name))
    {
      continue;
    }
    CloseValve(valve.Name,
               valve.Csv,
               valve.Columns,
               mitraltest::AdvisedSmoothing(mitraltest::ReadCloudCsv(valve.Csv), valve.Columns),
               valve.Closed,
               valve.ProlapseSegment);
  }
  CHECK(closed == 4);
  std::printf("\n%d valves closed in %.1f s\n",
              Valves,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return mitraltest::Finish("TestValveClosureFamily");
}
