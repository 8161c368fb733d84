// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ClosureValidation.h
 * @brief Whether a model and options can be solved for closure: finite nodes,
 * consistent elements, leaflet elements, an ANNULUS set, sets naming existing
 * ids, sensible options and material constants, prescribed motions of one
 * finite displacement per node.
 */
#ifndef MitralKit_ClosureValidation_h
#define MitralKit_ClosureValidation_h

#include "ClosureSolver.h"

#include <string>

namespace mitral
{
/// Empty when @p model can be solved with @p options, else what is wrong with
/// it.
std::string ValidateClosureModel(const FEModel& model, const ClosureOptions& options);
} // namespace mitral

#endif
