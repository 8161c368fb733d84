// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ChordaeBuilder.h
 * @brief The whole chordae step on a leaflet mesh: earlier chordae dropped, the free edge
 * ordered, the papillary tips placed, the chordae built and checked against the leaflet.
 *
 * AddChordae is what vtkChordaeGenerator runs, on the mesh in plain form:
 *  1. Chordae already in the mesh (cells flagged OldChord) are dropped, with the nodes only they
 *     or an old tip set (OldTip) used; every other node and cell is kept, in order.
 *  2. The free edge is the kept free-edge nodes and the boundary edges of the kept shells that
 *     join two of them (ShellTopology), ordered into pieces in the valve frame (OrderFreeEdge).
 *  3. The landmarks are the mesh's own (Carried) or derived from its sets (LandmarksOfSets).
 *  4. With AutoPlacePapillaryMuscles the tips are EstimatePapillaryTips; otherwise the tips given.
 *  5. BuildChordae; then every chord whose interior crosses a leaflet shell is counted. With
 *     automatic tips, as long as some chord crosses, both tips are brought toward the valve axis
 *     in steps of 10 % of their inward offset (down to 20 %), and a step is kept when fewer chords
 *     cross.
 */
#ifndef MitralKit_ChordaeBuilder_h
#define MitralKit_ChordaeBuilder_h

#include "ChordaeTopology.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mitral
{
/// A valve mesh as AddChordae reads it.
struct ChordaeInput
{
  std::vector<Point3> Nodes;
  /// Cell c has the node ids Connectivity[Offsets[c]] up to Connectivity[Offsets[c + 1]].
  std::vector<int> Offsets{ 0 };
  std::vector<int> Connectivity;
  /// Per cell: a shell (a polygon, its corners in order around it); lines and other cells are not.
  std::vector<char> Shell;
  std::vector<char> FreeEdge; ///< per node: NSET_FREE_EDGE
  std::vector<char> Annulus;  ///< per node: NSET_ANNULUS (may be empty)
  std::vector<char> Anterior; ///< per cell: ELSET_ANTERIOR (may be empty)
  std::vector<char> OldChord; ///< per cell: ELSET_CHORDAE_MAIN or _SUB, replaced (may be empty)
  std::vector<char> OldTip;   ///< per node: NSET_PAPILLARY_1 or _2 (may be empty)
  /// The frame and commissure angles the mesh carries (ValveFrame field data), when it does.
  std::optional<ValveLandmarks> Carried;

  int CellCount() const { return static_cast<int>(this->Offsets.size()) - 1; }
  /// Appends a cell.
  void AddCell(const std::vector<int>& nodes, bool shell);
};

/// Figures of the chordae added, as the filter reports them (lengths in mm).
struct ChordaeFigures
{
  int ChordCount = 0;
  int MainChordCount = 0;
  int SubChordCount = 0;
  int CrossingChordCount = 0;
  double ChordLengthMin = 0.0;
  double ChordLengthMean = 0.0;
  double ChordLengthMax = 0.0;
  double MainChordLengthMin = 0.0;
  double MainChordLengthMax = 0.0;
};

struct ChordaeResult
{
  /// Empty when the chordae were added; else the whole message, naming the bad value.
  std::string Error;
  /// Non-fatal findings (a tip above the annulus plane, chordae crossing the leaflet).
  std::vector<std::string> Warnings;

  /// Input node id -> output node id, -1 for a dropped node; output ids follow the input order.
  std::vector<int> NodeMap;
  /// The input cells kept, in order: output cell k is input cell KeptCells[k].
  std::vector<int> KeptCells;
  /// The kept nodes (output ids 0 .. size - 1); the chordae's new nodes follow them.
  std::vector<Point3> Nodes;
  ValveLandmarks Landmarks;
  /// The parameters used, with the papillary tips finally chosen.
  ChordaeParameters Parameters;
  mitral::Chordae Chordae;
  /// The truss elements, chord by chord, after the kept cells: output node ids and main or sub.
  std::vector<std::array<int, 2>> Elements;
  std::vector<char> MainElement;
  ChordaeFigures Figures;

  bool Ok() const { return this->Error.empty(); }
};

/// Adds main and sub chordae to @p input (see the file comment). @p progress, when given, hears
/// the fraction done.
ChordaeResult AddChordae(const ChordaeInput& input,
                         const ChordaeParameters& parameters,
                         const std::function<void(double)>& progress = {});

/// Chords of @p chordae (on @p points, then its own new nodes) with an element whose interior
/// passes through a face of @p shells: each element is shortened at both ends by the smaller of
/// 0.05 mm and a quarter of its length, so that touching the leaflet at its own node is no
/// crossing.
int CountChordsCrossing(const std::vector<std::vector<int>>& shells,
                        const std::vector<Point3>& points,
                        const Chordae& chordae);
}

#endif
