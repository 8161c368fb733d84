// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ShellTopology.h
 * @brief The edges of a shell surface, built once: which are on its boundary, the ordered
 * chains they form, the connected pieces and the length of a node set's boundary.
 *
 * A surface is a list of polygons (shell elements) over 0-based node ids. An edge is shared by
 * the faces that hold both its ends next to each other; a boundary edge is used by exactly one.
 */
#pragma once

#include "Geometry.h"

#include <functional>
#include <utility>
#include <vector>

namespace mitral
{
class ShellTopology
{
public:
  /// An undirected edge, the smaller node id first.
  using Edge = std::pair<int, int>;
  static Edge Key(int a, int b) { return a < b ? Edge(a, b) : Edge(b, a); }

  ShellTopology() = default;

  /// The faces given in compressed form: face f has corners connectivity[offsets[f]] up to
  /// connectivity[offsets[f + 1]]. Faces for which @p include says false are left out.
  ShellTopology(const std::vector<int>& offsets,
                const std::vector<int>& connectivity,
                const std::function<bool(int face)>& include = {});

  /// The faces given as corner lists.
  explicit ShellTopology(const std::vector<std::vector<int>>& faces);

  /// Adds one more face (call Finish before asking anything).
  void AddFace(const int* corners, std::size_t count);
  /// Sorts and counts the edges of the faces added so far.
  void Finish();

  /// Every edge of the surface once, sorted, with how many faces use it.
  const std::vector<std::pair<Edge, int>>& Edges() const { return this->EdgeUses; }
  /// How many faces use edge (a, b); 0 when it is not an edge of the surface.
  int Uses(int a, int b) const;
  bool IsBoundary(int a, int b) const { return this->Uses(a, b) == 1; }

  /// The edges used by exactly one face, sorted.
  std::vector<Edge> BoundaryEdges() const;
  /// The boundary edges whose both ends satisfy @p member.
  std::vector<Edge> BoundaryEdgesWithin(const std::function<bool(int node)>& member) const;

  /// The nodes that some face uses, sorted.
  std::vector<int> UsedNodes() const;
  /// Connected pieces (faces sharing a node): the piece of every used node, numbered from 0 in
  /// the order of the smallest node id, −1 for a node no face uses; @p nodeCount at least one
  /// more than the largest id.
  std::vector<int> Pieces(std::size_t nodeCount, int* pieceCount = nullptr) const;
  int CountPieces(std::size_t nodeCount) const;

  /// The edges @p edges joined into chains of node ids. Each edge lands in exactly one chain;
  /// open chains start at a node with one edge (smallest id first), closed ones repeat their
  /// first node at the end. A node where chains branch ends one chain and starts another.
  static std::vector<std::vector<int>> Chains(const std::vector<Edge>& edges);

  /// Shortest distances along the surface's edges (lengths at @p nodes) from the nearest of
  /// @p sources to every node; infinite where no source is connected, and for ids no face uses.
  std::vector<double> DistancesFrom(const std::vector<int>& sources,
                                    const std::vector<Point3>& nodes) const;

  /// Summed length of @p edges.
  static double Length(const std::vector<Edge>& edges, const std::vector<Point3>& nodes);

private:
  std::vector<Edge> Pending;
  std::vector<int> FaceOffsets{ 0 }; ///< face f: FaceNodes[FaceOffsets[f] .. FaceOffsets[f + 1])
  std::vector<int> FaceNodes;
  std::vector<std::pair<Edge, int>> EdgeUses;
};
}
