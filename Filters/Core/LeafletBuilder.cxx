// SPDX-License-Identifier: BSD-3-Clause
#include "LeafletBuilder.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace mitral
{
namespace
{
bool Fail(std::string* error, const std::string& message)
{
  if (error)
  {
    *error = message;
  }
  return false;
}
}

bool BuildLeaflet(const PointCloud& cloud,
                  const LeafletParameters& parameters,
                  Leaflet& leaflet,
                  std::string* error,
                  const std::function<void(double)>& progress)
{
  leaflet = Leaflet();
  if (parameters.CircumferentialResolution < 3 || parameters.RadialResolution < 2)
  {
    std::ostringstream out;
    out << "CircumferentialResolution (" << parameters.CircumferentialResolution
        << ") must be at least 3 and RadialResolution (" << parameters.RadialResolution
        << ") at least 2";
    return Fail(error, out.str());
  }
  if (!(parameters.AnteriorArc > 0.0 && parameters.AnteriorArc < 360.0))
  {
    std::ostringstream out;
    out << "AnteriorArc is " << parameters.AnteriorArc
        << " degrees; it must lie strictly between 0 and 360";
    return Fail(error, out.str());
  }
  if (!(parameters.Surface.Smoothing >= 0.0) || !std::isfinite(parameters.Surface.Smoothing))
  {
    std::ostringstream out;
    out << "Smoothing is " << parameters.Surface.Smoothing << "; it must be 0 or more";
    return Fail(error, out.str());
  }
  LeafletGrid grid;
  auto surfaceProgress = [&](double f)
  {
    if (progress)
    {
      progress(0.7 * f);
    }
  };
  // Smooth once; the surface then interpolates the smoothed cloud.
  const PointCloud surfaceCloud = SmoothPointCloud(cloud, parameters.Surface.Smoothing);
  SurfaceOptions interpolate = parameters.Surface;
  interpolate.Smoothing = 0.0;
  std::string why;
  if (!FitLeafletSurface(surfaceCloud,
                         parameters.CircumferentialResolution,
                         parameters.RadialResolution,
                         interpolate,
                         grid,
                         &why,
                         surfaceProgress))
  {
    return Fail(error, why);
  }
  for (const Point3& node : grid.Nodes)
  {
    if (!node.allFinite())
    {
      return Fail(error, "the spline surface has a non-finite node (the cloud's coordinates are "
                         "too large or too close together)");
    }
  }

  // Frame from the annulus ring; commissures from the traced columns' lengths.
  std::vector<Point3> ring(static_cast<std::size_t>(grid.Columns));
  Point3 freeEdgeCentre = Point3::Zero();
  for (int j = 0; j < grid.Columns; ++j)
  {
    ring[static_cast<std::size_t>(j)] = grid.Nodes[static_cast<std::size_t>(grid.NodeId(j, 0))];
    freeEdgeCentre += grid.Nodes[static_cast<std::size_t>(grid.NodeId(j, grid.Rows - 1))];
  }
  freeEdgeCentre /= grid.Columns;
  std::vector<double> heights(static_cast<std::size_t>(cloud.Columns), 0.0);
  for (int c = 0; c < cloud.Columns; ++c)
  {
    heights[static_cast<std::size_t>(c)] = ColumnHeight(
      surfaceCloud.Points, static_cast<std::size_t>(c) * cloud.Rows, cloud.Rows, &cloud.Points);
  }
  leaflet.Landmarks = LocateValveLandmarks(ring, grid.ColumnKnots, heights, freeEdgeCentre,
                                           parameters.DetectCommissures, parameters.AnteriorArc);
  const ValveLandmarks& landmarks = leaflet.Landmarks;
  if (parameters.DetectCommissures && !landmarks.CommissuresDetected)
  {
    std::ostringstream out;
    out << "No commissures could be located from the data: " << landmarks.FallbackReason
        << ". The anterior leaflet is taken as AnteriorArc = " << parameters.AnteriorArc
        << " degrees centred on column 0.";
    leaflet.Warnings.push_back(out.str());
  }
  if (landmarks.AnteriorLooksShorter)
  {
    leaflet.Warnings.push_back(
      "The leaflet that holds column 0 (taken as anterior) is on average shorter than the "
      "other one; the anterior leaflet is normally the taller. Does column 0 lie on the "
      "anterior leaflet?");
  }

  leaflet.Ordering = CheckOrdering(grid, landmarks.Frame, cloud.Rows);
  const OrderingCheck& ordering = leaflet.Ordering;
  if (ordering.RowsReversed)
  {
    leaflet.Warnings.push_back(
      "Row 0 of the cloud lies closer to the valve axis than its last row: the rows look "
      "reversed (the annulus must come first, the free edge last).");
  }
  else if (ordering.ColumnsClockwise) // reversed rows turn the frame over: say that only
  {
    leaflet.Warnings.push_back(
      "The annulus columns run clockwise seen from the atrium: the element normals will face "
      "the atrium, not the ventricle. Reverse the column order.");
  }
  if (ordering.Folds > 0)
  {
    std::ostringstream out;
    out << "The leaflet surface folds over itself at " << ordering.Folds << " places, in columns "
        << ordering.FoldColumns[0] << "-" << ordering.FoldColumns[1] + 1 << " and rows "
        << ordering.FoldRows[0] << "-" << ordering.FoldRows[1] << " of the cloud";
    if (ordering.Folds * 10 > ordering.Cells)
    {
      out << ". Folds everywhere mean the point order is not the convention's: is it shuffled? "
             "It must be c*R + r, column by column from the annulus to the free edge.";
    }
    else
    {
      out << ". Local folds like these come from tracing noise: set Smoothing above 0 (e.g. 0.6) "
             "to smooth them out.";
    }
    leaflet.Warnings.push_back(out.str());
  }
  leaflet.TraceNoise = EstimateTraceNoise(cloud);
  const TraceNoiseEstimate& noise = leaflet.TraceNoise;
  if (!(parameters.Surface.Smoothing > 0.0) && noise.Ratio() > NoisyTraceRatio)
  {
    std::ostringstream out;
    out.precision(2);
    out << "The trace looks noisy: about " << noise.Noise << " mm of tracing noise, " << std::fixed
        << std::setprecision(0) << 100.0 * noise.Ratio() << " % of the point spacing ("
        << std::setprecision(2) << noise.Spacing
        << " mm). Meshed as traced, the leaflet is rough and its area too large: set Smoothing "
           "above 0 (e.g. 0.6) to smooth it.";
    leaflet.Warnings.push_back(out.str());
  }
  if (progress)
  {
    progress(0.8);
  }

  leaflet.Mesh = BuildLeafletMesh(std::move(grid), parameters.Shape, landmarks);
  const LeafletMesh& mesh = leaflet.Mesh;
  const int n = mesh.NodesPerElement;
  Point3 corners[4];
  for (int e = 0; e < mesh.GetNumberOfElements(); ++e)
  {
    for (int k = 0; k < n; ++k)
    {
      corners[k] = mesh.Grid.Nodes[static_cast<std::size_t>(mesh.Connectivity[static_cast<std::size_t>(e * n + k)])];
    }
    leaflet.Quality.Add(corners, n);
  }
  leaflet.Measures = MeasureLeaflet(mesh);
  leaflet.TraceResidual = TraceResidual(cloud, mesh);
  if (leaflet.Measures.AnnulusPerimeter < 1.0)
  {
    std::ostringstream out;
    out << "The annulus perimeter is " << leaflet.Measures.AnnulusPerimeter
        << " mm; a mitral annulus is about 100 mm around, so the units look like metres. "
           "MitralKit expects millimetres: scale the cloud by 1000.";
    leaflet.Warnings.push_back(out.str());
  }
  if (progress)
  {
    progress(1.0);
  }
  return true;
}
}

namespace mitral
{
bool BuildLeafletFromPoints(std::vector<Point3> points,
                            int columns,
                            const LeafletParameters& parameters,
                            Leaflet& leaflet,
                            std::string* error,
                            const std::function<void(double)>& progress)
{
  leaflet = Leaflet();
  std::string why;
  CloudShape shape;
  if (columns == 0)
  {
    if (!InferCloudShape(points, shape, &why))
    {
      return Fail(error,
                  "Cannot build a leaflet with CircumferentialPoints = 0 (Auto): " + why + ".");
    }
    columns = shape.Columns;
  }
  PointCloud cloud;
  if (!MakePointCloud(std::move(points), columns, cloud, &why) ||
      !BuildLeaflet(cloud, parameters, leaflet, &why, progress))
  {
    return Fail(error, "Cannot build a leaflet: " + why + ".");
  }
  leaflet.Shape = shape;
  return true;
}
}
