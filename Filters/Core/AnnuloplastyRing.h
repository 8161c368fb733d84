// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AnnuloplastyRing.h
 * @brief A D-shaped mitral annuloplasty ring (complete or posterior band, saddle or flat), its
 *        placement in the valve frame, the annulus nodes mapped onto it, and its automatic size.
 *
 * Shape, in the valve frame (conventions.md: +x toward A2, +z toward the atrium). The label size
 * T is the ring's transverse (commissure-to-commissure) width; its anteroposterior diameter is
 * 3/4 of it, the AP:T proportion quoted for the Carpentier-Edwards Physio II semi-rigid ring
 * (not checked here against the maker's size chart). The
 * posterior arc is a semicircle on the commissural width; the anterior side is straight between
 * the trigones and joins the commissures by two quarter ellipses, T/4 deep. The intertrigonal
 * distance is 0.64 T, the ratio of the intertrigonal distance (18 mm) to the orifice diameter
 * (28 mm) measured in 82 fresh, non-dilated cadaveric hearts (a study of the orifice dimensions
 * for annuloplasty ring selection, PubMed 17965505). A saddle ring rises and falls as
 * (H/2)·cos 2φ about the middle of its commissural axis, high at A2 and P2, low at the
 * commissures, H = 15 % of T: the annular-height-to-commissural-width ratio at which leaflet
 * stress is least (Salgo et al., "Effect of annular shape on leaflet curvature in reducing
 * mitral leaflet stress", Circulation 2002; saddle rings are designed to 15-20 %). A flat ring
 * has H = 0.
 *
 * Placement: the ring lies in the valve frame's xy plane (the least-squares annulus plane), its
 * AP axis on the frame's x (the straight side toward A2), its transverse axis along y (the
 * direction of the commissures), and its arc-length centroid on the annulus centroid (the frame's
 * origin, at mid-height of the saddle). Everything is in the valve frame, so the ring moves with
 * the valve.
 *
 * Mapping: the annulus nodes, ordered by angle, are split at the two commissures into the
 * anterior and the posterior arc; each node goes to the point of the matching ring arc at the
 * same fraction of arc length from the posteromedial commissure. A posterior band covers the
 * posterior arc only.
 *
 * Automatic size, after Carpentier's rule ("The French correction", J Thorac Cardiovasc Surg
 * 1983; Carpentier, Adams and Filsoufi, "Carpentier's Reconstructive Valve Surgery", 2010): the
 * ring is the one whose intertrigonal distance matches the valve's and whose anterior part
 * matches the anterior leaflet, both measures being those the fibrous anterior annulus and the
 * anterior leaflet keep when the annulus dilates (the intertrigonal distance did not differ
 * between prolapse and normal valves on 3D echocardiography: "Is the anterior intertrigonal
 * distance increased in patients with mitral regurgitation due to leaflet prolapse?", Ann Thorac
 * Surg 2009;88:1202-8). The trigones are not detected: they are estimated on the anterior
 * annulus arc, centred on its midpoint, spanning 76/121 of it (the angles the trigones and the
 * commissures subtend in the cadaveric study above, 76° and 121°). Size by trigones
 * = the valve's intertrigonal chord ÷ 0.64; size by leaflet = the anterior leaflet's height at
 * A2 (annulus to free edge) ÷ 0.75, the sizer's anterior leaflet template spanning the ring's
 * AP diameter. A dilated measure can only read too large, so the chosen size is the smaller of
 * the two, rounded to the nearest label (even mm) and clamped to 24-40 mm.
 *
 * PlaceRing is the whole step Annuloplasty runs: size (or check the label), make the ring,
 * map the annulus onto it; MeasureAfterRing measures the annulus the ring leaves.
 */
#ifndef MitralKit_AnnuloplastyRing_h
#define MitralKit_AnnuloplastyRing_h

#include "FEModel.h"
#include "ValveFrame.h"
#include "ValveMeasures.h"

#include <array>
#include <string>
#include <vector>

namespace mitral
{
enum class RingType
{
  Complete,
  PosteriorBand,
};

enum class RingShape
{
  Saddle,
  Flat,
};

constexpr double RingAnteroposteriorRatio = 0.75;   ///< AP ÷ transverse (Physio II, 3:4)
constexpr double RingSaddleRatio = 0.15;            ///< saddle height ÷ commissural width
constexpr double RingIntertrigonalRatio = 0.64;     ///< intertrigonal distance ÷ transverse width
constexpr double TrigoneArcFraction = 76.0 / 121.0; ///< intertrigonal arc ÷ anterior arc
constexpr int SmallestRingSize = 24;
constexpr int LargestRingSize = 40;

/// Whether @p size (mm) is a ring label: 24-40 mm in 2 mm steps. False with the reason.
bool IsRingSize(double size, std::string* error);

struct AnnuloplastyRing
{
  double Size = 0.0;            ///< label size = transverse width, mm
  double Anteroposterior = 0.0; ///< AP diameter, mm
  double SaddleHeight = 0.0;    ///< highest minus lowest point, mm
  /// The two arcs as fine polylines in valve coordinates, both running counter-clockwise seen
  /// from the atrium: Anterior from the posteromedial commissure (−y) through A2 to the
  /// anterolateral commissure (+y); Posterior from the anterolateral commissure through P2 back
  /// to the posteromedial one. They share their end points.
  std::vector<Point3> Anterior;
  std::vector<Point3> Posterior;

  /// The ring's centre line in valve coordinates: the closed loop (first point not repeated)
  /// for a complete ring, the posterior arc for a band.
  std::vector<Point3> CentreLine(RingType type) const;
};

/// The ring of label @p size (mm, assumed valid) and @p shape, each arc sampled by
/// @p samplesPerArc segments, placed in the valve frame.
AnnuloplastyRing MakeAnnuloplastyRing(double size, RingShape shape, int samplesPerArc = 400);

/// The point at @p fraction (0-1) of the arc length of the open polyline @p line.
Point3 PointAtArcFraction(const std::vector<Point3>& line, double fraction);

/// Distance from @p p to the polyline @p line (open; close it by repeating its first point).
double DistanceToPolyline(const Point3& p, const std::vector<Point3>& line);

struct AnnulusOnRing
{
  std::vector<char> Covered;  ///< per annulus node: the ring holds it
  std::vector<char> Anterior; ///< per annulus node: strictly between the commissures, anterior
  std::vector<Point3> Displacement; ///< per annulus node, input coordinates, mm (0 if uncovered)
};

/// Maps the annulus nodes @p annulus (input coordinates, any order) onto @p ring placed in
/// @p frame, the arcs split at @p commissureAngles (valve-frame degrees, anterolateral first).
/// False with the reason when fewer than 3 nodes or an arc without nodes.
bool MapAnnulusOntoRing(const ValveFrame& frame,
                        const std::array<double, 2>& commissureAngles,
                        const std::vector<Point3>& annulus,
                        const AnnuloplastyRing& ring,
                        RingType type,
                        AnnulusOnRing& result,
                        std::string* error);

struct RingSizing
{
  double IntertrigonalDistance = 0.0; ///< chord between the estimated trigones, mm
  double AnteriorLeafletHeight = 0.0; ///< A2 annulus point to the free edge at A2, mm
  double SizeByTrigones = 0.0;        ///< IntertrigonalDistance ÷ RingIntertrigonalRatio
  double SizeByLeaflet = 0.0;         ///< AnteriorLeafletHeight ÷ RingAnteroposteriorRatio
  int Size = 0;                       ///< the label chosen
};

/// Carpentier-style sizing (see the file comment) from the annulus nodes, the free-edge nodes
/// (input coordinates, any order) and the commissures. False with the reason when a set is
/// too small.
bool ChooseRingSize(const ValveFrame& frame,
                    const std::array<double, 2>& commissureAngles,
                    const std::vector<Point3>& annulus,
                    const std::vector<Point3>& freeEdge,
                    RingSizing& sizing,
                    std::string* error);

/// An annulus node moved farther than this (mm) is worth a warning: the ring is far from it.
constexpr double LargeAnnulusMotion = 15.0;

struct RingOptions
{
  RingType Type = RingType::Complete;
  RingShape Shape = RingShape::Saddle;
  bool AutoSize = true; ///< Carpentier's choice (ChooseRingSize) instead of Size
  double Size = 30.0;   ///< label, mm, when AutoSize is off
};

/// The valve as PlaceRing reads it.
struct RingValve
{
  std::vector<int> AnnulusNodes; ///< ids of the ANNULUS nodes (for messages and results)
  std::vector<Point3> Annulus;   ///< their positions, input coordinates
  std::vector<Point3> FreeEdge;  ///< the FREE_EDGE nodes' positions
  bool HasAnnulusSet = true;     ///< false when the mesh has no ANNULUS set at all
  ValveLandmarks Landmarks;
};

struct RingPlacement
{
  double Size = 0.0; ///< the label used, mm
  RingSizing Sizing; ///< with AutoSize only
  AnnuloplastyRing Ring;
  AnnulusOnRing Mapped;             ///< per entry of RingValve::Annulus
  double MaximumDisplacement = 0.0; ///< mm, over the covered annulus nodes
  int MaximumDisplacementNode = -1; ///< its node id, −1 when none moves
  std::vector<Point3> CentreLine;   ///< the ring's centre line in input coordinates
  bool Closed = true;               ///< the centre line is a loop (a complete ring)
  std::vector<std::string> Warnings;
};

/// Sizes, makes and places the ring of @p options on @p valve. False with @p error, a whole
/// sentence naming the value, when the annulus has fewer than 3 nodes, the label is no ring
/// size, the automatic size cannot be found or an arc of the annulus holds no node.
bool PlaceRing(const RingValve& valve,
               const RingOptions& options,
               RingPlacement& placement,
               std::string* error);

/// The valve measures (MeasureValve) of @p model, the valve @p valve came from, with its annulus
/// nodes moved onto the ring of @p placement and measured in the valve's own frame.
std::vector<ValveMeasure> MeasureAfterRing(FEModel model,
                                           const RingValve& valve,
                                           const RingPlacement& placement);
}

#endif
