// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LeafletContact.h
 * @brief Penalty contact of the leaflets: every leaflet node against every
 * membrane triangle, both ways and within a leaflet (folds), keeping
 * mid-surfaces one thickness h apart. The closest point of a triangle, the
 * candidate pairs from a uniform grid of cell 2 h (a Verlet list, rebuilt when
 * a node has moved h / 2), the mesh neighbourhood a node never meets, and the
 * contact forces and their stiffness bounds (ClosureSolver.h has the rule).
 */
#ifndef MitralKit_LeafletContact_h
#define MitralKit_LeafletContact_h

#include "ClosureThreads.h"
#include "MembraneElements.h"
#include "NodalAssembly.h"

#include <algorithm>
#include <vector>

namespace mitral::closure
{
using mitral::ClosestPointOnTriangle;

/// A candidate contact: a node and a membrane triangle, and the side of the
/// triangle the node was on when they first came within 2 h (+1 along its
/// normal, −1 against).
struct ContactPair
{
  int Node;
  int Triangle;
  int Side;
};

/// Depth, as a fraction of h, at which the contact penalty has doubled (LeafletContact's
/// AddForces).
constexpr double PenaltyStiffeningDepth = 0.05;

class LeafletContact
{
public:
  /// The leaflet nodes and mesh neighbours of @p membranes (@p nodeCount
  /// nodes), thickness h and penalty modulus k_c (MPa / mm).
  void Setup(int nodeCount,
             const std::vector<Membrane>& membranes,
             double thickness,
             double modulus);

  /// The neighbourhoods a node never meets, from the positions @p x after the
  /// prescribed motions: nodes @p x brings together count as one, and a node is
  /// kept from every node two mesh edges or fewer away and from every node
  /// within 2 h of it.
  void SetupExclusion(const std::vector<Point3>& x);

  /// Rebuilds the candidate pairs at @p x (keeping the side of the pairs
  /// already known).
  void BuildPairs(const std::vector<Membrane>& membranes, const std::vector<Point3>& x);
  /// Builds the pairs when there are none yet or a node has moved h / 2 since
  /// they were built.
  void UpdatePairs(const std::vector<Membrane>& membranes, const std::vector<Point3>& x);
  /// The largest squared distance a leaflet node has moved since the pairs were
  /// built.
  double LargestMoveSquared(const std::vector<Point3>& x) const;
  /// Threads for the pair search (null: serial). The pairs do not depend on it: each worker
  /// scans its share of the triangles and the pairs are sorted as one list.
  void UsePool(WorkerPool* pool) { this->Pool = pool; }
  /// The penalty modulus k_c (MPa / mm) from now on.
  void SetModulus(double modulus) { this->Modulus = modulus; }
  bool HasPairs() const { return this->PairsValid; }
  void Invalidate() { this->PairsValid = false; }

  /// Adds the contact forces at @p x (and their stiffness bounds when @p forces
  /// asks), each node's penalty k_c × @p nodeArea; @p normals are the
  /// membranes' current unit normals.
  /// @p contactForce (may be null) receives them too. A pair more than h / 2
  /// past the mid-surface over the face turns its side.
  void AddForces(const std::vector<Membrane>& membranes,
                 const std::vector<Point3>& normals,
                 const std::vector<double>& nodeArea,
                 const std::vector<Point3>& x,
                 NodalForces& forces,
                 std::vector<Point3>* contactForce);

  const std::vector<int>& Nodes() const { return this->ContactNodes; }

private:
  /// The contact nodes bucketed in a uniform grid (cells of at least 2 h): cell (i, j, k)'s
  /// members are Members[Start[c], Start[c + 1]), c = (k Ny + j) Nx + i.
  struct NodeGrid
  {
    Point3 Low = Point3::Zero();
    double Cell = 1.0;
    int Nx = 1, Ny = 1, Nz = 1;
    std::vector<int> Start;
    std::vector<int> Members;
    /// The cell index along one axis of coordinate @p v (@p origin its low, @p count cells),
    /// clamped to the grid.
    int CellOf(double v, double origin, int count) const
    {
      return std::min(std::max(static_cast<int>((v - origin) / this->Cell), 0), count - 1);
    }
  };
  /// The pairs of triangles [@p first, @p last) with the nodes of @p grid within 2 h, appended
  /// to @p found (each with its side: the known pair's, else the node's side now).
  void ScanTriangles(const std::vector<Membrane>& membranes,
                     const std::vector<Point3>& x,
                     int first,
                     int last,
                     const NodeGrid& grid,
                     std::vector<ContactPair>& found) const;

  double Thickness = 0.0;
  double Modulus = 0.0;            ///< k_c (MPa / mm)
  std::vector<int> ContactNodes;   ///< leaflet nodes
  std::vector<int> NeighbourStart; ///< CSR mesh neighbours of every node
  std::vector<int> Neighbours;
  std::vector<Point3> Exclusion; ///< positions after step 0
  std::vector<int> Joined;       ///< per node: the lowest id at its position after step 0
  std::vector<int> RingStart;    ///< CSR: per node, the nodes two mesh edges or fewer away
  std::vector<int> Ring;         ///< (joined where step 0 made nodes coincide), ascending
  WorkerPool* Pool = nullptr;
  std::vector<ContactPair> Pairs; ///< sorted by PairKey
  std::vector<Point3> BuildPositions;
  bool PairsValid = false;
};
} // namespace mitral::closure

#endif
