// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LeafletBuilder.h
 * @brief The whole leaflet step as one entry point: traced cloud → spline surface → valve frame
 * and commissures → shell mesh with segments, checks and measures. PointCloudToLeaflet and the
 * fuzz target both call BuildLeafletFromPoints, which first reads the cloud's shape.
 */
#ifndef MitralKit_LeafletBuilder_h
#define MitralKit_LeafletBuilder_h

#include "CloudOrdering.h"
#include "LeafletMesh.h"
#include "LeafletSurface.h"
#include "MeshQuality.h"
#include "TraceNoise.h"
#include "ValveFrame.h"

#include <functional>
#include <string>
#include <vector>

namespace mitral
{
struct LeafletParameters
{
  int CircumferentialResolution = 120;
  int RadialResolution = 15;
  ElementShape Shape = ElementShape::Triangle;
  SurfaceOptions Surface;
  bool DetectCommissures = true;
  double AnteriorArc = 120.0; ///< degrees, used when detection is off or finds nothing
};

struct Leaflet
{
  LeafletMesh Mesh;
  ValveLandmarks Landmarks;
  OrderingCheck Ordering;
  QualitySummary Quality;
  LeafletMeasures Measures;
  double TraceResidual = 0.0; ///< mm, largest distance from a traced point to the mesh
  TraceNoiseEstimate TraceNoise; ///< of the cloud as traced (TraceNoise.h)
  std::vector<std::string> Warnings;
  /// The cloud's columns and rows as read from its order (BuildLeafletFromPoints with columns
  /// 0 only; Columns stays 0 otherwise).
  CloudShape Shape;
};

/// Builds the leaflet of @p cloud. False, with @p error naming the value, when the parameters or
/// the cloud cannot give a mesh; warnings (ordering, folds, noise, flat heights, units) go to
/// Leaflet::Warnings.
bool BuildLeaflet(const PointCloud& cloud,
                  const LeafletParameters& parameters,
                  Leaflet& leaflet,
                  std::string* error,
                  const std::function<void(double)>& progress = {});

/// The whole leaflet step from the traced points @p points in convention order (point c·R + r):
/// the column count read from the order when @p columns is 0 (InferCloudShape, kept in
/// Leaflet::Shape), the cloud shaped (MakePointCloud), then BuildLeaflet. False with @p error, a
/// whole sentence naming the value, when a step refuses.
bool BuildLeafletFromPoints(std::vector<Point3> points,
                            int columns,
                            const LeafletParameters& parameters,
                            Leaflet& leaflet,
                            std::string* error,
                            const std::function<void(double)>& progress = {});
}

#endif
