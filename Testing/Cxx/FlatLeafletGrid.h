// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlatLeafletGrid.h
 * @brief The hand-checkable leaflet of the resection and surface-cut tests: 12 × 6 unit quads
 * in the plane y = 0, annulus on top (z = 0), free edge at z = -6, the valve axis +z through
 * (6, 20, 0), so the leaflet lies on the valve's −y side, its x growing clockwise seen from the
 * atrium.
 */
#ifndef MitralKit_FlatLeafletGrid_h
#define MitralKit_FlatLeafletGrid_h

#include "Resection.h"

namespace flatleaflet
{
constexpr int Columns = 13; // x = 0 ... 12 mm
constexpr int Rows = 7;     // z = 0 (annulus) ... -6 mm (free edge)

inline int NodeId(int column, int row)
{
  return column * Rows + row;
}

/// The leaflet's nodes, quads, annulus and free-edge sets and valve frame; no other elements.
inline mitral::ResectionInput Shell()
{
  mitral::ResectionInput mesh;
  for (int c = 0; c < Columns; ++c)
  {
    for (int r = 0; r < Rows; ++r)
    {
      mesh.Nodes.emplace_back(c, 0.0, -r);
      mesh.Annulus.push_back(r == 0);
      mesh.FreeEdge.push_back(r == Rows - 1);
    }
  }
  for (int c = 0; c + 1 < Columns; ++c)
  {
    for (int r = 0; r + 1 < Rows; ++r)
    {
      for (int id : { NodeId(c, r), NodeId(c, r + 1), NodeId(c + 1, r + 1), NodeId(c + 1, r) })
      {
        mesh.ShellConnectivity.push_back(id);
      }
      mesh.ShellOffsets.push_back(static_cast<int>(mesh.ShellConnectivity.size()));
    }
  }
  mesh.HasFrame = true;
  mesh.FrameOrigin = mitral::Point3(6.0, 20.0, 0.0);
  mesh.FrameAxis = mitral::Point3::UnitZ();
  return mesh;
}
}

#endif
