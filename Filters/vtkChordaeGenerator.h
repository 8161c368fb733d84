// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkChordaeGenerator
 * @brief   Adds main and sub chordae tendineae, as truss (line) elements, to a leaflet mesh.
 *
 * Input: a leaflet mesh with the node set NSET_FREE_EDGE (from vtkPointCloudToLeaflet,
 * vtkResectionClip or any later filter). Chordae already in the input (ELSET_CHORDAE_MAIN /
 * ELSET_CHORDAE_SUB, with their own nodes) are replaced, so applying the filter twice equals once.
 *
 * Output: one vtkUnstructuredGrid with the leaflet and the chordae, nodes shared: a main chord
 * starts on the leaflet's own free-edge node and every main chord of a muscle ends on that
 * muscle's single tip node. New sets ELSET_CHORDAE_MAIN, ELSET_CHORDAE_SUB, NSET_PAPILLARY_1,
 * NSET_PAPILLARY_2; every other set passes through (zero on the new nodes and elements). Field
 * data: ChordCount, MainChordCount, SubChordCount, ChordLengthMin/Mean/Max and
 * MainChordLengthMin/Max (mm), PapillaryTip1/2 (the positions used).
 *
 * The work is mitral::AddChordae (ChordaeBuilder.h): this filter hands it the mesh and its sets
 * and turns its result back into VTK data. Topology: see mitral::BuildChordae. With
 * AutoPlacePapillaryMuscles on (the default) the tips come from mitral::EstimatePapillaryTips;
 * off, they are PapillaryMuscle1/2.
 */
#ifndef vtkChordaeGenerator_h
#define vtkChordaeGenerator_h

#include "MitralKitFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class MITRALKITFILTERS_EXPORT vtkChordaeGenerator : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkChordaeGenerator* New();
  vtkTypeMacro(vtkChordaeGenerator, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Tip of papillary muscle 1 (anterolateral, +θ side) and 2 (posteromedial), mm. Used only
  /// while AutoPlacePapillaryMuscles is off; setting them leaves AutoPlacePapillaryMuscles as
  /// it is (turn it off to use them).
  vtkSetVector3Macro(PapillaryMuscle1, double);
  vtkGetVector3Macro(PapillaryMuscle1, double);
  vtkSetVector3Macro(PapillaryMuscle2, double);
  vtkGetVector3Macro(PapillaryMuscle2, double);
  ///@}

  ///@{
  /// Estimate both tips from the valve geometry instead of using PapillaryMuscle1/2. Default on;
  /// only this property switches between the estimated and the set tips.
  vtkSetMacro(AutoPlacePapillaryMuscles, bool);
  vtkGetMacro(AutoPlacePapillaryMuscles, bool);
  vtkBooleanMacro(AutoPlacePapillaryMuscles, bool);
  ///@}

  ///@{
  /// Consecutive free-edge nodes served by one main chord (the others get sub chordae). Default 5.
  vtkSetMacro(MainChordGroupSize, int);
  vtkGetMacro(MainChordGroupSize, int);
  ///@}

  ///@{
  /// Truss elements per chord, all of equal length. Default 6.
  vtkSetMacro(ElementsPerChord, int);
  vtkGetMacro(ElementsPerChord, int);
  ///@}

  ///@{
  /// Where sub chordae leave the main chord, as a fraction of its length from the leaflet; the
  /// branch is the main chord's node nearest to it. Default 0.5.
  vtkSetMacro(BranchFraction, double);
  vtkGetMacro(BranchFraction, double);
  ///@}

protected:
  vtkChordaeGenerator();
  ~vtkChordaeGenerator() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double PapillaryMuscle1[3] = { 0.0, 0.0, 0.0 };
  double PapillaryMuscle2[3] = { 0.0, 0.0, 0.0 };
  bool AutoPlacePapillaryMuscles = true;
  int MainChordGroupSize = 5;
  int ElementsPerChord = 6;
  double BranchFraction = 0.5;

private:
  vtkChordaeGenerator(const vtkChordaeGenerator&) = delete;
  void operator=(const vtkChordaeGenerator&) = delete;
};

#endif
