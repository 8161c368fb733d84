// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Resection.h
 * @brief A leaflet resection from region to repaired leaflet: the cut through the shell
 * elements (SurfaceCut), the two suture sides paired in order (SuturePairing), the chordae that
 * lost an attachment, the node sets carried onto the new nodes and the figures the surgeon and
 * the FE analyst read afterwards.
 *
 * The mesh is a list of nodes, its shell (leaflet) elements and its other elements (chordae
 * trusses and the like), each list in compressed form. The suture sides are named in the valve's
 * own frame when the mesh carries it, otherwise about the least-squares plane of the annulus
 * nodes (of all nodes when the annulus has fewer than three). A chordae group is a set of
 * non-shell elements joined through their own nodes (leaflet nodes and papillary tips do not
 * join); a group goes when one of its leaflet attachments was cut away.
 */
#ifndef MitralKit_Resection_h
#define MitralKit_Resection_h

#include "MeshQuality.h"
#include "ResectionPresets.h"
#include "SurfaceCut.h"
#include "SuturePairing.h"
#include "ValveFrame.h"
#include "ValveMeasures.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace mitral
{
/// The quadrangular region: the box of @p size (mm, every edge > 0) centred on @p centre,
/// rotated by @p rotationDegrees (BoxRegion). False, with the reason in @p error, when a value is
/// not finite or the box is degenerate.
bool MakeBoxResectionRegion(const Point3& centre,
                            const Point3& size,
                            const Point3& rotationDegrees,
                            std::vector<HalfSpace>& region,
                            std::string* error);

/// The triangular region: the wedge on the side both normals point to. False, with the reason in
/// @p error, when a value is not finite, a normal is zero or the planes are parallel.
bool MakeWedgeResectionRegion(const Point3& origin1,
                              const Point3& normal1,
                              const Point3& origin2,
                              const Point3& normal2,
                              std::vector<HalfSpace>& region,
                              std::string* error);

struct ResectionInput;

/// The region of a segment preset (PlaceSegmentResection) on the leaflet @p mesh, placed from its
/// annulus and free-edge nodes.
/// When the mesh names its leaflets (AnteriorShells), the preset removes the segment's own
/// tissue only: @p removable (one value per shell element) admits the elements of the segment's
/// leaflet that overlap the strip or wedge and are joined, inside it, to its node nearest the
/// segment's annulus,
/// and @p region drops the side half-space through the valve axis. So a closed valve, whose
/// leaflets meet off the axis, loses no tissue of the leaflet across the orifice. Otherwise
/// @p removable is left empty (every element may go) and the side half-space stays.
/// False, with the reason in @p error, when the preset cannot be placed.
bool MakeSegmentResectionRegion(const ResectionInput& mesh,
                                const ValveLandmarks& landmarks,
                                Segment segment,
                                ResectionShape shape,
                                double width,
                                std::vector<HalfSpace>& region,
                                std::vector<char>& removable,
                                std::string* error);

/// What the surgeon asked for: a segment preset, or a box (quadrangular) or a wedge
/// (triangular) placed by hand.
struct ResectionRegionRequest
{
  ResectionShape Shape = ResectionShape::Quadrangular;
  bool UseSegment = false; ///< place the region on Segment instead of the box or planes
  Segment OnSegment = Segment::P2;
  double SegmentWidth = 0.0; ///< mm, 0: the preset's default
  Point3 BoxCenter = Point3::Zero();
  Point3 BoxSize = Point3::Ones();
  Point3 BoxRotation = Point3::Zero(); ///< degrees
  Point3 Plane1Origin = Point3::Zero();
  Point3 Plane1Normal = Point3::UnitX();
  Point3 Plane2Origin = Point3::Zero();
  Point3 Plane2Normal = Point3::UnitY();
};

/// The region of @p request on @p mesh (whose landmarks place a segment preset): one of
/// MakeSegmentResectionRegion, MakeBoxResectionRegion and MakeWedgeResectionRegion, and the
/// shell elements it may remove (empty: all; see MakeSegmentResectionRegion).
bool MakeResectionRegion(const ResectionRegionRequest& request,
                         const ResectionInput& mesh,
                         const ValveLandmarks& landmarks,
                         std::vector<HalfSpace>& region,
                         std::vector<char>& removable,
                         std::string* error);

/// The value a node made by the cut takes from the ends of its edge: a set member only where both
/// ends are (the smaller membership value), any other quantity interpolated linearly.
double ValueAtCutNode(const EdgePoint& where, double valueA, double valueB, bool isSet);

/// A node set's membership values (non-zero: member) over the input nodes carried onto every
/// node of @p cut; empty stays empty (the mesh has no such set).
std::vector<double> SetValuesAtCut(const SurfaceCut& cut, const std::vector<double>& values);

struct ResectionInput
{
  std::vector<Point3> Nodes;
  /// Shell element e has the corners ShellConnectivity[ShellOffsets[e] .. ShellOffsets[e + 1]).
  std::vector<int> ShellOffsets{ 0 };
  std::vector<int> ShellConnectivity;
  /// Every other element (chordae), in the same form.
  std::vector<int> OtherOffsets{ 0 };
  std::vector<int> OtherConnectivity;
  /// Node sets as one membership value per input node (non-zero: member); empty when absent.
  std::vector<double> Annulus;
  std::vector<double> FreeEdge;
  std::vector<double> Papillary1;
  std::vector<double> Papillary2;
  /// Element set ELSET_ANTERIOR as one value per shell element (non-zero: on the anterior
  /// leaflet); empty when absent. A segment preset keeps to its own leaflet with it.
  std::vector<double> AnteriorShells;
  /// The valve frame's origin and +z axis, when the mesh carries the frame.
  bool HasFrame = false;
  Point3 FrameOrigin = Point3::Zero();
  Point3 FrameAxis = Point3::UnitZ();
  /// The valve frame and its commissures, where the annular plication's shares stop
  /// (AnnularPlication.h); without them each share runs to the middle of the kept annulus.
  bool HasCommissures = false;
  ValveFrame Frame;
  std::array<double, 2> CommissureAngles{ { 60.0, 300.0 } };
};

struct ResectionOptions
{
  std::vector<HalfSpace> Region; ///< removed where every half-space says so; not empty
  /// Per shell element, non-zero: it may be removed; empty: every one may (see CutSurface).
  std::vector<char> Removable;
  double SnapFraction = 0.35; ///< see CutSurface
  /// Called with the fraction done after the cut (0.5) and after the suture pairing (0.7).
  std::function<void(double)> Progress;
};

enum class ResectionOutcome
{
  Resected,
  NoShells,          ///< the mesh has no shell element: nothing was cut
  NothingRemoved,    ///< the region misses the leaflet: pass it through unchanged
  EverythingRemoved, ///< the region covers the whole leaflet
};

/// The figures left on the repaired leaflet (mm, mm², degrees).
struct ResectionMeasures
{
  double RemovedArea = 0.0;
  double LeafletArea = 0.0;       ///< of the kept shells
  double AnnulusPerimeter = 0.0;  ///< kept boundary edges with both ends on the annulus
  double FreeEdgePerimeter = 0.0; ///< kept boundary edges with both ends on the free edge
  double CutEdge1Length = 0.0;    ///< 0 without suture pairs
  double CutEdge2Length = 0.0;
  int SuturePairCount = 0;
  int SnappedNodeCount = 0; ///< distinct input nodes moved onto a cutting plane
  QualitySummary Quality;   ///< of the kept shells
};

struct ResectionResult
{
  ResectionOutcome Outcome = ResectionOutcome::NoShells;
  /// Nodes (input, then new), kept and removed faces (Parent: a shell element index).
  SurfaceCut Cut;
  /// The cut edges along the planes, as FindCutChains gives them.
  std::vector<std::vector<int>> CutChains;
  bool Paired = false;
  std::string NoPairReason; ///< why there are no suture pairs, when !Paired
  SutureSides Sides;        ///< ids of Cut.Nodes, equal lengths, when Paired
  /// Per node of Cut.Nodes: on the repaired mesh (a kept shell or a kept other element).
  std::vector<char> KeptNode;
  /// The other elements that stay, ascending.
  std::vector<int> KeptOtherElements;
  int PrunedChordaeGroups = 0;
  int PrunedElements = 0;
  /// Per node of Cut.Nodes: side membership (1) and the displacement that brings each paired
  /// node to its pair's midpoint (zero elsewhere).
  std::vector<char> CutEdge1;
  std::vector<char> CutEdge2;
  std::vector<Point3> SutureDisplacement;
  /// Per node of Cut.Nodes: the annular plication (AnnularPlication.h) on the kept annulus
  /// beside a cut through it, and the nodes it moves (its set). Zero, and out of the set, on the
  /// cut ends themselves (the suture moves them) and everywhere else.
  std::vector<Point3> PlicationDisplacement;
  std::vector<char> Plication;
  /// The annulus and free-edge sets over Cut.Nodes (SetValuesAtCut).
  std::vector<double> Annulus;
  std::vector<double> FreeEdge;
  ResectionMeasures Measures;
  int Pieces = 0; ///< connected pieces of the kept shells
};

/// The figures as named rows, in the order the filter leaves them as field data: RemovedArea,
/// LeafletArea, AnnulusPerimeter, FreeEdgePerimeter, CutEdge1Length, CutEdge2Length,
/// SuturePairCount, SnappedNodeCount, MinimumAngle, MaximumAspectRatio.
std::vector<ValveMeasure> ResectionFigures(const ResectionMeasures& measures);

/// Resects @p mesh by @p options. Cut is filled unless Outcome is NoShells; the rest only when
/// Outcome is Resected.
ResectionResult Resect(const ResectionInput& mesh, const ResectionOptions& options);
}

#endif
