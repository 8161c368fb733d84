// SPDX-License-Identifier: BSD-3-Clause
// vtkValveMetrics against an analytic valve (elliptic saddle annulus) and against the measures
// the other filters report for the same meshes.
#include "AnalyticValve.h"
#include "FilterTestUtilities.h"
#include "TestHarness.h"
#include "vtkChordaeGenerator.h"
#include "vtkPointCloudToLeaflet.h"
#include "vtkResectionClip.h"
#include "vtkValveMetrics.h"

#include "vtkDoubleArray.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <map>

using mitraltest::FieldValue;

namespace
{
std::map<std::string, double> Measure(vtkDataObject* mesh)
{
  vtkNew<vtkValveMetrics> metrics;
  metrics->SetInputData(mesh);
  metrics->Update();
  vtkTable* table = metrics->GetOutput();
  auto* names = vtkStringArray::SafeDownCast(table->GetColumnByName("Measure"));
  auto* values = vtkDoubleArray::SafeDownCast(table->GetColumnByName("Value"));
  CHECK(names && values && table->GetColumnByName("Unit"));
  std::map<std::string, double> rows;
  for (vtkIdType r = 0; names && values && r < table->GetNumberOfRows(); ++r)
  {
    rows[names->GetValue(r)] = values->GetValue(r);
  }
  return rows;
}
}

int main()
{
  // 48 x 12 analytic cloud meshed at 96 x 23: nodes at exactly θ = 0, 90, 180 and 270 degrees.
  const mitraltest::AnalyticValve valve;
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> points;
  for (const mitral::Point3& p : valve.Cloud(48, 12))
  {
    points->InsertNextPoint(p.data());
  }
  cloud->SetPoints(points);
  vtkNew<vtkPointCloudToLeaflet> leaflet;
  leaflet->SetInputData(cloud);
  leaflet->SetCircumferentialPoints(48);
  leaflet->SetCircumferentialResolution(96);
  leaflet->SetRadialResolution(23);
  leaflet->SetNodePlacement(vtkPointCloudToLeaflet::TRACED_POINTS);
  // The analytic valve's commissures are at θ = ±90° by construction (its smooth height
  // profile has no notch there): give them as a fixed 180° arc.
  leaflet->SetCommissureDetection(false);
  leaflet->SetAnteriorArc(180.0);
  vtkNew<vtkChordaeGenerator> chordae;
  chordae->SetInputConnection(leaflet->GetOutputPort());
  chordae->Update();
  auto* mesh = vtkUnstructuredGrid::SafeDownCast(chordae->GetOutput());
  std::map<std::string, double> m = Measure(mesh);

  const double pi = mitraltest::Pi;
  const double a = valve.SemiAxisX;
  const double b = valve.SemiAxisY;
  CHECK_NEAR(m["AnteroposteriorDiameter"], 2.0 * a, 1e-9);
  CHECK_NEAR(m["CommissuralDiameter"], 2.0 * b, 1e-9);
  // AP over the largest transverse extent, which the ellipse reaches at its nodes at ±90°.
  CHECK_NEAR(m["SphericityIndex"], a / b, 1e-9);
  CHECK_NEAR(m["CommissureAngle1"], 90.0, 1e-9);
  CHECK_NEAR(m["CommissureAngle2"], 270.0, 1e-9);
  CHECK_NEAR(m["AnnularHeight"], valve.SaddleHeight, 1e-9);
  // The 96 annulus nodes at even angles form an affine image of a regular 96-gon.
  // Half the nodes are spline-interpolated between the traced columns: 1e-4 relative.
  CHECK_NEAR(
    m["AnnulusProjectedArea"], 48.0 * a * b * std::sin(2.0 * pi / 96.0), 1e-4 * pi * a * b);
  const double truth = valve.TrueAnnulusPerimeter();
  CHECK(std::fabs(m["AnnulusPerimeter"] - truth) < 5e-4 * truth);
  CHECK_NEAR(m["AnnulusPerimeter"], FieldValue(mesh, "AnnulusPerimeter"), 1e-9);
  CHECK_NEAR(m["FreeEdgePerimeter"], FieldValue(mesh, "FreeEdgePerimeter"), 1e-9);
  CHECK_NEAR(m["LeafletArea"], FieldValue(mesh, "LeafletArea"), 1e-6);
  CHECK_NEAR(m["AnteriorArea"] + m["PosteriorArea"], m["LeafletArea"], 1e-6);
  CHECK_NEAR(m["SegmentA1Area"] + m["SegmentA2Area"] + m["SegmentA3Area"], m["AnteriorArea"], 1e-6);
  CHECK_NEAR(
    m["SegmentP1Area"] + m["SegmentP2Area"] + m["SegmentP3Area"], m["PosteriorArea"], 1e-6);
  // A1 and A3 mirror each other across the AP plane.
  CHECK_NEAR(m["SegmentA1Area"], m["SegmentA3Area"], 1e-6 * m["SegmentA1Area"]);
  CHECK(m["ChordCount"] == FieldValue(mesh, "ChordCount"));
  CHECK_NEAR(m["ChordLengthMin"], FieldValue(mesh, "ChordLengthMin"), 1e-9);
  CHECK_NEAR(m["ChordLengthMean"], FieldValue(mesh, "ChordLengthMean"), 1e-9);
  CHECK_NEAR(m["ChordLengthMax"], FieldValue(mesh, "ChordLengthMax"), 1e-9);
  CHECK(m["ShellElementCount"] == 2 * 96 * 22 && m["TrussElementCount"] == 96 * 6);
  CHECK(m["NodeCount"] == mesh->GetNumberOfPoints());
  CHECK_NEAR(m["MinimumAngle"], FieldValue(mesh, "MinimumAngle"), 1e-9);
  CHECK(m.count("CutEdge1Length") == 0);

  // Commissures at ±60° (polar angles in the valve frame): the commissural diameter is their
  // chord, 2 r(60°) sin 60° on the ellipse r(φ) = a b / √(b² cos² φ + a² sin² φ), measured on the
  // 96-gon of annulus nodes, while the sphericity index keeps the largest transverse extent, 2 b.
  leaflet->SetAnteriorArc(120.0);
  chordae->Update();
  std::map<std::string, double> narrow =
    Measure(vtkUnstructuredGrid::SafeDownCast(chordae->GetOutput()));
  CHECK_NEAR(narrow["CommissureAngle1"], 60.0, 1e-9);
  CHECK_NEAR(narrow["CommissureAngle2"], 300.0, 1e-9);
  const double r60 = a * b / std::sqrt(b * b * 0.25 + a * a * 0.75);
  CHECK_NEAR(narrow["CommissuralDiameter"], 2.0 * r60 * std::sin(pi / 3.0), 0.02);
  CHECK_NEAR(narrow["AnteroposteriorDiameter"], 2.0 * a, 1e-9);
  CHECK_NEAR(narrow["SphericityIndex"], a / b, 1e-9);
  leaflet->SetAnteriorArc(180.0);
  chordae->Update();

  // After a resection: the cut-edge lengths agree with ResectionClip's.
  vtkNew<vtkResectionClip> clip;
  clip->SetInputConnection(leaflet->GetOutputPort());
  clip->SetBoxCenter(-12.0, 0.0, -3.0);
  clip->SetBoxSize(14.0, 8.0, 32.0);
  clip->Update();
  std::map<std::string, double> r = Measure(clip->GetOutput());
  CHECK_NEAR(r["CutEdge1Length"], FieldValue(clip->GetOutput(), "CutEdge1Length"), 1e-9);
  CHECK_NEAR(r["CutEdge2Length"], FieldValue(clip->GetOutput(), "CutEdge2Length"), 1e-9);
  CHECK_NEAR(r["LeafletArea"] + FieldValue(clip->GetOutput(), "RemovedArea"),
             m["LeafletArea"],
             1e-4 * m["LeafletArea"]);
  CHECK(r["AnnulusPerimeter"] < m["AnnulusPerimeter"] - 7.0);
  std::cout << "analytic valve: AP " << m["AnteroposteriorDiameter"] << ", commissural "
            << m["CommissuralDiameter"] << ", height " << m["AnnularHeight"] << ", area "
            << m["AnnulusProjectedArea"] << " mm2, annulus " << m["AnnulusPerimeter"]
            << " mm (analytic " << truth << "), cut edges " << r["CutEdge1Length"] << " / "
            << r["CutEdge2Length"] << " mm\n";
  return mitraltest::Finish("TestValveMetricsFilter");
}
