// SPDX-License-Identifier: BSD-3-Clause
// The leaflet and chordae on every member of the varied-valve family (sizes, saddles, tilts,
// prolapse in every scallop, asymmetric commissures, uneven columns, noise, C from 24 to 72,
// R from 8 to 16, closed valves, any pose): element quality, commissures and anterior area
// against the generator's truth, no chord through the leaflet, and folds reported only where
// the generator put one.
#include "FamilySmoothing.h"
#include "FilterTestUtilities.h"
#include "TestHarness.h"
#include "ValveFamily.h"
#include "vtkChordaeGenerator.h"
#include "vtkPointCloudToLeaflet.h"

#include "ValveFrame.h"

#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <iomanip>
#include <map>
#include <set>

using mitraltest::FieldValue;

namespace
{
/// Smoothing used where meshing as traced asks for it (ValveFamily.h; a second argument replaces
/// it, a third "all" applies it to every noisy member whether asked for or not).
double NoisySmoothing = mitraltest::FamilyNoisySmoothing;
bool SmoothEveryNoisyMember = false;

/// Checks that these members do not meet yet, each with what limits it. They are measured and
/// printed, not asserted; every other check of every member is asserted. None at present.
const std::map<std::string, std::set<std::string>> KnownShortfalls = {};

/// Asserts @p ok unless @p check is a known shortfall of @p valve, which is only reported.
void Expect(const std::string& valve, const std::string& check, bool ok)
{
  const auto known = KnownShortfalls.find(valve);
  if (known != KnownShortfalls.end() && known->second.count(check))
  {
    std::cout << "  known shortfall (" << check << "): " << (ok ? "now met" : "not met") << "\n";
    return;
  }
  if (!ok)
  {
    std::cout << "  FAILED: " << check << "\n";
  }
  CHECK(ok);
}

double SetArea(vtkUnstructuredGrid* mesh, const char* set)
{
  vtkDataArray* members = mesh->GetCellData()->GetArray(set);
  double area = 0.0;
  for (vtkIdType c = 0; members && c < mesh->GetNumberOfCells(); ++c)
  {
    if (members->GetComponent(c, 0) == 0.0)
    {
      continue;
    }
    vtkCell* cell = mesh->GetCell(c);
    mitral::Point3 p[4];
    const int n = static_cast<int>(cell->GetNumberOfPoints());
    for (int k = 0; k < n && k < 4; ++k)
    {
      cell->GetPoints()->GetPoint(k, p[k].data());
    }
    area += mitral::PolygonArea(p, n);
  }
  return area;
}

double AngleGap(double a, double b)
{
  return std::fabs(mitral::WrapDegrees(a - b + 180.0) - 180.0);
}

void CheckValve(const mitraltest::FamilyValve& valve)
{
  vtkSmartPointer<vtkPolyData> cloud = mitraltest::ReadCloudCsv(valve.Csv);
  CHECK(cloud->GetNumberOfPoints() == valve.Columns * valve.Rows);
  // Meshed as a user would: as traced, then with Smoothing where the filter asks for it.
  const bool asked = mitraltest::AdvisedSmoothing(cloud, valve.Columns) > 0.0;
  const bool smoothed = asked || (SmoothEveryNoisyMember && !valve.Smooth);
  vtkNew<mitraltest::MessageCatcher> catcher;
  vtkNew<vtkPointCloudToLeaflet> leaflet;
  catcher->Watch(leaflet);
  leaflet->SetInputData(cloud);
  leaflet->SetCircumferentialPoints(valve.Columns);
  leaflet->SetSmoothing(smoothed ? NoisySmoothing : 0.0);
  vtkNew<vtkChordaeGenerator> chordae;
  catcher->Watch(chordae);
  chordae->SetInputConnection(leaflet->GetOutputPort());
  chordae->Update();
  vtkUnstructuredGrid* mesh = leaflet->GetOutput();
  vtkUnstructuredGrid* withChordae = chordae->GetOutput();
  CHECK(mesh->GetNumberOfCells() == 3360);

  // Commissures against the truth, as angles in the detected valve frame.
  mitral::ValveLandmarks landmarks;
  vtkDataArray* frameArray = mesh->GetFieldData()->GetArray("ValveFrame");
  vtkDataArray* angles = mesh->GetFieldData()->GetArray("CommissureAngles");
  CHECK(frameArray && angles);
  if (!frameArray || !angles)
  {
    return;
  }
  double matrix[16];
  for (int k = 0; k < 16; ++k)
  {
    matrix[k] = frameArray->GetComponent(k, 0);
  }
  CHECK(mitral::ValveFrame::FromMatrix(matrix, landmarks.Frame));
  double commissureError = 0.0;
  for (int k = 0; k < 2; ++k)
  {
    const double truth = landmarks.Frame.AngleDegrees(valve.CommissurePoints[k]);
    commissureError = std::max(commissureError, AngleGap(truth, angles->GetComponent(k, 0)));
  }
  // +z of the frame is the atrial normal.
  const double tilt = std::acos(std::min(1.0, landmarks.Frame.Z().dot(valve.AtrialNormal))) * mitral::DegreesPerRadian;

  const double anterior = SetArea(mesh, "ELSET_ANTERIOR");
  const double anteriorError = std::fabs(anterior - valve.AnteriorArea) / valve.AnteriorArea;
  const double minAngle = FieldValue(mesh, "MinimumAngle");
  const double aspect = FieldValue(mesh, "MaximumAspectRatio");
  const double crossing = FieldValue(withChordae, "CrossingChordCount");
  const bool foldWarning = catcher->WarningHas("folds over itself");
  const double noise = FieldValue(mesh, "TraceNoise");
  std::cout << std::left << std::setw(32) << valve.Name << std::right << std::fixed
            << std::setprecision(2) << " min " << std::setw(5) << minAngle << " deg, aspect "
            << aspect << ", commissures off by " << commissureError << " deg, axis off by " << tilt
            << " deg, anterior area " << anterior << " vs " << valve.AnteriorArea << " mm2 ("
            << 100.0 * anteriorError << " %), crossing chords " << crossing << ", trace residual "
            << FieldValue(mesh, "TraceResidual") << " mm, noise " << noise << " mm (generator "
            << valve.NoiseSd << "), " << (smoothed ? "smoothed" : "as traced")
            << (foldWarning ? ", fold warning" : "") << "\n";
  Expect(valve.Name, "quality", minAngle >= 15.0 && aspect <= 5.0);
  Expect(valve.Name, "commissures", commissureError <= 5.0);
  Expect(valve.Name, "axis", tilt < 5.0);
  Expect(valve.Name, "area", anteriorError <= 0.03);
  Expect(valve.Name, "crossing", crossing == 0.0);
  Expect(valve.Name, "folds", !foldWarning); // smooth valves have none; the noisy ones are smoothed
  // A smooth trace is never asked to be smoothed; the noise estimate finds the generator's.
  Expect(valve.Name, "no smoothing asked", !valve.Smooth || !asked);
  Expect(valve.Name,
         "noise estimate",
         valve.Smooth ? noise < 0.1 : std::fabs(noise - valve.NoiseSd) <= 0.25 * valve.NoiseSd);
  Expect(valve.Name, "folded trace asks for smoothing", !valve.Folded || asked);
  CHECK(withChordae->GetNumberOfCells() > 3360);

  // A genuinely folded trace, meshed as traced (Smoothing 0), is reported with its place.
  if (valve.Folded)
  {
    vtkNew<mitraltest::MessageCatcher> raw;
    vtkNew<vtkPointCloudToLeaflet> traced;
    raw->Watch(traced);
    traced->SetInputData(cloud);
    traced->SetCircumferentialPoints(valve.Columns);
    traced->Update();
    std::cout << "  as traced: " << raw->Warning;
    CHECK(raw->WarningHas("folds over itself"));
    CHECK(raw->WarningHas("in columns"));
    CHECK(raw->WarningHas("set Smoothing"));
    CHECK(FieldValue(mesh, "TraceResidual") < 1.0);
  }
}
}

int main(int argc, char* argv[])
{
  const std::string familyDir = argc > 1 ? argv[1] : "valve_family";
  if (argc > 2)
  {
    NoisySmoothing = std::atof(argv[2]);
  }
  SmoothEveryNoisyMember = argc > 3 && std::string(argv[3]) == "all";
  const std::vector<mitraltest::FamilyValve> family = mitraltest::ReadFamily(familyDir);
  std::cout << family.size() << " valves in " << familyDir << "\n";
  CHECK(family.size() >= 20);
  int closed = 0;
  for (const mitraltest::FamilyValve& valve : family)
  {
    CheckValve(valve);
    closed += valve.Closed;
  }
  CHECK(closed >= 3);
  return mitraltest::Finish("TestValveFamily");
}
