// SPDX-License-Identifier: BSD-3-Clause
// Writes 3D Slicer markups files (.mrk.json) for the tests, as Slicer 5 lays them out.
#ifndef MitralKit_MarkupsTestFiles_h
#define MitralKit_MarkupsTestFiles_h

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace mitraltest
{
struct MarkupPoint
{
  double X = 0.0;
  double Y = 0.0;
  double Z = 0.0;
  std::string Label;
  std::string Status = "defined";
};

/// One markup object of the "markups" list. @p ras writes the positions as RAS (x and y
/// negated from the LPS points given) with "coordinateSystem": "RAS".
inline std::string MarkupJson(const std::string& type,
                              const std::vector<MarkupPoint>& points,
                              bool ras,
                              const std::string& name = "Annulus")
{
  std::ostringstream out;
  out.precision(17);
  out << "{\n      \"type\": \"" << type << "\",\n      \"coordinateSystem\": \""
      << (ras ? "RAS" : "LPS")
      << "\",\n      \"coordinateUnits\": \"mm\",\n      \"locked\": false,\n"
      << "      \"fixedNumberOfControlPoints\": false,\n      \"labelFormat\": \"%N-%d\",\n"
      << "      \"name\": \"" << name << "\",\n      \"controlPoints\": [";
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    const MarkupPoint& p = points[k];
    const double sign = ras ? -1.0 : 1.0;
    out << (k ? "," : "") << "\n        {\n          \"id\": \"" << k + 1
        << "\",\n          \"label\": \"" << p.Label << "\",\n          \"description\": \"\",\n"
        << "          \"associatedNodeID\": \"\",\n          \"position\": [" << sign * p.X << ", "
        << sign * p.Y << ", " << p.Z << "],\n"
        << "          \"orientation\": [-1.0, -0.0, -0.0, -0.0, -1.0, -0.0, 0.0, 0.0, 1.0],\n"
        << "          \"selected\": true,\n          \"locked\": false,\n"
        << "          \"visibility\": true,\n          \"positionStatus\": \"" << p.Status
        << "\"\n        }";
  }
  out << "\n      ],\n      \"measurements\": [],\n      \"display\": {\n"
      << "        \"visibility\": true,\n        \"opacity\": 1.0,\n"
      << "        \"color\": [0.4, 1.0, 1.0]\n      }\n    }";
  return out.str();
}

/// A whole file holding @p markups (each from MarkupJson).
inline std::string MarkupsFileJson(const std::vector<std::string>& markups)
{
  std::string text = "{\n  \"@schema\": \"https://raw.githubusercontent.com/slicer/slicer/master/"
                     "Modules/Loadable/Markups/Resources/Schema/markups-schema-v1.0.3.json#\",\n"
                     "  \"markups\": [";
  for (std::size_t k = 0; k < markups.size(); ++k)
  {
    text += (k ? ", " : "") + markups[k];
  }
  return text + "]\n}\n";
}

inline void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
}
}

#endif
