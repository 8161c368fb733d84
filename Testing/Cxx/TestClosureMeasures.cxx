// SPDX-License-Identifier: BSD-3-Clause
// Closure measures on synthetic closed valves with known answers: a coaptation band of known
// height and length, the same pulled apart (wholly or in the middle), a prolapsing bump, tented
// and billowing pyramids, rigid motion, a leaflet folded onto itself and a sharp bend that must
// not touch itself, bad input, and the time taken on 3360-triangle valves.
#include "ClosureMeasures.h"
#include "DeckTestModels.h"
#include "TestHarness.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

using mitral::ClosureMap;
using mitral::ElementKind;
using mitral::FEModel;
using mitral::FindMeasure;
using mitral::Point3;
using mitral::ValveMeasure;

namespace
{
/// Adds a structured sheet of (columns + 1) × (rows + 1) nodes placed by @p at(i, j), two
/// triangles per cell split along (i, j)-(i + 1, j + 1) where @p mainDiagonal says so, else along
/// the other diagonal; @p tag(i, j, element) files each element. Returns node id(i, j) as
/// base + i (rows + 1) + j.
int AddSheet(FEModel& m,
             int columns,
             int rows,
             const std::function<Point3(int, int)>& at,
             const std::function<bool(int, int)>& mainDiagonal,
             const std::function<void(int, int, int)>& tag)
{
  const int base = m.GetNumberOfNodes();
  for (int i = 0; i <= columns; ++i)
  {
    for (int j = 0; j <= rows; ++j)
    {
      m.Nodes.push_back(at(i, j));
    }
  }
  auto id = [&](int i, int j) { return base + i * (rows + 1) + j; };
  for (int i = 0; i < columns; ++i)
  {
    for (int j = 0; j < rows; ++j)
    {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (mainDiagonal(i, j))
      {
        tag(i, j, m.AddElement(ElementKind::Triangle, { a, b, c }));
        tag(i, j, m.AddElement(ElementKind::Triangle, { a, c, d }));
      }
      else
      {
        tag(i, j, m.AddElement(ElementKind::Triangle, { a, b, d }));
        tag(i, j, m.AddElement(ElementKind::Triangle, { b, c, d }));
      }
    }
  }
  return base;
}

void AddToSet(std::vector<mitral::NamedIdSet>& sets, const std::string& name, int id)
{
  for (auto& set : sets)
  {
    if (set.first == name)
    {
      set.second.push_back(id);
      return;
    }
  }
  sets.push_back({ name, { id } });
}

/// Two rectangular leaflets on a rectangular annulus (z = 0, x in [-L/2, L/2], y = ±W): each
/// runs from its annulus edge toward the line y = 0, sloping down by Depth, to y = ±(t + Gap)/2,
/// then turns straight down into a vertical band of height H ending at the free edge. The
/// ANNULUS is the two long edges (the projected polygon is the rectangle, its short sides
/// straight edges between the leaflets' corners). Anterior y > 0; segments are thirds in x. With
/// Gap = 0 the bands' mid-surfaces are exactly one thickness apart: they touch. OpenHalfWidth > 0
/// pulls the bands apart by Gap only for columns with |x| < OpenHalfWidth, the others touching.
struct BandValve
{
  double L = 24.0, W = 10.25, T = 0.5, H = 6.0, Depth = 0.0, Gap = 0.0, OpenHalfWidth = -1.0;
  int Nx = 48, Ny = 20, Nh = 12;

  double BandY(int i) const
  {
    const double x = -0.5 * this->L + this->L * i / this->Nx;
    const bool open = this->OpenHalfWidth < 0.0 || std::fabs(x) < this->OpenHalfWidth - 1e-9;
    return 0.5 * (this->T + (open ? this->Gap : 0.0));
  }

  FEModel Build() const
  {
    FEModel m;
    std::vector<int> annulus, freeEdge;
    for (int side = 0; side < 2; ++side)
    {
      const double sign = side == 0 ? 1.0 : -1.0;
      const char* leaflet = side == 0 ? "ANTERIOR" : "POSTERIOR";
      auto at = [&](int i, int j)
      {
        const double x = -0.5 * this->L + this->L * i / this->Nx;
        const double yc = this->BandY(i);
        if (j <= this->Ny)
        {
          const double f = static_cast<double>(j) / this->Ny;
          return Point3(x, sign * (this->W - f * (this->W - yc)), -this->Depth * f);
        }
        return Point3(x, sign * yc, -this->Depth - this->H * (j - this->Ny) / this->Nh);
      };
      auto tag = [&](int i, int, int e)
      {
        AddToSet(m.ElementSets, leaflet, e);
        const int third = std::min(2, 3 * i / this->Nx);
        AddToSet(m.ElementSets, std::string(1, leaflet[0]) + std::to_string(third + 1), e);
      };
      const int rows = this->Ny + this->Nh;
      const int base = AddSheet(m, this->Nx, rows, at, [](int, int) { return true; }, tag);
      for (int i = 0; i <= this->Nx; ++i)
      {
        annulus.push_back(base + i * (rows + 1));
        freeEdge.push_back(base + i * (rows + 1) + rows);
      }
    }
    m.NodeSets = { { "ANNULUS", annulus }, { "FREE_EDGE", freeEdge } };
    return m;
  }
  /// Node (i, j) of a leaflet (0 anterior, 1 posterior) in Build()'s numbering.
  int Node(int side, int i, int j) const
  {
    const int rows = this->Ny + this->Nh;
    return side * (this->Nx + 1) * (rows + 1) + i * (rows + 1) + j;
  }
};

/// A square sheet over the annulus [-a, a]² whose height is Apex × (1 - max(|x|, |y|) / a): a
/// pyramid, tented below (Apex < 0) or billowing above, its triangles split along the ridges so
/// that the mesh is the pyramid exactly. It carries its frame (identity) as landmarks.
FEModel Pyramid(double a, double apex, int n)
{
  FEModel m;
  auto at = [&](int i, int j)
  {
    const double x = -a + 2.0 * a * i / n, y = -a + 2.0 * a * j / n;
    return Point3(x, y, apex * (1.0 - std::max(std::fabs(x), std::fabs(y)) / a));
  };
  auto main = [&](int i, int j) { return (2 * i + 1 - n) * (2 * j + 1 - n) > 0; };
  AddSheet(m, n, n, at, main, [](int, int, int) {});
  std::vector<int> annulus;
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n; ++j)
    {
      if (i == 0 || j == 0 || i == n || j == n)
      {
        annulus.push_back(i * (n + 1) + j);
      }
    }
  }
  m.NodeSets = { { "ANNULUS", annulus } };
  m.HasLandmarks = true; // identity frame, commissures at the default angles
  return m;
}

/// Moves the model (and its landmarks) rigidly.
FEModel Moved(const FEModel& model, const Eigen::Matrix3d& rotation, const Point3& shift)
{
  FEModel m = model;
  for (Point3& p : m.Nodes)
  {
    p = rotation * p + shift;
  }
  m.Landmarks.Frame.Origin = rotation * m.Landmarks.Frame.Origin + shift;
  m.Landmarks.Frame.Axes = m.Landmarks.Frame.Axes * rotation.transpose();
  return m;
}

void CheckSameRows(const std::vector<ValveMeasure>& a, const std::vector<ValveMeasure>& b, double relative)
{
  CHECK(a.size() == b.size());
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k)
  {
    CHECK(a[k].Name == b[k].Name && a[k].Unit == b[k].Unit);
    CHECK_NEAR(b[k].Value, a[k].Value, relative * std::max(1.0, std::fabs(a[k].Value)));
  }
}

void Print(const char* title, const std::vector<ValveMeasure>& rows)
{
  std::cout << title << ":";
  for (const ValveMeasure& row : rows)
  {
    std::cout << " " << row.Name << "=" << row.Value;
  }
  std::cout << "\n";
}

int CountCoapted(const ClosureMap& map)
{
  return static_cast<int>(std::count(map.Coapted.begin(), map.Coapted.end(), 1));
}

const double Nan = std::numeric_limits<double>::quiet_NaN();

void TestClosedBand()
{
  const BandValve valve; // L 24, h 6, t 0.5, default tolerance 0.05
  const FEModel model = valve.Build();
  const double tol = mitral::CoaptationTolerance(valve.T, -1.0);
  CHECK_NEAR(tol, 0.05, 1e-15);
  const ClosureMap map = mitral::MapContact(model, valve.T, -1.0);
  CHECK(map.ContactGap.size() == model.Nodes.size() && map.Coapted.size() == model.Nodes.size());
  CHECK_NEAR(map.Tolerance, tol, 1e-15);
  // The band nodes (rows Ny..Ny+Nh of both leaflets, every column) touch, the rest do not.
  int expected = 0;
  bool bandTouches = true;
  for (int side = 0; side < 2; ++side)
  {
    for (int i = 0; i <= valve.Nx; ++i)
    {
      for (int j = 0; j <= valve.Ny + valve.Nh; ++j)
      {
        const int n = valve.Node(side, i, j);
        if (j >= valve.Ny)
        {
          ++expected;
          bandTouches = bandTouches && map.Coapted[n] == 1 && std::fabs(map.ContactGap[n]) < 1e-12;
        }
      }
    }
  }
  CHECK(bandTouches);
  CHECK(CountCoapted(map) == expected);
  // The row above the band is one row spacing (0.5 mm) from the other leaflet's corner; far
  // from the line nothing opposes within the search distance.
  CHECK_NEAR(map.ContactGap[valve.Node(0, 10, valve.Ny - 1)], 0.5, 1e-12);
  CHECK(std::isinf(map.ContactGap[valve.Node(1, 10, 3)]));
  CHECK_NEAR(map.SearchDistance, 2 * valve.T + tol, 1e-15);

  const std::vector<ValveMeasure> rows = mitral::MeasureClosure(model, map);
  Print("closed band", rows);
  CheckSameRows(rows, mitral::MeasureClosure(model, valve.T), 0.0);
  // Area: the band (L h) plus the strip of the flat part within the tolerance of the other
  // leaflet's corner (the gap rises linearly by 1 mm per mm there: L × tol), exact for the
  // piecewise-linear gap.
  CHECK_NEAR(FindMeasure(rows, "CoaptationArea"), valve.L * (valve.H + tol), 1e-9);
  CHECK_NEAR(FindMeasure(rows, "CoaptationLength"), valve.L, 1e-9);
  CHECK_NEAR(FindMeasure(rows, "CoaptationHeightMin"), valve.H, 1e-9);
  CHECK_NEAR(FindMeasure(rows, "CoaptationHeightMean"), valve.H, 1e-9);
  CHECK_NEAR(FindMeasure(rows, "CoaptationHeightMax"), valve.H, 1e-9);
  // The bands' dilations meet exactly on y = 0. The anti-aliased raster is exact along straight
  // boundaries; it leaves under a tenth of a pixel (0.01 mm²) where the line meets the annulus.
  const double pixelTenth = 1e-3;
  CHECK_NEAR(FindMeasure(rows, "RegurgitantOrificeArea"), 0.0, pixelTenth);
  CHECK_NEAR(FindMeasure(rows, "TentingHeight"), valve.H, 1e-12);
  CHECK_NEAR(FindMeasure(rows, "TentingVolume"), 0.0, 1e-12);
  CHECK_NEAR(FindMeasure(rows, "BillowHeight"), 0.0, 1e-12);
  CHECK_NEAR(FindMeasure(rows, "BillowVolume"), 0.0, 1e-12);
  for (const char* segment : { "A1", "A2", "A3", "P1", "P2", "P3" })
  {
    CHECK_NEAR(FindMeasure(rows, std::string("ProlapseHeight") + segment), 0.0, 1e-12);
  }
  CHECK_NEAR(FindMeasure(rows, "FreeEdgeHeight"), -valve.H, 1e-12);
  CHECK(rows.size() == 17u);

  // A smaller tolerance: the strip narrows with it.
  const std::vector<ValveMeasure> tight = mitral::MeasureClosure(model, valve.T, 0.01);
  CHECK_NEAR(FindMeasure(tight, "CoaptationArea"), valve.L * (valve.H + 0.01), 1e-9);

  // Tented: the flat parts slope down by 3 mm to the band.
  BandValve tented;
  tented.Depth = 3.0;
  const std::vector<ValveMeasure> tent = mitral::MeasureClosure(tented.Build(), tented.T);
  Print("tented band", tent);
  CHECK_NEAR(FindMeasure(tent, "CoaptationLength"), tented.L, 1e-9);
  CHECK_NEAR(FindMeasure(tent, "CoaptationHeightMean"), tented.H, 1e-9);
  CHECK_NEAR(FindMeasure(tent, "TentingHeight"), tented.Depth + tented.H, 1e-12);
  // Two wedges L × (W - t/2) × Depth / 2; the raster samples the drop at the band's top edges
  // (depth 3 mm, 24 mm long) at 0.1 mm: at most a pixel row of error on each.
  const double wedges = tented.L * (tented.W - 0.5 * tented.T) * tented.Depth;
  CHECK_NEAR(FindMeasure(tent, "TentingVolume"), wedges, 2 * 0.1 * tented.L * tented.Depth);
  CHECK_NEAR(FindMeasure(tent, "RegurgitantOrificeArea"), 0.0, pixelTenth);
  CHECK_NEAR(FindMeasure(tent, "BillowVolume"), 0.0, 1e-12);
  // The row above the band slopes (0.5 mm across, 0.15 mm down) and its gap is its distance to
  // the other leaflet's corner less t: the part within the tolerance is tol / gap of its width.
  const double across = 0.5, down = tented.Depth / tented.Ny;
  const double rowGap = std::hypot(tented.T + across, down) - tented.T;
  CHECK_NEAR(FindMeasure(tent, "CoaptationArea"),
             tented.L * (tented.H + tol / rowGap * std::hypot(across, down)),
             1e-9);
}

void TestGaps()
{
  // Pulled apart by 0.3 mm between the surfaces: a gap map of 0.3 on the bands, no contact, and
  // an orifice of (g - tol) L (each band dilated by (t + tol)/2 leaves the surface gap less the
  // coaptation tolerance open).
  BandValve open;
  open.Gap = 0.3;
  const FEModel model = open.Build();
  const ClosureMap map = mitral::MapContact(model, open.T);
  CHECK(CountCoapted(map) == 0);
  CHECK_NEAR(map.ContactGap[open.Node(0, 20, open.Ny + 5)], 0.3, 1e-12);
  CHECK_NEAR(map.ContactGap[open.Node(1, 0, open.Ny + open.Nh)], 0.3, 1e-12);
  const std::vector<ValveMeasure> rows = mitral::MeasureClosure(model, map);
  Print("0.3 mm gap", rows);
  // Exact along the strip; under a tenth of a pixel (0.01 mm²) at its ends on the annulus.
  const double tolerance = mitral::CoaptationTolerance(open.T, -1.0);
  CHECK_NEAR(FindMeasure(rows, "RegurgitantOrificeArea"), (0.3 - tolerance) * open.L, 1e-3);
  CHECK_NEAR(FindMeasure(rows, "CoaptationArea"), 0.0, 1e-12);
  CHECK_NEAR(FindMeasure(rows, "CoaptationLength"), 0.0, 1e-12);
  CHECK(std::isnan(FindMeasure(rows, "CoaptationHeightMean")));
  CHECK(std::isnan(FindMeasure(rows, "TentingHeight")));
  CHECK(rows.size() == 13u);

  BandValve wide;
  wide.Gap = 1.0;
  const FEModel wideModel = wide.Build();
  const ClosureMap wideMap = mitral::MapContact(wideModel, wide.T);
  CHECK(std::isinf(wideMap.ContactGap[wide.Node(0, 20, wide.Ny + 5)])); // beyond t + tol
  CHECK_NEAR(FindMeasure(mitral::MeasureClosure(wideModel, wideMap), "RegurgitantOrificeArea"),
             (1.0 - tolerance) * wide.L,
             1e-3);

  // Open only where |x| < 4 mm: two touching runs of 8 mm each, an orifice of g - tol over the
  // 7 mm of open columns plus wedges in the two cells where the bands close (0.23 mm² in all).
  // The bands' tolerance-wide strip at their rims still closes the orifice.
  BandValve middle;
  middle.Gap = 1.0;
  middle.OpenHalfWidth = 4.0;
  const std::vector<ValveMeasure> partial = mitral::MeasureClosure(middle.Build(), middle.T);
  Print("middle open", partial);
  CHECK_NEAR(FindMeasure(partial, "CoaptationLength"), 16.0, 1e-9);
  CHECK_NEAR(FindMeasure(partial, "CoaptationHeightMin"), middle.H, 1e-9);
  CHECK_NEAR(FindMeasure(partial, "CoaptationHeightMax"), middle.H, 1e-9);
  CHECK_NEAR(FindMeasure(partial, "RegurgitantOrificeArea"), 7.0 * (1.0 - tolerance) + 0.23, 0.02);
  CHECK(FindMeasure(partial, "CoaptationArea") > 16.0 * middle.H - 1e-9);
  CHECK(FindMeasure(partial, "CoaptationArea") < 16.0 * (middle.H + 0.05) + 2.0);
}

void TestProlapseBump()
{
  // A node in the middle of P2 raised 2.5 mm toward the atrium.
  const BandValve valve;
  FEModel model = valve.Build();
  const int apex = valve.Node(1, valve.Nx / 2, valve.Ny / 2);
  model.Nodes[apex].z() = 2.5;
  const std::vector<ValveMeasure> rows = mitral::MeasureClosure(model, valve.T);
  Print("P2 bump", rows);
  // The annulus plane is unchanged (the bump holds no annulus node).
  CHECK_NEAR(FindMeasure(rows, "ProlapseHeightP2"), 2.5, 1e-12);
  for (const char* segment : { "A1", "A2", "A3", "P1", "P3" })
  {
    CHECK_NEAR(FindMeasure(rows, std::string("ProlapseHeight") + segment), 0.0, 1e-12);
  }
  CHECK_NEAR(FindMeasure(rows, "BillowHeight"), 2.5, 1e-12);
  // The bump is in the body: the free edge stays where the band hangs it, H below the annulus.
  CHECK_NEAR(FindMeasure(rows, "FreeEdgeHeight"), -valve.H, 1e-12);
  // A free-edge node of P2 raised 3 mm above the annulus overrides it.
  FEModel flail = model;
  flail.Nodes[valve.Node(1, valve.Nx / 2, valve.Ny + valve.Nh)].z() = 3.0;
  const std::vector<ValveMeasure> overriding = mitral::MeasureClosure(flail, valve.T);
  CHECK_NEAR(FindMeasure(overriding, "FreeEdgeHeight"), 3.0, 1e-12);
  CHECK_NEAR(FindMeasure(overriding, "ProlapseHeightP2"), 3.0, 1e-12);
  // A pyramid of 2.5 mm over the node's six triangles (0.75 mm²); the raster (0.1 mm) samples
  // it within a few per cent.
  CHECK_NEAR(FindMeasure(rows, "BillowVolume"), 2.5 * 0.75 / 3.0, 0.05 * 0.625);
  CHECK_NEAR(FindMeasure(rows, "CoaptationLength"), valve.L, 1e-9);
  CHECK_NEAR(FindMeasure(rows, "RegurgitantOrificeArea"), 0.0, 1e-3);
}

void TestPyramids()
{
  // Square pyramids over a 20 mm square: volume 4 a² H / 3 = 800 mm³ for H = 6 mm.
  const double a = 10.0, height = 6.0;
  const std::vector<ValveMeasure> tent = mitral::MeasureClosure(Pyramid(a, -height, 40), 0.5);
  Print("tented pyramid", tent);
  const double volume = 4.0 * a * a * height / 3.0;
  CHECK_NEAR(FindMeasure(tent, "TentingVolume"), volume, 1e-3 * volume);
  CHECK_NEAR(FindMeasure(tent, "BillowVolume"), 0.0, 1e-12);
  CHECK_NEAR(FindMeasure(tent, "BillowHeight"), 0.0, 1e-12);
  CHECK_NEAR(FindMeasure(tent, "RegurgitantOrificeArea"), 0.0, 1e-9);
  CHECK_NEAR(FindMeasure(tent, "CoaptationArea"), 0.0, 1e-12);
  CHECK(std::isnan(FindMeasure(tent, "TentingHeight")));
  CHECK(std::isnan(FindMeasure(tent, "ProlapseHeightA1"))); // no segment sets

  const FEModel billowing = Pyramid(a, height, 40);
  const std::vector<ValveMeasure> billow = mitral::MeasureClosure(billowing, 0.5);
  Print("billowing pyramid", billow);
  CHECK_NEAR(FindMeasure(billow, "BillowVolume"), volume, 1e-3 * volume);
  CHECK_NEAR(FindMeasure(billow, "BillowHeight"), height, 1e-12);
  CHECK_NEAR(FindMeasure(billow, "TentingVolume"), 0.0, 1e-12);
  CHECK(CountCoapted(mitral::MapContact(billowing, 0.5)) == 0);
}

void TestRigidMotion()
{
  const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(0.7, Point3(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  const Point3 shift(13.2, -7.1, 41.5);
  BandValve tented;
  tented.Depth = 3.0;
  BandValve middle;
  middle.Gap = 1.0;
  middle.OpenHalfWidth = 4.0;
  BandValve bump;
  FEModel bumped = bump.Build();
  bumped.Nodes[bump.Node(1, bump.Nx / 2, bump.Ny / 2)].z() = 2.5;
  for (const FEModel& model : { tented.Build(), middle.Build(), bumped, Pyramid(10.0, 6.0, 40) })
  {
    const std::vector<ValveMeasure> here = mitral::MeasureClosure(model, 0.5);
    const std::vector<ValveMeasure> there = mitral::MeasureClosure(Moved(model, rotation, shift), 0.5);
    CHECK(!here.empty());
    CheckSameRows(here, there, 1e-9);
  }
}

void TestFoldAndBend()
{
  // A strip folded back on itself: layer 1 at z = 0 for y in [0, 6], a half turn of radius t/2,
  // layer 2 at z = -t back to y = 0. Away from the turn the layers touch; at the turn, a node's
  // own neighbourhood is not contact.
  const double t = 0.5, length = 6.0;
  std::vector<Point3> path; // (y, z) along the strip
  for (int k = 0; k <= 24; ++k)
  {
    path.emplace_back(0.0, 0.25 * k, 0.0);
  }
  for (int k = 1; k < 4; ++k)
  {
    const double phi = mitral::Pi * k / 4.0;
    path.emplace_back(0.0, length + 0.5 * t * std::sin(phi), -0.5 * t + 0.5 * t * std::cos(phi));
  }
  for (int k = 0; k <= 24; ++k)
  {
    path.emplace_back(0.0, length - 0.25 * k, -t);
  }
  FEModel fold;
  const int rows = static_cast<int>(path.size()) - 1;
  AddSheet(
    fold, 16, rows, [&](int i, int j) { return Point3(0.25 * i, path[j].y(), path[j].z()); },
    [](int, int) { return true; }, [](int, int, int) {});
  const ClosureMap map = mitral::MapContact(fold, t);
  auto node = [&](int i, int j) { return i * (rows + 1) + j; };
  bool layersTouch = true;
  bool turnApart = true;
  for (int i = 0; i <= 16; ++i)
  {
    for (int j = 0; j <= 18; ++j) // y <= 4.5 on layer 1, and the same stretch of layer 2
    {
      layersTouch = layersTouch && map.Coapted[node(i, j)] == 1 && map.Coapted[node(i, rows - j)] == 1 &&
                    std::fabs(map.ContactGap[node(i, j)]) < 1e-12;
    }
    for (int j = 22; j <= 29; ++j) // the turn and half a millimetre either side
    {
      turnApart = turnApart && map.Coapted[node(i, j)] == 0;
    }
  }
  std::cout << "fold: " << CountCoapted(map) << " of " << fold.Nodes.size() << " nodes coapted\n";
  CHECK(layersTouch);
  CHECK(turnApart);

  // A right-angled bend (and the open analytic valve below) never touches itself.
  FEModel bend;
  AddSheet(
    bend, 16, 40,
    [](int i, int j) { return j <= 20 ? Point3(0.25 * i, 0.25 * j, 0.0) : Point3(0.25 * i, 5.0, -0.25 * (j - 20)); },
    [](int, int) { return true; }, [](int, int, int) {});
  const ClosureMap bent = mitral::MapContact(bend, t);
  double nearest = std::numeric_limits<double>::infinity();
  for (double gap : bent.ContactGap)
  {
    nearest = std::min(nearest, gap);
  }
  std::cout << "right-angled bend: smallest gap " << nearest << " mm\n";
  CHECK(CountCoapted(bent) == 0);
  CHECK(nearest > bent.Tolerance);
  // A fine flat sheet: no gap within the search distance at all.
  FEModel fine;
  AddSheet(
    fine, 40, 40, [](int i, int j) { return Point3(0.05 * i, 0.05 * j, 0.0); },
    [](int, int) { return true; }, [](int, int, int) {});
  const ClosureMap flat = mitral::MapContact(fine, t);
  CHECK(std::all_of(flat.ContactGap.begin(), flat.ContactGap.end(), [](double g) { return std::isinf(g); }));
}

void TestBadInput()
{
  const FEModel empty;
  CHECK(mitral::MapContact(empty, 0.5).ContactGap.empty());
  CHECK(mitral::MeasureClosure(empty, 0.5).empty());

  // Trusses only: no leaflet, no rows, nothing coapted.
  FEModel chords;
  chords.Nodes = { { 0, 0, 0 }, { 0, 0, -1 }, { 1, 0, 0 } };
  chords.AddElement(ElementKind::Truss, { 0, 1 });
  chords.AddElement(ElementKind::Truss, { 1, 2 });
  chords.NodeSets = { { "ANNULUS", { 0, 1, 2 } } };
  const ClosureMap none = mitral::MapContact(chords, 0.5);
  CHECK(none.ContactGap.size() == 3u && CountCoapted(none) == 0);
  CHECK(std::isinf(none.ContactGap[0]));
  CHECK(mitral::MeasureClosure(chords, 0.5).empty());

  const BandValve valve;
  const FEModel model = valve.Build();
  // No ANNULUS: no rows, though the contact map is there.
  FEModel noAnnulus = model;
  noAnnulus.NodeSets.erase(noAnnulus.NodeSets.begin());
  CHECK(mitral::MeasureClosure(noAnnulus, valve.T).empty());
  CHECK(CountCoapted(mitral::MapContact(noAnnulus, valve.T)) > 0);
  // Bad thickness: no rows, nothing coapted.
  for (double thickness : { 0.0, -1.0, Nan, std::numeric_limits<double>::infinity() })
  {
    CHECK(mitral::MeasureClosure(model, thickness).empty());
    const ClosureMap bad = mitral::MapContact(model, thickness);
    CHECK(bad.ContactGap.size() == model.Nodes.size() && CountCoapted(bad) == 0);
  }
  // A map of another model: no rows.
  CHECK(mitral::MeasureClosure(model, mitral::MapContact(chords, 0.5)).empty());
  // NaN tolerance: the default.
  CheckSameRows(mitral::MeasureClosure(model, valve.T), mitral::MeasureClosure(model, valve.T, Nan), 0.0);

  // Ids out of range in elements and sets, a non-finite stray node: skipped, same rows.
  FEModel broken = model;
  broken.Nodes.push_back(Point3(Nan, 0.0, 0.0));
  const int stray = broken.GetNumberOfNodes() - 1;
  broken.AddElement(ElementKind::Triangle, { 0, 1, 999999 });
  broken.AddElement(ElementKind::Triangle, { 0, 1, stray });
  broken.AddElement(ElementKind::Quad, { -3, 1, 2, 3 });
  broken.NodeSets[0].second.push_back(-5);
  broken.NodeSets[0].second.push_back(1 << 30);
  broken.NodeSets[0].second.push_back(stray);
  broken.NodeSets[1].second.push_back(-1);
  for (auto& set : broken.ElementSets)
  {
    set.second.push_back(1 << 30);
    set.second.push_back(-7);
  }
  const std::vector<ValveMeasure> clean = mitral::MeasureClosure(model, valve.T);
  CheckSameRows(clean, mitral::MeasureClosure(broken, valve.T), 1e-12);
  // Broken offsets: no valid element at all.
  FEModel offsets = model;
  offsets.Offsets.pop_back();
  CHECK(mitral::MeasureClosure(offsets, valve.T).empty());
  // A collinear annulus: rows without a crash, all finite.
  FEModel line = model;
  line.NodeSets[0].second = { valve.Node(0, 0, 0), valve.Node(0, 1, 0), valve.Node(0, 2, 0) };
  for (const ValveMeasure& row : mitral::MeasureClosure(line, valve.T))
  {
    CHECK(std::isfinite(row.Value));
  }
}

template <class Work>
double BestMilliseconds(int repeats, Work&& work)
{
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < repeats; ++r)
  {
    const auto start = std::chrono::steady_clock::now();
    work();
    const auto stop = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::milli>(stop - start).count());
  }
  return best;
}

void TestSpeed()
{
  // The open analytic valve (3360 triangles, 120 chordae): no contact anywhere, a wide orifice.
  const FEModel open = mitraltest::ValveLike(false);
  const ClosureMap map = mitral::MapContact(open, 0.5);
  CHECK(CountCoapted(map) == 0);
  const std::vector<ValveMeasure> rows = mitral::MeasureClosure(open, map);
  Print("open analytic valve", rows);
  CHECK(FindMeasure(rows, "RegurgitantOrificeArea") > 100.0);
  CHECK_NEAR(FindMeasure(rows, "CoaptationArea"), 0.0, 1e-12);
  // Its saddle horns rise about 2.9 mm above the least-squares plane, yet nothing billows or
  // prolapses: heights are taken above the annulus at the same angle.
  CHECK_NEAR(FindMeasure(rows, "BillowHeight"), 0.0, 1e-9);
  for (const char* segment : { "A1", "A2", "A3", "P1", "P2", "P3" })
  {
    CHECK(FindMeasure(rows, std::string("ProlapseHeight") + segment) <= 1e-9);
  }
  const double openMap = BestMilliseconds(10, [&] { mitral::MapContact(open, 0.5); });
  const double openAll = BestMilliseconds(10, [&] { mitral::MeasureClosure(open, 0.5); });

  // A closed band valve of 3360 triangles.
  BandValve valve;
  valve.Nx = 35;
  valve.Ny = 16;
  valve.Nh = 8;
  const FEModel closed = valve.Build();
  CHECK(closed.GetNumberOfElements() == 3360);
  const double closedMap = BestMilliseconds(10, [&] { mitral::MapContact(closed, 0.5); });
  const double closedAll = BestMilliseconds(10, [&] { mitral::MeasureClosure(closed, 0.5); });
  std::cout << "3360 triangles: open analytic valve MapContact " << openMap << " ms, MeasureClosure "
            << openAll << " ms; closed band valve MapContact " << closedMap << " ms, MeasureClosure "
            << closedAll << " ms\n";
}
}

int main()
{
  TestClosedBand();
  TestGaps();
  TestProlapseBump();
  TestPyramids();
  TestRigidMotion();
  TestFoldAndBend();
  TestBadInput();
  TestSpeed();
  return mitraltest::Finish("TestClosureMeasures");
}
