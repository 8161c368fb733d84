// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MitralDeckModel.h
 * @brief A VTK valve mesh as the plain mitral::FEModel the deck writer formats.
 */
#ifndef MitralDeckModel_h
#define MitralDeckModel_h

#include "FEModel.h"

#include <string>

class vtkPointSet;

namespace mitral
{
/// Fills @p model from @p mesh: copies its points, cells and types, ghost-cell flags, the
/// NSET_<NAME> and ELSET_<NAME> arrays, FiberDirection, CrossFiberDirection, the repair motions
/// (SutureDisplacement, StitchDisplacement, AnnulusDisplacement) and the field data the deck
/// reads into a DeckModelInput, and reads that with BuildDeckModel (DeckModelBuilder.h), which
/// holds every rule. Returns false with its message (naming the cell and its type, or the array)
/// when the mesh cannot be represented.
bool MakeDeckModel(vtkPointSet* mesh, FEModel& model, std::string* error);
}

#endif
