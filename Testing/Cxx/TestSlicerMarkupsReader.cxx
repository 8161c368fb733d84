// SPDX-License-Identifier: BSD-3-Clause
// vtkSlicerMarkupsReader on .mrk.json files written here: RAS and LPS in and out, curves,
// closed curves and point lists, labels, units, the markup choice, undefined points, and every
// bad file of its contract (message and empty output).
#include "FilterTestUtilities.h"
#include "Geometry.h"
#include "MarkupsTestFiles.h"
#include "TestHarness.h"
#include "vtkSlicerMarkupsReader.h"

#include "vtkCellArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

using mitraltest::MarkupJson;
using mitraltest::MarkupPoint;
using mitraltest::MarkupsFileJson;

namespace
{
std::string Scratch;

std::vector<MarkupPoint> Ring(int count)
{
  std::vector<MarkupPoint> points;
  for (int k = 0; k < count; ++k)
  {
    const double t = 2.0 * mitral::Pi * k / count;
    points.push_back({ 14.0 * std::cos(t) + 3.5,
                       17.0 * std::sin(t) - 120.25,
                       3.0 * std::cos(2 * t) + 40.0,
                       "CC-" + std::to_string(k + 1) });
  }
  return points;
}

/// @p text with the first coordinate of the first position after @p after replaced by @p value.
std::string ReplaceCoordinate(std::string text, const std::string& after, const std::string& value)
{
  const std::string key = "\"position\": [";
  const std::size_t start = text.find(key, text.find(after)) + key.size();
  return text.replace(start, text.find(',', start) - start, value);
}

std::string Write(const std::string& name, const std::string& text)
{
  const std::string path = Scratch + "/" + name;
  mitraltest::WriteText(path, text);
  return path;
}

struct Read
{
  vtkSmartPointer<vtkPolyData> Output;
  std::string Error;
  std::string Warning;
};

Read Run(const std::string& path, int index = -1, int system = vtkSlicerMarkupsReader::LPS)
{
  vtkNew<vtkSlicerMarkupsReader> reader;
  vtkNew<mitraltest::MessageCatcher> catcher;
  catcher->Watch(reader);
  catcher->Watch(reader->GetExecutive());
  if (!path.empty())
  {
    reader->SetFileName(path.c_str());
  }
  reader->SetMarkupIndex(index);
  reader->SetOutputCoordinateSystem(system);
  reader->Update();
  Read result;
  result.Output = vtkSmartPointer<vtkPolyData>::New();
  result.Output->ShallowCopy(reader->GetOutput());
  result.Error = catcher->Error;
  result.Warning = catcher->Warning;
  return result;
}

std::string FieldString(vtkPolyData* data, const char* name)
{
  auto* array = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array && array->GetNumberOfValues() == 1 ? array->GetValue(0) : std::string("?");
}

/// Largest distance between output point k and the LPS point k, flipped to RAS when asked.
double Mismatch(vtkPolyData* data,
                const std::vector<MarkupPoint>& points,
                bool ras,
                double scale = 1.0)
{
  if (data->GetNumberOfPoints() != static_cast<vtkIdType>(points.size()))
  {
    return 1e300;
  }
  double worst = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    double x[3];
    data->GetPoint(static_cast<vtkIdType>(k), x);
    const double sign = ras ? -1.0 : 1.0;
    worst = std::max({ worst,
                       std::fabs(x[0] - sign * scale * points[k].X),
                       std::fabs(x[1] - sign * scale * points[k].Y),
                       std::fabs(x[2] - scale * points[k].Z) });
  }
  return worst;
}

void TestCoordinateSystems()
{
  const std::vector<MarkupPoint> ring = Ring(24);
  const std::string ras =
    Write("annulus_ras.mrk.json", MarkupsFileJson({ MarkupJson("ClosedCurve", ring, true) }));
  const std::string lps =
    Write("annulus_lps.mrk.json", MarkupsFileJson({ MarkupJson("ClosedCurve", ring, false) }));
  for (const std::string& path : { ras, lps })
  {
    const bool fileIsRas = path == ras;
    const Read toLps = Run(path);
    const Read toRas = Run(path, -1, vtkSlicerMarkupsReader::RAS);
    CHECK(toLps.Error.empty() && toLps.Warning.empty());
    CHECK(toLps.Output->GetNumberOfPoints() == 24);
    CHECK(Mismatch(toLps.Output, ring, false) < 1e-12);
    CHECK(Mismatch(toRas.Output, ring, true) < 1e-12);
    CHECK(FieldString(toLps.Output, "CoordinateSystem") == "LPS");
    CHECK(FieldString(toRas.Output, "CoordinateSystem") == "RAS");
    CHECK(FieldString(toLps.Output, "MarkupType") == "ClosedCurve");
    CHECK(FieldString(toLps.Output, "MarkupName") == "Annulus");
    std::cout << (fileIsRas ? "RAS" : "LPS") << " file: LPS output off by "
              << Mismatch(toLps.Output, ring, false) << ", RAS output off by "
              << Mismatch(toRas.Output, ring, true) << "\n";
  }
  // A closed curve is one polyline through every point and back to the first.
  const Read closed = Run(lps);
  CHECK(closed.Output->GetNumberOfLines() == 1 && closed.Output->GetNumberOfVerts() == 0);
  vtkNew<vtkIdList> ids;
  closed.Output->GetLines()->GetCellAtId(0, ids);
  CHECK(ids->GetNumberOfIds() == 25 && ids->GetId(0) == 0 && ids->GetId(23) == 23 &&
        ids->GetId(24) == 0);
  auto* labels =
    vtkStringArray::SafeDownCast(closed.Output->GetPointData()->GetAbstractArray("Label"));
  CHECK(labels && labels->GetNumberOfValues() == 24 && labels->GetValue(0) == "CC-1" &&
        labels->GetValue(23) == "CC-24");
  CHECK(vtkSlicerMarkupsReader::CanReadFile(lps.c_str()) == 1);
  const std::string csv = Write("not_markups.csv", "x,y,z\n1,2,3\n");
  CHECK(vtkSlicerMarkupsReader::CanReadFile(csv.c_str()) == 0);
  CHECK(vtkSlicerMarkupsReader::CanReadFile((Scratch + "/absent.mrk.json").c_str()) == 0);

  // No coordinateSystem: the schema's default, LPS.
  std::string text = MarkupsFileJson({ MarkupJson("Curve", ring, false) });
  const std::string system = "\"coordinateSystem\": \"LPS\",";
  text.erase(text.find(system), system.size());
  const Read implicit = Run(Write("no_system.mrk.json", text));
  CHECK(implicit.Error.empty() && Mismatch(implicit.Output, ring, false) < 1e-12);
}

void TestKindsAndChoice()
{
  const std::vector<MarkupPoint> ring = Ring(10);
  // An open curve: one polyline, not closed.
  const Read curve =
    Run(Write("curve.mrk.json", MarkupsFileJson({ MarkupJson("Curve", ring, true) })));
  vtkNew<vtkIdList> ids;
  CHECK(curve.Output->GetNumberOfLines() == 1);
  if (curve.Output->GetNumberOfLines() == 1)
  {
    curve.Output->GetLines()->GetCellAtId(0, ids);
    CHECK(ids->GetNumberOfIds() == 10 && ids->GetId(9) == 9);
  }
  // A point list: vertices, in order.
  const Read list =
    Run(Write("points.mrk.json", MarkupsFileJson({ MarkupJson("Fiducial", ring, false) })));
  CHECK(list.Output->GetNumberOfVerts() == 10 && list.Output->GetNumberOfLines() == 0);
  CHECK(Mismatch(list.Output, ring, false) < 1e-12);
  // The first readable markup, or the one asked for.
  const std::vector<MarkupPoint> three = Ring(3);
  const std::string mixed =
    Write("mixed.mrk.json",
          MarkupsFileJson({ MarkupJson("Plane", three, false, "Plane"),
                            MarkupJson("ClosedCurve", ring, false, "Annulus"),
                            MarkupJson("Fiducial", three, false, "Tips") }));
  const Read first = Run(mixed);
  CHECK(first.Error.empty() && first.Output->GetNumberOfPoints() == 10);
  CHECK(FieldString(first.Output, "MarkupName") == "Annulus");
  const Read tips = Run(mixed, 2);
  CHECK(tips.Error.empty() && tips.Output->GetNumberOfPoints() == 3 &&
        FieldString(tips.Output, "MarkupType") == "Fiducial");
  // Units: micrometres are scaled to mm; the DICOM-style array form is understood.
  std::string micro = MarkupsFileJson({ MarkupJson("ClosedCurve", ring, false) });
  micro.replace(micro.find("\"coordinateUnits\": \"mm\""), 23, "\"coordinateUnits\": \"um\"");
  CHECK(Mismatch(Run(Write("micro.mrk.json", micro)).Output, ring, false, 1e-3) < 1e-12);
  std::string coded = MarkupsFileJson({ MarkupJson("ClosedCurve", ring, false) });
  coded.replace(coded.find("\"coordinateUnits\": \"mm\""),
                23,
                "\"coordinateUnits\": [\"mm\", \"UCUM\", \"millimeter\"]");
  const Read codedRead = Run(Write("coded.mrk.json", coded));
  CHECK(codedRead.Warning.empty() && Mismatch(codedRead.Output, ring, false) < 1e-12);
  // Points not placed yet are skipped, with a warning.
  std::vector<MarkupPoint> partial = ring;
  partial[4].Status = "undefined";
  const Read skipped =
    Run(Write("partial.mrk.json", MarkupsFileJson({ MarkupJson("ClosedCurve", partial, false) })));
  CHECK(skipped.Output->GetNumberOfPoints() == 9);
  CHECK(skipped.Warning.find("Skipped 1 control point") != std::string::npos);
}

void ExpectError(const std::string& name, const Read& read, const std::string& text)
{
  const bool ok = read.Error.find(text) != std::string::npos &&
                  read.Output->GetNumberOfPoints() == 0 && read.Output->GetNumberOfCells() == 0;
  if (!ok)
  {
    std::cerr << name << ": expected an error with '" << text << "' and an empty output, got '"
              << read.Error << "' and " << read.Output->GetNumberOfPoints() << " points\n";
  }
  CHECK(ok);
}

void TestBadFiles()
{
  const std::vector<MarkupPoint> ring = Ring(8);
  ExpectError("no file name", Run(""), "No FileName");
  ExpectError(
    "missing file", Run(Scratch + "/absent.mrk.json"), "Cannot open the Slicer markups file");
  // A missing comma on line 4: the message says where.
  const std::string broken =
    Write("broken.mrk.json",
          "{\n  \"@schema\": \"x\",\n  \"markups\": [\n    {\"type\": \"Curve\" "
          "\"controlPoints\": []}\n  ]\n}\n");
  const Read malformed = Run(broken);
  ExpectError("malformed JSON", malformed, "is not valid JSON: at line 4, column");
  std::cout << "malformed: " << malformed.Error << "\n";
  ExpectError(
    "truncated JSON", Run(Write("truncated.mrk.json", "{\"markups\": [")), "is not valid JSON");
  ExpectError(
    "top-level list", Run(Write("list.mrk.json", "[1, 2]")), "its top level is a JSON array");
  ExpectError("no markups key",
              Run(Write("nokey.mrk.json", "{\"@schema\": \"x\"}")),
              "it has no \"markups\" list");
  ExpectError("empty markups",
              Run(Write("empty.mrk.json", MarkupsFileJson({}))),
              "its \"markups\" list is empty");
  const std::vector<MarkupPoint> three = Ring(3);
  const std::string unusable = Write("unusable.mrk.json",
                                     MarkupsFileJson({ MarkupJson("Angle", three, false),
                                                       MarkupJson("ROI", three, false),
                                                       MarkupJson("Line", Ring(2), false) }));
  ExpectError("only angles, ROIs and lines", Run(unusable), "(its markups: Angle, ROI, Line)");
  ExpectError(
    "a plane asked for",
    Run(Write("plane.mrk.json", MarkupsFileJson({ MarkupJson("Plane", three, false) })), 0),
    "Markup 0 of " + Scratch + "/plane.mrk.json is of type Plane");
  ExpectError("an angle asked for", Run(unusable, 0), "is of type Angle");
  ExpectError("index out of range", Run(unusable, 5), "MarkupIndex 5 is out of range: ");
  ExpectError(
    "two-point curve",
    Run(Write("short.mrk.json", MarkupsFileJson({ MarkupJson("Curve", Ring(2), false) }))),
    "has 2 defined control points; a curve needs at least 3");
  std::vector<MarkupPoint> undefinedMost = Ring(4);
  undefinedMost[0].Status = undefinedMost[1].Status = "undefined";
  ExpectError("curve with two defined points",
              Run(Write("undefined.mrk.json",
                        MarkupsFileJson({ MarkupJson("ClosedCurve", undefinedMost, false) }))),
              "has 2 defined control points");
  const std::string nan = ReplaceCoordinate(
    MarkupsFileJson({ MarkupJson("ClosedCurve", ring, false, "Annulus") }), "\"CC-3\"", "NaN");
  ExpectError("NaN position",
              Run(Write("nan.mrk.json", nan)),
              "control point 2 ('CC-3') of the markup 0 (ClosedCurve 'Annulus')");
  ExpectError(
    "NaN position says non-finite", Run(Write("nan.mrk.json", nan)), "non-finite position (nan");
  const std::string infinite = ReplaceCoordinate(
    MarkupsFileJson({ MarkupJson("Curve", ring, false) }), "\"CC-1\"", "-Infinity");
  ExpectError(
    "infinite position", Run(Write("inf.mrk.json", infinite)), "non-finite position (-inf");
  std::string flat = MarkupsFileJson({ MarkupJson("Curve", ring, false) });
  const std::size_t p = flat.find("\"position\": [");
  flat.replace(p, flat.find("]", p) - p + 1, "\"position\": [1.0, 2.0]");
  ExpectError("two coordinates",
              Run(Write("flat.mrk.json", flat)),
              "has no position of three numbers: it has [1.0,2.0]");
  const std::string words =
    ReplaceCoordinate(MarkupsFileJson({ MarkupJson("Curve", ring, false) }), "\"CC-1\"", "\"one\"");
  ExpectError("a word for a coordinate",
              Run(Write("words.mrk.json", words)),
              "has no position of three numbers");
  std::string unknown = MarkupsFileJson({ MarkupJson("ClosedCurve", ring, false) });
  unknown.replace(unknown.find("\"LPS\""), 5, "\"XYZ\"");
  ExpectError("unknown coordinate system",
              Run(Write("xyz.mrk.json", unknown)),
              "has the unknown coordinate system 'XYZ'; Slicer writes LPS or RAS");
  // A label that reads "NaN" is a label, not a number.
  std::vector<MarkupPoint> named = Ring(5);
  named[1].Label = "NaN";
  const Read label =
    Run(Write("label.mrk.json", MarkupsFileJson({ MarkupJson("ClosedCurve", named, false) })));
  CHECK(label.Error.empty() && label.Output->GetNumberOfPoints() == 5);
}
}

int main(int argc, char* argv[])
{
  Scratch = argc > 2 ? argv[2] : "TestSlicerMarkupsReader.files";
  std::filesystem::create_directories(Scratch);
  TestCoordinateSystems();
  TestKindsAndChoice();
  TestBadFiles();
  return mitraltest::Finish("TestSlicerMarkupsReader");
}
