// SPDX-License-Identifier: BSD-3-Clause
#include "LeafletMesh.h"

#include "GridRelaxation.h"
#include "MeshQuality.h"

#include <Eigen/Geometry>

#include <algorithm>

#include <cmath>

namespace mitral
{
LeafletMesh BuildLeafletMesh(LeafletGrid grid, ElementShape shape, const ValveLandmarks& landmarks)
{
  LeafletMesh mesh;
  mesh.Grid = std::move(grid);
  const LeafletGrid& g = mesh.Grid;
  const bool triangles = shape == ElementShape::Triangle;
  mesh.NodesPerElement = triangles ? 3 : 4;
  const std::size_t quads = static_cast<std::size_t>(g.Columns) * (g.Rows - 1);
  const std::size_t elements = triangles ? 2 * quads : quads;
  mesh.Connectivity.reserve(elements * mesh.NodesPerElement);
  mesh.Segments.reserve(elements);
  mesh.FiberDirection.reserve(elements);
  mesh.CrossFiberDirection.reserve(elements);

  auto addElement =
    [&](std::initializer_list<int> ids, const Point3& circumferential, Segment segment)
  {
    Point3 corners[4];
    int n = 0;
    for (int id : ids)
    {
      mesh.Connectivity.push_back(id);
      corners[n++] = g.Nodes[static_cast<std::size_t>(id)];
    }
    const Point3 normal = PolygonNormal(corners, n);
    const Point3 fiber = (circumferential - circumferential.dot(normal) * normal).normalized();
    mesh.FiberDirection.push_back(fiber);
    mesh.CrossFiberDirection.push_back(fiber.cross(normal).normalized());
    mesh.Segments.push_back(segment);
  };

  for (int j = 0; j < g.Columns; ++j)
  {
    const int next = (j + 1) % g.Columns;
    const Point3 annulusMiddle =
      0.5 * (g.Nodes[static_cast<std::size_t>(g.NodeId(j, 0))] +
             g.Nodes[static_cast<std::size_t>(g.NodeId(next, 0))]);
    const Segment segment = landmarks.SegmentAt(landmarks.Frame.AngleDegrees(annulusMiddle));
    for (int i = 0; i + 1 < g.Rows; ++i)
    {
      const int a = g.NodeId(j, i);
      const int b = g.NodeId(j, i + 1);
      const int c = g.NodeId(next, i + 1);
      const int d = g.NodeId(next, i);
      const Point3& pa = g.Nodes[static_cast<std::size_t>(a)];
      const Point3& pb = g.Nodes[static_cast<std::size_t>(b)];
      const Point3& pc = g.Nodes[static_cast<std::size_t>(c)];
      const Point3& pd = g.Nodes[static_cast<std::size_t>(d)];
      const Point3 circumferential = 0.5 * ((pd - pa) + (pc - pb));
      if (!triangles)
      {
        addElement({ a, b, c, d }, circumferential, segment);
      }
      else if (SplitMinimumAngle(pa, pb, pc, pd) >= SplitMinimumAngle(pb, pc, pd, pa) - 1e-9)
      {
        addElement({ a, b, c }, circumferential, segment);
        addElement({ a, c, d }, circumferential, segment);
      }
      else
      {
        addElement({ a, b, d }, circumferential, segment);
        addElement({ b, c, d }, circumferential, segment);
      }
    }
  }
  return mesh;
}

LeafletMeasures MeasureLeaflet(const LeafletMesh& mesh)
{
  LeafletMeasures measures;
  const LeafletGrid& g = mesh.Grid;
  for (int j = 0; j < g.Columns; ++j)
  {
    const int next = (j + 1) % g.Columns;
    measures.AnnulusPerimeter += (g.Nodes[g.NodeId(next, 0)] - g.Nodes[g.NodeId(j, 0)]).norm();
    measures.FreeEdgePerimeter +=
      (g.Nodes[g.NodeId(next, g.Rows - 1)] - g.Nodes[g.NodeId(j, g.Rows - 1)]).norm();
  }
  const int n = mesh.NodesPerElement;
  Point3 corners[4];
  for (std::size_t e = 0; e * n < mesh.Connectivity.size(); ++e)
  {
    for (int k = 0; k < n; ++k)
    {
      corners[k] = g.Nodes[static_cast<std::size_t>(mesh.Connectivity[e * n + k])];
    }
    measures.Area += PolygonArea(corners, n);
  }
  return measures;
}

double TraceResidual(const PointCloud& traced, const LeafletMesh& mesh)
{
  const LeafletGrid& g = mesh.Grid;
  const int n = mesh.NodesPerElement;
  const int perCell = n == 3 ? 2 : 1;
  return LargestCellDistance(g, traced, [&](const Point3& p, int j, int i) {
    double best = HUGE_VAL;
    for (int e = (j * (g.Rows - 1) + i) * perCell; e < (j * (g.Rows - 1) + i + 1) * perCell; ++e)
    {
      const int* ids = &mesh.Connectivity[static_cast<std::size_t>(e) * n];
      for (int k = 1; k + 1 < n; ++k)
      {
        best = std::min(best, PointTriangleDistance(p, g.Nodes[static_cast<std::size_t>(ids[0])],
                                                    g.Nodes[static_cast<std::size_t>(ids[k])],
                                                    g.Nodes[static_cast<std::size_t>(ids[k + 1])]));
      }
    }
    return best;
  });
}

OrderingCheck CheckOrdering(const LeafletGrid& g, const ValveFrame& frame, int cloudRows)
{
  // Neighbouring cells more than 120° apart: the surface turns back on itself. A tight but
  // smooth bend (a billowing scallop, the end of a closed valve's coaptation slot) stays
  // well below that at the default resolution.
  const double FoldCosine = -0.5;
  OrderingCheck check;
  double twiceArea = 0.0;
  double annulusRadius = 0.0;
  double freeEdgeRadius = 0.0;
  for (int j = 0; j < g.Columns; ++j)
  {
    const Point3 a = frame.ToValve(g.Nodes[static_cast<std::size_t>(g.NodeId(j, 0))]);
    const Point3 b = frame.ToValve(g.Nodes[static_cast<std::size_t>(g.NodeId((j + 1) % g.Columns, 0))]);
    const Point3 f = frame.ToValve(g.Nodes[static_cast<std::size_t>(g.NodeId(j, g.Rows - 1))]);
    twiceArea += a.x() * b.y() - b.x() * a.y();
    annulusRadius += std::hypot(a.x(), a.y());
    freeEdgeRadius += std::hypot(f.x(), f.y());
  }
  check.ColumnsClockwise = twiceArea < 0.0;
  check.RowsReversed = annulusRadius < freeEdgeRadius;
  // Normals of the grid cells, in the element order of BuildLeafletMesh.
  auto normal = [&](int j, int i)
  {
    const int next = (j + 1) % g.Columns;
    const Point3 corners[4] = { g.Nodes[static_cast<std::size_t>(g.NodeId(j, i))],
                                g.Nodes[static_cast<std::size_t>(g.NodeId(j, i + 1))],
                                g.Nodes[static_cast<std::size_t>(g.NodeId(next, i + 1))],
                                g.Nodes[static_cast<std::size_t>(g.NodeId(next, i))] };
    return PolygonNormal(corners, 4);
  };
  auto cloudColumn = [&](int j)
  {
    return g.ColumnKnots.size() == static_cast<std::size_t>(g.Columns)
             ? static_cast<int>(g.ColumnKnots[static_cast<std::size_t>(j)])
             : j;
  };
  auto cloudRow = [&](int i)
  { return g.Rows > 1 ? static_cast<int>(std::lround(static_cast<double>(i) * (cloudRows - 1) / (g.Rows - 1))) : 0; };
  auto mark = [&](int j, int i)
  {
    const int c = cloudColumn(j);
    const int r = cloudRow(i);
    if (check.Folds == 0)
    {
      check.FoldColumns[0] = check.FoldColumns[1] = c;
      check.FoldRows[0] = check.FoldRows[1] = r;
    }
    check.FoldColumns[0] = std::min(check.FoldColumns[0], c);
    check.FoldColumns[1] = std::max(check.FoldColumns[1], c);
    check.FoldRows[0] = std::min(check.FoldRows[0], r);
    check.FoldRows[1] = std::max(check.FoldRows[1], r);
    ++check.Folds;
  };
  for (int j = 0; j < g.Columns; ++j)
  {
    for (int i = 0; i + 1 < g.Rows; ++i)
    {
      ++check.Cells;
      const Point3 n = normal(j, i);
      if (n.dot(normal((j + 1) % g.Columns, i)) < FoldCosine)
      {
        mark(j, i);
      }
      if (i + 2 < g.Rows && n.dot(normal(j, i + 1)) < FoldCosine)
      {
        mark(j, i);
      }
    }
  }
  return check;
}
}
