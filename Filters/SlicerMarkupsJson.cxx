// SPDX-License-Identifier: BSD-3-Clause
#include "SlicerMarkupsJson.h"

#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)

#include <algorithm>
#include <cstddef>
#include <utility>

namespace
{
using Json = nlohmann::json;

std::string TypeOf(const Json& markup)
{
  if (markup.is_object() && markup.contains("type") && markup["type"].is_string())
  {
    return markup["type"].get<std::string>();
  }
  return markup.is_object() ? "markup without a type" : std::string("JSON ") + markup.type_name();
}

/// A string member of @p object, "" when it is absent or not a string.
std::string StringMember(const Json& object, const char* key)
{
  return object.is_object() && object.contains(key) && object[key].is_string()
           ? object[key].get<std::string>()
           : "";
}

/// A string value as it is, any other value as JSON text.
std::string TextOf(const Json& value)
{
  return value.is_string() ? value.get<std::string>() : value.dump();
}

mitral::MarkupScalar ScalarOf(const Json& value)
{
  mitral::MarkupScalar scalar;
  if (value.is_number())
  {
    scalar.Kind = mitral::MarkupScalar::Number;
    scalar.Value = value.get<double>();
  }
  else if (value.is_string())
  {
    scalar.Kind = mitral::MarkupScalar::String;
    scalar.Text = value.get<std::string>();
  }
  return scalar;
}

mitral::MarkupControlPoint PointOf(const Json& entry)
{
  mitral::MarkupControlPoint point;
  point.Label = StringMember(entry, "label");
  point.PositionStatus = StringMember(entry, "positionStatus");
  point.HasPosition = entry.is_object() && entry.contains("position");
  if (point.HasPosition)
  {
    const Json& position = entry["position"];
    point.PositionIsList = position.is_array();
    const bool threeValues = point.PositionIsList && position.size() == 3;
    for (std::size_t k = 0; threeValues && k < 3; ++k)
    {
      point.Position.push_back(ScalarOf(position[k]));
    }
    const auto number = [](const mitral::MarkupScalar& c)
    { return c.Kind == mitral::MarkupScalar::Number; };
    if (!threeValues || !std::all_of(point.Position.begin(), point.Position.end(), number))
    {
      point.PositionJson = position.dump(); // only what a message quotes
    }
  }
  return point;
}

mitral::MarkupDescription MarkupOf(const Json& markup)
{
  mitral::MarkupDescription description;
  description.Type = TypeOf(markup);
  description.Name = StringMember(markup, "name");
  if (!markup.is_object())
  {
    return description;
  }
  if (markup.contains("coordinateSystem"))
  {
    description.CoordinateSystem = TextOf(markup["coordinateSystem"]);
  }
  if (markup.contains("coordinateUnits"))
  {
    const Json& value = markup["coordinateUnits"];
    description.CoordinateUnits = TextOf(value.is_array() && !value.empty() ? value[0] : value);
  }
  if (markup.contains("controlPoints"))
  {
    const Json& list = markup["controlPoints"];
    if (!list.is_array())
    {
      description.ControlPointsNotList = list.type_name();
      return description;
    }
    for (const Json& entry : list)
    {
      description.ControlPoints.push_back(PointOf(entry));
    }
  }
  return description;
}
}

namespace mitral
{
bool ParseMarkupsJson(const std::string& text,
                      const std::string& file,
                      std::vector<MarkupDescription>& markups,
                      std::string* error)
{
  markups.clear();
  std::string problem;
  std::vector<std::size_t> inserted;
  Json root;
  try
  {
    root = Json::parse(QuoteNonFiniteTokens(text, inserted));
  }
  catch (const Json::parse_error& e)
  {
    // The parser's position, back in the file as written.
    const std::size_t offset = OffsetBeforeQuoting(e.byte > 0 ? e.byte - 1 : 0, inserted);
    problem = file + " is not valid JSON: at " + LineAndColumn(text, offset) + ": " +
              ParserMessageDetail(e.what()) + ".";
  }
  catch (const Json::exception& e)
  {
    problem = file + " cannot be read as JSON: " + e.what() + ".";
  }
  if (problem.empty() && (!root.is_object() || !root.contains("markups") ||
                          !root["markups"].is_array() || root["markups"].empty()))
  {
    problem = file + " holds no markups: " +
              (!root.is_object()
                 ? std::string("its top level is a JSON ") + root.type_name() + ", not an object"
               : !root.contains("markups")   ? std::string("it has no \"markups\" list")
               : !root["markups"].is_array() ? std::string("its \"markups\" is a JSON ") +
                                                 root["markups"].type_name() + ", not a list"
                                             : std::string("its \"markups\" list is empty")) +
              ".";
  }
  if (!problem.empty())
  {
    if (error)
    {
      *error = problem;
    }
    return false;
  }
  for (const Json& markup : root["markups"])
  {
    markups.push_back(MarkupOf(markup));
  }
  return true;
}
}
