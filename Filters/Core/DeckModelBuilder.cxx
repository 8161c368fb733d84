// SPDX-License-Identifier: BSD-3-Clause
#include "DeckModelBuilder.h"

#include <sstream>

namespace mitral
{
namespace
{
/// VTK's class name of the linear cells of @p type (vtkCellType.h), for messages.
const char* CellTypeName(int type)
{
  static const char* const names[] = { "vtkEmptyCell",     "vtkVertex",   "vtkPolyVertex",
                                       "vtkLine",          "vtkPolyLine", "vtkTriangle",
                                       "vtkTriangleStrip", "vtkPolygon",  "vtkPixel",
                                       "vtkQuad",          "vtkTetra",    "vtkVoxel",
                                       "vtkHexahedron",    "vtkWedge",    "vtkPyramid" };
  return type >= 0 && type < static_cast<int>(sizeof(names) / sizeof(names[0])) ? names[type]
                                                                                : "cell";
}

bool Fail(std::string* error, FEModel& model, const std::string& message)
{
  model = FEModel();
  if (error)
  {
    *error = message;
  }
  return false;
}

/// The vectors called @p name in @p arrays, or nullptr.
const std::vector<Point3>* FindVectors(const std::vector<NamedVectors>& arrays, const char* name)
{
  for (const NamedVectors& array : arrays)
  {
    if (array.Name == name)
    {
      return &array.Values;
    }
  }
  return nullptr;
}
}

void DeckModelInput::AddCell(int type, std::initializer_list<long long> ids)
{
  if (this->CellOffsets.empty())
  {
    this->CellOffsets.push_back(0);
  }
  this->CellTypes.push_back(type);
  this->CellConnectivity.insert(this->CellConnectivity.end(), ids.begin(), ids.end());
  this->CellOffsets.push_back(static_cast<long long>(this->CellConnectivity.size()));
}

bool BuildDeckModel(const DeckModelInput& input, FEModel& model, std::string* error)
{
  model = FEModel();
  const std::size_t points = input.Points.size();
  const std::size_t cells = input.CellTypes.size();
  bool offsetsValid =
    input.CellOffsets.empty() ? cells == 0 : input.CellOffsets.size() == cells + 1;
  for (std::size_t k = 0; offsetsValid && k < input.CellOffsets.size(); ++k)
  {
    const long long at = input.CellOffsets[k];
    offsetsValid = (k == 0 ? at == 0 : at >= input.CellOffsets[k - 1]) &&
                   (k + 1 < input.CellOffsets.size() ||
                    at == static_cast<long long>(input.CellConnectivity.size()));
  }
  if (!offsetsValid)
  {
    std::ostringstream msg;
    msg << "the cells' " << input.CellOffsets.size() << " offsets do not describe " << cells
        << " cells over " << input.CellConnectivity.size() << " point ids";
    return Fail(error, model, msg.str());
  }
  if (!input.DuplicateCells.empty() && input.DuplicateCells.size() != cells)
  {
    std::ostringstream msg;
    msg << "the ghost-cell flags have " << input.DuplicateCells.size() << " values for " << cells
        << " cells";
    return Fail(error, model, msg.str());
  }
  model.HasLandmarks = input.HasLandmarks;
  model.Landmarks = input.Landmarks;
  model.Nodes = input.Points;
  model.Offsets.push_back(0);
  // The cells written, in order: cell arrays are read at these rows.
  std::vector<std::size_t> written;
  for (std::size_t c = 0; c < cells; ++c)
  {
    if (!input.DuplicateCells.empty() && input.DuplicateCells[c])
    {
      continue; // a ghost copy is written by the piece that owns it
    }
    written.push_back(c);
    const int type = input.CellTypes[c];
    ElementKind kind;
    switch (type)
    {
      case DeckTriangle:
        kind = ElementKind::Triangle;
        break;
      case DeckQuad:
        kind = ElementKind::Quad;
        break;
      case DeckLine:
        kind = ElementKind::Truss;
        break;
      default:
      {
        std::ostringstream msg;
        msg << "cell " << c << " is a " << CellTypeName(type) << " (VTK type " << type
            << "); a deck holds triangles (S3R), quads (S4R) and lines (T3D2) only";
        return Fail(error, model, msg.str());
      }
    }
    const long long begin = input.CellOffsets[c];
    const long long end = input.CellOffsets[c + 1];
    if (end - begin != NodesPerElement(kind))
    {
      std::ostringstream msg;
      msg << "cell " << c << " is a " << CellTypeName(type) << " with " << end - begin
          << " corners; it needs " << NodesPerElement(kind);
      return Fail(error, model, msg.str());
    }
    for (long long k = begin; k < end; ++k)
    {
      const long long id = input.CellConnectivity[static_cast<std::size_t>(k)];
      if (id < 0 || static_cast<std::size_t>(id) >= points)
      {
        std::ostringstream msg;
        msg << "cell " << c << " uses point id " << id << "; the mesh has " << points
            << " points (ids 0 to " << static_cast<long long>(points) - 1 << ")";
        return Fail(error, model, msg.str());
      }
      model.Connectivity.push_back(static_cast<int>(id));
    }
    model.Kinds.push_back(kind);
    model.Offsets.push_back(static_cast<int>(model.Connectivity.size()));
  }
  // A set array covers every point (cell); its members become the set, in id order.
  const auto readSets = [&](const std::vector<NamedFlags>& arrays,
                            const char* prefix,
                            std::size_t count,
                            const std::vector<std::size_t>* rows,
                            std::vector<NamedIdSet>& sets)
  {
    for (const NamedFlags& array : arrays)
    {
      if (array.Members.size() != count)
      {
        std::ostringstream msg;
        msg << "the set array " << prefix << array.Name << " has " << array.Members.size()
            << " values for " << count << (rows ? " cells" : " points");
        return Fail(error, model, msg.str());
      }
      NamedIdSet set{ array.Name, {} };
      const std::size_t entities = rows ? rows->size() : count;
      for (std::size_t k = 0; k < entities; ++k)
      {
        if (array.Members[rows ? (*rows)[k] : k] != 0)
        {
          set.second.push_back(static_cast<int>(k));
        }
      }
      sets.push_back(std::move(set));
    }
    return true;
  };
  if (!readSets(input.NodeSets, NodeSetArrayPrefix, points, nullptr, model.NodeSets) ||
      !readSets(input.ElementSets, ElementSetArrayPrefix, cells, &written, model.ElementSets))
  {
    return false;
  }
  // Vector arrays by name; one that does not cover every point (cell) is refused.
  const auto readVectors = [&](const std::vector<NamedVectors>& arrays,
                               const char* name,
                               std::size_t count,
                               const std::vector<std::size_t>* rows,
                               std::vector<Point3>& vectors)
  {
    const std::vector<Point3>* values = FindVectors(arrays, name);
    if (!values)
    {
      return true;
    }
    if (values->size() != count)
    {
      std::ostringstream msg;
      msg << "the array " << name << " has " << values->size() << " vectors for " << count
          << (rows ? " cells" : " points");
      return Fail(error, model, msg.str());
    }
    if (!rows)
    {
      vectors = *values;
      return true;
    }
    vectors.clear();
    for (std::size_t row : *rows)
    {
      vectors.push_back((*values)[row]);
    }
    return true;
  };
  if (!readVectors(input.CellVectors, FiberDirectionArray, cells, &written, model.FiberDirection) ||
      !readVectors(
        input.CellVectors, CrossFiberDirectionArray, cells, &written, model.CrossFiberDirection))
  {
    return false;
  }
  for (const RepairMotionKind& kind : RepairMotionKinds())
  {
    std::vector<Point3> motion;
    if (!readVectors(input.PointVectors, kind.ArrayName, points, nullptr, motion))
    {
      return false;
    }
    // A repair array that moves no node (e.g. passed through from before the repair) is none.
    for (const Point3& u : motion)
    {
      if (u.squaredNorm() > 0.0)
      {
        model.*kind.Field = std::move(motion);
        break;
      }
    }
  }
  model.NeochordModulus = input.NeochordModulus;
  model.NeochordDiameter = input.NeochordDiameter;
  return true;
}
}
