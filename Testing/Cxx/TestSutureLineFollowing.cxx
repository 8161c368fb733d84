// SPDX-License-Identifier: BSD-3-Clause
// mitral::SutureLineShares on hand-checkable suture lines: a quadrangular cut's two sides from
// the annulus to the free edge, given in either direction, share one motion that falls linearly
// from the ring's at the annulus to zero at the free edge; a triangular cut's apex below the
// annulus starts from its own weight; nothing moves without an annulus or a free edge.
#include "SutureLineFollowing.h"
#include "TestHarness.h"

#include <iostream>
#include <map>

using mitral::Point3;

namespace
{
/// Nodes: the annulus at z = 0 (ids 0, 1: x = 0 and x = 5), the free edge at z = −10 (id 2,
/// x = 0), then the chain nodes given.
mitral::SutureLineInput Line(const std::vector<Point3>& chain)
{
  mitral::SutureLineInput line;
  line.Nodes = { Point3(0, 0, 0), Point3(5, 0, 0), Point3(0, 0, -10) };
  line.AnnulusNodes = { 0, 1 };
  line.RingMotion = { Point3(1.0, 0.0, 0.0), Point3(0.0, 2.0, 0.0) };
  line.FreeEdgeNodes = { 2 };
  for (const Point3& x : chain)
  {
    line.Nodes.push_back(x);
  }
  return line;
}

void TestQuadrangular()
{
  // Two sides sutured onto one line x = 0 from the annulus (node 0) down to the free edge
  // (node 2): side 1 is 0, 3 … 11, 2 from the top; side 2 the same points, given bottom-up.
  std::vector<Point3> chain;
  for (int k = 1; k < 10; ++k)
  {
    chain.emplace_back(0.0, 0.0, -k);
  }
  for (int k = 9; k >= 1; --k)
  {
    chain.emplace_back(0.0, 0.0, -k);
  }
  mitral::SutureLineInput line = Line(chain);
  std::vector<int> side1 = { 0 }, side2 = { 2 };
  for (int k = 0; k < 9; ++k)
  {
    side1.push_back(3 + k);
    side2.push_back(12 + k);
  }
  side1.push_back(2);
  side2.push_back(0);
  line.Sides = { side1, side2 };
  const auto shares = mitral::SutureLineShares(line);
  std::map<int, Point3> by;
  for (const auto& share : shares)
  {
    by[share.first] = share.second;
  }
  // The annulus end is the ring's to move; the free-edge end has no share.
  CHECK(shares.size() == 18 && !by.count(0) && !by.count(2));
  double worst = 0.0;
  for (int k = 1; k < 10; ++k)
  {
    const Point3 expected(1.0 - k / 10.0, 0.0, 0.0); // the motion of annulus node 0
    worst = std::max(worst, (by[2 + k] - expected).norm());
    worst = std::max(worst, (by[21 - k] - expected).norm()); // the partner, same point
  }
  std::cout << "quadrangular: " << shares.size() << " shares, worst error " << worst << " mm\n";
  CHECK(worst < 1e-12);
}

void TestTriangular()
{
  // A wedge's side from its apex at z = −2.5 (w0 = 7.5 / 10) to the free edge at z = −10.
  mitral::SutureLineInput line = Line({ Point3(0, 0, -2.5), Point3(0, 0, -6.25) });
  line.Sides = { { 2, 4, 3 } };
  const auto shares = mitral::SutureLineShares(line);
  CHECK(shares.size() == 2);
  for (const auto& share : shares)
  {
    const double expected = share.first == 3 ? 0.75 : 0.375;
    CHECK_NEAR(share.second.x(), expected, 1e-12);
    CHECK_NEAR(share.second.y(), 0.0, 0.0);
  }
}

void TestNothingToFollow()
{
  mitral::SutureLineInput line = Line({ Point3(0, 0, -5) });
  line.Sides = { { 0, 3, 2 } };
  line.FreeEdgeNodes.clear();
  CHECK(mitral::SutureLineShares(line).empty());
  line = Line({ Point3(0, 0, -5) });
  line.Sides = { { 0, 3, 2 } };
  line.RingMotion[0] = Point3::Zero(); // a band that leaves this part of the annulus
  CHECK(mitral::SutureLineShares(line).empty());
  line.RingMotion.pop_back(); // one motion per annulus node, or none
  CHECK(mitral::SutureLineShares(line).empty());
}
}

int main()
{
  TestQuadrangular();
  TestTriangular();
  TestNothingToFollow();
  return mitraltest::Finish("TestSutureLineFollowing");
}
