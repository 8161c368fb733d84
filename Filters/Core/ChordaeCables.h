// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ChordaeCables.h
 * @brief The chordae as tension-only cables: every chain of Truss elements
 * between junctions (a leaflet node, a held node, a branch) is one cable, T = E
 * A (l − L) / L for l > L, else 0, E A in series along it; its inner nodes are
 * no unknowns and are reported on the straight line between its ends. Systolic
 * lengthening: a chord to a leaflet node is lengthened, where needed, to the
 * distance from its papillary tip to the node's estimated systolic position
 * (SystolicChordLength.h), the extra length going to the chain that inserts in
 * the leaflet.
 */
#ifndef MitralKit_ChordaeCables_h
#define MitralKit_ChordaeCables_h

#include "DeckOptions.h"
#include "FEModel.h"
#include "NodalAssembly.h"

#include <string>
#include <vector>

namespace mitral::closure
{
struct Cable
{
  int Node[2];      ///< the ends of a chain of trusses
  double Length;    ///< its rest length
  double Stiffness; ///< E A (in series along the chain)
  int Chain;        ///< its chain in ChordaeCables::Chains
};

/// A chain of truss elements from junction A to junction B, its inner nodes and
/// their shares of the chain's rest length from A.
struct Chain
{
  int A = 0, B = 0;
  std::vector<int> Elements;
  std::vector<int> Interior;
  std::vector<double> Fraction;
};

struct ChordaeCables
{
  std::vector<Cable> Cables;
  std::vector<Chain> Chains;
  std::vector<char> Slaved; ///< per node: inside a chain of trusses (no unknown)
  int Lengthened = 0;       ///< chains lengthened to their systolic span
};

/// The cables of @p model's trusses: main chordae, CHORDAE_SUB (SubChordae) and
/// NEOCHORDAE (the model's ePTFE modulus and diameter where it names them, else
/// @p materials' Neochordae);
/// @p held nodes are junctions. @p systolic: lengthened to their systolic span
/// (neochordae keep theirs). Warnings when there are no chordae, or no
/// PAPILLARY set anchors them.
ChordaeCables BuildChordae(const FEModel& model,
                           const DeckOptions& materials,
                           const std::vector<char>& held,
                           bool systolic,
                           std::vector<std::string>& warnings);

/// Adds the taut cables' forces at @p x (and their stiffness bounds when @p
/// forces asks).
void AddCableForces(const std::vector<Cable>& cables,
                    const std::vector<Point3>& x,
                    NodalForces& forces);

/// Axial force (N) of a cable at @p x: 0 when slack.
double CableTension(const Cable& cable, const std::vector<Point3>& x);

/// The chordae's branch points: unknown nodes on cables alone (no leaflet
/// element), and the cables that meet at each.
struct ChordalBranches
{
  std::vector<int> Nodes;
  std::vector<int> Start; ///< per branch point, its first entry in CableIndex
  std::vector<int> CableIndex;
};

/// The branch points among the @p unknown nodes (per node: an unknown of the
/// relaxation) that no leaflet element holds (@p onLeaflet per node).
ChordalBranches FindChordalBranches(const std::vector<Cable>& cables,
                                    const std::vector<char>& unknown,
                                    const std::vector<char>& onLeaflet);

/// Moves every branch point of @p branches to the equilibrium of its cables
/// with the other ends held: @p passes Gauss–Seidel sweeps of one Newton step
/// each, a step at most @p maximumStep long. A branch point has no mass of its
/// own, so it follows the leaflet quasi-statically instead of ringing between
/// its taut and slack cables.
void EquilibrateChordalBranches(const ChordalBranches& branches,
                                const std::vector<Cable>& cables,
                                int passes,
                                double maximumStep,
                                std::vector<Point3>& x);

/// Places every chain's inner nodes on the straight line between its ends, at
/// their share of its rest length.
void PlaceChainInteriors(const std::vector<Chain>& chains, std::vector<Point3>& x);
} // namespace mitral::closure

#endif
