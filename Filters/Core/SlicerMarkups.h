// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SlicerMarkups.h
 * @brief What a 3D Slicer markups file (.mrk.json) says: which markup to read, its control
 *        points in file order, in mm, in the frame asked for.
 *
 * The JSON parser stays with the reader; this unit takes the values it found in plain structs
 * (MarkupDescription) and interprets them as Slicer's markups schema (markups-schema-v1.0.x)
 * defines them:
 * - the types read: Curve and ClosedCurve (a polyline through the points, closed for the
 *   latter) and Fiducial / PointList (points); Line, Angle, Plane, ROI are not;
 * - "coordinateSystem": "LPS" (the default) or "RAS", any case; RAS = (−x, −y, z) of LPS;
 * - "coordinateUnits": "mm" (the default), "um", "cm", "m"; another is read as mm, with a
 *   warning;
 * - control points whose "positionStatus" is "undefined" or "missing" are skipped (with a
 *   warning), the others keep the file's order; a curve needs 3 of them, a point list 1;
 * - a position is three numbers, NaN / Infinity / -Infinity (as Python's json module writes
 *   them) being read, then refused as non-finite.
 * It also prepares the text for a strict JSON parser: QuoteNonFiniteTokens turns those three
 * tokens into strings, and OffsetBeforeQuoting takes a parser's error position back to the
 * file as written.
 */
#ifndef MitralKit_SlicerMarkups_h
#define MitralKit_SlicerMarkups_h

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace mitral
{
/// @p text with every unquoted NaN, Infinity and -Infinity value (after '[', ',' or ':', not
/// followed by a letter or digit) put in double quotes; strings are left alone. @p inserted
/// receives the offset in @p text of each quoted token, in order (each adds two characters).
std::string QuoteNonFiniteTokens(const std::string& text, std::vector<std::size_t>& inserted);

/// The offset in the original text of byte @p offset of QuoteNonFiniteTokens' output.
std::size_t OffsetBeforeQuoting(std::size_t offset, const std::vector<std::size_t>& inserted);

/// "line L, column C" (both from 1) of byte @p offset (from 0) of @p text.
std::string LineAndColumn(const std::string& text, std::size_t offset);

/// A parser message with its own position prefix removed: the text after "column N: ", or the
/// whole message when it has none.
std::string ParserMessageDetail(const std::string& message);

/// True for the markup types the reader takes: Curve, ClosedCurve, Fiducial, PointList.
bool IsReadableMarkupType(const std::string& type);

/// Millimetres per unit of Slicer's @p units ("mm", "um", "cm", "m"); 0 when unknown.
double MillimetresPerUnit(const std::string& units);

/// A scalar of the JSON file as the parser found it.
struct MarkupScalar
{
  enum Kinds
  {
    Number,
    String,
    Other,
  };
  Kinds Kind = Other;
  double Value = 0.0; ///< for a Number
  std::string Text;   ///< for a String
};

/// The value of a coordinate: a number, or NaN, Infinity, -Infinity as a string. False for
/// anything else.
bool ReadMarkupCoordinate(const MarkupScalar& scalar, double& x);

/// One entry of a markup's "controlPoints" list.
struct MarkupControlPoint
{
  std::string Label;          ///< "label" when it is a string, else ""
  std::string PositionStatus; ///< "positionStatus" when it is a string, else ""
  bool HasPosition = false;   ///< the entry is an object with a "position"
  std::string PositionJson;   ///< that "position" as JSON text, for messages
  bool PositionIsList = false;
  std::vector<MarkupScalar> Position; ///< its elements, when it is a list of three
};

/// One entry of the file's "markups" list.
struct MarkupDescription
{
  std::string Type; ///< "type", or what the entry is when it has none (see the reader)
  std::string Name; ///< "name" when it is a string, else ""
  std::optional<std::string> CoordinateSystem; ///< as written (JSON text when not a string)
  std::optional<std::string> CoordinateUnits;  ///< idem; the first element of a list
  std::string ControlPointsNotList; ///< JSON type of "controlPoints" when not a list, else ""
  std::vector<MarkupControlPoint> ControlPoints;
};

/// The markup to read among markups of @p types (one per entry of the "markups" list):
/// @p requested when >= 0, otherwise the first Curve, ClosedCurve or point list. -1, with
/// @p error naming the problem and @p file, when @p requested is out of range, names a markup
/// of another type, or when no markup is readable.
int ChooseMarkup(const std::vector<std::string>& types,
                 int requested,
                 const std::string& file,
                 std::string* error);

/// "markup I (TYPE 'NAME') of FILE", the phrase messages name a markup by.
std::string MarkupPhrase(int index,
                         const std::string& type,
                         const std::string& name,
                         const std::string& file);

enum class MarkupFrame
{
  LPS,
  RAS,
};

/// A markup's defined control points, ready for a polyline or vertices.
struct MarkupPoints
{
  std::vector<std::array<double, 3>> Positions; ///< mm, in the frame asked for, file order
  std::vector<std::string> Labels;              ///< one per position
  bool Curve = false;                           ///< Curve or ClosedCurve: a polyline
  bool Closed = false;                          ///< ClosedCurve: the polyline returns to 0
  std::vector<std::string> Warnings;            ///< unknown units, skipped points
};

/// Interprets @p markup (called @p phrase in messages, see MarkupPhrase) as the points of
/// @p points in @p frame. False, with @p error naming the problem and the value, for an
/// unknown coordinate system, "controlPoints" that is not a list, a defined point whose
/// position is not three numbers or not finite, a curve with fewer than 3 defined points or a
/// point list with none. Warnings found before an error stay in points.Warnings.
bool ReadMarkupPoints(const MarkupDescription& markup,
                      const std::string& phrase,
                      MarkupFrame frame,
                      MarkupPoints& points,
                      std::string* error);
}

#endif
