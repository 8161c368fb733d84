// SPDX-License-Identifier: BSD-3-Clause
#ifndef MitralKit_AnnularPlication_h
#define MitralKit_AnnularPlication_h

#include "Geometry.h"

#include <array>
#include <cstddef>
#include <vector>

namespace mitral
{
/**
 * The annular plication of a quadrangular resection.
 *
 * Sutured, the two annulus ends of the cut meet at their midpoint. In the operating room the
 * plication stitches close that gap in the annulus, which shortens beside the resection; the
 * single mesh edge next to each cut end cannot take that shortening alone (it stretches several
 * times over). Each end's displacement d is therefore shared along the kept annulus by arc
 * length s from that end: d (1 − s / S), where S is the arc length from the end to the first
 * commissure met along the annulus. The posterior annulus, the muscular part that dilates and
 * is plicated, moves; the fibrous anterior annulus between the commissures stays. Without
 * commissure angles, or when no commissure lies along the kept annulus, each end's share runs
 * to the middle of the kept annulus by arc length.
 */
struct PlicationStops
{
  std::size_t Front = 0; ///< index where the first point's share ends (its displacement 0)
  std::size_t Back = 0;  ///< index where the last point's share ends
};

/// Where each end's share stops along the open annulus @p points (ordered from one cut end to
/// the other): the first point past a commissure angle (valve-frame degrees; @p angles one per
/// point, or empty) walking in from each end, else the arc-length middle.
PlicationStops FindPlicationStops(const std::vector<Point3>& points,
                                  const std::vector<double>& angles,
                                  const std::array<double, 2>& commissures);

/// Per point of @p points, its share of the plication: @p front at the first point and @p back
/// at the last, falling linearly with arc length to zero at @p stops.
std::vector<Point3> SpreadPlication(const std::vector<Point3>& points,
                                    const PlicationStops& stops,
                                    const Point3& front,
                                    const Point3& back);
}

#endif
