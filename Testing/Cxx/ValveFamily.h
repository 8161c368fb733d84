// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ValveFamily.h
 * @brief Reads the varied-valve family written by Testing/ValveFamily/valve_family.py: each
 * cloud with its ground truth (shape, commissures, areas, pose).
 */
#ifndef MitralKit_ValveFamily_h
#define MitralKit_ValveFamily_h

#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)

#include <Eigen/Core>

#include <array>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace mitraltest
{
/// PointCloudToLeaflet's Smoothing where meshing a member as traced asks for it (a fold, or
/// tracing noise above a tenth of the point spacing; FamilySmoothing.h): the middle of the
/// documented 0.1–1, enough to smooth the folds of every folded member.
constexpr double FamilyNoisySmoothing = 0.6;

struct FamilyValve
{
  std::string Name;
  std::string Csv;
  int Columns = 0;
  int Rows = 0;
  bool Closed = false;
  bool Smooth = true;
  bool Folded = false;
  double NoiseSd = 0.0; ///< mm, the generator's tracing noise
  std::array<Eigen::Vector3d, 2> CommissurePoints;
  std::array<double, 2> CommissureAngles{ { 0.0, 0.0 } }; ///< generator's own frame, degrees
  Eigen::Vector3d AtrialNormal = Eigen::Vector3d::UnitZ();
  double AnteriorArea = 0.0;
  double PosteriorArea = 0.0;
  double LeafletArea = 0.0;
  double AnnulusPerimeter = 0.0;
  std::map<std::string, double> SegmentAreas;
  std::string ProlapseSegment; ///< the Carpentier segment the generator made prolapse, or empty
};

inline Eigen::Vector3d JsonPoint(const nlohmann::json& value)
{
  return { value.at(0).get<double>(), value.at(1).get<double>(), value.at(2).get<double>() };
}

/// The truth of @p directory/NAME.json beside NAME.csv.
inline FamilyValve ReadFamilyValve(const std::string& directory, const std::string& name)
{
  FamilyValve valve;
  std::ifstream in(directory + "/" + name + ".json");
  const nlohmann::json truth = nlohmann::json::parse(in);
  valve.Name = name;
  valve.Csv = directory + "/" + name + ".csv";
  valve.Columns = truth.at("columns").get<int>();
  valve.Rows = truth.at("rows").get<int>();
  valve.Closed = truth.value("closed", false);
  valve.Smooth = truth.value("smooth", true);
  valve.Folded = truth.value("folded", false);
  valve.CommissurePoints = { JsonPoint(truth.at("commissure_points").at(0)),
                             JsonPoint(truth.at("commissure_points").at(1)) };
  valve.CommissureAngles = { truth.at("commissure_angles_canonical").at(0).get<double>(),
                             truth.at("commissure_angles_canonical").at(1).get<double>() };
  valve.AtrialNormal = JsonPoint(truth.at("atrial_normal"));
  valve.AnteriorArea = truth.at("anterior_area").get<double>();
  valve.NoiseSd = truth.value("noise_sd_mm", 0.0);
  valve.PosteriorArea = truth.at("posterior_area").get<double>();
  valve.LeafletArea = truth.at("leaflet_area").get<double>();
  valve.AnnulusPerimeter = truth.value("annulus_perimeter", 0.0);
  if (truth.contains("prolapse_segment") && truth.at("prolapse_segment").is_string())
  {
    valve.ProlapseSegment = truth.at("prolapse_segment").get<std::string>();
  }
  for (const auto& [segment, area] : truth.at("segment_areas").items())
  {
    valve.SegmentAreas[segment] = area.get<double>();
  }
  return valve;
}

/// Every valve listed in @p directory/family.json.
inline std::vector<FamilyValve> ReadFamily(const std::string& directory)
{
  std::ifstream in(directory + "/family.json");
  std::vector<FamilyValve> family;
  if (!in)
  {
    return family;
  }
  const nlohmann::json index = nlohmann::json::parse(in);
  const nlohmann::json& list = index.is_array() ? index : index.at("valves");
  for (const nlohmann::json& entry : list)
  {
    const std::string name =
      entry.is_string() ? entry.get<std::string>() : entry.at("name").get<std::string>();
    family.push_back(ReadFamilyValve(directory, name));
  }
  return family;
}
}

#endif
