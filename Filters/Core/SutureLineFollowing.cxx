// SPDX-License-Identifier: BSD-3-Clause
#include "SutureLineFollowing.h"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace mitral
{
namespace
{
/// The index into @p ids of the node nearest @p x, and its distance.
std::pair<std::size_t, double> Nearest(const std::vector<Point3>& nodes,
                                       const std::vector<int>& ids,
                                       const Point3& x)
{
  std::pair<std::size_t, double> best{ 0, std::numeric_limits<double>::infinity() };
  for (std::size_t k = 0; k < ids.size(); ++k)
  {
    const double d = (nodes[static_cast<std::size_t>(ids[k])] - x).norm();
    if (d < best.second)
    {
      best = { k, d };
    }
  }
  return best;
}
}

std::vector<std::pair<int, Point3>> SutureLineShares(const SutureLineInput& line)
{
  std::vector<std::pair<int, Point3>> shares;
  if (line.AnnulusNodes.empty() || line.FreeEdgeNodes.empty() ||
      line.RingMotion.size() != line.AnnulusNodes.size())
  {
    return shares;
  }
  const auto at = [&](int id) -> const Point3& { return line.Nodes[static_cast<std::size_t>(id)]; };
  for (std::vector<int> side : line.Sides)
  {
    if (side.size() < 2)
    {
      continue;
    }
    auto upper = Nearest(line.Nodes, line.AnnulusNodes, at(side.front()));
    const auto back = Nearest(line.Nodes, line.AnnulusNodes, at(side.back()));
    if (back.second < upper.second)
    {
      std::reverse(side.begin(), side.end());
      upper = back;
    }
    const double toFreeEdge = Nearest(line.Nodes, line.FreeEdgeNodes, at(side.front())).second;
    const double w0 =
      upper.second + toFreeEdge > 0.0 ? toFreeEdge / (upper.second + toFreeEdge) : 0.0;
    const Point3& motion = line.RingMotion[upper.first];
    std::vector<double> s(side.size(), 0.0);
    for (std::size_t k = 1; k < side.size(); ++k)
    {
      s[k] = s[k - 1] + (at(side[k]) - at(side[k - 1])).norm();
    }
    const double length = s.back();
    for (std::size_t k = 0; length > 0.0 && k < side.size(); ++k)
    {
      const bool onAnnulus =
        std::find(line.AnnulusNodes.begin(), line.AnnulusNodes.end(), side[k]) !=
        line.AnnulusNodes.end();
      const Point3 share = w0 * (1.0 - s[k] / length) * motion;
      if (!onAnnulus && share.squaredNorm() > 0.0)
      {
        shares.emplace_back(side[k], share);
      }
    }
  }
  return shares;
}
}
