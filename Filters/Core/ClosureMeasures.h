// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ClosureMeasures.h
 * @brief The measures a surgeon judges a closed valve by, computed from a deformed (closed)
 * valve model: where the leaflets touch, how much of them touches, whether an orifice stays open,
 * and how far the leaflets sit below (tenting) or above (billow, prolapse) the annulus plane.
 *
 * The model is the deformed one: same topology as the reference model, its Nodes the deformed
 * positions (mm). Only leaflet shells (Triangle, Quad; a quad is split along its 0-2 diagonal)
 * enter; trusses are ignored. Each leaflet is a shell of uniform thickness t around its mesh
 * (the mid-surface). Everything, lengths along the leaflets included, is measured in the
 * deformed configuration: the reference positions are not needed.
 *
 * **Contact map** (MapContact). For each leaflet node, ContactGap = d − t, where d is the
 * distance from the node to the nearest *opposing* leaflet triangle: two mid-surfaces one
 * thickness apart touch (gap 0); a negative gap is a penetration. Opposing triangles are all
 * leaflet triangles except the node's own neighbourhood: a triangle is excluded when one of its
 * corners lies within the graph distance R = 1.5 (S + h) of the node along the mesh edges
 * (element sides and both quad diagonals, deformed lengths), where S = 2 t + tolerance is the
 * search distance and h the longest mesh edge at the node. The graph distance exceeds the
 * distance along the surface by at most √2 (a triangle grid along its missing diagonals), so on
 * a smooth leaflet every triangle that is not excluded lies more than S away in space, and even
 * across a right-angled bend more than t + tolerance: a node never touches its own
 * neighbourhood. A fold of a leaflet onto itself is contact wherever its two layers are more
 * than R apart along the surface. The other leaflet never lies in a node's neighbourhood, except
 * within R of a commissure where the two leaflets share mesh nodes. Gaps are found up to
 * S − t = t + tolerance; a node with no opposing triangle within S has ContactGap = +infinity
 * (as does every node that is not on a leaflet). The distance is unsigned: a node pushed through
 * the opposing surface by more than 2 t + tolerance reads as apart. Coapted = 1 where
 * ContactGap <= tolerance, leaflet nodes only. The default tolerance is
 * DefaultCoaptationToleranceFraction × t. Triangles are looked up in a uniform bucket grid
 * (buckets of S plus the triangles' size) and each neighbourhood is grown along the mesh only as
 * far as the triangles near the node ask, so the map costs O(N) for N nodes: about 2 ms on a
 * 3360-triangle valve, and all the rows about 4-5 ms.
 *
 * **Reference plane and axis** (MeasureClosure). The annulus plane is the least-squares plane of
 * the deformed ANNULUS nodes (ordered by angle about the axis, each edge of that loop weighted by
 * its length, as ValveFrame does). The valve axis is that plane's normal, oriented like +z of
 * the model's landmarks (LandmarksOfModel: the model's own when it carries them, else derived
 * from the deformed ANNULUS, ANTERIOR and FREE_EDGE sets), i.e. from the ventricle to the
 * atrium; the in-plane x is the landmarks' +x (toward A2) projected onto the plane. Heights are
 * signed distances from that plane (positive toward the atrium), except BillowHeight's,
 * FreeEdgeHeight's and ProlapseHeight's, which are taken above the annulus itself (see there).
 * Landmarks derived from the mesh take the FREE_EDGE nodes' centroid as the ventricular side:
 * without landmarks and without a FREE_EDGE set the axis' sign is not defined by the anatomy.
 *
 * **Rows** (units in brackets; rows marked * are left out as said):
 * - CoaptationArea [mm2]: half the leaflet area whose (linearly interpolated) ContactGap is at
 *   most the tolerance, the elements of both sides summed: each touching pair counted once. The
 *   boundary of the region is found inside the elements (gaps clamped to t + tolerance), so the
 *   area includes the strip within the tolerance of touching at the rim of the contact band.
 * - CoaptationLength [mm]: the coaptation line seen from the atrium. The coapted nodes are
 *   projected on the annulus plane and binned along the intercommissural direction (from the
 *   landmarks' posteromedial to its anterolateral commissure angle) in bins of twice the mean
 *   mesh edge; in each bin the line's point is the mean, over the leaflets (ANTERIOR, POSTERIOR,
 *   other shells) with coapted nodes in it, of each leaflet's mean position there. The length is
 *   that polyline's, each run of consecutive non-empty bins extended at its ends to the first and
 *   last coapted node along the direction; an empty bin breaks the line. A line that turns
 *   back along the direction (a hook at a commissure) counts by its extent along it. 0 without
 *   contact.
 * - CoaptationHeightMin / Mean / Max [mm]*: in each bin of the line and for each leaflet in it,
 *   the extent of its coapted nodes along the leaflet (the largest minus the smallest graph
 *   distance from the FREE_EDGE nodes, or from the ANNULUS nodes without a FREE_EDGE set); the
 *   bin's height is the mean over its leaflets; statistics over the bins. Left out without
 *   contact.
 * - RegurgitantOrificeArea [mm2]: seen along the axis, the area inside the projected annulus
 *   polygon (ANNULUS nodes ordered by angle) that no leaflet covers, each leaflet's projection
 *   dilated by (t + tolerance) / 2: two leaflets within the tolerance of touching, which are
 *   coapted, leave no orifice between them. Raster of spacing `rasterSpacing` (default 0.1 mm, widened to keep at most
 *   MaximumClosurePixels pixels), anti-aliased: a pixel's uncovered fraction with respect to one
 *   leaflet comes from its centre's distance to that leaflet's projection, the leaflets combine
 *   as max(0, Σ f − (leaflets − 1)) (exact where two leaflets' edges face each other within a
 *   pixel, as at a closed coaptation line), and the annulus boundary is anti-aliased the same
 *   way. Straight boundaries are integrated exactly, up to a tenth of a pixel's area where
 *   boundaries meet; 0 for a competent valve. Pixel centres are offset from the outline's
 *   bounding box by irrational fractions of a pixel, so that they do not fall on the round
 *   coordinates of a generated mesh, and the raster is laid in the plane's own axes: the rows do
 *   not change when the valve moves rigidly.
 * - OrificeAreaLateral, OrificeAreaMedial [mm2]*: with an edge-to-edge stitch (non-empty
 *   STITCH_ANTERIOR and STITCH_POSTERIOR sets), RegurgitantOrificeArea split in two by the line,
 *   seen along the axis, through the centroid of the stitch nodes and across the
 *   intercommissural direction (the one CoaptationLength bins along): the part on the
 *   anterolateral commissure's side and the part on the posteromedial side. They sum to
 *   RegurgitantOrificeArea. On a closed (systolic) valve they are the residual regurgitant
 *   orifices on either side of the stitch; on the unloaded stitched valve they are the
 *   diastolic double orifice. Left out without a stitch.
 * - TentingHeight [mm]*: the distance from the annulus plane down to the most ventricular coapted
 *   node (negative if all contact lies above the plane): the depth of the contact's ventricular
 *   end, i.e. the echocardiographic coaptation depth (measured to the atrial end of the contact)
 *   plus the contact band's extent along the axis. Left out without contact.
 * - TentingVolume [mm3]: the volume between the annulus plane and the leaflets below it, within
 *   the projected annulus: on the same raster, the depth below the plane of the atrial-most
 *   leaflet surface over each pixel centre (no dilation).
 * - BillowHeight [mm]: the highest leaflet node above the annulus, 0 if none is above. Heights
 *   here and in ProlapseHeight are taken as long-axis echo views take them (AnnulusHeight.h):
 *   in the slice through the node across the intercommissural line, above the chord joining
 *   the annulus's anterior and posterior hinges in that slice, so that neither the horns nor
 *   the low commissures of a saddle-shaped annulus read as billow or prolapse.
 * - FreeEdgeHeight [mm]*: the highest FREE_EDGE node above the annulus, on the same reference
 *   as BillowHeight (negative when the whole free edge lies below it): more than 2 mm is
 *   Carpentier's prolapse, the free edge overriding the orifice, where a leaflet body above the
 *   annulus with its edge below is billowing. Left out without a FREE_EDGE set.
 * - BillowVolume [mm3]: the volume between the annulus plane and the atrial-most leaflet surface
 *   where it lies above the plane, over the whole raster (also beyond the annulus outline).
 * - ProlapseHeightA1 … ProlapseHeightP3 [mm]*: the highest node of each Carpentier segment's
 *   leaflet elements above the annulus (negative when the segment lies wholly below it);
 *   clinical prolapse is more than 2 mm. Left out when the segment's set is absent or empty.
 *
 * **Bad input.** No rows (and a map of +infinity gaps, nothing coapted) when the thickness is not
 * a positive finite number or the model has no valid leaflet element; no rows when the model has
 * no ANNULUS set of at least 3 valid nodes. Elements with node ids out of range or non-finite
 * nodes are skipped, as are set members out of range.
 */
#ifndef MitralKit_ClosureMeasures_h
#define MitralKit_ClosureMeasures_h

#include "FEModel.h"
#include "ValveMeasures.h"

#include <vector>

namespace mitral
{
/// The coaptation tolerance when none is given, as a fraction of the leaflet thickness.
constexpr double DefaultCoaptationToleranceFraction = 0.1;
/// The default raster spacing of the projected measures (mm).
constexpr double DefaultClosureRasterSpacing = 0.1;
/// The raster's spacing grows so that it has at most this many pixels.
constexpr long MaximumClosurePixels = 4L << 20;

/// Per node contact state of a deformed model.
struct ClosureMap
{
  /// mm, per node: distance to the nearest opposing leaflet surface minus the thickness; <= 0
  /// touching; +infinity off the leaflets and where no opposing surface lies within
  /// SearchDistance.
  std::vector<double> ContactGap;
  /// Per node: 1 where ContactGap <= Tolerance (leaflet nodes only), else 0.
  std::vector<unsigned char> Coapted;
  double Thickness = 0.0;      ///< mm, as used
  double Tolerance = 0.0;      ///< mm, as used
  double SearchDistance = 0.0; ///< mm: 2 × Thickness + Tolerance
};

/// The tolerance MapContact uses for @p tolerance: itself when it is finite and >= 0, else
/// DefaultCoaptationToleranceFraction × @p thickness.
double CoaptationTolerance(double thickness, double tolerance);

/// The contact map of @p deformed for leaflets of @p thickness (mm); a negative or non-finite
/// @p tolerance (mm) selects the default.
ClosureMap MapContact(const FEModel& deformed, double thickness, double tolerance = -1.0);

/// The closure rows of @p deformed (see the file's documentation), its contact map computed
/// with MapContact(deformed, thickness, tolerance).
std::vector<ValveMeasure> MeasureClosure(const FEModel& deformed,
                                         double thickness,
                                         double tolerance = -1.0,
                                         double rasterSpacing = DefaultClosureRasterSpacing);

/// The closure rows of @p deformed from a contact map already computed for it (with its
/// thickness and tolerance), e.g. by a filter that also outputs the map. No rows when @p map
/// does not have one entry per node.
std::vector<ValveMeasure> MeasureClosure(const FEModel& deformed,
                                         const ClosureMap& map,
                                         double rasterSpacing = DefaultClosureRasterSpacing);
}

#endif
