// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPointCloudToLeaflet
 * @brief   Ordered TEE point cloud → structured mitral leaflet shell mesh by cubic splines.
 *
 * Input: the ordered diastolic cloud, C columns around the annulus × R points from annulus to
 * free edge (point c·R + r), as any vtkPointSet (e.g. CSV reader + Table To Points) or directly
 * as a vtkTable with x, y, z columns.
 *
 * Output: a vtkUnstructuredGrid of CircumferentialResolution × RadialResolution nodes, closed
 * around the annulus, with triangles (two per grid quad) or quads whose normals all point to the
 * ventricular side. Point arrays NSET_ANNULUS and NSET_FREE_EDGE; cell arrays ELSET_ANTERIOR,
 * ELSET_POSTERIOR, ELSET_A1 .. ELSET_P3, FiberDirection (circumferential) and
 * CrossFiberDirection (radial); field data ValveFrame (16 values, row-major 4 × 4, input →
 * valve coordinates), CommissureAngles (2, degrees in the valve frame, anterolateral first),
 * AnteriorArcDegrees, InferredColumns/InferredRows/ColumnJumpRatio (Auto column count only),
 * TraceResidual (mm), TraceNoise (mm), AnnulusPerimeter, FreeEdgePerimeter (mm),
 * LeafletArea (mm²), MinimumAngle (degrees) and MaximumAspectRatio.
 *
 * The surface is a tensor-product C² cubic spline interpolation (radial splines per column,
 * then periodic circumferential splines per row; chord-length parameters down the columns,
 * centripetal ones around the rows), optionally of a
 * smoothed cloud; the frame and commissures come from the data. See mitral::BuildLeaflet.
 */
#ifndef vtkPointCloudToLeaflet_h
#define vtkPointCloudToLeaflet_h

#include "MitralKitFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class MITRALKITFILTERS_EXPORT vtkPointCloudToLeaflet : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkPointCloudToLeaflet* New();
  vtkTypeMacro(vtkPointCloudToLeaflet, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ElementTypes
  {
    TRIANGLE = 0,
    QUAD = 1
  };

  /// CircumferentialPoints value asking for the column count to be read from the cloud's order.
  enum ColumnCounts
  {
    AUTO = 0
  };

  ///@{
  /// Number of columns C of the input cloud (points around the annulus); R = N / C. Default 0
  /// (AUTO): C and R are inferred from the order (the jump back to the annulus between columns,
  /// see mitral::InferCloudShape) and reported as field data InferredColumns, InferredRows and
  /// ColumnJumpRatio; an ambiguous order is an error naming the point count.
  vtkSetMacro(CircumferentialPoints, int);
  vtkGetMacro(CircumferentialPoints, int);
  ///@}

  ///@{
  /// Nodes around the annulus in the output mesh. Default 120.
  vtkSetMacro(CircumferentialResolution, int);
  vtkGetMacro(CircumferentialResolution, int);
  ///@}

  ///@{
  /// Node rows from annulus to free edge in the output mesh. Default 15.
  vtkSetMacro(RadialResolution, int);
  vtkGetMacro(RadialResolution, int);
  ///@}

  ///@{
  /// Element shape: TRIANGLE (default, two per grid quad) or QUAD. An out-of-range value is
  /// reported and ignored.
  void SetElementType(int type);
  vtkGetMacro(ElementType, int);
  void SetElementTypeToTriangle() { this->SetElementType(TRIANGLE); }
  void SetElementTypeToQuad() { this->SetElementType(QUAD); }
  ///@}

  ///@{
  /// Degrees of the annulus occupied by the anterior leaflet, centred on column 0, used when
  /// CommissureDetection is off or finds no commissure. Default 120.
  vtkSetMacro(AnteriorArc, double);
  vtkGetMacro(AnteriorArc, double);
  ///@}

  ///@{
  /// Locate both commissures from the data (the two deepest minima of the leaflet height around
  /// the annulus). Default on.
  vtkSetMacro(CommissureDetection, bool);
  vtkGetMacro(CommissureDetection, bool);
  vtkBooleanMacro(CommissureDetection, bool);
  ///@}

  ///@{
  /// Weight of the smoothing of the traced grid (dimensionless, ≥ 0). 0 (default) interpolates
  /// every traced point; 0.1–1 remove tracing noise and small folds.
  vtkSetMacro(Smoothing, double);
  vtkGetMacro(Smoothing, double);
  ///@}

  enum NodePlacements
  {
    GRADED = 0,
    TRACED_POINTS = 1
  };

  ///@{
  /// Where the nodes go: GRADED (default; even along each column, around the annulus in
  /// proportion to the local leaflet height, for element quality on any valve) or
  /// TRACED_POINTS (evenly in the cloud's index space: whole refinements keep every traced
  /// point as a node). An out-of-range value is reported and ignored.
  void SetNodePlacement(int placement);
  vtkGetMacro(NodePlacement, int);
  ///@}

protected:
  vtkPointCloudToLeaflet();
  ~vtkPointCloudToLeaflet() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int CircumferentialPoints = AUTO;
  int CircumferentialResolution = 120;
  int RadialResolution = 15;
  int ElementType = TRIANGLE;
  double AnteriorArc = 120.0;
  bool CommissureDetection = true;
  double Smoothing = 0.0;
  int NodePlacement = GRADED;

private:
  vtkPointCloudToLeaflet(const vtkPointCloudToLeaflet&) = delete;
  void operator=(const vtkPointCloudToLeaflet&) = delete;
};

#endif
