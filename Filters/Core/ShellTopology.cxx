// SPDX-License-Identifier: BSD-3-Clause
#include "ShellTopology.h"

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <set>

namespace mitral
{
namespace
{
/// Sorts @p edges as std::sort would (by first node, then second), in linear time: two stable
/// counting passes, by the second node and then by the first.
void SortEdges(std::vector<ShellTopology::Edge>& edges)
{
  int largest = -1;
  for (const ShellTopology::Edge& e : edges)
  {
    if (e.first < 0 || e.second < 0)
    {
      std::sort(edges.begin(), edges.end()); // negative ids: no counting
      return;
    }
    largest = std::max({ largest, e.first, e.second });
  }
  std::vector<ShellTopology::Edge> sorted(edges.size());
  std::vector<std::size_t> start(static_cast<std::size_t>(largest) + 2);
  auto pass =
    [&](auto node, std::vector<ShellTopology::Edge>& from, std::vector<ShellTopology::Edge>& to)
  {
    std::fill(start.begin(), start.end(), 0);
    for (const ShellTopology::Edge& e : from)
    {
      ++start[static_cast<std::size_t>(node(e)) + 1];
    }
    std::partial_sum(start.begin(), start.end(), start.begin());
    for (const ShellTopology::Edge& e : from)
    {
      to[start[static_cast<std::size_t>(node(e))]++] = e;
    }
  };
  pass([](const ShellTopology::Edge& e) { return e.second; }, edges, sorted);
  pass([](const ShellTopology::Edge& e) { return e.first; }, sorted, edges);
}
}

ShellTopology::ShellTopology(const std::vector<int>& offsets,
                             const std::vector<int>& connectivity,
                             const std::function<bool(int)>& include)
{
  for (std::size_t f = 0; f + 1 < offsets.size(); ++f)
  {
    if (include && !include(static_cast<int>(f)))
    {
      continue;
    }
    const int begin = offsets[f];
    this->AddFace(connectivity.data() + begin, static_cast<std::size_t>(offsets[f + 1] - begin));
  }
  this->Finish();
}

ShellTopology::ShellTopology(const std::vector<std::vector<int>>& faces)
{
  for (const std::vector<int>& face : faces)
  {
    this->AddFace(face.data(), face.size());
  }
  this->Finish();
}

void ShellTopology::AddFace(const int* corners, std::size_t count)
{
  if (count == 0)
  {
    return;
  }
  this->FaceNodes.insert(this->FaceNodes.end(), corners, corners + count);
  this->FaceOffsets.push_back(static_cast<int>(this->FaceNodes.size()));
  for (std::size_t k = 0; k < count; ++k)
  {
    this->Pending.push_back(Key(corners[k], corners[(k + 1) % count]));
  }
}

void ShellTopology::Finish()
{
  std::vector<Edge> all;
  all.reserve(this->Pending.size() + this->EdgeUses.size());
  for (const auto& entry : this->EdgeUses)
  {
    all.insert(all.end(), static_cast<std::size_t>(entry.second), entry.first);
  }
  all.insert(all.end(), this->Pending.begin(), this->Pending.end());
  this->Pending.clear();
  SortEdges(all);
  this->EdgeUses.clear();
  for (std::size_t k = 0; k < all.size();)
  {
    std::size_t end = k;
    while (end < all.size() && all[end] == all[k])
    {
      ++end;
    }
    this->EdgeUses.emplace_back(all[k], static_cast<int>(end - k));
    k = end;
  }
}

int ShellTopology::Uses(int a, int b) const
{
  const Edge key = Key(a, b);
  const auto it = std::lower_bound(this->EdgeUses.begin(),
                                   this->EdgeUses.end(),
                                   key,
                                   [](const std::pair<Edge, int>& entry, const Edge& edge)
                                   { return entry.first < edge; });
  return it != this->EdgeUses.end() && it->first == key ? it->second : 0;
}

std::vector<ShellTopology::Edge> ShellTopology::BoundaryEdges() const
{
  return this->BoundaryEdgesWithin({});
}

std::vector<ShellTopology::Edge> ShellTopology::BoundaryEdgesWithin(
  const std::function<bool(int)>& member) const
{
  std::vector<Edge> boundary;
  for (const auto& entry : this->EdgeUses)
  {
    if (entry.second == 1 && (!member || (member(entry.first.first) && member(entry.first.second))))
    {
      boundary.push_back(entry.first);
    }
  }
  return boundary;
}

std::vector<int> ShellTopology::UsedNodes() const
{
  std::vector<int> nodes;
  for (const auto& entry : this->EdgeUses)
  {
    nodes.push_back(entry.first.first);
    nodes.push_back(entry.first.second);
  }
  for (std::size_t f = 0; f + 1 < this->FaceOffsets.size(); ++f)
  {
    if (this->FaceOffsets[f + 1] - this->FaceOffsets[f] == 1) // no edge of its own
    {
      nodes.push_back(this->FaceNodes[static_cast<std::size_t>(this->FaceOffsets[f])]);
    }
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

std::vector<int> ShellTopology::Pieces(std::size_t nodeCount, int* pieceCount) const
{
  std::vector<int> parent(nodeCount);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](int x)
  {
    while (parent[static_cast<std::size_t>(x)] != x)
    {
      const int up = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      parent[static_cast<std::size_t>(x)] = up;
      x = up;
    }
    return x;
  };
  for (std::size_t f = 0; f + 1 < this->FaceOffsets.size(); ++f)
  {
    const int first = this->FaceNodes[static_cast<std::size_t>(this->FaceOffsets[f])];
    for (int k = this->FaceOffsets[f]; k < this->FaceOffsets[f + 1]; ++k)
    {
      parent[static_cast<std::size_t>(find(this->FaceNodes[static_cast<std::size_t>(k)]))] =
        find(first);
    }
  }
  std::vector<int> piece(nodeCount, -1);
  std::map<int, int> number; // root -> piece
  for (int id : this->UsedNodes())
  {
    const auto inserted = number.emplace(find(id), static_cast<int>(number.size()));
    piece[static_cast<std::size_t>(id)] = inserted.first->second;
  }
  if (pieceCount)
  {
    *pieceCount = static_cast<int>(number.size());
  }
  return piece;
}

int ShellTopology::CountPieces(std::size_t nodeCount) const
{
  int count = 0;
  this->Pieces(nodeCount, &count);
  return count;
}

std::vector<std::vector<int>> ShellTopology::Chains(const std::vector<Edge>& edges)
{
  std::map<int, std::vector<int>> neighbours;
  for (const Edge& e : edges)
  {
    neighbours[e.first].push_back(e.second);
    neighbours[e.second].push_back(e.first);
  }
  // Walk edges, not nodes: every edge lands in exactly one chain, and a node where the chains
  // branch may end one chain and start another.
  std::set<Edge> used;
  auto unusedEdge = [&](int node)
  {
    for (int candidate : neighbours[node])
    {
      if (!used.count(Key(node, candidate)))
      {
        return candidate;
      }
    }
    return -1;
  };
  std::vector<std::vector<int>> chains;
  auto walk = [&](int start)
  {
    std::vector<int> chain{ start };
    int current = start;
    for (int next = unusedEdge(current); next >= 0; next = unusedEdge(current))
    {
      used.insert(Key(current, next));
      chain.push_back(next);
      if (next == start)
      {
        break; // closed
      }
      current = next;
    }
    return chain;
  };
  for (const auto& entry : neighbours)
  {
    if (entry.second.size() == 1 && unusedEdge(entry.first) >= 0)
    {
      chains.push_back(walk(entry.first));
    }
  }
  for (const auto& entry : neighbours)
  {
    while (unusedEdge(entry.first) >= 0)
    {
      chains.push_back(walk(entry.first));
    }
  }
  return chains;
}

std::vector<double> ShellTopology::DistancesFrom(const std::vector<int>& sources,
                                                 const std::vector<Point3>& nodes) const
{
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> distance(nodes.size(), infinity);
  // Adjacency in compressed rows.
  std::vector<int> start(nodes.size() + 1, 0);
  auto valid = [&](int n) { return n >= 0 && static_cast<std::size_t>(n) < nodes.size(); };
  for (const auto& [edge, uses] : this->EdgeUses)
  {
    if (valid(edge.first) && valid(edge.second))
    {
      ++start[edge.first + 1];
      ++start[edge.second + 1];
    }
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int> fill(start.begin(), start.end() - 1), next(start.back());
  for (const auto& [edge, uses] : this->EdgeUses)
  {
    if (valid(edge.first) && valid(edge.second))
    {
      next[fill[edge.first]++] = edge.second;
      next[fill[edge.second]++] = edge.first;
    }
  }
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  for (int s : sources)
  {
    if (valid(s) && start[s + 1] > start[s] && distance[s] > 0.0)
    {
      distance[s] = 0.0;
      heap.emplace(0.0, s);
    }
  }
  while (!heap.empty())
  {
    const auto [d, n] = heap.top();
    heap.pop();
    if (d > distance[n])
    {
      continue;
    }
    for (int k = start[n]; k < start[n + 1]; ++k)
    {
      const int m = next[k];
      const double through = d + (nodes[m] - nodes[n]).norm();
      if (through < distance[m])
      {
        distance[m] = through;
        heap.emplace(through, m);
      }
    }
  }
  return distance;
}

double ShellTopology::Length(const std::vector<Edge>& edges, const std::vector<Point3>& nodes)
{
  double length = 0.0;
  for (const Edge& e : edges)
  {
    length +=
      (nodes[static_cast<std::size_t>(e.first)] - nodes[static_cast<std::size_t>(e.second)]).norm();
  }
  return length;
}
}
