// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkResectionClip
 * @brief   Quadrangular or triangular leaflet resection with automatic suture pairing.
 *
 * Input: a leaflet mesh (with or without chordae). Output 0: the leaflet to be repaired;
 * output 1: the removed tissue (for display).
 *
 * Quadrangular: the tissue inside an oriented box (BoxCenter, BoxSize, BoxRotation in degrees
 * about the centre, ParaView's Z-X-Y order) is removed. Triangular: the tissue on the positive
 * side of both planes (the wedge between them) is removed. The cut goes through the elements,
 * so every new node lies on its cutting face or plane; a cut that passes within SnapTolerance
 * (a fraction of the crossed edge) of a node moves that node onto the face instead.
 *
 * The two sides of the cut become NSET_CUT_EDGE_1 (the clockwise side) and NSET_CUT_EDGE_2,
 * given the same node count and paired in order from the free edge. The point vector
 * SutureDisplacement moves each pair to its midpoint (zero elsewhere). Chordae whose group lost
 * a leaflet attachment are removed; every set is updated to what remains. Field data:
 * CutEdge1Length, CutEdge2Length, RemovedArea, SuturePairCount, MinimumAngle,
 * MaximumAspectRatio and the updated AnnulusPerimeter, FreeEdgePerimeter and LeafletArea.
 *
 * The algorithm is mitral::Resect (Core/Resection.h); this class converts the mesh and its sets,
 * reports what the core found and writes its result back as VTK data.
 */
#ifndef vtkResectionClip_h
#define vtkResectionClip_h

#include "MitralKitFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class MITRALKITFILTERS_EXPORT vtkResectionClip : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkResectionClip* New();
  vtkTypeMacro(vtkResectionClip, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Segments
  {
    CUSTOM = 0, ///< the box or planes as set
    SEGMENT_A1 = 1,
    SEGMENT_A2,
    SEGMENT_A3,
    SEGMENT_P1,
    SEGMENT_P2,
    SEGMENT_P3,
  };

  enum Techniques
  {
    QUADRANGULAR = 0,
    TRIANGULAR = 1
  };

  ///@{
  /// QUADRANGULAR (default, box) or TRIANGULAR (two planes). An out-of-range value is
  /// reported and ignored.
  void SetTechnique(int technique);
  vtkGetMacro(Technique, int);
  void SetTechniqueToQuadrangular() { this->SetTechnique(QUADRANGULAR); }
  void SetTechniqueToTriangular() { this->SetTechnique(TRIANGULAR); }
  ///@}

  ///@{
  /// The quadrangular resection box: centre (mm), edge lengths (mm), rotation (degrees).
  vtkSetVector3Macro(BoxCenter, double);
  vtkGetVector3Macro(BoxCenter, double);
  vtkSetVector3Macro(BoxSize, double);
  vtkGetVector3Macro(BoxSize, double);
  vtkSetVector3Macro(BoxRotation, double);
  vtkGetVector3Macro(BoxRotation, double);
  ///@}

  ///@{
  /// The triangular resection planes; tissue on the side the normals point to is removed.
  vtkSetVector3Macro(Plane1Origin, double);
  vtkGetVector3Macro(Plane1Origin, double);
  vtkSetVector3Macro(Plane1Normal, double);
  vtkGetVector3Macro(Plane1Normal, double);
  vtkSetVector3Macro(Plane2Origin, double);
  vtkGetVector3Macro(Plane2Origin, double);
  vtkSetVector3Macro(Plane2Normal, double);
  vtkGetVector3Macro(Plane2Normal, double);
  ///@}

  ///@{
  /// Segment preset: 0 (CUSTOM, default) cuts with the box or planes above; 1-6 (A1 ... P3)
  /// places the box (quadrangular) or wedge (triangular) on that Carpentier segment in the valve
  /// frame (mitral::PlaceSegmentResection), and the box and plane properties are not used. A
  /// preset removes tissue of its own leaflet only (mitral::MakeSegmentResectionRegion).
  /// Another value is reported and ignored.
  void SetSegment(int segment);
  vtkGetMacro(Segment, int);
  /// Width (mm) of a segment preset's strip or wedge base; 0 (default) = half the segment's
  /// annulus arc length. Must be >= 0.
  vtkSetMacro(SegmentWidth, double);
  vtkGetMacro(SegmentWidth, double);
  ///@}

  ///@{
  /// Fraction of an edge within which a cut snaps to the edge's node. Default 0.2.
  vtkSetClampMacro(SnapTolerance, double, 0.0, 0.49);
  vtkGetMacro(SnapTolerance, double);
  ///@}

protected:
  vtkResectionClip();
  ~vtkResectionClip() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Technique = QUADRANGULAR;
  double BoxCenter[3] = { -12.0, 0.0, -3.0 };
  double BoxSize[3] = { 12.0, 8.0, 30.0 };
  double BoxRotation[3] = { 0.0, 0.0, 0.0 };
  double Plane1Origin[3] = { 10.0, 0.0, -8.0 };
  double Plane1Normal[3] = { 0.153, -0.940, -0.306 };
  double Plane2Origin[3] = { 10.0, 0.0, -8.0 };
  double Plane2Normal[3] = { 0.153, 0.940, -0.306 };
  double SnapTolerance = 0.35;
  int Segment = 0;
  double SegmentWidth = 0.0;

private:
  vtkResectionClip(const vtkResectionClip&) = delete;
  void operator=(const vtkResectionClip&) = delete;
};

#endif
