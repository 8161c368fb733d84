// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MembraneElements.h
 * @brief The leaflets as constant-strain membrane elements (every Triangle one,
 * every Quad two): their reference fibre frames, internal forces, follower
 * pressure load and stiffness bounds, and the per-element stress and strain
 * reported (ClosureSolver.h has the formulas).
 */
#ifndef MitralKit_MembraneElements_h
#define MitralKit_MembraneElements_h

#include "FEModel.h"
#include "MembraneMaterial.h"
#include "NodalAssembly.h"

#include <string>
#include <vector>

namespace mitral::closure
{
/// One constant-strain triangle in its reference fibre frame.
struct Membrane
{
  int Node[3];
  double Inv[4];     ///< Dm⁻¹ row-major; F = [x1 − x0, x2 − x0] Dm⁻¹
  double Volume;     ///< h A0
  double Weight[3];  ///< h A0 |∇N_k| Σ_l |∇N_l|: the node's share of the
                     ///< stiffness bound
  double Area;       ///< A0
  double Wrinkle[2]; ///< last wrinkle direction (fibre frame), 0 when none
  int LawIndex;      ///< 0 anterior, 1 posterior
  int Element;       ///< the model's element it belongs to
};

/// The membranes of @p model's leaflet elements (thickness @p thickness): law 1
/// for POSTERIOR elements, 0 otherwise. A triangle two of whose corners the
/// prescribed motions bring onto one point (both @p held, @p target within 1e-6
/// of their distance) collapses: it carries nothing and counts in @p collapsed.
/// @p nodeArea (per node, zeroed by the caller) receives each node's share of
/// the reference area; a warning counts the elements without a fibre direction.
std::vector<Membrane> BuildMembranes(const FEModel& model,
                                     const std::vector<char>& held,
                                     const std::vector<Point3>& target,
                                     double thickness,
                                     std::vector<double>& nodeArea,
                                     int& collapsed,
                                     std::vector<std::string>& warnings);

/// Adds every membrane's internal force and the follower pressure (@p pressure,
/// MPa, on the ventricular face) at positions @p x to @p forces (and the
/// stiffness bounds when it asks);
/// @p normals receives each membrane's current unit normal. @p wrinkle < 0: no
/// tension field.
void AddMembraneForces(std::vector<Membrane>& membranes,
                       const std::vector<Law>& laws,
                       bool fung,
                       double wrinkle,
                       double pressure,
                       const std::vector<Point3>& x,
                       NodalForces& forces,
                       std::vector<Point3>& normals);

/// Per membrane corner (slot 3 t + k of membrane t): its force and stiffness
/// bound, Block + I × Isotropic.
struct MembraneSlotForces
{
  std::vector<Point3> Force;
  std::vector<Sym3> Block;
  std::vector<double> Isotropic;

  void Resize(std::size_t membranes)
  {
    this->Force.assign(3 * membranes, Point3::Zero());
    this->Block.assign(3 * membranes, Sym3());
    this->Isotropic.assign(3 * membranes, 0.0);
  }
};

/// AddMembraneForces (with bounds when @p bounds) for membranes [@p begin, @p end), each
/// into its own slots instead of its nodes: the nodes' sums in membrane order
/// are AddMembraneForces' to the last bit.
void MembraneSlots(std::vector<Membrane>& membranes,
                   const std::vector<Law>& laws,
                   bool fung,
                   double wrinkle,
                   double pressure,
                   const std::vector<Point3>& x,
                   int begin,
                   int end,
                   bool bounds,
                   MembraneSlotForces& slots,
                   std::vector<Point3>& normals);

/// Per model element (@p elements of them): the area-weighted mean over its
/// membranes of the largest principal Cauchy stress and Green–Lagrange strain
/// at @p x; 0 where no membrane.
void MembraneResults(const std::vector<Membrane>& membranes,
                     const std::vector<Law>& laws,
                     bool fung,
                     double wrinkle,
                     const std::vector<Point3>& x,
                     int elements,
                     std::vector<double>& stress,
                     std::vector<double>& strain);
} // namespace mitral::closure

#endif
