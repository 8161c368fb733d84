// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ChordaeEditing.h
 * @brief Ruptured chordae and ePTFE neochordae: which chord elements go when the chordae of
 * some free-edge nodes are cut, and where a new artificial chord runs.
 *
 * **Cutting.** The native chordae are a forest of truss elements hanging from the papillary tip
 * nodes: a main chord from its free-edge insertion to the tip, sub chordae from a branch node of
 * the main chord to their own insertions (ChordaeTopology.h), or any other tree. Rooted at the
 * tips, every element is kept when it lies on the path from some kept insertion to its tip and
 * removed otherwise: a cut insertion loses its whole chord, up to the branch where a kept
 * insertion's path joins it, or up to the tip when none does. The result is again a valid tree
 * of chordae hanging from the tips.
 *
 * **Neochordae.** A neochord runs from a papillary tip to a free-edge node. Its rest length L is
 * given, or estimated as the distance from the tip to the node's projection onto the annulus
 * plane: the length that holds the node level with the annulus when the chord is taut at peak
 * systole. It is a chain of elements; when L is at least the straight distance d from the tip
 * to the node, its nodes lie on a circular arc through both ends (a slack suture, bowed toward
 * the valve axis), spaced so that every element is L / elements long: its current length is
 * its rest length, and the chain's length is L;
 * when L < d the chain is straight and each element's rest length, L / elements, is shorter
 * than its current length (a neochord that pulls the node down).
 *
 * **The whole edit** (EditChordae, what ChordaeEdit runs): pick free-edge nodes (a Carpentier
 * segment, a valve-frame arc or given nodes), order them along their arc, cut their chordae,
 * drop the interior chord nodes no element uses any more (papillary tips always stay), and hang
 * neochordae from a papillary tip to nodes spread evenly over the selection.
 */
#ifndef MitralKit_ChordaeEditing_h
#define MitralKit_ChordaeEditing_h

#include "Geometry.h"
#include "ValveFrame.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace mitral
{
/// The native chordae of a valve model, as a graph of truss elements.
struct ChordGraph
{
  int NodeCount = 0;
  std::vector<std::array<int, 2>> Elements; ///< node ids of each chord element
  std::vector<char> LeafletNode;            ///< per node: on a leaflet element (an insertion)
  std::vector<int> TipNodes;                ///< papillary tip nodes (the roots)
};

struct ChordCut
{
  std::vector<char> RemoveElement; ///< per element of ChordGraph::Elements
  std::vector<int> CutInsertions;  ///< the selected nodes that had a chord, in the given order
  int RemovedElementCount = 0;
  /// Elements in a group of chordae that reaches no papillary tip: left as they are.
  int UnrootedElementCount = 0;
};

/// The elements to remove so that the chordae of the insertion nodes @p cut are gone and every
/// other insertion keeps its path to its tip. Nodes in @p cut without a chord are ignored.
ChordCut CutChordae(const ChordGraph& graph, const std::vector<int>& cut);

/// True when valve-frame angle @p degrees lies on the arc from @p fromDegrees counter-clockwise
/// to @p toDegrees (ends included; equal ends: that one angle).
bool AngleInArc(double degrees, double fromDegrees, double toDegrees);

/// Order of @p degrees along the arc they occupy: counter-clockwise, starting after the widest
/// empty gap between two of them (so a range across 0° is not split).
std::vector<int> OrderAlongArc(const std::vector<double>& degrees);

/// @p count indices spread evenly over 0 .. available-1 (the middle of each of @p count equal
/// shares); empty when count < 1 or count > available.
std::vector<int> SpreadEvenly(int available, int count);

/// Distance from @p tip to the projection of @p node onto the annulus plane of @p frame (mm).
double AutomaticNeochordLength(const ValveFrame& frame, const Point3& tip, const Point3& node);

/// A neochord from @p tip to @p node of rest length @p length in @p elements elements.
struct Neochord
{
  std::vector<Point3> Interior;   ///< elements − 1 new nodes, from the tip toward the node
  double ElementRestLength = 0.0; ///< length / elements
  double StraightDistance = 0.0;  ///< |node − tip|
  bool Slack = false;             ///< length > straight distance: laid on an arc
};

/// The chain of a neochord; @p bowToward is a point the slack arc bends toward (the valve axis
/// at the node's height). Assumes length > 0, elements ≥ 1 and tip ≠ node.
Neochord LayNeochord(const Point3& tip,
                     const Point3& node,
                     double length,
                     int elements,
                     const Point3& bowToward);

/// An ePTFE suture size.
struct NeochordMaterial
{
  const char* Name;
  double Diameter; ///< mm
  double Modulus;  ///< MPa
};

/// The sizes offered: CV-4 and CV-5 (see the file comment of ChordaeEditing.cxx for sources).
const std::array<NeochordMaterial, 2>& NeochordMaterials();

/// Line elements of each neochord EditChordae lays.
constexpr int NeochordElements = 6;

/// How EditChordae picks the free-edge nodes (values as in the ChordaeEdit proxy).
enum class ChordSelection : int
{
  Segment = 0,    ///< the nodes of a Carpentier segment
  AngleRange = 1, ///< the nodes on a valve-frame arc
  Points = 2,     ///< the nodes flagged in ChordaeValve::Selected
};

/// Which papillary tip a neochord hangs from (values as in the ChordaeEdit proxy).
enum class NeochordTip : int
{
  Nearer = 0, ///< each neochord its nearer tip
  Tip1 = 1,
  Tip2 = 2,
};

struct ChordaeEditOptions
{
  bool CutChordae = true;
  bool AddNeochordae = false;
  ChordSelection Selection = ChordSelection::Segment;
  std::string SegmentName = "P2";                ///< Segment mode: "A1" .. "P3"
  std::array<double, 2> Arc{ { 240.0, 300.0 } }; ///< AngleRange mode, degrees, counter-clockwise
  NeochordTip Tip = NeochordTip::Nearer;
  int NeochordCount = 2;
  double NeochordLength = 0.0; ///< mm; 0: each neochord its automatic length
  int NeochordMaterial = 0;    ///< index into NeochordMaterials()
};

/// A valve with chordae, as EditChordae reads it: nodes, elements and the sets it uses.
struct ChordaeValve
{
  std::vector<Point3> Nodes;
  std::vector<std::vector<int>> Elements; ///< node ids of every element (shells and lines)
  std::vector<char> Line;                 ///< per element: a line element (truss)
  std::vector<char> Chord;                ///< per element: in CHORDAE_MAIN or CHORDAE_SUB
  std::vector<char> FreeEdge;             ///< per node: in FREE_EDGE; empty when the set is absent
  /// Per Carpentier segment (Segment order), per element: in its set; empty when absent.
  std::array<std::vector<char>, SegmentCount> SegmentSets;
  std::vector<char> Selected;            ///< per node, Points mode: chosen by the user
  int SelectedCount = 0;                 ///< points the user's selection held (for messages)
  std::array<int, 2> Tips{ { -1, -1 } }; ///< the PAPILLARY_1 / _2 node, −1 when absent
  std::vector<char> Neochord;            ///< per element: in NEOCHORDAE; empty when absent
  std::vector<double> RestLength;        ///< per element, mm; empty when absent
  ValveLandmarks Landmarks;
  /// The nodes' estimated systolic positions (SystolicChordLength.h), asked for only when an
  /// automatic neochord length is needed; may be empty or return fewer positions than nodes.
  std::function<std::vector<Point3>()> SystolicPositions;
};

/// The edited valve: kept input nodes and elements (renumbered, in input order), then the
/// neochordae's interior nodes and line elements.
struct ChordaeEditResult
{
  std::vector<int> NewNodeId;                 ///< per input node: its output id, −1 when removed
  std::vector<char> KeepElement;              ///< per input element
  std::vector<Point3> AddedNodes;             ///< after the kept nodes, in order
  std::vector<std::array<int, 2>> AddedLines; ///< output node ids, after the kept elements
  std::vector<char> Neochord;                 ///< per output element: in NEOCHORDAE
  std::vector<double> RestLength;             ///< per output element, mm (0 on shells)
  int CutChordCount = 0;                      ///< selected nodes whose chordae were cut
  int NeochordCount = 0;
  double NeochordLength = 0.0; ///< mm, mean of those added (0 when none)
  std::vector<std::string> Warnings;
};

/// Cuts and adds chordae on @p valve as @p options say. False with @p error, a whole sentence
/// naming the value, when an option is out of range, the valve lacks what the edit needs or the
/// selection holds no free-edge node; @p progress receives fractions up to 0.7.
bool EditChordae(const ChordaeValve& valve,
                 const ChordaeEditOptions& options,
                 ChordaeEditResult& result,
                 std::string* error,
                 const std::function<void(double)>& progress = {});
}

#endif
