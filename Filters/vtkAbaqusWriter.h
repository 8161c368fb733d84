// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkAbaqusWriter
 * @brief   Writes a valve mesh as a complete, runnable Abaqus or CalculiX input deck (.inp).
 *
 * Input: a vtkUnstructuredGrid (or any point set) of leaflet shells (triangles, quads) and
 * chordae (lines), with the NSET_ / ELSET_ set arrays, FiberDirection / CrossFiberDirection and,
 * after a resection, SutureDisplacement. Every set becomes *NSET / *ELSET; materials, loads,
 * boundary conditions, contact and steps come from the properties below (defaults and their
 * sources: mitral::DeckOptions). The file is written atomically: a failed write leaves no
 * partial deck and never damages an existing file.
 */
#ifndef vtkAbaqusWriter_h
#define vtkAbaqusWriter_h

#include "MitralKitFiltersModule.h"
#include "vtkWriter.h"

#include <memory>

namespace mitral
{
struct DeckOptions;
}

class MITRALKITFILTERS_EXPORT vtkAbaqusWriter : public vtkWriter
{
public:
  static vtkAbaqusWriter* New();
  vtkTypeMacro(vtkAbaqusWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Dialects
  {
    ABAQUS = 0,
    CALCULIX = 1
  };

  ///@{
  /// The deck file (.inp).
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// ABAQUS (default: Fung leaflets, general contact, dynamic steps) or CALCULIX (isotropic
  /// substitute, static steps, chordae as beams). Another value is reported and ignored.
  void SetDialect(int dialect);
  int GetDialect();
  ///@}

  ///@{
  /// Leaflet shell thickness (mm), density of leaflets and chordae (t/mm³).
  void SetLeafletThickness(double value);
  double GetLeafletThickness();
  void SetDensity(double value);
  double GetDensity();
  ///@}

  ///@{
  /// Fung law W = C/2 (e^Q - 1), Q = A1 E11² + A2 E22² + 2 A3 E11 E22 per leaflet (C in MPa).
  void SetAnteriorFung(double c, double a1, double a2, double a3);
  void SetPosteriorFung(double c, double a1, double a2, double a3);
  void SetFungShearFraction(double value);
  void SetFungOutOfPlaneFraction(double value);
  void SetBulkToShearRatio(double value);
  void SetShellSectionPoints(int value);
  ///@}

  ///@{
  /// Chordae: Young's modulus (MPa), Poisson's ratio and cross-section area (mm²).
  void SetMainChordae(double modulus, double poisson, double area);
  void SetSubChordae(double modulus, double poisson, double area);
  ///@}

  ///@{
  /// Loads and supports: mass-proportional damping alpha (1/s), peak systolic transvalvular
  /// pressure (mmHg), the pressure curve (time s, fraction of the peak), fixity of ANNULUS and
  /// PAPILLARY_* (0 pinned, 1 encastre; another value is reported and ignored) and the leaflet
  /// friction coefficient.
  void SetMassDampingAlpha(double value);
  void SetPeakSystolicPressure(double mmHg);
  void SetNumberOfPressurePoints(int count);
  void SetPressurePoint(int index, double time, double fraction);
  void SetBoundaryFixity(int fixity);
  void SetFrictionCoefficient(double value);
  ///@}

  ///@{
  /// Steps: 0 explicit dynamic, 1 implicit (another value is reported and ignored); suture and
  /// cycle durations (s), implicit increments (s) and the number of field-output intervals.
  void SetStepProcedure(int procedure);
  void SetSutureStepTime(double value);
  void SetCycleStepTime(double value);
  void SetImplicitIncrements(double initial, double minimum, double maximum);
  void SetOutputIntervals(int value);
  ///@}

  ///@{
  /// CalculiX substitutes: leaflet law (0 neo-Hooke, 1 Yeoh; another value is reported and
  /// ignored), the fraction of the peak pressure the static step reaches, and the grounded
  /// leaflet spring (N/mm); the chordae (0 B31 beams, 1 tension-only SPRINGA cables, as
  /// ValveClosure models them; another value is reported and ignored); the steps (0
  /// Automatic: damped dynamic with a ring, static otherwise; 1 Static; 2 DampedDynamic) and
  /// the damped dynamic steps' mass-proportional damping (1/s).
  void SetCalculixLeafletLaw(int law);
  void SetCalculixPressureFraction(double value);
  void SetCalculixLeafletSpring(double value);
  void SetCalculixChordae(int chordae);
  void SetCalculixProcedure(int procedure);
  void SetCalculixMassDamping(double value);
  ///@}

  /// The options the next write uses.
  const mitral::DeckOptions& GetDeckOptions() const { return *this->Options; }

  ///@{
  /// Off (default): this writer writes the input it is given, on whatever rank it runs (e.g.
  /// one deck per case of a cohort spread over ranks). On (the ParaView proxy's setting): in a
  /// parallel run every rank asks for its piece and the pieces are gathered to the first rank,
  /// which writes one deck; every rank must then write together.
  vtkSetMacro(GatherPieces, bool);
  vtkGetMacro(GatherPieces, bool);
  vtkBooleanMacro(GatherPieces, bool);
  ///@}

protected:
  vtkAbaqusWriter();
  ~vtkAbaqusWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  /// In parallel, asks the input for this rank's piece, so that the pieces gathered to the first
  /// rank make up the mesh once.
  vtkTypeBool ProcessRequest(vtkInformation* request,
                             vtkInformationVector** inputVector,
                             vtkInformationVector* outputVector) override;
  void WriteData() override;

  bool GatherPieces = false;

  char* FileName = nullptr;
  std::unique_ptr<mitral::DeckOptions> Options;

private:
  vtkAbaqusWriter(const vtkAbaqusWriter&) = delete;
  void operator=(const vtkAbaqusWriter&) = delete;
};

#endif
