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

/// The transvalvular pressure on the leaflets' ventricular faces (ClosureSolver.h, Pressure).
struct PressureLoad
{
  double Pressure = 0.0; ///< MPa
  /// Tissue above the annulus plane whose ventricular face looks toward the atrium (an everted,
  /// flail scallop) has atrial blood on both faces and carries a smaller share (Share); false:
  /// every triangle carries the whole pressure.
  bool UnloadAtrialFacing = false;
  Point3 Atrial = Point3::UnitZ(); ///< unit normal of the annulus plane, toward the atrium
  Point3 Origin = Point3::Zero();  ///< a point of the annulus plane
  double Band = 0.0;               ///< height above the plane (mm) over which the unloading sets in
  /// Per membrane, how far the unloading applies to it (0–1, EversibleWeights); null: fully.
  const std::vector<double>* Eversible = nullptr;

  PressureLoad(double pressure = 0.0) // NOLINT: a bare pressure loads every face
    : Pressure(pressure)
  {
  }
  /// The share of the pressure on a triangle with centre @p centre and area vector @p area
  /// (any positive length, along the ventricular normal) and weight @p eversible:
  /// 1 − eversible · s((c − c₀) / (1 − c₀)) · s(height / Band), s the smoothstep on [0, 1],
  /// c₀ = AtrialFacingOnset,
  /// c = n · Atrial the facing of its ventricular normal n, height its centre's above the
  /// plane; 1 when UnloadAtrialFacing is off.
  double Share(const Point3& centre, const Point3& area, double eversible = 1.0) const;
};

/// The facing n · Atrial beyond which a ventricular face above the annulus plane starts to shed
/// the pressure: it looks more than 17° above the plane. It sheds all of it looking straight up.
constexpr double AtrialFacingOnset = 0.3;

/// Per membrane, the weight of the unloading (PressureLoad::Eversible): s((σ − 1/4) / (1/4)),
/// σ the mean over its corners of d_a / (d_a + d_f), d_a and d_f a node's distances along the
/// mesh edges at @p x from the nearest @p annulus and @p freeEdge node (without free-edge
/// nodes, d_a over the largest d_a). So the quarter of the leaflet next to the annulus keeps
/// its pressure, the free half may evert.
std::vector<double> EversibleWeights(const std::vector<Membrane>& membranes,
                                     const std::vector<Point3>& x,
                                     const std::vector<int>& annulus,
                                     const std::vector<int>& freeEdge);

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

/// Adds every membrane's internal force and the follower pressure (@p load, on the
/// ventricular face) at positions @p x to @p forces (and the
/// stiffness bounds when it asks);
/// @p normals receives each membrane's current unit normal. @p wrinkle < 0: no
/// tension field.
void AddMembraneForces(std::vector<Membrane>& membranes,
                       const std::vector<Law>& laws,
                       bool fung,
                       double wrinkle,
                       const PressureLoad& load,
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
                   const PressureLoad& load,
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
