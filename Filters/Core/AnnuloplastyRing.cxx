// SPDX-License-Identifier: BSD-3-Clause
#include "AnnuloplastyRing.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace mitral
{
namespace
{
constexpr double CommissureSnapDegrees = 1e-7;

/// Cumulative arc length at each point of the open polyline @p line.
std::vector<double> ArcLengths(const std::vector<Point3>& line)
{
  std::vector<double> s(line.size(), 0.0);
  for (std::size_t k = 1; k < line.size(); ++k)
  {
    s[k] = s[k - 1] + (line[k] - line[k - 1]).norm();
  }
  return s;
}

/// Angle of @p theta counter-clockwise from @p start, degrees in [0, 360).
double DegreesFrom(double start, double theta)
{
  return WrapDegrees(theta - start);
}

/// The annulus in the valve frame, ordered counter-clockwise from the posteromedial commissure:
/// each node's angle from it, and the anterior arc's span.
struct OrderedAnnulus
{
  std::vector<int> Order;       ///< node ids, by angle from the posteromedial commissure
  std::vector<double> Angle;    ///< that angle, per entry of Order
  std::vector<Point3> Valve;    ///< valve coordinates, per entry of Order
  double AnteriorDegrees = 0.0; ///< from the posteromedial to the anterolateral commissure
};

OrderedAnnulus OrderAnnulus(const ValveFrame& frame,
                            const std::array<double, 2>& commissureAngles,
                            const std::vector<Point3>& annulus)
{
  OrderedAnnulus ordered;
  const double start = commissureAngles[1];
  ordered.AnteriorDegrees = DegreesFrom(start, commissureAngles[0]);
  std::vector<double> angle(annulus.size());
  for (std::size_t k = 0; k < annulus.size(); ++k)
  {
    // A node on a commissure, up to the rounding of a moved frame, is on it exactly.
    double a = DegreesFrom(start, frame.AngleDegrees(annulus[k]));
    a = a > 360.0 - CommissureSnapDegrees ? 0.0 : a;
    angle[k] =
      std::fabs(a - ordered.AnteriorDegrees) < CommissureSnapDegrees ? ordered.AnteriorDegrees : a;
  }
  ordered.Order.resize(annulus.size());
  std::iota(ordered.Order.begin(), ordered.Order.end(), 0);
  std::stable_sort(ordered.Order.begin(),
                   ordered.Order.end(),
                   [&](int a, int b) {
                     return angle[static_cast<std::size_t>(a)] < angle[static_cast<std::size_t>(b)];
                   });
  for (int id : ordered.Order)
  {
    ordered.Angle.push_back(angle[static_cast<std::size_t>(id)]);
    ordered.Valve.push_back(frame.ToValve(annulus[static_cast<std::size_t>(id)]));
  }
  return ordered;
}

/// The point of the loop between entries @p before and @p after (angles @p a0 < @p target <=
/// @p a1, already unwrapped) interpolated by angle.
Point3 Between(const Point3& before, const Point3& after, double a0, double a1, double target)
{
  const double t = a1 > a0 ? std::clamp((target - a0) / (a1 - a0), 0.0, 1.0) : 0.0;
  return (1.0 - t) * before + t * after;
}
}

bool IsRingSize(double size, std::string* error)
{
  std::ostringstream why;
  if (!std::isfinite(size))
  {
    why << "RingSize " << size << " is not a finite number";
  }
  else if (size < SmallestRingSize || size > LargestRingSize)
  {
    why << "RingSize " << size << " mm is outside the ring labels " << SmallestRingSize << "-"
        << LargestRingSize << " mm";
  }
  else if (std::fabs(size / 2.0 - std::round(size / 2.0)) > 1e-9)
  {
    why << "RingSize " << size << " mm is not a ring label: labels go in 2 mm steps ("
        << SmallestRingSize << ", " << SmallestRingSize + 2 << ", ... " << LargestRingSize << ")";
  }
  if (why.str().empty())
  {
    return true;
  }
  if (error)
  {
    *error = why.str();
  }
  return false;
}

std::vector<Point3> AnnuloplastyRing::CentreLine(RingType type) const
{
  if (type == RingType::PosteriorBand)
  {
    return this->Posterior;
  }
  std::vector<Point3> loop(this->Anterior.begin(), this->Anterior.end());
  if (this->Posterior.size() > 2)
  {
    loop.insert(loop.end(), this->Posterior.begin() + 1, this->Posterior.end() - 1);
  }
  return loop;
}

AnnuloplastyRing MakeAnnuloplastyRing(double size, RingShape shape, int samplesPerArc)
{
  AnnuloplastyRing ring;
  ring.Size = size;
  ring.Anteroposterior = RingAnteroposteriorRatio * size;
  ring.SaddleHeight = shape == RingShape::Saddle ? RingSaddleRatio * size : 0.0;
  const int n = std::max(samplesPerArc, 8);
  const double half = 0.5 * size;                             // commissure to the ring's axis
  const double trigone = 0.5 * RingIntertrigonalRatio * size; // trigone to the AP axis
  const double depth = ring.Anteroposterior - half;           // anterior side from the commissures
  const double rise = 0.5 * ring.SaddleHeight;
  auto lift = [&](double u, double v)
  {
    const double r2 = u * u + v * v;
    return Point3(u, v, r2 > 0.0 ? rise * (u * u - v * v) / r2 : 0.0);
  };

  // Anterior: quarter ellipse, straight intertrigonal side, quarter ellipse.
  const int corner = n / 4;
  const int straight = n - 2 * corner;
  for (int k = 0; k <= corner; ++k)
  {
    const double phi = 0.5 * Pi * k / corner;
    ring.Anterior.push_back(
      lift(depth * std::sin(phi), -trigone - (half - trigone) * std::cos(phi)));
  }
  for (int k = 1; k < straight; ++k)
  {
    ring.Anterior.push_back(lift(depth, -trigone + 2.0 * trigone * k / straight));
  }
  for (int k = 0; k <= corner; ++k)
  {
    const double phi = 0.5 * Pi * k / corner;
    ring.Anterior.push_back(
      lift(depth * std::cos(phi), trigone + (half - trigone) * std::sin(phi)));
  }
  // Posterior: the semicircle on the commissural width.
  for (int k = 0; k <= n; ++k)
  {
    const double psi = 0.5 * Pi + Pi * k / n;
    ring.Posterior.push_back(lift(half * std::cos(psi), half * std::sin(psi)));
  }
  ring.Posterior.front() = ring.Anterior.back();
  ring.Posterior.back() = ring.Anterior.front();

  // Centre the whole ring's arc-length centroid on the annulus centroid.
  const std::vector<Point3> loop = ring.CentreLine(RingType::Complete);
  Point3 centroid = Point3::Zero();
  double length = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k)
  {
    const Point3& a = loop[k];
    const Point3& b = loop[(k + 1) % loop.size()];
    const double l = (b - a).norm();
    centroid += 0.5 * l * (a + b);
    length += l;
  }
  centroid /= length;
  centroid.y() = 0.0; // symmetric about the AP axis
  for (Point3& p : ring.Anterior)
  {
    p -= centroid;
  }
  for (Point3& p : ring.Posterior)
  {
    p -= centroid;
  }
  return ring;
}

Point3 PointAtArcFraction(const std::vector<Point3>& line, double fraction)
{
  if (line.empty())
  {
    return Point3::Zero();
  }
  const std::vector<double> s = ArcLengths(line);
  const double target = std::clamp(fraction, 0.0, 1.0) * s.back();
  const auto upper = std::lower_bound(s.begin(), s.end(), target);
  if (upper == s.begin())
  {
    return line.front();
  }
  if (upper == s.end())
  {
    return line.back();
  }
  const std::size_t k = static_cast<std::size_t>(upper - s.begin());
  const double span = s[k] - s[k - 1];
  const double t = span > 0.0 ? (target - s[k - 1]) / span : 0.0;
  return (1.0 - t) * line[k - 1] + t * line[k];
}

double DistanceToPolyline(const Point3& p, const std::vector<Point3>& line)
{
  double best = line.empty() ? HUGE_VAL : (p - line.front()).norm();
  for (std::size_t k = 1; k < line.size(); ++k)
  {
    const Point3 d = line[k] - line[k - 1];
    const double l2 = d.squaredNorm();
    const double t = l2 > 0.0 ? std::clamp((p - line[k - 1]).dot(d) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (line[k - 1] + t * d)).norm());
  }
  return best;
}

bool MapAnnulusOntoRing(const ValveFrame& frame,
                        const std::array<double, 2>& commissureAngles,
                        const std::vector<Point3>& annulus,
                        const AnnuloplastyRing& ring,
                        RingType type,
                        AnnulusOnRing& result,
                        std::string* error)
{
  auto fail = [&](const std::string& why)
  {
    if (error)
    {
      *error = why;
    }
    return false;
  };
  if (annulus.size() < 3)
  {
    return fail("the annulus has " + std::to_string(annulus.size()) + " nodes; at least 3 needed");
  }
  const OrderedAnnulus ordered = OrderAnnulus(frame, commissureAngles, annulus);
  const double span = ordered.AnteriorDegrees;
  const std::size_t count = ordered.Order.size();
  const std::size_t posteriorBegin = static_cast<std::size_t>(
    std::lower_bound(ordered.Angle.begin(), ordered.Angle.end(), span) - ordered.Angle.begin());
  if (posteriorBegin == 0 || posteriorBegin == count)
  {
    std::ostringstream why;
    why << "no annulus node lies on the " << (posteriorBegin == 0 ? "anterior" : "posterior")
        << " arc between the commissures at " << commissureAngles[0] << " and "
        << commissureAngles[1] << " degrees";
    return fail(why.str());
  }

  // The closed loop from the posteromedial commissure, through the anterolateral one, back.
  const Point3 posteromedial = Between(ordered.Valve.back(),
                                       ordered.Valve.front(),
                                       ordered.Angle.back(),
                                       ordered.Angle.front() + 360.0,
                                       360.0);
  const Point3 anterolateral = Between(ordered.Valve[posteriorBegin - 1],
                                       ordered.Valve[posteriorBegin],
                                       ordered.Angle[posteriorBegin - 1],
                                       ordered.Angle[posteriorBegin],
                                       span);
  std::vector<double> s(count, 0.0); // arc length of each ordered node from the posteromedial
  double length = (ordered.Valve.front() - posteromedial).norm();
  s[0] = length;
  for (std::size_t k = 1; k < count; ++k)
  {
    if (k == posteriorBegin)
    {
      length +=
        (anterolateral - ordered.Valve[k - 1]).norm() + (ordered.Valve[k] - anterolateral).norm();
    }
    else
    {
      length += (ordered.Valve[k] - ordered.Valve[k - 1]).norm();
    }
    s[k] = length;
  }
  const double anteriorLength =
    s[posteriorBegin - 1] + (anterolateral - ordered.Valve[posteriorBegin - 1]).norm();
  const double total = length + (posteromedial - ordered.Valve.back()).norm();

  result.Covered.assign(annulus.size(), 0);
  result.Anterior.assign(annulus.size(), 0);
  result.Displacement.assign(annulus.size(), Point3::Zero());
  for (std::size_t k = 0; k < count; ++k)
  {
    const std::size_t id = static_cast<std::size_t>(ordered.Order[k]);
    // The commissure nodes end both arcs; the band holds them too.
    const bool onCommissure = ordered.Angle[k] == 0.0 || ordered.Angle[k] == span;
    const bool anterior = k < posteriorBegin;
    result.Anterior[id] = anterior && !onCommissure ? 1 : 0;
    if (result.Anterior[id] && type == RingType::PosteriorBand)
    {
      continue;
    }
    Point3 target;
    if (anterior && type == RingType::Complete)
    {
      target = PointAtArcFraction(ring.Anterior, s[k] / anteriorLength);
    }
    else
    {
      target = anterior ? ring.Posterior.back() // the posteromedial commissure
                        : PointAtArcFraction(ring.Posterior,
                                             (s[k] - anteriorLength) / (total - anteriorLength));
    }
    result.Covered[id] = 1;
    result.Displacement[id] = frame.ToInput(target) - annulus[id];
  }
  return true;
}

bool ChooseRingSize(const ValveFrame& frame,
                    const std::array<double, 2>& commissureAngles,
                    const std::vector<Point3>& annulus,
                    const std::vector<Point3>& freeEdge,
                    RingSizing& sizing,
                    std::string* error)
{
  if (annulus.size() < 3 || freeEdge.size() < 3)
  {
    if (error)
    {
      std::ostringstream why;
      why << "automatic sizing needs the annulus and the free edge (" << annulus.size() << " and "
          << freeEdge.size() << " nodes; at least 3 each)";
      *error = why.str();
    }
    return false;
  }
  const double start = commissureAngles[1];
  const double span = DegreesFrom(start, commissureAngles[0]);
  const double middle = start + 0.5 * span;
  const double halfTrigones = 0.5 * TrigoneArcFraction * span;
  const Point3 trigone1 = LoopPointAtAngle(frame, annulus, WrapDegrees(middle + halfTrigones));
  const Point3 trigone2 = LoopPointAtAngle(frame, annulus, WrapDegrees(middle - halfTrigones));
  sizing.IntertrigonalDistance = (trigone1 - trigone2).norm();
  sizing.AnteriorLeafletHeight =
    (LoopPointAtAngle(frame, annulus, 0.0) - LoopPointAtAngle(frame, freeEdge, 0.0)).norm();
  sizing.SizeByTrigones = sizing.IntertrigonalDistance / RingIntertrigonalRatio;
  sizing.SizeByLeaflet = sizing.AnteriorLeafletHeight / RingAnteroposteriorRatio;
  const double smaller = std::min(sizing.SizeByTrigones, sizing.SizeByLeaflet);
  const int label = 2 * static_cast<int>(std::lround(0.5 * smaller));
  sizing.Size = std::clamp(label, SmallestRingSize, LargestRingSize);
  return true;
}
}

namespace mitral
{
bool PlaceRing(const RingValve& valve,
               const RingOptions& options,
               RingPlacement& placement,
               std::string* error)
{
  placement = RingPlacement();
  auto fail = [error](const std::string& message)
  {
    if (error)
    {
      *error = message;
    }
    return false;
  };
  if (valve.Annulus.size() < 3)
  {
    return fail("Cannot place a ring: the input has " +
                (valve.HasAnnulusSet ? std::to_string(valve.Annulus.size()) + " NSET_ANNULUS nodes"
                                     : std::string("no NSET_ANNULUS set")) +
                "; the annulus needs at least 3 nodes (apply Point Cloud To Leaflet first).");
  }
  const ValveLandmarks& landmarks = valve.Landmarks;
  std::string why;
  placement.Size = options.Size;
  if (options.AutoSize)
  {
    if (!ChooseRingSize(landmarks.Frame,
                        landmarks.CommissureAngles,
                        valve.Annulus,
                        valve.FreeEdge,
                        placement.Sizing,
                        &why))
    {
      return fail("Cannot size the ring: " + why + "; turn AutoSize off and set RingSize.");
    }
    placement.Size = placement.Sizing.Size;
  }
  else if (!IsRingSize(placement.Size, &why))
  {
    return fail("Cannot place a ring: " + why + ".");
  }
  placement.Ring = MakeAnnuloplastyRing(placement.Size, options.Shape);
  if (!MapAnnulusOntoRing(landmarks.Frame,
                          landmarks.CommissureAngles,
                          valve.Annulus,
                          placement.Ring,
                          options.Type,
                          placement.Mapped,
                          &why))
  {
    return fail("Cannot place a ring: " + why + ".");
  }
  for (std::size_t k = 0; k < valve.Annulus.size(); ++k)
  {
    const double moved = placement.Mapped.Displacement[k].norm();
    if (placement.Mapped.Covered[k] && moved > placement.MaximumDisplacement)
    {
      placement.MaximumDisplacement = moved;
      placement.MaximumDisplacementNode = valve.AnnulusNodes[k];
    }
  }
  if (placement.MaximumDisplacement > LargeAnnulusMotion)
  {
    std::ostringstream warning;
    warning << "The " << placement.Size << " mm ring moves annulus node "
            << placement.MaximumDisplacementNode << " by " << placement.MaximumDisplacement
            << " mm (more than " << LargeAnnulusMotion
            << " mm): check the ring size and the valve frame.";
    placement.Warnings.push_back(warning.str());
  }
  for (const Point3& p : placement.Ring.CentreLine(options.Type))
  {
    placement.CentreLine.push_back(landmarks.Frame.ToInput(p));
  }
  placement.Closed = options.Type == RingType::Complete;
  return true;
}

std::vector<ValveMeasure> MeasureAfterRing(FEModel model,
                                           const RingValve& valve,
                                           const RingPlacement& placement)
{
  for (std::size_t k = 0; k < valve.AnnulusNodes.size(); ++k)
  {
    model.Nodes[static_cast<std::size_t>(valve.AnnulusNodes[k])] +=
      placement.Mapped.Displacement[k];
  }
  model.Landmarks = valve.Landmarks;
  model.HasLandmarks = true;
  return MeasureValve(model);
}
}
