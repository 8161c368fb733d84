// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ModelPacking.h
 * @brief An FEModel as a flat byte buffer, and the union of model pieces, so that the pieces of
 * a distributed mesh can be gathered to one rank as raw bytes (no text round trip).
 */
#ifndef MitralKit_ModelPacking_h
#define MitralKit_ModelPacking_h

#include "FEModel.h"

#include <vector>

namespace mitral
{
/// Every field of @p model, in native byte order (the ranks of one job share it).
std::vector<char> PackModel(const FEModel& model);

/// Reads a buffer written by PackModel; false when it is truncated or inconsistent.
bool UnpackModel(const char* data, std::size_t size, FEModel& model);

/// Appends @p piece to @p model: its nodes after the model's (ids shifted), its elements after
/// the model's, sets of the same name merged, per-element axes and per-node suture motion
/// filled with zeros where one side has none. The landmarks are the first piece's that has them.
void AppendModel(FEModel& model, const FEModel& piece);
}

#endif
