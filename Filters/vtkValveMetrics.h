// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkValveMetrics
 * @brief   The measures a valve modeler reports, as a table (ParaView's spreadsheet view).
 *
 * Input: any mesh of the chain (leaflet, with chordae, resected). Output: a vtkTable with one
 * row per measure and the columns Measure, Value and Unit: annulus perimeter, anteroposterior and
 * commissural diameters, annular height, projected annulus area, free-edge perimeter, leaflet
 * areas (total, per leaflet, per segment A1-P3), chord count and min/mean/max length, cut-edge
 * lengths, node and element counts, minimum angle and maximum aspect ratio
 * (see mitral::MeasureValve); then the closure measures of the mesh as it stands
 * (mitral::MeasureClosure: CoaptationArea, CoaptationLength, CoaptationHeightMin/Mean/Max,
 * RegurgitantOrificeArea, tenting, billow and ProlapseHeightA1 ... P3), the same rows, from the
 * same code, as ValveClosure's table. On a CalculiX result, warp it by its Displacement first.
 */
#ifndef vtkValveMetrics_h
#define vtkValveMetrics_h

#include "MitralKitFiltersModule.h"
#include "vtkTableAlgorithm.h"

class MITRALKITFILTERS_EXPORT vtkValveMetrics : public vtkTableAlgorithm
{
public:
  static vtkValveMetrics* New();
  vtkTypeMacro(vtkValveMetrics, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Leaflet thickness (mm) for the closure measures: leaflets closer than it touch. > 0;
  /// default 0.51.
  vtkSetMacro(LeafletThickness, double);
  vtkGetMacro(LeafletThickness, double);

protected:
  vtkValveMetrics() = default;
  ~vtkValveMetrics() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double LeafletThickness = 0.51;

private:
  vtkValveMetrics(const vtkValveMetrics&) = delete;
  void operator=(const vtkValveMetrics&) = delete;
};

#endif
