// SPDX-License-Identifier: BSD-3-Clause
// Models for the deck tests: a tiny hand-checkable valve piece, and a valve-like model built
// from the analytic valve (leaflet mesh, chordae) with an optional sutured window resection.
#ifndef MitralKit_DeckTestModels_h
#define MitralKit_DeckTestModels_h

#include "AnalyticValve.h"
#include "ChordaeTopology.h"
#include "FEModel.h"
#include "LeafletMesh.h"
#include "LeafletSurface.h"

#include <map>
#include <set>
#include <string>
#include <vector>

namespace mitraltest
{
using mitral::ElementKind;
using mitral::FEModel;
using mitral::Point3;

/// Ten nodes in the plane y = 0 (ventricular side -y): two anterior triangles and a posterior
/// quad hanging from a 4-node annulus (z = 0) to the free edge (z = -1), a 0.5 mm gap between
/// them at the free edge closed by the suture pair (6, 7), and a 2-element chord from node 8 to
/// the papillary tip 10. Ids in comments are the deck's (1-based).
inline FEModel TinyValve()
{
  FEModel m;
  m.Nodes = { { 0, 0, 0 },  { 1, 0, 0 },    { 1.5, 0, 0 },  { 2.5, 0, 0 },  { 0, 0, -1 },
              { 1, 0, -1 }, { 1.5, 0, -1 }, { 2.5, 0, -1 }, { 2.5, 0, -2 }, { 2.5, 0, -3 } };
  m.AddElement(ElementKind::Triangle, { 0, 4, 5 }); // 1
  m.AddElement(ElementKind::Triangle, { 0, 5, 1 }); // 2
  m.AddElement(ElementKind::Quad, { 2, 6, 7, 3 });  // 3
  m.AddElement(ElementKind::Truss, { 7, 8 });       // 4
  m.AddElement(ElementKind::Truss, { 8, 9 });       // 5
  m.NodeSets = { { "ANNULUS", { 0, 1, 2, 3 } }, { "FREE_EDGE", { 4, 5, 6, 7 } },
                 { "PAPILLARY_1", { 9 } },      { "CUT_EDGE_1", { 5 } },
                 { "CUT_EDGE_2", { 6 } },       { "ALL_NODES", { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 } } };
  m.ElementSets = { { "ANTERIOR", { 0, 1 } },
                    { "POSTERIOR", { 2 } },
                    { "CHORDAE_MAIN", { 3, 4 } } };
  m.FiberDirection.assign(5, Point3::Zero());
  m.CrossFiberDirection.assign(5, Point3::Zero());
  for (int e = 0; e < 3; ++e)
  {
    m.FiberDirection[e] = Point3(1, 0, 0);       // circumferential
    m.CrossFiberDirection[e] = Point3(0, 0, -1); // radial, fibre × normal
  }
  m.SutureDisplacement.assign(10, Point3::Zero());
  m.SutureDisplacement[5] = Point3(0.25, 0, 0);
  m.SutureDisplacement[6] = Point3(-0.25, 0, 0);
  return m;
}

/// The analytic valve meshed 120 × 15 (3360 triangles) with 24 main and 96 sub chordae of 6
/// elements (2402 nodes, 4080 elements). With @p resect, a wedge of the P2 free edge is cut
/// out (the cells of columns 59-60, rows 9-14, and the sub chord of the lost free-edge node:
/// 2392 nodes, 4054 elements) and the cut's sides (columns 59 and 61, rows 10-14) are sutured,
/// each node moving halfway to its partner; the apex (row 9) stays open by one element edge.
inline FEModel ValveLike(bool resect)
{
  using namespace mitral;
  const AnalyticValve valve;
  PointCloud cloud;
  MakePointCloud(valve.Cloud(36, 10), 36, cloud, nullptr);
  LeafletGrid grid;
  SurfaceOptions options;
  options.Placement = NodePlacement::TracedPoints;
  FitLeafletSurface(cloud, 120, 15, options, grid, nullptr);
  std::vector<Point3> ring;
  Point3 below = Point3::Zero();
  for (int j = 0; j < grid.Columns; ++j)
  {
    ring.push_back(grid.Nodes[static_cast<std::size_t>(grid.NodeId(j, 0))]);
    below += grid.Nodes[static_cast<std::size_t>(grid.NodeId(j, grid.Rows - 1))] / grid.Columns;
  }
  const ValveLandmarks landmarks = LocateValveLandmarks(ring, {}, {}, below, false, 120.0);
  const LeafletMesh mesh = BuildLeafletMesh(grid, ElementShape::Triangle, landmarks);
  const int rows = mesh.Grid.Rows, columns = mesh.Grid.Columns;
  const int c0 = 59, c1 = 61, r0 = 9, r1 = rows - 1;
  auto column = [&](int id) { return id / rows; };
  auto row = [&](int id) { return id % rows; };
  auto removed = [&](int e)
  {
    if (!resect)
    {
      return false;
    }
    for (int k = 0; k < 3; ++k)
    {
      const int id = mesh.Connectivity[3 * e + k];
      if (column(id) < c0 || column(id) > c1 || row(id) < r0)
      {
        return false;
      }
    }
    return true;
  };

  FEModel m;
  m.Nodes = mesh.Grid.Nodes;
  std::map<std::string, std::vector<int>> sets;
  for (int e = 0; e < mesh.GetNumberOfElements(); ++e)
  {
    if (removed(e))
    {
      continue;
    }
    const int* c = &mesh.Connectivity[3 * e];
    const int id = m.AddElement(ElementKind::Triangle, { c[0], c[1], c[2] });
    m.FiberDirection.push_back(mesh.FiberDirection[e]);
    m.CrossFiberDirection.push_back(mesh.CrossFiberDirection[e]);
    sets[IsAnterior(mesh.Segments[e]) ? "ANTERIOR" : "POSTERIOR"].push_back(id);
    sets[SegmentName(mesh.Segments[e])].push_back(id);
  }
  std::vector<Point3> annulus, freeEdge;
  FreeEdgePiece piece;
  piece.Closed = true;
  std::vector<int> annulusIds, freeEdgeIds;
  for (int j = 0; j < columns; ++j)
  {
    annulusIds.push_back(mesh.Grid.NodeId(j, 0));
    freeEdgeIds.push_back(mesh.Grid.NodeId(j, rows - 1));
    annulus.push_back(m.Nodes[annulusIds.back()]);
    freeEdge.push_back(m.Nodes[freeEdgeIds.back()]);
  }
  piece.Nodes = freeEdgeIds;
  ChordaeParameters parameters;
  parameters.PapillaryTips = EstimatePapillaryTips(landmarks, annulus, freeEdge);
  const Chordae chordae = BuildChordae(m.Nodes, { piece }, parameters);
  m.Nodes.insert(m.Nodes.end(), chordae.NewNodes.begin(), chordae.NewNodes.end());
  const std::set<int> shellNodes(m.Connectivity.begin(), m.Connectivity.end());
  for (const Chord& chord : chordae.Chords)
  {
    const int leafletEnd = chord.Main ? chord.Nodes.front() : chord.Nodes.back();
    if (!shellNodes.count(leafletEnd))
    {
      continue; // its insertion was cut out
    }
    for (std::size_t k = 0; k + 1 < chord.Nodes.size(); ++k)
    {
      const int id = m.AddElement(ElementKind::Truss, { chord.Nodes[k], chord.Nodes[k + 1] });
      m.FiberDirection.push_back(Point3::Zero());
      m.CrossFiberDirection.push_back(Point3::Zero());
      sets[chord.Main ? "CHORDAE_MAIN" : "CHORDAE_SUB"].push_back(id);
    }
  }
  for (const char* name : { "ANTERIOR",
                            "POSTERIOR",
                            "A1",
                            "A2",
                            "A3",
                            "P1",
                            "P2",
                            "P3",
                            "CHORDAE_MAIN",
                            "CHORDAE_SUB" })
  {
    m.ElementSets.push_back({ name, sets[name] });
  }
  m.NodeSets = { { "ANNULUS", annulusIds },
                 { "FREE_EDGE", freeEdgeIds },
                 { "PAPILLARY_1", { chordae.TipNodes[0] } },
                 { "PAPILLARY_2", { chordae.TipNodes[1] } } };
  if (!resect)
  {
    return m;
  }
  // Suture the window's sides; then drop the nodes the cut orphaned, renumbering all ids.
  std::vector<int> side1, side2;
  m.SutureDisplacement.assign(m.Nodes.size(), Point3::Zero());
  for (int r = r0 + 1; r <= r1; ++r)
  {
    const int a = mesh.Grid.NodeId(c0, r), b = mesh.Grid.NodeId(c1, r);
    side1.push_back(a);
    side2.push_back(b);
    m.SutureDisplacement[a] = 0.5 * (m.Nodes[b] - m.Nodes[a]);
    m.SutureDisplacement[b] = 0.5 * (m.Nodes[a] - m.Nodes[b]);
  }
  m.NodeSets.push_back({ "CUT_EDGE_1", side1 });
  m.NodeSets.push_back({ "CUT_EDGE_2", side2 });
  std::set<int> used(m.Connectivity.begin(), m.Connectivity.end());
  std::vector<int> newId(m.Nodes.size(), -1);
  FEModel compact = m;
  compact.Nodes.clear();
  compact.SutureDisplacement.clear();
  for (int n = 0; n < m.GetNumberOfNodes(); ++n)
  {
    if (used.count(n))
    {
      newId[n] = compact.GetNumberOfNodes();
      compact.Nodes.push_back(m.Nodes[n]);
      compact.SutureDisplacement.push_back(m.SutureDisplacement[n]);
    }
  }
  for (int& id : compact.Connectivity)
  {
    id = newId[id];
  }
  for (auto& set : compact.NodeSets)
  {
    std::vector<int> kept;
    for (int id : set.second)
    {
      if (newId[id] >= 0)
      {
        kept.push_back(newId[id]);
      }
    }
    set.second = kept;
  }
  return compact;
}
}

#endif
