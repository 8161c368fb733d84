// SPDX-License-Identifier: BSD-3-Clause
#include "SlicerMarkups.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>

namespace mitral
{
std::string QuoteNonFiniteTokens(const std::string& text, std::vector<std::size_t>& inserted)
{
  static const char* const tokens[] = { "-Infinity", "Infinity", "NaN" };
  std::string out;
  out.reserve(text.size());
  bool inString = false;
  char previous = '[';
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    const char c = text[i];
    if (inString)
    {
      out += c;
      if (c == '\\' && i + 1 < text.size())
      {
        out += text[++i];
      }
      else if (c == '"')
      {
        inString = false;
      }
      continue;
    }
    bool replaced = false;
    if (previous == '[' || previous == ',' || previous == ':')
    {
      for (const char* token : tokens)
      {
        const std::size_t length = std::char_traits<char>::length(token);
        const bool ends =
          i + length >= text.size() || !std::isalnum(static_cast<unsigned char>(text[i + length]));
        if (text.compare(i, length, token) == 0 && ends)
        {
          out += '"';
          out += token;
          out += '"';
          inserted.push_back(i);
          i += length - 1;
          previous = 'x';
          replaced = true;
          break;
        }
      }
    }
    if (replaced)
    {
      continue;
    }
    out += c;
    if (c == '"')
    {
      inString = true;
    }
    if (!std::isspace(static_cast<unsigned char>(c)))
    {
      previous = c;
    }
  }
  return out;
}

std::size_t OffsetBeforeQuoting(std::size_t offset, const std::vector<std::size_t>& inserted)
{
  for (std::size_t k = 0; k < inserted.size() && inserted[k] + 2 * (k + 1) <= offset; ++k)
  {
    offset -= 2;
  }
  return offset;
}

std::string LineAndColumn(const std::string& text, std::size_t offset)
{
  offset = std::min(offset, text.size());
  std::size_t line = 1;
  std::size_t lineStart = 0;
  for (std::size_t k = 0; k < offset; ++k)
  {
    if (text[k] == '\n')
    {
      ++line;
      lineStart = k + 1;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(offset - lineStart + 1);
}

std::string ParserMessageDetail(const std::string& message)
{
  const std::size_t column = message.find("column");
  const std::size_t colon = column == std::string::npos ? column : message.find(": ", column);
  return colon == std::string::npos ? message : message.substr(colon + 2);
}

bool IsReadableMarkupType(const std::string& type)
{
  return type == "Curve" || type == "ClosedCurve" || type == "Fiducial" || type == "PointList";
}

double MillimetresPerUnit(const std::string& units)
{
  if (units == "mm")
  {
    return 1.0;
  }
  if (units == "um")
  {
    return 1e-3;
  }
  if (units == "cm")
  {
    return 10.0;
  }
  if (units == "m")
  {
    return 1000.0;
  }
  return 0.0;
}

bool ReadMarkupCoordinate(const MarkupScalar& scalar, double& x)
{
  if (scalar.Kind == MarkupScalar::Number)
  {
    x = scalar.Value;
    return true;
  }
  if (scalar.Kind == MarkupScalar::String)
  {
    const std::string& text = scalar.Text;
    if (text == "NaN" || text == "Infinity" || text == "-Infinity")
    {
      x = text == "NaN" ? std::numeric_limits<double>::quiet_NaN()
                        : (text[0] == '-' ? -1.0 : 1.0) * std::numeric_limits<double>::infinity();
      return true;
    }
  }
  return false;
}

int ChooseMarkup(const std::vector<std::string>& types,
                 int requested,
                 const std::string& file,
                 std::string* error)
{
  std::ostringstream message;
  const int count = static_cast<int>(types.size());
  int index = requested;
  if (index >= count)
  {
    message << "MarkupIndex " << index << " is out of range: " << file << " holds " << count
            << (count == 1 ? " markup." : " markups.");
  }
  else if (index < 0)
  {
    std::string listed;
    for (int k = 0; k < count && index < 0; ++k)
    {
      const std::string& type = types[static_cast<std::size_t>(k)];
      if (IsReadableMarkupType(type))
      {
        index = k;
      }
      listed += (k ? ", " : "") + type;
    }
    if (index < 0)
    {
      message << file
              << " holds no curve, closed curve or point list markup (its markups: " << listed
              << "); the reader takes a Curve, a ClosedCurve or a Fiducial list.";
    }
  }
  else if (!IsReadableMarkupType(types[static_cast<std::size_t>(index)]))
  {
    message << "Markup " << index << " of " << file << " is of type "
            << types[static_cast<std::size_t>(index)]
            << "; the reader takes a Curve, a ClosedCurve or a Fiducial (point) list.";
  }
  if (!message.str().empty())
  {
    if (error)
    {
      *error = message.str();
    }
    return -1;
  }
  return index;
}

std::string MarkupPhrase(int index,
                         const std::string& type,
                         const std::string& name,
                         const std::string& file)
{
  return "markup " + std::to_string(index) + " (" + type + (name.empty() ? "" : " '" + name + "'") +
         ") of " + file;
}

bool ReadMarkupPoints(const MarkupDescription& markup,
                      const std::string& phrase,
                      MarkupFrame frame,
                      MarkupPoints& points,
                      std::string* error)
{
  points = MarkupPoints();
  std::ostringstream message;
  const auto fail = [&]()
  {
    if (error)
    {
      *error = message.str();
    }
    return false;
  };

  // Coordinate system (the schema's default is LPS) and units (default mm).
  std::string system = markup.CoordinateSystem.value_or("LPS");
  for (char& c : system)
  {
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  if (system != "LPS" && system != "RAS")
  {
    message << "The " << phrase << " has the unknown coordinate system '" << system
            << "'; Slicer writes LPS or RAS.";
    return fail();
  }
  double scale = 1.0;
  if (markup.CoordinateUnits)
  {
    scale = MillimetresPerUnit(*markup.CoordinateUnits);
    if (scale == 0.0)
    {
      points.Warnings.push_back("The " + phrase + " has the unknown coordinate units '" +
                                *markup.CoordinateUnits +
                                "'; the positions are read as millimetres.");
      scale = 1.0;
    }
  }
  const bool flip = (system == "RAS") != (frame == MarkupFrame::RAS);

  if (!markup.ControlPointsNotList.empty())
  {
    message << "The " << phrase << " has \"controlPoints\" of JSON type "
            << markup.ControlPointsNotList << ", not a list.";
    return fail();
  }
  int skipped = 0;
  for (std::size_t k = 0; k < markup.ControlPoints.size(); ++k)
  {
    const MarkupControlPoint& point = markup.ControlPoints[k];
    if (point.PositionStatus == "undefined" || point.PositionStatus == "missing")
    {
      ++skipped;
      continue;
    }
    const std::string which = "control point " + std::to_string(k) +
                              (point.Label.empty() ? "" : " ('" + point.Label + "')") + " of the " +
                              phrase;
    std::array<double, 3> x = { 0.0, 0.0, 0.0 };
    if (!point.HasPosition || !point.PositionIsList || point.Position.size() != 3 ||
        !ReadMarkupCoordinate(point.Position[0], x[0]) ||
        !ReadMarkupCoordinate(point.Position[1], x[1]) ||
        !ReadMarkupCoordinate(point.Position[2], x[2]))
    {
      message << "The " << which << " has no position of three numbers"
              << (point.HasPosition ? ": it has " + point.PositionJson : std::string()) << ".";
      return fail();
    }
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      message << "The " << which << " has a non-finite position (" << x[0] << ", " << x[1] << ", "
              << x[2] << ").";
      return fail();
    }
    for (double& c : x)
    {
      c *= scale;
    }
    if (flip)
    {
      x[0] = -x[0];
      x[1] = -x[1];
    }
    points.Positions.push_back(x);
    points.Labels.push_back(point.Label);
  }
  const std::size_t n = points.Positions.size();
  points.Curve = markup.Type == "Curve" || markup.Type == "ClosedCurve";
  points.Closed = markup.Type == "ClosedCurve";
  if (points.Curve && n < 3)
  {
    message << "The " << phrase << " has " << n
            << " defined control points; a curve needs at least 3.";
    return fail();
  }
  if (n == 0)
  {
    message << "The " << phrase << " has no defined control points.";
    return fail();
  }
  if (skipped > 0)
  {
    points.Warnings.push_back("Skipped " + std::to_string(skipped) + " control point(s) of the " +
                              phrase + " whose position is undefined.");
  }
  return true;
}
}
