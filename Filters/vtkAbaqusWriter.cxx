// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAbaqusWriter.h"

#include "AbaqusDeck.h"
#include "DeckOptions.h"
#include "MitralDeckModel.h"
#include "MitralParallel.h"

#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>

vtkStandardNewMacro(vtkAbaqusWriter);

vtkAbaqusWriter::vtkAbaqusWriter()
  : Options(new mitral::DeckOptions)
{
  this->Options->ToolVersion = MITRALKIT_VERSION;
}

vtkAbaqusWriter::~vtkAbaqusWriter()
{
  this->SetFileName(nullptr);
}

int vtkAbaqusWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

// Each setter updates the options and marks the writer modified.
#define MITRAL_OPTION_SETTER(Name, Type, Member)                                                   \
  void vtkAbaqusWriter::Set##Name(Type value)                                                      \
  {                                                                                                \
    this->Options->Member = value;                                                                 \
    this->Modified();                                                                              \
  }

// The enumerated properties take only their listed values; another is an error naming it, and
// the property keeps its value.
void vtkAbaqusWriter::SetDialect(int dialect)
{
  if (dialect != ABAQUS && dialect != CALCULIX)
  {
    vtkErrorMacro(<< "Dialect " << dialect << " is not one of 0 (Abaqus) and 1 (CalculiX); it stays "
                  << this->GetDialect() << ".");
    return;
  }
  this->Options->Dialect =
    dialect == CALCULIX ? mitral::DeckDialect::CalculiX : mitral::DeckDialect::Abaqus;
  this->Modified();
}

int vtkAbaqusWriter::GetDialect()
{
  return this->Options->Dialect == mitral::DeckDialect::CalculiX ? CALCULIX : ABAQUS;
}

MITRAL_OPTION_SETTER(LeafletThickness, double, LeafletThickness)
MITRAL_OPTION_SETTER(Density, double, Density)
MITRAL_OPTION_SETTER(FungShearFraction, double, FungShearFraction)
MITRAL_OPTION_SETTER(FungOutOfPlaneFraction, double, FungOutOfPlaneFraction)
MITRAL_OPTION_SETTER(BulkToShearRatio, double, BulkToShearRatio)
MITRAL_OPTION_SETTER(ShellSectionPoints, int, ShellSectionPoints)
MITRAL_OPTION_SETTER(MassDampingAlpha, double, MassDampingAlpha)
MITRAL_OPTION_SETTER(FrictionCoefficient, double, FrictionCoefficient)
MITRAL_OPTION_SETTER(SutureStepTime, double, SutureStepTime)
MITRAL_OPTION_SETTER(CycleStepTime, double, CycleStepTime)
MITRAL_OPTION_SETTER(OutputIntervals, int, OutputIntervals)
MITRAL_OPTION_SETTER(CalculixPressureFraction, double, CalculixPressureFraction)
MITRAL_OPTION_SETTER(CalculixLeafletSpring, double, CalculixLeafletSpring)
MITRAL_OPTION_SETTER(CalculixMassDamping, double, CalculixMassDamping)
#undef MITRAL_OPTION_SETTER

double vtkAbaqusWriter::GetLeafletThickness()
{
  return this->Options->LeafletThickness;
}

double vtkAbaqusWriter::GetDensity()
{
  return this->Options->Density;
}

void vtkAbaqusWriter::SetAnteriorFung(double c, double a1, double a2, double a3)
{
  this->Options->AnteriorFung = { c, a1, a2, a3 };
  this->Modified();
}

void vtkAbaqusWriter::SetPosteriorFung(double c, double a1, double a2, double a3)
{
  this->Options->PosteriorFung = { c, a1, a2, a3 };
  this->Modified();
}

void vtkAbaqusWriter::SetMainChordae(double modulus, double poisson, double area)
{
  this->Options->MainChordae = { modulus, poisson, area };
  this->Modified();
}

void vtkAbaqusWriter::SetSubChordae(double modulus, double poisson, double area)
{
  this->Options->SubChordae = { modulus, poisson, area };
  this->Modified();
}

void vtkAbaqusWriter::SetPeakSystolicPressure(double mmHg)
{
  this->Options->PeakSystolicPressure = mmHg * mitral::MegapascalPerMmHg;
  this->Modified();
}

void vtkAbaqusWriter::SetNumberOfPressurePoints(int count)
{
  this->Options->PressureCurve.resize(static_cast<std::size_t>(std::max(count, 0)));
  this->Modified();
}

void vtkAbaqusWriter::SetPressurePoint(int index, double time, double fraction)
{
  if (index >= 0 && static_cast<std::size_t>(index) >= this->Options->PressureCurve.size())
  {
    this->Options->PressureCurve.resize(static_cast<std::size_t>(index) + 1);
  }
  if (index >= 0)
  {
    this->Options->PressureCurve[static_cast<std::size_t>(index)] = { time, fraction };
    this->Modified();
  }
}

void vtkAbaqusWriter::SetBoundaryFixity(int fixity)
{
  if (fixity != 0 && fixity != 1)
  {
    vtkErrorMacro(<< "BoundaryFixity " << fixity
                  << " is not one of 0 (Pinned) and 1 (Encastre); it stays "
                  << (this->Options->Fixity == mitral::BoundaryFixity::Encastre ? 1 : 0) << ".");
    return;
  }
  this->Options->Fixity =
    fixity == 1 ? mitral::BoundaryFixity::Encastre : mitral::BoundaryFixity::Pinned;
  this->Modified();
}

void vtkAbaqusWriter::SetStepProcedure(int procedure)
{
  if (procedure != 0 && procedure != 1)
  {
    vtkErrorMacro(<< "StepProcedure " << procedure
                  << " is not one of 0 (Explicit) and 1 (Implicit); it stays "
                  << (this->Options->Procedure == mitral::StepProcedure::Implicit ? 1 : 0) << ".");
    return;
  }
  this->Options->Procedure =
    procedure == 1 ? mitral::StepProcedure::Implicit : mitral::StepProcedure::ExplicitDynamic;
  this->Modified();
}

void vtkAbaqusWriter::SetImplicitIncrements(double initial, double minimum, double maximum)
{
  this->Options->ImplicitInitialIncrement = initial;
  this->Options->ImplicitMinimumIncrement = minimum;
  this->Options->ImplicitMaximumIncrement = maximum;
  this->Modified();
}

void vtkAbaqusWriter::SetCalculixLeafletLaw(int law)
{
  if (law != 0 && law != 1)
  {
    vtkErrorMacro(<< "CalculixLeafletLaw " << law
                  << " is not one of 0 (NeoHooke) and 1 (Yeoh); it stays "
                  << (this->Options->CalculixLaw == mitral::CalculixLeafletLaw::NeoHooke ? 0 : 1)
                  << ".");
    return;
  }
  this->Options->CalculixLaw =
    law == 0 ? mitral::CalculixLeafletLaw::NeoHooke : mitral::CalculixLeafletLaw::Yeoh;
  this->Modified();
}

void vtkAbaqusWriter::SetCalculixChordae(int chordae)
{
  if (chordae != 0 && chordae != 1)
  {
    vtkErrorMacro(<< "CalculixChordae " << chordae
                  << " is not one of 0 (Beams) and 1 (Cables); it stays "
                  << (this->Options->CalculixChordaeCables ? 1 : 0) << ".");
    return;
  }
  this->Options->CalculixChordaeCables = chordae == 1;
  this->Modified();
}

void vtkAbaqusWriter::SetCalculixProcedure(int procedure)
{
  using P = mitral::CalculixStepProcedure;
  if (procedure < 0 || procedure > 2)
  {
    vtkErrorMacro(<< "CalculixProcedure " << procedure
                  << " is not one of 0 (Automatic), 1 (Static) and 2 (DampedDynamic); it stays "
                  << static_cast<int>(this->Options->CalculixProcedure) << ".");
    return;
  }
  const P chosen[] = { P::Automatic, P::Static, P::DampedDynamic };
  this->Options->CalculixProcedure = chosen[procedure];
  this->Modified();
}

vtkTypeBool vtkAbaqusWriter::ProcessRequest(vtkInformation* request,
                                            vtkInformationVector** inputVector,
                                            vtkInformationVector* outputVector)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (this->GatherPieces &&
      request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()) && controller &&
      controller->GetNumberOfProcesses() > 1)
  {
    vtkInformation* in = inputVector[0]->GetInformationObject(0);
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(),
            controller->GetLocalProcessId());
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(),
            controller->GetNumberOfProcesses());
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    return 1;
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

void vtkAbaqusWriter::WriteData()
{
  // Every rank turns its piece into a model; in parallel the pieces are gathered to the first
  // rank as raw bytes, which writes the deck. With one process nothing is copied.
  auto* mesh = vtkPointSet::SafeDownCast(this->GetInput());
  mitral::FEModel model;
  std::string error;
  if (mesh && mesh->GetNumberOfCells() > 0 && !mitral::MakeDeckModel(mesh, model, &error))
  {
    model = mitral::FEModel(); // nothing of a piece that cannot be represented
  }
  if (this->GatherPieces && !mitral::GatherModelToFirstRank(model))
  {
    return; // not the writing rank
  }
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No FileName is set for the deck.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  if (model.GetNumberOfElements() == 0)
  {
    error = !error.empty() ? error : "the input has no elements";
  }
  else
  {
    this->UpdateProgress(0.3);
    if (mitral::WriteDeckFile(model, *this->Options, this->FileName, &error))
    {
      this->UpdateProgress(1.0);
      return;
    }
  }
  vtkErrorMacro(<< "Cannot write the deck " << this->FileName << ": " << error);
  this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
}

void vtkAbaqusWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const mitral::DeckOptions& o = *this->Options;
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "GatherPieces: " << (this->GatherPieces ? "on" : "off") << "\n";
  os << indent << "Dialect: " << (this->GetDialect() == CALCULIX ? "CalculiX" : "Abaqus") << "\n";
  os << indent << "LeafletThickness: " << o.LeafletThickness << " mm\n";
  os << indent << "Density: " << o.Density << " t/mm3\n";
  os << indent << "AnteriorFung: " << o.AnteriorFung.C << " " << o.AnteriorFung.A1 << " "
     << o.AnteriorFung.A2 << " " << o.AnteriorFung.A3 << "\n";
  os << indent << "PosteriorFung: " << o.PosteriorFung.C << " " << o.PosteriorFung.A1 << " "
     << o.PosteriorFung.A2 << " " << o.PosteriorFung.A3 << "\n";
  os << indent << "FungShearFraction: " << o.FungShearFraction << "\n";
  os << indent << "FungOutOfPlaneFraction: " << o.FungOutOfPlaneFraction << "\n";
  os << indent << "BulkToShearRatio: " << o.BulkToShearRatio << "\n";
  os << indent << "ShellSectionPoints: " << o.ShellSectionPoints << "\n";
  os << indent << "MainChordae: " << o.MainChordae.YoungsModulus << " "
     << o.MainChordae.PoissonRatio << " " << o.MainChordae.Area << "\n";
  os << indent << "SubChordae: " << o.SubChordae.YoungsModulus << " " << o.SubChordae.PoissonRatio
     << " " << o.SubChordae.Area << "\n";
  os << indent << "MassDampingAlpha: " << o.MassDampingAlpha << " 1/s\n";
  os << indent << "PeakSystolicPressure: " << o.PeakSystolicPressure / mitral::MegapascalPerMmHg
     << " mmHg (" << o.PeakSystolicPressure << " MPa)\n";
  os << indent << "PressureCurve (" << o.PressureCurve.size() << " points, time s, fraction):";
  for (const mitral::PressurePoint& p : o.PressureCurve)
  {
    os << " (" << p.Time << ", " << p.Fraction << ")";
  }
  os << "\n";
  os << indent
     << "BoundaryFixity: " << (o.Fixity == mitral::BoundaryFixity::Encastre ? "Encastre" : "Pinned")
     << "\n";
  os << indent << "FrictionCoefficient: " << o.FrictionCoefficient << "\n";
  os << indent << "StepProcedure: "
     << (o.Procedure == mitral::StepProcedure::Implicit ? "Implicit" : "Explicit") << "\n";
  os << indent << "SutureStepTime: " << o.SutureStepTime << " s\n";
  os << indent << "CycleStepTime: " << o.CycleStepTime << " s\n";
  os << indent << "ImplicitIncrements: " << o.ImplicitInitialIncrement << " "
     << o.ImplicitMinimumIncrement << " " << o.ImplicitMaximumIncrement << " s\n";
  os << indent << "OutputIntervals: " << o.OutputIntervals << "\n";
  os << indent << "CalculixLeafletLaw: "
     << (o.CalculixLaw == mitral::CalculixLeafletLaw::NeoHooke ? "NeoHooke" : "Yeoh") << "\n";
  os << indent << "CalculixPressureFraction: " << o.CalculixPressureFraction << "\n";
  os << indent << "CalculixLeafletSpring: " << o.CalculixLeafletSpring << " N/mm\n";
  os << indent << "CalculixChordae: " << (o.CalculixChordaeCables ? "Cables" : "Beams") << "\n";
  const char* const procedures[] = { "Automatic", "Static", "DampedDynamic" };
  os << indent << "CalculixProcedure: " << procedures[static_cast<int>(o.CalculixProcedure)]
     << "\n";
  os << indent << "CalculixMassDamping: " << o.CalculixMassDamping << " /s\n";
}
