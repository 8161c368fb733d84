// SPDX-License-Identifier: BSD-3-Clause
#include "ScallopClefts.h"

#include "ShellTopology.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace mitral
{
namespace
{
/// Neighbours of every node along the shell elements' edges, ascending (ShellTopology's edges
/// come sorted, the smaller id first).
std::vector<std::vector<int>> ShellNeighbours(const CleftMesh& mesh)
{
  std::vector<std::vector<int>> faces;
  for (std::size_t e = 0; e < mesh.Elements.size(); ++e)
  {
    if (mesh.Shell[e] && mesh.Elements[e].size() >= 3)
    {
      faces.push_back(mesh.Elements[e]);
    }
  }
  const ShellTopology topology(faces);
  std::vector<std::vector<int>> neighbours(mesh.Nodes.size());
  for (const auto& [edge, uses] : topology.Edges())
  {
    neighbours[static_cast<std::size_t>(edge.first)].push_back(edge.second);
    neighbours[static_cast<std::size_t>(edge.second)].push_back(edge.first);
  }
  return neighbours;
}

/// Hops from the nearest free-edge node over the shell edges (-1 where none leads).
std::vector<int> HopsFromFreeEdge(const CleftMesh& mesh,
                                  const std::vector<std::vector<int>>& neighbours)
{
  std::vector<int> hops(mesh.Nodes.size(), -1);
  std::deque<int> queue;
  for (std::size_t n = 0; n < mesh.Nodes.size(); ++n)
  {
    if (mesh.FreeEdge[n] && !neighbours[n].empty())
    {
      hops[n] = 0;
      queue.push_back(static_cast<int>(n));
    }
  }
  while (!queue.empty())
  {
    const int n = queue.front();
    queue.pop_front();
    for (int m : neighbours[static_cast<std::size_t>(n)])
    {
      if (hops[static_cast<std::size_t>(m)] < 0)
      {
        hops[static_cast<std::size_t>(m)] = hops[static_cast<std::size_t>(n)] + 1;
        queue.push_back(m);
      }
    }
  }
  return hops;
}

bool Adjacent(const std::vector<std::vector<int>>& neighbours, int a, int b)
{
  const std::vector<int>& list = neighbours[static_cast<std::size_t>(a)];
  return std::binary_search(list.begin(), list.end(), b);
}

bool Fail(std::string* error, const std::string& message)
{
  if (error)
  {
    *error = message;
  }
  return false;
}
}

bool CutScallopClefts(const CleftMesh& mesh, double depth, CleftResult& result, std::string* error)
{
  result = CleftResult();
  const std::size_t nodeCount = mesh.Nodes.size();
  if (!(depth > 0.0 && depth < 1.0))
  {
    return Fail(error,
                "the cleft depth " + std::to_string(depth) +
                  " is not a fraction of the leaflet height in (0, 1)");
  }
  if (mesh.Shell.size() != mesh.Elements.size() ||
      mesh.PosteriorScallop.size() != mesh.Elements.size() || mesh.FreeEdge.size() != nodeCount)
  {
    return Fail(error, "the element and node lists of the mesh differ in length");
  }
  if (std::find(mesh.FreeEdge.begin(), mesh.FreeEdge.end(), 1) == mesh.FreeEdge.end())
  {
    return Fail(error, "the mesh has no free-edge node (NSET_FREE_EDGE)");
  }
  // touches[s][n]: node n is a corner of a shell element of scallop s (1..3).
  std::vector<std::vector<char>> touches(4, std::vector<char>(nodeCount, 0));
  for (std::size_t e = 0; e < mesh.Elements.size(); ++e)
  {
    const int s = mesh.PosteriorScallop[e];
    if (!mesh.Shell[e] || s < 1 || s > 3)
    {
      continue;
    }
    for (int n : mesh.Elements[e])
    {
      if (n < 0 || static_cast<std::size_t>(n) >= nodeCount)
      {
        return Fail(error,
                    "element " + std::to_string(e) + " names node " + std::to_string(n) +
                      ", which the mesh does not have");
      }
      touches[static_cast<std::size_t>(s)][static_cast<std::size_t>(n)] = 1;
    }
  }
  for (int s = 1; s <= 3; ++s)
  {
    if (std::find(touches[static_cast<std::size_t>(s)].begin(),
                  touches[static_cast<std::size_t>(s)].end(),
                  1) == touches[static_cast<std::size_t>(s)].end())
    {
      return Fail(error,
                  "the mesh has no shell element in P" + std::to_string(s) + " (ELSET_P" +
                    std::to_string(s) + "): no scallops to separate");
    }
  }
  const std::vector<std::vector<int>> neighbours = ShellNeighbours(mesh);
  const std::vector<int> hops = HopsFromFreeEdge(mesh, neighbours);

  // Each boundary's split path, free edge first, and its apex; both checked before any cut.
  std::vector<std::vector<int>> paths;
  std::vector<char> split(nodeCount, 0);
  result.CleftNode.assign(nodeCount, 0);
  for (int left = 1; left <= 2; ++left)
  {
    const std::string name = "P" + std::to_string(left) + " | P" + std::to_string(left + 1);
    std::vector<int> line;
    for (std::size_t n = 0; n < nodeCount; ++n)
    {
      if (touches[static_cast<std::size_t>(left)][n] &&
          touches[static_cast<std::size_t>(left + 1)][n] && hops[n] >= 0)
      {
        line.push_back(static_cast<int>(n));
      }
    }
    std::sort(line.begin(),
              line.end(),
              [&hops](int a, int b)
              { return hops[static_cast<std::size_t>(a)] < hops[static_cast<std::size_t>(b)]; });
    if (line.empty() || hops[static_cast<std::size_t>(line.front())] != 0)
    {
      return Fail(error, "the boundary " + name + " does not reach the free edge");
    }
    const int height = hops[static_cast<std::size_t>(line.back())];
    if (height < 2)
    {
      return Fail(error,
                  "the boundary " + name + " is " + std::to_string(height) +
                    " mesh edge(s) long: too short to cleft");
    }
    const int k = std::min(height - 1, std::max(1, static_cast<int>(std::lround(depth * height))));
    // One node per distance up to the apex, each next to the one before.
    std::vector<int> path;
    for (int d = 0; d <= k; ++d)
    {
      int found = -1, count = 0;
      for (int n : line)
      {
        if (hops[static_cast<std::size_t>(n)] == d)
        {
          found = n;
          ++count;
        }
      }
      if (count != 1 || (d > 0 && !Adjacent(neighbours, path.back(), found)))
      {
        return Fail(error,
                    "the boundary " + name + " is not a line of mesh edges " + std::to_string(d) +
                      " edge(s) from the free edge (" + std::to_string(count) + " nodes there)");
      }
      if (d < k && split[static_cast<std::size_t>(found)])
      {
        return Fail(error,
                    "P2 is too narrow: its two boundaries share node " + std::to_string(found));
      }
      path.push_back(found);
    }
    double length = 0.0, leafletHeight = 0.0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
    {
      length += (mesh.Nodes[static_cast<std::size_t>(path[i + 1])] -
                 mesh.Nodes[static_cast<std::size_t>(path[i])])
                  .norm();
    }
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
    {
      leafletHeight += (mesh.Nodes[static_cast<std::size_t>(line[i + 1])] -
                        mesh.Nodes[static_cast<std::size_t>(line[i])])
                         .norm();
    }
    result.Length.push_back(length);
    result.LeafletHeight.push_back(leafletHeight);
    for (int d = 0; d <= k; ++d)
    {
      result.CleftNode[static_cast<std::size_t>(path[static_cast<std::size_t>(d)])] = 1;
      if (d < k)
      {
        split[static_cast<std::size_t>(path[static_cast<std::size_t>(d)])] = 1;
      }
    }
    path.pop_back(); // the apex stays shared
    paths.push_back(path);
  }

  // The copies, in path order, and P2's elements on them.
  std::vector<int> copy(nodeCount, -1);
  for (const std::vector<int>& path : paths)
  {
    for (int n : path)
    {
      copy[static_cast<std::size_t>(n)] = static_cast<int>(nodeCount + result.Source.size());
      result.Source.push_back(n);
      result.CleftNode.push_back(1);
    }
  }
  result.Elements = mesh.Elements;
  for (std::size_t e = 0; e < mesh.Elements.size(); ++e)
  {
    if (!mesh.Shell[e] || mesh.PosteriorScallop[e] != 2)
    {
      continue;
    }
    for (int& n : result.Elements[e])
    {
      if (copy[static_cast<std::size_t>(n)] >= 0)
      {
        n = copy[static_cast<std::size_t>(n)];
      }
    }
  }
  result.CleftCount = static_cast<int>(paths.size());
  return true;
}
}
