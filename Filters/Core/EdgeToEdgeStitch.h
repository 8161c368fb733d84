// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file EdgeToEdgeStitch.h
 * @brief The edge-to-edge (Alfieri) stitch or clip: which anterior and posterior free-edge nodes
 * are brought together, paired in order.
 *
 * **Position.** The stitch is placed by a valve-frame angle θ (degrees) on the anterior arc of
 * the annulus, between the posteromedial commissure θ_PM and the anterolateral commissure θ_AL
 * (ValveLandmarks::CommissureAngles). Its fraction along the coaptation line, from the
 * anterolateral commissure, is f = (θ_AL − θ) / (θ_AL − θ_PM), the angles taken on the anterior
 * arc (θ = 0, the valve frame's +x, is the anterior midpoint A2, so f = 1/2 there: the A2–P2
 * midline). The stitch's centre on each leaflet is the point at the fraction f of that leaflet's
 * free edge, by arc length from its anterolateral end (the commissure node): the anterior free
 * edge for A, the posterior one for P. Being an angle in the valve frame and fractions of arc
 * lengths, the placement moves with the valve.
 *
 * **Nodes.** On each free edge the stitch takes the nodes whose arc length lies within Width / 2
 * of the centre. The two lists are ordered by increasing arc length from the anterolateral
 * commissure; where their counts differ, nodes are inserted on the shorter side (on its free-edge
 * element edges, splitting the one element there, so that the mesh stays conforming) at the
 * arc-length positions of the longer side's unmatched nodes, by the suture pairing's monotone
 * matching (EqualizeSutureSides). Anterior[k] is then stitched to Posterior[k].
 *
 * **Free edges.** The free edge of a leaflet is made of the mesh boundary edges with both ends in
 * FREE_EDGE, belonging to an element of that leaflet. Each leaflet's edges must form one chain
 * (open, from commissure to commissure) or several chains, which are then taken in order of
 * angle from the anterolateral commissure (a resection gap is skipped, its length not counted);
 * a stitch may not span such a gap.
 *
 * StitchLeaflets is the whole step EdgeToEdgeRepair runs: the position (an angle, or the angle
 * of a picked point), the width (given, or a clip device's), the placement, the stitch
 * displacements and the leaflet's smallest angle before and after the inserted nodes.
 */
#ifndef MitralKit_EdgeToEdgeStitch_h
#define MitralKit_EdgeToEdgeStitch_h

#include "SurfaceCut.h"
#include "ValveFrame.h"

#include <functional>
#include <string>
#include <vector>

namespace mitral
{
/// Which leaflet an element belongs to.
enum class LeafletSide : signed char
{
  None = -1,
  Anterior = 0,
  Posterior = 1,
};

struct StitchPlacement
{
  std::vector<int> Anterior;       ///< stitch nodes on the anterior free edge, from the AL end
  std::vector<int> Posterior;      ///< their partners, in the same order
  double Fraction = 0.5;           ///< f: position along the coaptation line from the AL commissure
  double AnteriorEdgeLength = 0.0; ///< mm, the anterior free edge (all its pieces)
  double PosteriorEdgeLength = 0.0; ///< mm
  double AnteriorSpan = 0.0;        ///< mm along the anterior free edge, first to last stitch node
  double PosteriorSpan = 0.0;       ///< mm
};

/// Fraction f of valve-frame angle @p thetaDegrees along the coaptation line (see the file's
/// documentation); false when the angle is not strictly inside the anterior arc between the
/// commissures of @p landmarks.
bool StitchFraction(const ValveLandmarks& landmarks, double thetaDegrees, double& fraction);

/// Places a stitch of @p width mm at valve-frame angle @p thetaDegrees on the surface @p mesh
/// (its Kept faces are the leaflet elements, Nodes their nodes; every face's Parent is its input
/// element), inserting nodes into @p mesh where the two sides' counts differ. @p freeEdge flags
/// the FREE_EDGE nodes, @p side the leaflet of each face (indexed like mesh.Kept). False, with
/// the reason naming the value, when the stitch cannot be placed; @p mesh is then unchanged.
bool PlaceEdgeToEdgeStitch(SurfaceCut& mesh,
                           const std::vector<char>& freeEdge,
                           const std::vector<LeafletSide>& side,
                           const ValveLandmarks& landmarks,
                           double thetaDegrees,
                           double width,
                           StitchPlacement& placement,
                           std::string* why);

/// Per node of @p nodes, the displacement that brings each stitch node to its pair's midpoint
/// (zero elsewhere).
std::vector<Point3> StitchDisplacements(const std::vector<Point3>& nodes,
                                        const StitchPlacement& placement);

/// A clip device: its grasp width (mm along each free edge) and arm length (mm, how deep it
/// reaches from the free edge into the leaflet), as published by its maker.
struct ClipDevice
{
  const char* Name;
  double GraspWidth;
  double ArmLength;
};

/// The clip devices of the Device preset: ClipDevices()[k - 1] is preset k (0 is Custom).
const ClipDevice* ClipDevices();
constexpr int ClipDeviceCount = 8;

struct StitchOptions
{
  double Position = 0.0;               ///< valve-frame degrees, unless UseStitchPoint
  bool UseStitchPoint = false;         ///< place the stitch at the angle of StitchPoint instead
  Point3 StitchPoint = Point3::Zero(); ///< input coordinates
  double Width = 6.0;                  ///< mm along each free edge, for Device 0 (Custom)
  int Device = 0;                      ///< 0: Custom; k: the clip ClipDevices()[k − 1]
};

/// The leaflet surface as StitchLeaflets reads it.
struct StitchValve
{
  SurfaceCut Surface;         ///< Kept: the leaflet elements, each face's Parent its index in Kept
  std::vector<char> FreeEdge; ///< per node: in FREE_EDGE
  std::vector<LeafletSide> Sides; ///< per face of Surface.Kept
  ValveLandmarks Landmarks;
};

struct StitchedLeaflets
{
  SurfaceCut Mesh;                   ///< the surface with the nodes the stitch inserted
  StitchPlacement Placement;         ///< node ids of Mesh
  std::vector<Point3> Displacement;  ///< per node of Mesh (StitchDisplacements)
  double Position = 0.0;             ///< valve-frame degrees used
  double Width = 0.0;                ///< mm used
  double ArmLength = 0.0;            ///< mm, the clip's (0 for a custom stitch)
  double MinimumAngleBefore = 180.0; ///< degrees, over the leaflet faces
  double MinimumAngleAfter = 180.0;  ///< degrees, with the inserted nodes
  std::vector<std::string> Warnings;
};

/// The smallest angle (degrees) of the Kept faces of @p mesh.
double SmallestAngle(const SurfaceCut& mesh);

/// Places the stitch of @p options on @p valve. False with @p error, a whole sentence naming the
/// value, when the device is unknown or the stitch cannot be placed; @p progress receives 0.3 and
/// 0.6.
bool StitchLeaflets(const StitchValve& valve,
                    const StitchOptions& options,
                    StitchedLeaflets& result,
                    std::string* error,
                    const std::function<void(double)>& progress = {});
}

#endif
