// SPDX-License-Identifier: BSD-3-Clause
#include "SystolicChordLength.h"

#include "ShellTopology.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace mitral
{
namespace
{
/// Shortest distance from the ANNULUS nodes over the leaflet elements' edges; infinity off the
/// leaflet.
std::vector<double> DistanceFromAnnulus(const FEModel& model, const std::vector<int>& annulus)
{
  const ShellTopology leaflets(
    model.Offsets, model.Connectivity, [&](int e) { return IsLeafletKind(model.Kinds[e]); });
  return leaflets.DistancesFrom(annulus, model.Nodes);
}

/// A function of angle known at samples (degrees, any order), interpolated linearly around the
/// circle.
class PeriodicSamples
{
public:
  void Add(double degrees, double value) { this->Samples.push_back({ degrees, value }); }
  bool Empty() const { return this->Samples.empty(); }
  void Finish() { std::sort(this->Samples.begin(), this->Samples.end()); }
  double At(double degrees) const
  {
    const std::size_t count = this->Samples.size();
    auto after = std::lower_bound(this->Samples.begin(),
                                  this->Samples.end(),
                                  std::make_pair(degrees, -std::numeric_limits<double>::infinity()));
    const std::pair<double, double>& hi = after == this->Samples.end() ? this->Samples.front() : *after;
    const std::pair<double, double>& lo =
      after == this->Samples.begin() ? this->Samples.back() : *(after - 1);
    double span = hi.first - lo.first, offset = degrees - lo.first;
    span += span <= 0.0 ? 360.0 : 0.0;
    offset += offset < 0.0 ? 360.0 : 0.0;
    return count == 1 || span <= 0.0 ? lo.second
                                     : lo.second + (hi.second - lo.second) * std::min(1.0, offset / span);
  }

private:
  std::vector<std::pair<double, double>> Samples;
};

/// The point of the annulus loop @p loop (valve coordinates, ordered around) across from
/// @p a along the anteroposterior axis: the crossing of the loop with the line y = a.y farthest
/// from @p a. @p a itself when the line only touches the loop there (at a commissure's extreme).
Point3 AcrossAnteroposterior(const std::vector<Point3>& loop, const Point3& a)
{
  Point3 best = a;
  double farthest = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k)
  {
    const Point3& p = loop[k];
    const Point3& q = loop[(k + 1) % loop.size()];
    if ((p.y() - a.y()) * (q.y() - a.y()) > 0.0 || p.y() == q.y())
    {
      continue;
    }
    const double t = (a.y() - p.y()) / (q.y() - p.y());
    const Point3 crossing = p + t * (q - p);
    const double distance = std::fabs(crossing.x() - a.x());
    if (distance > farthest)
    {
      farthest = distance;
      best = crossing;
    }
  }
  return best;
}
}

std::vector<Point3> EstimateSystolicPositions(const FEModel& model, const ValveFrame& frame)
{
  std::vector<Point3> positions = model.Nodes;
  const std::vector<int>* annulus = FEModel::FindSet(model.NodeSets, "ANNULUS");
  const std::vector<int>* freeEdge = FEModel::FindSet(model.NodeSets, "FREE_EDGE");
  if (!annulus || !freeEdge || annulus->size() < 3 || freeEdge->empty())
  {
    return positions;
  }
  const std::vector<double> s = DistanceFromAnnulus(model, *annulus);
  PeriodicSamples length;
  for (int id : *freeEdge)
  {
    if (std::isfinite(s[id]) && s[id] > 0.0)
    {
      length.Add(frame.AngleDegrees(model.Nodes[id]), s[id]);
    }
  }
  if (length.Empty())
  {
    return positions;
  }
  length.Finish();
  // The annulus in valve coordinates, ordered by angle.
  std::vector<std::pair<double, Point3>> byAngle;
  for (int id : *annulus)
  {
    byAngle.push_back({ frame.AngleDegrees(model.Nodes[id]), frame.ToValve(model.Nodes[id]) });
  }
  std::sort(byAngle.begin(),
            byAngle.end(),
            [](const std::pair<double, Point3>& p, const std::pair<double, Point3>& q)
            { return p.first < q.first; });
  std::vector<Point3> ring, loop;
  for (const auto& entry : byAngle)
  {
    loop.push_back(entry.second);
    ring.push_back(frame.ToInput(entry.second));
  }
  for (int i = 0; i < model.GetNumberOfNodes(); ++i)
  {
    if (!std::isfinite(s[i]))
    {
      continue;
    }
    const double theta = frame.AngleDegrees(model.Nodes[i]);
    const Point3 a = frame.ToValve(LoopPointAtAngle(frame, ring, theta));
    const Point3 b = AcrossAnteroposterior(loop, a);
    const double gap = std::hypot(b.x() - a.x(), b.y() - a.y());
    const double own = length.At(theta), other = length.At(frame.AngleDegrees(frame.ToInput(b)));
    if (own <= 0.0)
    {
      continue;
    }
    const Point3 toward =
      gap > 0.0 ? Point3((b.x() - a.x()) / gap, (b.y() - a.y()) / gap, 0.0) : Point3::Zero();
    // Together longer than the span: they meet, each running flat for its share and turning
    // down into the ventricle over the half of the excess (the coaptation band).
    const double band = std::max(0.0, 0.5 * (own + other - gap));
    const double flat = std::max(0.0, own - band);
    const Point3 down(0.0, 0.0, -1.0);
    const Point3 p = s[i] <= flat ? Point3(a + s[i] * toward)
                                  : Point3(a + flat * toward + std::min(s[i] - flat, band) * down);
    positions[i] = frame.ToInput(p);
  }
  return positions;
}
}
