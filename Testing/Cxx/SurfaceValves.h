// SPDX-License-Identifier: BSD-3-Clause
// Segmented leaflet surfaces for the SurfaceToPointCloud tests: the analytic open valve meshed
// as triangles, and a closed valve (leaflets meeting along a coaptation line) as one surface,
// as two surfaces, and as one surface with the coapted tips hanging below the line.
#ifndef MitralKit_SurfaceValves_h
#define MitralKit_SurfaceValves_h

#include "AnalyticValve.h"
#include "SurfaceColumns.h"

#include <cmath>
#include <vector>

namespace mitraltest
{
/// Adds the triangles of a structured grid of node ids (columns × rows, column-major); quads are
/// split along their shorter diagonal, triangles with a repeated node are left out.
inline void AddGrid(mitral::TriangleSurface& surface,
                    const std::vector<int>& ids,
                    int columns,
                    int rows,
                    bool periodic)
{
  const auto id = [&](int c, int r) { return ids[static_cast<std::size_t>(c * rows + r)]; };
  const int quads = periodic ? columns : columns - 1;
  for (int c = 0; c < quads; ++c)
  {
    const int n = (c + 1) % columns;
    for (int r = 0; r + 1 < rows; ++r)
    {
      const int a = id(c, r);
      const int b = id(n, r);
      const int d = id(n, r + 1);
      const int e = id(c, r + 1);
      const auto add = [&](int p, int q, int s)
      {
        if (p != q && q != s && p != s)
        {
          surface.Triangles.push_back({ p, q, s });
        }
      };
      const auto& x = surface.Nodes;
      if ((x[static_cast<std::size_t>(a)] - x[static_cast<std::size_t>(d)]).norm() <=
          (x[static_cast<std::size_t>(b)] - x[static_cast<std::size_t>(e)]).norm())
      {
        add(a, b, d);
        add(a, d, e);
      }
      else
      {
        add(a, b, e);
        add(b, d, e);
      }
    }
  }
}

/// The analytic open valve (AnalyticValve) as a triangle mesh of @p columns × @p rows nodes.
inline mitral::TriangleSurface OpenValveSurface(int columns = 180, int rows = 31)
{
  const AnalyticValve valve;
  mitral::TriangleSurface surface;
  std::vector<int> ids;
  for (int c = 0; c < columns; ++c)
  {
    for (int r = 0; r < rows; ++r)
    {
      ids.push_back(static_cast<int>(surface.Nodes.size()));
      surface.Nodes.push_back(valve.Surface(2.0 * Pi * c / columns, double(r) / (rows - 1)));
    }
  }
  AddGrid(surface, ids, columns, rows, true);
  return surface;
}

/// @p count points of the analytic open valve's annulus, counter-clockwise from +x.
inline std::vector<mitral::Point3> OpenValveAnnulus(int count)
{
  std::vector<mitral::Point3> points;
  for (int k = 0; k < count; ++k)
  {
    points.push_back(AnalyticValve().Annulus(2.0 * Pi * k / count));
  }
  return points;
}

/// A closed valve: saddle annulus (AP 28 mm along x, commissural 34 mm along y, height 6 mm),
/// commissures at ±CommissureDegrees, and a coaptation line that runs from the commissure at
/// −CommissureDegrees (u = 0) through (−Bow, 0) to the one at +CommissureDegrees (u = 1),
/// Depth mm below the commissures at its middle. Each leaflet is ruled by straight lines from
/// its annulus arc to the coaptation line, matched linearly in angle; the anterior leaflet (on
/// +x) covers the valve axis.
struct ClosedValve
{
  double SemiAxisX = 14.0;
  double SemiAxisY = 17.0;
  double SaddleHeight = 6.0;
  double CommissureDegrees = 65.0;
  double Bow = 4.0;
  double Depth = 8.0;

  double Commissure() const { return this->CommissureDegrees * Pi / 180.0; }
  /// Annulus point at polar angle @p theta.
  mitral::Point3 Annulus(double theta) const
  {
    const double a = this->SemiAxisX;
    const double b = this->SemiAxisY;
    const double radius =
      a * b / std::sqrt(std::pow(b * std::cos(theta), 2) + std::pow(a * std::sin(theta), 2));
    return { radius * std::cos(theta),
             radius * std::sin(theta),
             0.5 * this->SaddleHeight * std::cos(2.0 * theta) };
  }
  mitral::Point3 Coaptation(double u) const
  {
    const mitral::Point3 k = this->Annulus(this->Commissure());
    return { k.x() - (k.x() + this->Bow) * std::sin(Pi * u),
             k.y() * (2.0 * u - 1.0),
             k.z() - this->Depth * std::sin(Pi * u) };
  }
  double AnteriorAngle(double u) const { return this->Commissure() * (2.0 * u - 1.0); }
  double PosteriorAngle(double u) const
  {
    return this->Commissure() + (1.0 - u) * (2.0 * Pi - 2.0 * this->Commissure());
  }
  mitral::Point3 Leaflet(bool anterior, double u, double s) const
  {
    const double theta = anterior ? this->AnteriorAngle(u) : this->PosteriorAngle(u);
    return (1.0 - s) * this->Annulus(theta) + s * this->Coaptation(u);
  }

  /// Appends one leaflet of @p columns × @p rows nodes; the commissure columns collapse onto the
  /// commissure node, and @p coaptationIds (when not empty) supplies the last row's nodes.
  void AddLeaflet(mitral::TriangleSurface& surface,
                  bool anterior,
                  int columns,
                  int rows,
                  std::vector<int>* coaptationIds) const
  {
    std::vector<int> ids;
    const bool share = coaptationIds && !coaptationIds->empty();
    for (int c = 0; c < columns; ++c)
    {
      const double u = double(c) / (columns - 1);
      for (int r = 0; r < rows; ++r)
      {
        const bool commissure = c == 0 || c + 1 == columns;
        if (share && (commissure || r + 1 == rows))
        {
          ids.push_back((*coaptationIds)[static_cast<std::size_t>(c)]);
        }
        else if (commissure && r > 0)
        {
          ids.push_back(ids.back());
        }
        else
        {
          ids.push_back(static_cast<int>(surface.Nodes.size()));
          surface.Nodes.push_back(this->Leaflet(anterior, u, double(r) / (rows - 1)));
        }
        if (coaptationIds && !share && r + 1 == rows)
        {
          coaptationIds->push_back(ids.back());
        }
      }
    }
    AddGrid(surface, ids, columns, rows, false);
  }

  /// Both leaflets as one surface sharing the coaptation line's nodes.
  mitral::TriangleSurface MergedSurface(int columns = 81, int rows = 31) const
  {
    mitral::TriangleSurface surface;
    std::vector<int> coaptation;
    this->AddLeaflet(surface, true, columns, rows, &coaptation);
    this->AddLeaflet(surface, false, columns, rows, &coaptation);
    return surface;
  }

  /// The merged surface with the coapted tips: a strip @p tail mm long below the coaptation line,
  /// so the line's edges are shared by three triangles.
  mitral::TriangleSurface SurfaceWithTail(double tail, int columns = 81, int rows = 31) const
  {
    mitral::TriangleSurface surface;
    std::vector<int> coaptation;
    this->AddLeaflet(surface, true, columns, rows, &coaptation);
    this->AddLeaflet(surface, false, columns, rows, &coaptation);
    std::vector<int> ids;
    const int tailRows = 4;
    for (int c = 0; c < columns; ++c)
    {
      for (int r = 0; r < tailRows; ++r)
      {
        if (r == 0)
        {
          ids.push_back(coaptation[static_cast<std::size_t>(c)]);
          continue;
        }
        ids.push_back(static_cast<int>(surface.Nodes.size()));
        surface.Nodes.push_back(this->Coaptation(double(c) / (columns - 1)) -
                                tail * r / (tailRows - 1) * mitral::Point3::UnitZ());
      }
    }
    AddGrid(surface, ids, columns, tailRows, false);
    return surface;
  }

  /// The two leaflets as separate surfaces (in one soup) with different node counts, so they
  /// touch along the coaptation line without sharing its nodes.
  mitral::TriangleSurface SeparateSurfaces(int anteriorColumns = 61,
                                           int posteriorColumns = 97,
                                           int rows = 31) const
  {
    mitral::TriangleSurface surface;
    this->AddLeaflet(surface, true, anteriorColumns, rows, nullptr);
    this->AddLeaflet(surface, false, posteriorColumns, rows, nullptr);
    return surface;
  }

  std::vector<mitral::Point3> AnnulusPoints(int count) const
  {
    std::vector<mitral::Point3> points;
    for (int k = 0; k < count; ++k)
    {
      points.push_back(this->Annulus(2.0 * Pi * k / count));
    }
    return points;
  }

  /// Distance from @p p to the coaptation line (a fine polyline).
  double DistanceToCoaptation(const mitral::Point3& p) const
  {
    double best = 1e300;
    const int n = 4000;
    for (int k = 0; k < n; ++k)
    {
      const mitral::Point3 a = this->Coaptation(double(k) / n);
      const mitral::Point3 ab = this->Coaptation(double(k + 1) / n) - a;
      const double t = std::fmax(0.0, std::fmin(1.0, (p - a).dot(ab) / ab.squaredNorm()));
      best = std::fmin(best, (a + t * ab - p).norm());
    }
    return best;
  }
};
}

#endif
