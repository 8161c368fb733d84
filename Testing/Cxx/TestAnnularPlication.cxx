// SPDX-License-Identifier: BSD-3-Clause
// The annular plication's shares on a circular annulus cut open, worked out by hand.
#include "AnnularPlication.h"
#include "TestHarness.h"

#include <cmath>
#include <vector>

namespace
{
using mitral::Point3;

/// The annulus of radius 10 from @p first to @p last degrees (counter-clockwise, 5° apart),
/// and each point's angle.
void Arc(double first, double last, std::vector<Point3>& points, std::vector<double>& angles)
{
  const double pi = std::acos(-1.0);
  for (double a = first; a <= last + 1e-9; a += 5.0)
  {
    points.push_back(Point3(10.0 * std::cos(a * pi / 180.0), 10.0 * std::sin(a * pi / 180.0), 0.0));
    angles.push_back(std::fmod(a, 360.0));
  }
}
}

int main()
{
  // A P2 resection from 170° to 190°: the kept annulus runs from 190° round through 0° to 170°.
  std::vector<Point3> points;
  std::vector<double> angles;
  Arc(190.0, 530.0, points, angles); // 530° = 170°
  CHECK(points.size() == 69);
  const mitral::PlicationStops stops =
    mitral::FindPlicationStops(points, angles, { { 90.0, 270.0 } });
  // Walking in from 190° the first commissure is at 270° (index 16); from 170° at 90° (index 52).
  CHECK(stops.Front == 16);
  CHECK(stops.Back == 52);
  const Point3 front(0.0, 0.87, 0.0), back(0.0, -0.87, 0.0); // each end half the gap
  const std::vector<Point3> share = mitral::SpreadPlication(points, stops, front, back);
  CHECK(share.size() == points.size());
  CHECK((share.front() - front).norm() < 1e-12);
  CHECK((share.back() - back).norm() < 1e-12);
  // Equal spacing: the share falls linearly with the index, to 0 at the commissure.
  CHECK((share[8] - 0.5 * front).norm() < 1e-12);
  CHECK((share[12] - 0.25 * front).norm() < 1e-12);
  CHECK(share[16].norm() == 0.0);
  CHECK((share[60] - 0.5 * back).norm() < 1e-12);
  // The anterior annulus between the commissures stays.
  for (std::size_t i = 16; i <= 52; ++i)
  {
    CHECK(share[i].norm() == 0.0);
  }

  // Commissures across 0°: a cut at 90° ± 10° with commissures at 0° and 180°.
  points.clear();
  angles.clear();
  Arc(100.0, 440.0, points, angles); // 440° = 80°
  const mitral::PlicationStops across =
    mitral::FindPlicationStops(points, angles, { { 0.0, 180.0 } });
  CHECK(across.Front == 16); // 180°
  CHECK(across.Back == 52);  // 360° = 0°

  // Without angles, each end's share runs to the middle of the kept annulus by arc length.
  const mitral::PlicationStops middle = mitral::FindPlicationStops(points, {}, { { 0.0, 180.0 } });
  CHECK(middle.Front == 34 && middle.Back == 34);
  const std::vector<Point3> halves = mitral::SpreadPlication(points, middle, front, back);
  CHECK((halves[17] - 0.5 * front).norm() < 1e-12);
  CHECK((halves[51] - 0.5 * back).norm() < 1e-12);
  CHECK(halves[34].norm() == 0.0);

  // No commissure along the kept annulus (a short arc): the middle again.
  points.clear();
  angles.clear();
  Arc(100.0, 160.0, points, angles);
  const mitral::PlicationStops none =
    mitral::FindPlicationStops(points, angles, { { 0.0, 180.0 } });
  CHECK(none.Front == 6 && none.Back == 6);

  // Degenerate chains give no motion.
  CHECK(mitral::SpreadPlication({ Point3::Zero() }, {}, front, back).front().norm() == 0.0);
  CHECK(mitral::SpreadPlication({}, {}, front, back).empty());
  return mitraltest::Finish("TestAnnularPlication");
}
