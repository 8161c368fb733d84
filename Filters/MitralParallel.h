// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MitralParallel.h
 * @brief What a filter needs to know about ParaView's distributed pipeline.
 *
 * Under `mpirun pvbatch` a reader hands the whole valve to one rank and an empty piece to
 * the others; an empty piece is then normal, not a user error.
 */
#ifndef MitralParallel_h
#define MitralParallel_h

namespace mitral
{
struct FEModel;

/// True when the global controller runs more than one process.
bool RunsInParallel();

/// The first rank's model becomes the union of every rank's @p model piece, gathered as raw
/// bytes (mitral::PackModel); with one process nothing is copied. True on the first rank, which
/// then writes; false on the others. Every rank must call it.
bool GatherModelToFirstRank(FEModel& model);
}

#endif
