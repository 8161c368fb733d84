// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicerMarkupsReader.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)

#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkSlicerMarkupsReader);

namespace
{
using Json = nlohmann::json;

/// JSON has no NaN or infinity, but Python's json module (and other writers) put NaN, Infinity
/// and -Infinity in files. They become strings here, so that a position holding one is reported
/// as non-finite rather than the file as malformed. @p inserted receives the original offset of
/// each replacement (each adds two quote characters).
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

/// "line L, column C" of byte @p offset (0-based) of @p text.
std::string Where(const std::string& text, std::size_t offset)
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

bool IsReadableType(const std::string& type)
{
  return type == "Curve" || type == "ClosedCurve" || type == "Fiducial" || type == "PointList";
}

std::string TypeOf(const Json& markup)
{
  if (markup.is_object() && markup.contains("type") && markup["type"].is_string())
  {
    return markup["type"].get<std::string>();
  }
  return markup.is_object() ? "markup without a type" : std::string("JSON ") + markup.type_name();
}

/// A coordinate: a number, or one of the non-finite tokens QuoteNonFiniteTokens quoted.
bool ReadCoordinate(const Json& value, double& x)
{
  if (value.is_number())
  {
    x = value.get<double>();
    return true;
  }
  if (value.is_string())
  {
    const std::string text = value.get<std::string>();
    if (text == "NaN" || text == "Infinity" || text == "-Infinity")
    {
      x = text == "NaN" ? std::numeric_limits<double>::quiet_NaN()
                        : (text[0] == '-' ? -1.0 : 1.0) * std::numeric_limits<double>::infinity();
      return true;
    }
  }
  return false;
}

/// Millimetres per unit of @p units (0 when unknown).
double MillimetresPer(const std::string& units)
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

vtkSmartPointer<vtkStringArray> NewStringField(const char* name, const std::string& value)
{
  auto array = vtkSmartPointer<vtkStringArray>::New();
  array->SetName(name);
  array->InsertNextValue(value);
  return array;
}
}

vtkSlicerMarkupsReader::vtkSlicerMarkupsReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkSlicerMarkupsReader::~vtkSlicerMarkupsReader()
{
  this->SetFileName(nullptr);
}

void vtkSlicerMarkupsReader::SetOutputCoordinateSystem(int system)
{
  if (system != LPS && system != RAS)
  {
    vtkErrorMacro(<< "OutputCoordinateSystem " << system
                  << " is not one of 0 (LPS) and 1 (RAS); it stays " << this->OutputCoordinateSystem
                  << ".");
    return;
  }
  if (system != this->OutputCoordinateSystem)
  {
    this->OutputCoordinateSystem = system;
    this->Modified();
  }
}

int vtkSlicerMarkupsReader::CanReadFile(const char* name)
{
  std::ifstream in(name ? name : "", std::ios::binary);
  if (!in)
  {
    return 0;
  }
  std::string head(65536, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::size_t first = head.find_first_not_of(" \t\r\n");
  return first != std::string::npos && head[first] == '{' &&
         head.find("\"markups\"") != std::string::npos;
}

int vtkSlicerMarkupsReader::RequestData(vtkInformation*,
                                        vtkInformationVector**,
                                        vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No FileName is set for the Slicer markups (.mrk.json).");
    return 1;
  }
  const std::string file = this->FileName;
  std::ifstream in(file, std::ios::binary);
  if (!in)
  {
    vtkErrorMacro(<< "Cannot open the Slicer markups file " << file
                  << ": it does not exist or is not readable.");
    return 1;
  }
  std::ostringstream contents;
  contents << in.rdbuf();
  const std::string text = contents.str();

  std::vector<std::size_t> inserted;
  const std::string quoted = QuoteNonFiniteTokens(text, inserted);
  Json root;
  try
  {
    root = Json::parse(quoted);
  }
  catch (const Json::parse_error& e)
  {
    // Map the parser's position back to the file as written.
    std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    for (std::size_t k = 0; k < inserted.size() && inserted[k] + 2 * (k + 1) <= offset; ++k)
    {
      offset -= 2;
    }
    std::string detail = e.what();
    const std::size_t column = detail.find("column");
    const std::size_t colon = column == std::string::npos ? column : detail.find(": ", column);
    if (colon != std::string::npos)
    {
      detail = detail.substr(colon + 2);
    }
    vtkErrorMacro(<< file << " is not valid JSON: at " << Where(text, offset) << ": " << detail
                  << ".");
    return 1;
  }
  catch (const Json::exception& e)
  {
    vtkErrorMacro(<< file << " cannot be read as JSON: " << e.what() << ".");
    return 1;
  }

  if (!root.is_object() || !root.contains("markups") || !root["markups"].is_array() ||
      root["markups"].empty())
  {
    vtkErrorMacro(<< file << " holds no markups: "
                  << (!root.is_object() ? std::string("its top level is a JSON ") +
                                            root.type_name() + ", not an object"
                      : !root.contains("markups")   ? std::string("it has no \"markups\" list")
                      : !root["markups"].is_array() ? std::string("its \"markups\" is a JSON ") +
                                                        root["markups"].type_name() + ", not a list"
                                                    : std::string("its \"markups\" list is empty"))
                  << ".");
    return 1;
  }
  const Json& markups = root["markups"];
  const int count = static_cast<int>(markups.size());
  int index = this->MarkupIndex;
  if (index >= count)
  {
    vtkErrorMacro(<< "MarkupIndex " << index << " is out of range: " << file << " holds " << count
                  << (count == 1 ? " markup." : " markups."));
    return 1;
  }
  if (index < 0)
  {
    std::string types;
    for (int k = 0; k < count && index < 0; ++k)
    {
      const std::string type = TypeOf(markups[static_cast<std::size_t>(k)]);
      if (IsReadableType(type))
      {
        index = k;
      }
      types += (k ? ", " : "") + type;
    }
    if (index < 0)
    {
      vtkErrorMacro(<< file << " holds no curve, closed curve or point list markup (its markups: "
                    << types << "); the reader takes a Curve, a ClosedCurve or a Fiducial list.");
      return 1;
    }
  }
  const Json& markup = markups[static_cast<std::size_t>(index)];
  const std::string type = TypeOf(markup);
  if (!IsReadableType(type))
  {
    vtkErrorMacro(<< "Markup " << index << " of " << file << " is of type " << type
                  << "; the reader takes a Curve, a ClosedCurve or a Fiducial (point) list.");
    return 1;
  }
  const std::string name =
    markup.contains("name") && markup["name"].is_string() ? markup["name"].get<std::string>() : "";
  const std::string what = "markup " + std::to_string(index) + " (" + type +
                           (name.empty() ? "" : " '" + name + "'") + ") of " + file;

  // Coordinate system (the schema's default is LPS) and units (default mm).
  std::string system = "LPS";
  if (markup.contains("coordinateSystem"))
  {
    const Json& value = markup["coordinateSystem"];
    system = value.is_string() ? value.get<std::string>() : value.dump();
    for (char& c : system)
    {
      c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
  }
  if (system != "LPS" && system != "RAS")
  {
    vtkErrorMacro(<< "The " << what << " has the unknown coordinate system '" << system
                  << "'; Slicer writes LPS or RAS.");
    return 1;
  }
  double scale = 1.0;
  if (markup.contains("coordinateUnits"))
  {
    const Json& value = markup["coordinateUnits"];
    const Json& first = value.is_array() && !value.empty() ? value[0] : value;
    const std::string units = first.is_string() ? first.get<std::string>() : first.dump();
    scale = MillimetresPer(units);
    if (scale == 0.0)
    {
      vtkWarningMacro(<< "The " << what << " has the unknown coordinate units '" << units
                      << "'; the positions are read as millimetres.");
      scale = 1.0;
    }
  }
  const bool flip = (system == "RAS") != (this->OutputCoordinateSystem == RAS);

  // Control points.
  const Json empty = Json::array();
  const Json& controlPoints = markup.contains("controlPoints") ? markup["controlPoints"] : empty;
  if (!controlPoints.is_array())
  {
    vtkErrorMacro(<< "The " << what << " has \"controlPoints\" of JSON type "
                  << controlPoints.type_name() << ", not a list.");
    return 1;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkStringArray> labels;
  labels->SetName("Label");
  int skipped = 0;
  for (std::size_t k = 0; k < controlPoints.size(); ++k)
  {
    const Json& point = controlPoints[k];
    if (point.is_object() && point.contains("positionStatus") &&
        point["positionStatus"].is_string())
    {
      const std::string status = point["positionStatus"].get<std::string>();
      if (status == "undefined" || status == "missing")
      {
        ++skipped;
        continue;
      }
    }
    const std::string label =
      point.is_object() && point.contains("label") && point["label"].is_string()
        ? point["label"].get<std::string>()
        : "";
    const std::string which = "control point " + std::to_string(k) +
                              (label.empty() ? "" : " ('" + label + "')") + " of the " + what;
    double x[3] = { 0.0, 0.0, 0.0 };
    const bool hasPosition = point.is_object() && point.contains("position") &&
                             point["position"].is_array() && point["position"].size() == 3;
    if (!hasPosition || !ReadCoordinate(point["position"][0], x[0]) ||
        !ReadCoordinate(point["position"][1], x[1]) || !ReadCoordinate(point["position"][2], x[2]))
    {
      vtkErrorMacro(<< "The " << which << " has no position of three numbers"
                    << (point.is_object() && point.contains("position")
                          ? ": it has " + point["position"].dump()
                          : std::string())
                    << ".");
      output->Initialize();
      return 1;
    }
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      vtkErrorMacro(<< "The " << which << " has a non-finite position (" << x[0] << ", " << x[1]
                    << ", " << x[2] << ").");
      output->Initialize();
      return 1;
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
    points->InsertNextPoint(x);
    labels->InsertNextValue(label);
  }
  const vtkIdType n = points->GetNumberOfPoints();
  const bool curve = type == "Curve" || type == "ClosedCurve";
  if (curve && n < 3)
  {
    vtkErrorMacro(<< "The " << what << " has " << n
                  << " defined control points; a curve needs at least 3.");
    return 1;
  }
  if (n == 0)
  {
    vtkErrorMacro(<< "The " << what << " has no defined control points.");
    return 1;
  }
  if (skipped > 0)
  {
    vtkWarningMacro(<< "Skipped " << skipped << " control point(s) of the " << what
                    << " whose position is undefined.");
  }

  output->SetPoints(points);
  output->GetPointData()->AddArray(labels);
  vtkNew<vtkCellArray> cells;
  if (curve)
  {
    const bool closed = type == "ClosedCurve";
    cells->InsertNextCell(static_cast<int>(n + (closed ? 1 : 0)));
    for (vtkIdType k = 0; k < n; ++k)
    {
      cells->InsertCellPoint(k);
    }
    if (closed)
    {
      cells->InsertCellPoint(0);
    }
    output->SetLines(cells);
  }
  else
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      cells->InsertNextCell(1, &k);
    }
    output->SetVerts(cells);
  }
  vtkFieldData* field = output->GetFieldData();
  field->AddArray(NewStringField("MarkupType", type));
  field->AddArray(NewStringField("MarkupName", name));
  field->AddArray(
    NewStringField("CoordinateSystem", this->OutputCoordinateSystem == RAS ? "RAS" : "LPS"));
  vtkNew<vtkIntArray> indexArray;
  indexArray->SetName("MarkupIndex");
  indexArray->InsertNextValue(index);
  field->AddArray(indexArray);
  return 1;
}

void vtkSlicerMarkupsReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "MarkupIndex: " << this->MarkupIndex << "\n";
  os << indent
     << "OutputCoordinateSystem: " << (this->OutputCoordinateSystem == RAS ? "RAS" : "LPS") << "\n";
}
