// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DeckModelBuilder.h
 * @brief A valve mesh given as plain arrays (points, cells with their types, the named set
 * arrays, material axes and prescribed motions, in the order a data set holds them) read into
 * the FEModel the deck writer formats, following the conventions on sets and arrays.
 *
 * MakeDeckModel copies a VTK mesh's arrays into a DeckModelInput and calls BuildDeckModel;
 * anything else that holds a mesh this way (the core's own pipelines, tests) calls it the same
 * way, so every deck reads the filters' output by one rule.
 */
#ifndef MitralKit_DeckModelBuilder_h
#define MitralKit_DeckModelBuilder_h

#include "FEModel.h"

#include <string>
#include <vector>

namespace mitral
{
/// The prefixes of the set arrays: NSET_<NAME> on points, ELSET_<NAME> on cells.
constexpr const char* NodeSetArrayPrefix = "NSET_";
constexpr const char* ElementSetArrayPrefix = "ELSET_";
/// The cell vectors of the leaflet's local material axes.
constexpr const char* FiberDirectionArray = "FiberDirection";
constexpr const char* CrossFiberDirectionArray = "CrossFiberDirection";

/// The cell types a deck holds, numbered as VTK numbers them (vtkCellType.h).
enum DeckCellType : int
{
  DeckLine = 3,     ///< a chordae truss, T3D2
  DeckTriangle = 5, ///< a leaflet shell, S3R
  DeckQuad = 9,     ///< a leaflet shell, S4R
};

/// One set array: NAME (without its prefix) and, per point or per cell, 1 for a member.
struct NamedFlags
{
  std::string Name;
  std::vector<unsigned char> Members;
};

/// One three-component array, one vector per point or per cell.
struct NamedVectors
{
  std::string Name;
  std::vector<Point3> Values;
};

struct DeckModelInput
{
  std::vector<Point3> Points; ///< mm; point p becomes node p + 1
  /// Cell c has type CellTypes[c] (VTK numbering) and the point ids
  /// CellConnectivity[CellOffsets[c]] up to CellConnectivity[CellOffsets[c + 1]].
  std::vector<int> CellTypes;
  std::vector<long long> CellOffsets; ///< size cells + 1
  std::vector<long long> CellConnectivity;
  /// Per cell, 1 where the cell is a ghost copy of a neighbouring piece's cell: it is not
  /// written, and the cell arrays skip it. Empty when there are none.
  std::vector<unsigned char> DuplicateCells;
  /// The arrays NSET_<NAME> (per point) and ELSET_<NAME> (per cell), in the order the data
  /// holds them; the deck's sets come in that order.
  std::vector<NamedFlags> NodeSets;
  std::vector<NamedFlags> ElementSets;
  /// Three-component point arrays by name: the repair motions (RepairMotionKinds' ArrayName,
  /// e.g. SutureDisplacement); others are ignored.
  std::vector<NamedVectors> PointVectors;
  /// Three-component cell arrays by name: FiberDirection and CrossFiberDirection; others are
  /// ignored.
  std::vector<NamedVectors> CellVectors;
  /// Field data NeochordModulus (MPa) and NeochordDiameter (mm); 0 when absent.
  double NeochordModulus = 0.0;
  double NeochordDiameter = 0.0;
  ValveLandmarks Landmarks; ///< field data ValveFrame and CommissureAngles
  bool HasLandmarks = false;

  /// Appends a cell of @p type over @p ids (a convenience for building an input by hand).
  void AddCell(int type, std::initializer_list<long long> ids);
};

/// Fills @p model from @p input: every point as a node (id + 1 in the deck), triangles / quads /
/// lines as S3 / S4 / truss elements (ghost copies left out), each NSET_ / ELSET_ array as a set
/// of the members, in the arrays' order, FiberDirection and CrossFiberDirection per written
/// element when present, and each repair motion only if it moves a node (a motion passed
/// through from before its repair moves none, and is none). Returns false, @p model empty and
/// @p error naming the cell, array or value, when a cell cannot be represented (a type a deck
/// does not hold, the wrong number of corners, a point id out of range) or an array does not
/// cover every point or cell.
bool BuildDeckModel(const DeckModelInput& input, FEModel& model, std::string* error);
}

#endif
