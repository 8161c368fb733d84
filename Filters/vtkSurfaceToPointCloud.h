// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSurfaceToPointCloud
 * @brief   Segmented leaflet surface + annulus curve → the ordered C × R point cloud that
 *          vtkPointCloudToLeaflet meshes (the import path from 3D Slicer / SlicerHeart).
 *
 * Input port 0 (repeatable): the leaflet surface, any vtkPolyData with polygons or strips (as
 * ParaView reads .stl, .ply, .obj, .vtk, .vtp) or a vtkUnstructuredGrid (its outer surface is
 * used); several connections (e.g. the anterior and the posterior leaflet) form one surface.
 * Input port 1: the annulus, a vtkPointSet whose longest polyline (or, without lines, its
 * points in order) runs around the annulus, e.g. the output of vtkSlicerMarkupsReader. Both in
 * the same coordinates (LPS for files Slicer exports).
 *
 * Output: a vtkPolyData of CircumferentialPoints × RadialPoints points, one vertex each, in the
 * input coordinates and in the conventions' order: point c·R + r, r = 0 on the annulus,
 * r = R − 1 on the free edge, columns counter-clockwise seen from the atrium (the side of the
 * annulus plane away from the leaflets), column 0 in the middle of the anterior leaflet. Every
 * point lies on the surface; each column's points are evenly spaced by arc length.
 *
 * Rules (mitral::ComputeSurfaceColumns has the details):
 * - a column is the surface's cut by the plane through the valve axis (normal of the
 *   least-squares annulus plane, through the annulus centroid) and its annulus point, followed
 *   from the surface boundary next to the annulus;
 * - it ends at the first boundary edge (the free edge), at an edge shared by three or more
 *   triangles (where another leaflet's surface joins), or where the leaflets meet: the valley of
 *   the coaptation line in one closed-valve surface;
 * - in a closed valve the leaflet that covers the valve axis has its columns matched in order
 *   to the coaptation line between the commissures;
 * - column 0 is the middle of the arc of longest columns (the anterior leaflet is the taller).
 *
 * Errors (vtkErrorMacro, empty output): no annulus input or fewer than 3 annulus points, an
 * empty surface, a closed surface (no boundary), a curve that does not surround the surface or
 * along which a column finds no surface, non-finite coordinates, too few columns or rows.
 * Warnings (the output is still made): annulus points farther than AnnulusTolerance from the
 * surface boundary (with the distance), a surface lying in the annulus plane.
 */
#ifndef vtkSurfaceToPointCloud_h
#define vtkSurfaceToPointCloud_h

#include "MitralKitFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class MITRALKITFILTERS_EXPORT vtkSurfaceToPointCloud : public vtkPolyDataAlgorithm
{
public:
  static vtkSurfaceToPointCloud* New();
  vtkTypeMacro(vtkSurfaceToPointCloud, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Columns C of the output cloud (around the annulus). Default 36; at least 8.
  vtkSetMacro(CircumferentialPoints, int);
  vtkGetMacro(CircumferentialPoints, int);
  ///@}

  ///@{
  /// Points R of each column (annulus to free edge). Default 10; at least 4.
  vtkSetMacro(RadialPoints, int);
  vtkGetMacro(RadialPoints, int);
  ///@}

  ///@{
  /// Annulus points farther than this (mm) from the surface boundary are warned about. Default 2.
  vtkSetClampMacro(AnnulusTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(AnnulusTolerance, double);
  ///@}

  /// Connects the annulus curve (input port 1).
  void SetAnnulusConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetAnnulusData(vtkDataObject* data) { this->SetInputData(1, data); }

  /// Removes every surface connection (port 0) and keeps the annulus: what ParaView calls before
  /// it sets the surfaces again.
  void RemoveAllSurfaceInputs() { this->SetInputConnection(0, nullptr); }

protected:
  vtkSurfaceToPointCloud();
  ~vtkSurfaceToPointCloud() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int CircumferentialPoints = 36;
  int RadialPoints = 10;
  double AnnulusTolerance = 2.0;

private:
  vtkSurfaceToPointCloud(const vtkSurfaceToPointCloud&) = delete;
  void operator=(const vtkSurfaceToPointCloud&) = delete;
};

#endif
