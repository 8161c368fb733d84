// SPDX-License-Identifier: BSD-3-Clause
// The markups interpretation on hand-built values: the non-finite tokens quoted (and their
// offsets), error positions taken back to the file, the markup chosen by type, the units, the
// coordinate systems (RAS <-> LPS), the undefined points skipped in order, and every refusal
// with its message.
#include "SlicerMarkups.h"
#include "TestHarness.h"

#include <cmath>
#include <string>
#include <vector>

using mitral::MarkupControlPoint;
using mitral::MarkupDescription;
using mitral::MarkupFrame;
using mitral::MarkupPoints;
using mitral::MarkupScalar;

namespace
{
bool Contains(const std::string& text, const std::string& part)
{
  const bool found = text.find(part) != std::string::npos;
  if (!found)
  {
    std::cerr << "  '" << text << "' does not contain '" << part << "'\n";
  }
  return found;
}

MarkupScalar Number(double value)
{
  MarkupScalar scalar;
  scalar.Kind = MarkupScalar::Number;
  scalar.Value = value;
  return scalar;
}

MarkupScalar String(const std::string& text)
{
  MarkupScalar scalar;
  scalar.Kind = MarkupScalar::String;
  scalar.Text = text;
  return scalar;
}

MarkupControlPoint Point(double x,
                         double y,
                         double z,
                         const std::string& label,
                         const std::string& status = "defined")
{
  MarkupControlPoint point;
  point.Label = label;
  point.PositionStatus = status;
  point.HasPosition = true;
  point.PositionIsList = true;
  point.Position = { Number(x), Number(y), Number(z) };
  return point;
}

MarkupDescription Markup(const std::string& type, std::vector<MarkupControlPoint> points)
{
  MarkupDescription markup;
  markup.Type = type;
  markup.Name = "Annulus";
  markup.ControlPoints = std::move(points);
  return markup;
}

const std::string Phrase = "markup 0 (ClosedCurve 'Annulus') of a.mrk.json";

void TestQuoting()
{
  std::vector<std::size_t> inserted;
  // '[' at 0, NaN at 1, -Infinity at 5, a string holding NaN at 16..20, Infinity at 23.
  const std::string text = "[NaN,-Infinity, \"NaN\", Infinity]";
  CHECK(mitral::QuoteNonFiniteTokens(text, inserted) ==
        "[\"NaN\",\"-Infinity\", \"NaN\", \"Infinity\"]");
  CHECK((inserted == std::vector<std::size_t>{ 1, 5, 23 }));

  // After ':' too; not inside strings (an escaped quote does not end one); not when a letter
  // or digit follows; not after anything but '[', ',' or ':'.
  inserted.clear();
  CHECK(mitral::QuoteNonFiniteTokens("{\"k\": NaN}", inserted) == "{\"k\": \"NaN\"}");
  CHECK((inserted == std::vector<std::size_t>{ 6 }));
  inserted.clear();
  CHECK(mitral::QuoteNonFiniteTokens("[\"a\\\"NaN\", NaN]", inserted) == "[\"a\\\"NaN\", \"NaN\"]");
  CHECK((inserted == std::vector<std::size_t>{ 11 }));
  inserted.clear();
  const std::string untouched = "{\"x\": NaNo, \"y\": Infinity2, \"z\": 1 NaN}";
  CHECK(mitral::QuoteNonFiniteTokens(untouched, inserted) == untouched);
  CHECK(inserted.empty());

  // A parser's offset in the quoted text, back in the file: x is at 15 after two quoted
  // tokens and at 11 in the file.
  inserted.clear();
  const std::string two = "[NaN, NaN, x]";
  const std::string quoted = mitral::QuoteNonFiniteTokens(two, inserted);
  CHECK(quoted.find('x') == 15);
  CHECK(mitral::OffsetBeforeQuoting(15, inserted) == 11);
  CHECK(two[11] == 'x');
  CHECK(mitral::OffsetBeforeQuoting(0, inserted) == 0);
  CHECK(mitral::OffsetBeforeQuoting(8, inserted) == 6); // the second token's opening quote
  CHECK(mitral::OffsetBeforeQuoting(15, {}) == 15);

  CHECK(mitral::LineAndColumn("ab\ncd\nef", 0) == "line 1, column 1");
  CHECK(mitral::LineAndColumn("ab\ncd\nef", 4) == "line 2, column 2");
  CHECK(mitral::LineAndColumn("ab\ncd\nef", 99) == "line 3, column 3");
  CHECK(mitral::ParserMessageDetail("[json.exception.parse_error.101] parse error at line 3, "
                                    "column 7: syntax error while parsing value") ==
        "syntax error while parsing value");
  CHECK(mitral::ParserMessageDetail("no position here") == "no position here");
}

void TestValues()
{
  CHECK(mitral::MillimetresPerUnit("mm") == 1.0);
  CHECK(mitral::MillimetresPerUnit("um") == 1e-3);
  CHECK(mitral::MillimetresPerUnit("cm") == 10.0);
  CHECK(mitral::MillimetresPerUnit("m") == 1000.0);
  CHECK(mitral::MillimetresPerUnit("in") == 0.0);
  CHECK(mitral::MillimetresPerUnit("MM") == 0.0);

  for (const char* type : { "Curve", "ClosedCurve", "Fiducial", "PointList" })
  {
    CHECK(mitral::IsReadableMarkupType(type));
  }
  for (const char* type : { "Line", "Angle", "Plane", "ROI", "curve", "" })
  {
    CHECK(!mitral::IsReadableMarkupType(type));
  }

  double x = 0.0;
  CHECK(mitral::ReadMarkupCoordinate(Number(-2.5), x) && x == -2.5);
  CHECK(mitral::ReadMarkupCoordinate(String("NaN"), x) && std::isnan(x));
  CHECK(mitral::ReadMarkupCoordinate(String("Infinity"), x) && std::isinf(x) && x > 0.0);
  CHECK(mitral::ReadMarkupCoordinate(String("-Infinity"), x) && std::isinf(x) && x < 0.0);
  CHECK(!mitral::ReadMarkupCoordinate(String("nan"), x));
  CHECK(!mitral::ReadMarkupCoordinate(String("1.5"), x));
  CHECK(!mitral::ReadMarkupCoordinate(MarkupScalar(), x));
}

void TestChoice()
{
  const std::vector<std::string> types = { "Line", "JSON array", "ClosedCurve", "Curve" };
  std::string error;
  CHECK(mitral::ChooseMarkup(types, -1, "f.mrk.json", &error) == 2);
  CHECK(mitral::ChooseMarkup(types, 3, "f.mrk.json", &error) == 3);
  CHECK(mitral::ChooseMarkup(types, 0, "f.mrk.json", &error) == -1);
  CHECK(error == "Markup 0 of f.mrk.json is of type Line; the reader takes a Curve, a ClosedCurve "
                 "or a Fiducial (point) list.");
  CHECK(mitral::ChooseMarkup(types, 4, "f.mrk.json", &error) == -1);
  CHECK(error == "MarkupIndex 4 is out of range: f.mrk.json holds 4 markups.");
  CHECK(mitral::ChooseMarkup({ "Curve" }, 1, "f.mrk.json", &error) == -1);
  CHECK(error == "MarkupIndex 1 is out of range: f.mrk.json holds 1 markup.");
  CHECK(mitral::ChooseMarkup({ "Line", "Angle" }, -1, "f.mrk.json", &error) == -1);
  CHECK(Contains(error,
                 "holds no curve, closed curve or point list markup (its markups: Line, "
                 "Angle)"));
  CHECK(mitral::ChooseMarkup({ "Angle", "Fiducial" }, -1, "f.mrk.json", nullptr) == 1);

  CHECK(mitral::MarkupPhrase(2, "ClosedCurve", "Annulus", "a.mrk.json") ==
        "markup 2 (ClosedCurve 'Annulus') of a.mrk.json");
  CHECK(mitral::MarkupPhrase(0, "Curve", "", "a.mrk.json") == "markup 0 (Curve) of a.mrk.json");
}

void TestFramesAndUnits()
{
  MarkupDescription markup =
    Markup("ClosedCurve",
           { Point(1.0, 2.0, 3.0, "A"), Point(-4.0, 5.5, 0.0, "B"), Point(0.0, -1.0, 7.0, "C") });
  MarkupPoints points;
  std::string error;

  // No system or units given: LPS millimetres, kept as they are in LPS, x and y negated in RAS.
  CHECK(mitral::ReadMarkupPoints(markup, Phrase, MarkupFrame::LPS, points, &error));
  CHECK(points.Positions.size() == 3 && points.Curve && points.Closed && points.Warnings.empty());
  CHECK((points.Positions[1] == std::array<double, 3>{ -4.0, 5.5, 0.0 }));
  CHECK((points.Labels == std::vector<std::string>{ "A", "B", "C" }));
  CHECK(mitral::ReadMarkupPoints(markup, Phrase, MarkupFrame::RAS, points, &error));
  CHECK((points.Positions[1] == std::array<double, 3>{ 4.0, -5.5, 0.0 }));

  // RAS centimetres (any case): LPS = (-x, -y, z) × 10; in RAS only the scale.
  markup.CoordinateSystem = "ras";
  markup.CoordinateUnits = "cm";
  CHECK(mitral::ReadMarkupPoints(markup, Phrase, MarkupFrame::LPS, points, &error));
  CHECK((points.Positions[0] == std::array<double, 3>{ -10.0, -20.0, 30.0 }));
  CHECK((points.Positions[2] == std::array<double, 3>{ 0.0, 10.0, 70.0 }));
  CHECK(mitral::ReadMarkupPoints(markup, Phrase, MarkupFrame::RAS, points, &error));
  CHECK((points.Positions[0] == std::array<double, 3>{ 10.0, 20.0, 30.0 }));
  markup.CoordinateUnits = "um";
  CHECK(mitral::ReadMarkupPoints(markup, Phrase, MarkupFrame::RAS, points, &error));
  CHECK_NEAR(points.Positions[1][1], 5.5e-3, 1e-18);

  // Unknown units: millimetres, with a warning naming them.
  markup.CoordinateUnits = "in";
  CHECK(mitral::ReadMarkupPoints(markup, Phrase, MarkupFrame::RAS, points, &error));
  CHECK((points.Positions[0] == std::array<double, 3>{ 1.0, 2.0, 3.0 }));
  CHECK(points.Warnings.size() == 1 &&
        points.Warnings[0] == "The " + Phrase +
                                " has the unknown coordinate units 'in'; the positions are read "
                                "as millimetres.");

  // An unknown system is refused, named.
  markup.CoordinateSystem = "Xyz";
  CHECK(!mitral::ReadMarkupPoints(markup, Phrase, MarkupFrame::LPS, points, &error));
  CHECK(error == "The " + Phrase +
                   " has the unknown coordinate system 'XYZ'; Slicer writes LPS "
                   "or RAS.");
  markup.CoordinateSystem = "";
  CHECK(!mitral::ReadMarkupPoints(markup, Phrase, MarkupFrame::LPS, points, &error));
  CHECK(Contains(error, "unknown coordinate system ''"));
}

void TestPointsAndRefusals()
{
  MarkupPoints points;
  std::string error;

  // Undefined and missing points are skipped; the others keep the file's order.
  MarkupDescription curve = Markup("Curve",
                                   { Point(1, 0, 0, "P-1"),
                                     Point(9, 9, 9, "P-2", "undefined"),
                                     Point(2, 0, 0, "P-3"),
                                     Point(9, 9, 9, "P-4", "missing"),
                                     Point(3, 0, 0, "P-5") });
  CHECK(mitral::ReadMarkupPoints(curve, Phrase, MarkupFrame::LPS, points, &error));
  CHECK(points.Curve && !points.Closed);
  CHECK((points.Labels == std::vector<std::string>{ "P-1", "P-3", "P-5" }));
  CHECK(points.Positions.size() == 3 && points.Positions[2][0] == 3.0);
  CHECK(points.Warnings.size() == 1 && points.Warnings[0] == "Skipped 2 control point(s) of the " +
                                                               Phrase +
                                                               " whose position is undefined.");

  // A curve needs three defined points, a point list one.
  curve.ControlPoints.erase(curve.ControlPoints.begin());
  CHECK(!mitral::ReadMarkupPoints(curve, Phrase, MarkupFrame::LPS, points, &error));
  CHECK(error == "The " + Phrase + " has 2 defined control points; a curve needs at least 3.");
  MarkupDescription list = Markup("Fiducial", { Point(1, 2, 3, "F-1") });
  CHECK(mitral::ReadMarkupPoints(list, Phrase, MarkupFrame::LPS, points, &error));
  CHECK(!points.Curve && points.Positions.size() == 1);
  list.ControlPoints[0].PositionStatus = "undefined";
  CHECK(!mitral::ReadMarkupPoints(list, Phrase, MarkupFrame::LPS, points, &error));
  CHECK(error == "The " + Phrase + " has no defined control points.");

  // Positions that are not three finite numbers.
  MarkupDescription bad = Markup("PointList", { Point(1, 2, 3, "F-1"), Point(4, 5, 6, "F-2") });
  bad.ControlPoints[1].Position[1] = String("NaN");
  CHECK(!mitral::ReadMarkupPoints(bad, Phrase, MarkupFrame::LPS, points, &error));
  CHECK(error ==
        "The control point 1 ('F-2') of the " + Phrase + " has a non-finite position (4, nan, 6).");
  bad.ControlPoints[1].Position[1] = String("-Infinity");
  CHECK(!mitral::ReadMarkupPoints(bad, Phrase, MarkupFrame::LPS, points, &error));
  CHECK(Contains(error, "non-finite position (4, -inf, 6)"));
  bad.ControlPoints[1].Position[1] = String("five");
  bad.ControlPoints[1].PositionJson = "[4, \"five\", 6]";
  CHECK(!mitral::ReadMarkupPoints(bad, Phrase, MarkupFrame::LPS, points, &error));
  CHECK(error == "The control point 1 ('F-2') of the " + Phrase +
                   " has no position of three numbers: it has [4, \"five\", 6].");
  bad.ControlPoints[1].Position.pop_back();
  bad.ControlPoints[1].PositionJson = "[4, 5]";
  CHECK(!mitral::ReadMarkupPoints(bad, Phrase, MarkupFrame::LPS, points, &error));
  CHECK(Contains(error, "has no position of three numbers: it has [4, 5]."));
  bad.ControlPoints[1] = MarkupControlPoint();
  CHECK(!mitral::ReadMarkupPoints(bad, Phrase, MarkupFrame::LPS, points, &error));
  CHECK(error == "The control point 1 of the " + Phrase + " has no position of three numbers.");

  // "controlPoints" that is not a list; an unknown-units warning found before an error stays.
  MarkupDescription notList = Markup("Curve", {});
  notList.ControlPointsNotList = "object";
  notList.CoordinateUnits = "ft";
  CHECK(!mitral::ReadMarkupPoints(notList, Phrase, MarkupFrame::LPS, points, &error));
  CHECK(error == "The " + Phrase + " has \"controlPoints\" of JSON type object, not a list.");
  CHECK(points.Warnings.size() == 1 && Contains(points.Warnings[0], "units 'ft'"));
}
}

int main()
{
  TestQuoting();
  TestValues();
  TestChoice();
  TestFramesAndUnits();
  TestPointsAndRefusals();
  return mitraltest::Finish("TestSlicerMarkups");
}
