// SPDX-License-Identifier: BSD-3-Clause
#include "ResectionPresets.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mitral
{
std::pair<double, double> SegmentArcDegrees(const ValveLandmarks& landmarks, Segment segment)
{
  const double lateral = landmarks.CommissureAngles[0];
  const double medial = landmarks.CommissureAngles[1];
  const double anteriorArc = WrapDegrees(lateral - medial);
  const double posteriorArc = 360.0 - anteriorArc;
  // Anterior thirds run A3, A2, A1 from the posteromedial commissure; posterior thirds P1, P2,
  // P3 from the anterolateral one (as ValveLandmarks::SegmentAt).
  const int third = static_cast<int>(segment) % 3;
  const double start = IsAnterior(segment) ? medial + anteriorArc * (2 - third) / 3.0
                                           : lateral + posteriorArc * third / 3.0;
  const double span = (IsAnterior(segment) ? anteriorArc : posteriorArc) / 3.0;
  const double first = WrapDegrees(start);
  return { first, first + span };
}

namespace
{
/// Length of the loop through @p points (ordered by angle) between two angles.
double ArcLength(const ValveFrame& frame, const std::vector<Point3>& points, double from, double to)
{
  constexpr int samples = 32;
  double length = 0.0;
  Point3 previous = LoopPointAtAngle(frame, points, from);
  for (int i = 1; i <= samples; ++i)
  {
    const Point3 next = LoopPointAtAngle(frame, points, from + (to - from) * i / samples);
    length += (next - previous).norm();
    previous = next;
  }
  return length;
}
}

bool PlaceSegmentResection(const ValveLandmarks& landmarks,
                           const std::vector<Point3>& annulus,
                           const std::vector<Point3>& freeEdge,
                           Segment segment,
                           ResectionShape shape,
                           double width,
                           SegmentResection& placed,
                           std::string* error,
                           const std::vector<Point3>& leafletNodes)
{
  std::ostringstream bad;
  if (annulus.size() < 3 || freeEdge.size() < 3)
  {
    bad << "a segment resection needs the annulus and free-edge nodes (NSET_ANNULUS and "
           "NSET_FREE_EDGE); the mesh has "
        << annulus.size() << " and " << freeEdge.size();
  }
  else if (!(width >= 0.0) || !std::isfinite(width))
  {
    bad << "the resection width must be >= 0 mm (0 = half the segment's annulus arc), not "
        << width;
  }
  if (!bad.str().empty())
  {
    if (error)
    {
      *error = bad.str();
    }
    return false;
  }
  const ValveFrame& frame = landmarks.Frame;
  const std::pair<double, double> arc = SegmentArcDegrees(landmarks, segment);
  const double middle = 0.5 * (arc.first + arc.second);
  placed.MiddleDegrees = WrapDegrees(middle);
  placed.Width = width > 0.0 ? width : 0.5 * ArcLength(frame, annulus, arc.first, arc.second);
  placed.Region.clear();

  const double radians = middle / DegreesPerRadian;
  const Point3 radial = frame.ToInput(Point3(std::cos(radians), std::sin(radians), 0.0)) -
                        frame.Origin;
  const Point3 tangent = frame.Z().cross(radial);
  const double half = 0.5 * placed.Width;
  // Only the segment's side of the axis: the leaflet across the orifice is never touched.
  placed.Region.push_back({ frame.Origin, radial });
  if (shape == ResectionShape::Quadrangular)
  {
    placed.Region.push_back({ frame.Origin - half * tangent, tangent });
    placed.Region.push_back({ frame.Origin + half * tangent, -tangent });
    return true;
  }
  const Point3 rim = LoopPointAtAngle(frame, annulus, middle);
  const Point3 edge = LoopPointAtAngle(frame, freeEdge, middle);
  Point3 apex = rim + 0.25 * (edge - rim);
  if (!leafletNodes.empty())
  {
    apex = *std::min_element(leafletNodes.begin(),
                             leafletNodes.end(),
                             [&](const Point3& a, const Point3& b)
                             { return (a - apex).squaredNorm() < (b - apex).squaredNorm(); });
  }
  Point3 normal = (edge - rim).cross(tangent);
  if (normal.norm() < 1e-12)
  {
    normal = frame.Z();
  }
  normal.normalize();
  for (const double side : { -1.0, 1.0 })
  {
    const Point3 corner = edge + side * half * tangent;
    Point3 n = (corner - apex).cross(normal).normalized();
    if (n.dot(edge - apex) < 0.0) // the base's middle lies on each plane's removed side
    {
      n = -n;
    }
    placed.Region.push_back({ apex, n });
  }
  return true;
}
}
