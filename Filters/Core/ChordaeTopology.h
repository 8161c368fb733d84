// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ChordaeTopology.h
 * @brief Main and sub chordae tendineae as chains of truss elements (after Gade 2014, §3.3.2).
 *
 * The free edge is walked in order, one piece at a time (the intact leaflet has one closed
 * piece; a resected one several open pieces). Each run of `MainChordGroupSize` consecutive
 * free-edge nodes gets one *main* chord, from its middle node straight to the nearer papillary
 * tip, and *sub* chordae from the main chord's branch node to each other node of the run.
 * Every chord has `ElementsPerChord` equal, straight elements; the branch node is the main
 * chord's node nearest to `BranchFraction` of its length from the leaflet, so no element is split.
 */
#ifndef MitralKit_ChordaeTopology_h
#define MitralKit_ChordaeTopology_h

#include "CubicSpline.h"
#include "ValveFrame.h"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace mitral
{
/// One ordered run of free-edge node ids; Closed when the last node joins the first.
struct FreeEdgePiece
{
  std::vector<int> Nodes;
  bool Closed = false;
};

/// Orders free-edge nodes into pieces from the mesh edges that join two of them, along the
/// chains ShellTopology::Chains makes of those edges. Each piece runs counter-clockwise about
/// @p axis through @p centre; a closed piece starts at the node nearest to the direction
/// @p zeroDirection (θ = 0); pieces come in the order of their first node's angle. Nodes on no
/// such edge become single-node pieces. Where the free edge branches (two pieces of leaflet
/// meeting at one node), every node still lands in exactly one piece, and so gets one chord:
/// the node stays in the first chain that reaches it, and a later chain through it is split
/// there into open pieces that leave it out.
std::vector<FreeEdgePiece> OrderFreeEdge(const std::vector<int>& freeEdgeNodes,
                                         const std::vector<std::pair<int, int>>& edges,
                                         const std::vector<Point3>& points,
                                         const Point3& centre,
                                         const Point3& axis,
                                         const Point3& zeroDirection);

struct ChordaeParameters
{
  std::array<Point3, 2> PapillaryTips;
  /// AddChordae only: estimate the tips (EstimatePapillaryTips) instead of PapillaryTips.
  bool AutoPlacePapillaryMuscles = false;
  int MainChordGroupSize = 5;
  int ElementsPerChord = 6;
  double BranchFraction = 0.5;
};

struct Chord
{
  bool Main = false;
  int Papillary = 0;      ///< 0 or 1: the muscle this chord hangs from
  std::vector<int> Nodes; ///< ElementsPerChord + 1 ids, from its start to its end
  double Length = 0.0;
};

struct Chordae
{
  std::array<int, 2> TipNodes{ { -1, -1 } }; ///< ids of the two papillary tip nodes
  std::vector<Point3> NewNodes;              ///< ids existingCount, existingCount + 1, ... in order
  std::vector<Chord> Chords;
};

/// Checks the parameters against the free edge; returns false with a message naming the value.
bool ValidateChordae(const std::vector<FreeEdgePiece>& pieces,
                     const ChordaeParameters& parameters,
                     std::string* error);

/// Builds the chordae on @p points (the existing nodes, ids 0 .. size-1). Main chords start on
/// their free-edge node and end on the shared tip node; sub chordae start on the branch node and
/// end on their free-edge node. Assumes ValidateChordae passed.
Chordae BuildChordae(const std::vector<Point3>& points,
                     const std::vector<FreeEdgePiece>& pieces,
                     const ChordaeParameters& parameters);

/// Index along a chord of ElementsPerChord elements of its branch node.
int BranchIndex(int elementsPerChord, double branchFraction);

/// Estimated papillary tips, in the valve frame of @p landmarks: tip k hangs below commissure k
/// (anterolateral first), at @p inward × 60 % of that commissure's radius from the valve axis,
/// moved @p inward × 30 % of the posterior annulus radius toward the posterior, at the depth
/// below the annulus plane that makes the mean distance from the free-edge nodes the tip serves
/// (those nearer its commissure) equal to @p tipToLeafletDistance (22 mm: Gade 2014, §2.1.3).
/// A smaller @p inward brings both tips toward the axis (see ChordaeGenerator's crossing check).
std::array<Point3, 2> EstimatePapillaryTips(const ValveLandmarks& landmarks,
                                            const std::vector<Point3>& annulus,
                                            const std::vector<Point3>& freeEdge,
                                            double inward = 1.0,
                                            double tipToLeafletDistance = 22.0);
}

#endif
