// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkScallopClefts
 * @brief   Cuts the indentations between the posterior scallops (P1 | P2 and P2 | P3) into the
 * leaflet mesh as slits from the free edge toward the annulus, so that P2 can flail on its own.
 *
 * Input: a leaflet mesh from vtkPointCloudToLeaflet, or a valve with chordae (before or after
 * vtkChordaeGenerator, any other repair), with the Carpentier sets ELSET_P1, ELSET_P2,
 * ELSET_P3 and NSET_FREE_EDGE. mitral::CutScallopClefts (ScallopClefts.h) says where each cleft
 * runs: along the boundary between the two scallops' elements, from the free edge to
 * CleftDepth of the leaflet's height there (in mesh edges). Every node on a cleft but its apex
 * gets a coincident copy, which P2's elements take; chordae keep the original nodes.
 *
 * Output: the cut mesh. The copies follow the input's nodes (the input's node ids are kept) and
 * carry their originals' point arrays; the point set NSET_CLEFT marks both sides of every cleft
 * and its apex. Cells and their arrays are unchanged apart from P2's node ids. Field data
 * CleftCount, CleftLength (mm, mean along the clefts), CleftDepth (the fraction) and
 * CleftNodeCount (copies added).
 *
 * Errors (vtkErrorMacro, empty output): an empty input, no NSET_FREE_EDGE, no element in one of
 * ELSET_P1 ... P3, a boundary that is not a line of mesh edges from the free edge.
 */
#ifndef vtkScallopClefts_h
#define vtkScallopClefts_h

#include "MitralKitFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class MITRALKITFILTERS_EXPORT vtkScallopClefts : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkScallopClefts* New();
  vtkTypeMacro(vtkScallopClefts, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Depth of each cleft, a fraction of the leaflet's height along it (0.05–0.95, default 0.5:
  /// the "half the depth of the adjacent leaflet" that defines a cleft-like indentation).
  vtkSetClampMacro(CleftDepth, double, 0.05, 0.95);
  vtkGetMacro(CleftDepth, double);
  ///@}

protected:
  vtkScallopClefts() = default;
  ~vtkScallopClefts() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double CleftDepth = 0.5;

private:
  vtkScallopClefts(const vtkScallopClefts&) = delete;
  void operator=(const vtkScallopClefts&) = delete;
};

#endif
