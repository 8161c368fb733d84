// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LeafletIntersections.h
 * @brief Where a leaflet mesh already passes through itself: the edges that cross a triangle
 * they do not touch (two leaflets traced through each other, a fold that turned through the
 * sheet). Contact keeps surfaces apart that start apart; it cannot separate these.
 */
#ifndef MitralKit_LeafletIntersections_h
#define MitralKit_LeafletIntersections_h

#include "Geometry.h"

#include <array>
#include <vector>

namespace mitral
{
/// The undirected edges of @p triangles (node ids into @p points) that pass through a triangle
/// sharing no node with them, each edge counted once. A uniform grid of the triangles' bounds
/// finds the candidates; the crossing test is SegmentCrossesTriangle, end points and triangle
/// edges excluded by its relative margin, so touching is not crossing.
int CountCrossingEdges(const std::vector<std::array<int, 3>>& triangles,
                       const std::vector<Point3>& points);
}

#endif
