// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LeafletMaterial.h
 * @brief Constants derived from the leaflets' Fung law, shared by the deck writers and the
 * closure solver so that every consumer of DeckOptions derives them the same way.
 */
#ifndef MitralKit_LeafletMaterial_h
#define MitralKit_LeafletMaterial_h

#include "DeckOptions.h"

#include <algorithm>

namespace mitral
{
/// Yeoh constants W = C10 x + C20 x² + C30 x³, x = I1 − 3 (MPa).
struct YeohConstants
{
  double C10 = 0.0;
  double C20 = 0.0;
  double C30 = 0.0;
};

/// The isotropic Yeoh substitute of a Fung leaflet (see CalculixLeafletLaw::Yeoh): the first
/// three terms of C/2 (exp(K x / 12) − 1), K = A1 + A2 + 2 A3, i.e. C10 = C K / 24,
/// C20 = C K² / 576, C30 = C K³ / 20736.
inline YeohConstants YeohFromFung(const FungLeaflet& fung)
{
  const double k = fung.A1 + fung.A2 + 2.0 * fung.A3;
  return { fung.C * k / 24.0, fung.C * k * k / 576.0, fung.C * k * k * k / 20736.0 };
}

/// The shear constant b1212 the decks give a Fung leaflet, which has no shear data:
/// @p shearFraction (DeckOptions::FungShearFraction) × min(A1, A2). With it the in-plane
/// Q = A1 E11² + A2 E22² + 2 A3 E11 E22 + 2 b1212 E12² (b1212 summed over both index orders).
inline double FungShearConstant(const FungLeaflet& fung, double shearFraction)
{
  return shearFraction * std::min(fung.A1, fung.A2);
}
}

#endif
