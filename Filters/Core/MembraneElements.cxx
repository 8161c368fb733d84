// SPDX-License-Identifier: BSD-3-Clause
// Constant-strain membrane elements: reference fibre frames, forces, bounds and
// results.
#include "MembraneElements.h"

#include "ShellTopology.h"

#include <algorithm>
#include <cmath>

namespace mitral::closure
{
std::vector<Membrane> BuildMembranes(const FEModel& m,
                                     const std::vector<char>& held,
                                     const std::vector<Point3>& target,
                                     double thickness,
                                     std::vector<double>& nodeArea,
                                     int& collapsed,
                                     std::vector<std::string>& warnings)
{
  std::vector<Membrane> membranes;
  std::vector<char> posterior(m.GetNumberOfElements(), 0);
  if (const std::vector<int>* set = FEModel::FindSet(m.ElementSets, "POSTERIOR"))
  {
    for (int e : *set)
    {
      posterior[e] = 1;
    }
  }
  const double h = thickness;
  int withoutFibre = 0;
  // Two corners that the prescribed motions bring onto one point (a sutured
  // pair in one element, e.g. at the apex of a resection) collapse the
  // triangle: it carries nothing.
  auto joined = [&](int i, int j)
  {
    return held[i] && held[j] &&
           (target[i] - target[j]).norm() <= 1e-6 * (m.Nodes[i] - m.Nodes[j]).norm();
  };
  for (int e = 0; e < m.GetNumberOfElements(); ++e)
  {
    if (!IsLeafletKind(m.Kinds[e]))
    {
      continue;
    }
    const int* c = &m.Connectivity[m.Offsets[e]];
    const bool quad = m.Kinds[e] == ElementKind::Quad;
    bool fibreMissing = false;
    for (int part = 0; part < (quad ? 2 : 1); ++part)
    {
      Membrane mem;
      mem.Node[0] = c[0];
      mem.Node[1] = c[1 + part];
      mem.Node[2] = c[2 + part];
      if (joined(mem.Node[0], mem.Node[1]) || joined(mem.Node[1], mem.Node[2]) ||
          joined(mem.Node[2], mem.Node[0]))
      {
        ++collapsed;
        continue;
      }
      const Point3& p0 = m.Nodes[mem.Node[0]];
      const Point3 d1 = m.Nodes[mem.Node[1]] - p0, d2 = m.Nodes[mem.Node[2]] - p0;
      const Point3 normal = d1.cross(d2).normalized();
      Point3 a1 = Point3::Zero();
      if (static_cast<int>(m.FiberDirection.size()) > e)
      {
        const Point3& f = m.FiberDirection[e];
        a1 = f - f.dot(normal) * normal;
        if (!Finite(a1) || a1.norm() <= 1e-6 * std::max(f.norm(), 1e-300))
        {
          a1.setZero();
        }
      }
      if (a1.squaredNorm() == 0.0)
      {
        fibreMissing = true;
        a1 = d1;
      }
      a1.normalize();
      Point3 a2 = Point3::Zero();
      if (static_cast<int>(m.CrossFiberDirection.size()) > e)
      {
        const Point3& f = m.CrossFiberDirection[e];
        a2 = f - f.dot(normal) * normal - f.dot(a1) * a1;
        if (!Finite(a2) || a2.norm() <= 1e-6 * std::max(f.norm(), 1e-300))
        {
          a2.setZero();
        }
      }
      if (a2.squaredNorm() == 0.0)
      {
        a2 = normal.cross(a1);
      }
      a2.normalize();
      const double p1x = d1.dot(a1), p1y = d1.dot(a2), p2x = d2.dot(a1), p2y = d2.dot(a2);
      const double det = p1x * p2y - p2x * p1y;
      mem.Inv[0] = p2y / det;
      mem.Inv[1] = -p2x / det;
      mem.Inv[2] = -p1y / det;
      mem.Inv[3] = p1x / det;
      mem.Area = 0.5 * std::fabs(det);
      mem.Volume = h * mem.Area;
      const double g1 = std::hypot(mem.Inv[0], mem.Inv[1]);
      const double g2 = std::hypot(mem.Inv[2], mem.Inv[3]);
      const double g0 = std::hypot(mem.Inv[0] + mem.Inv[2], mem.Inv[1] + mem.Inv[3]);
      const double sum = g0 + g1 + g2;
      mem.Weight[0] = mem.Volume * g0 * sum;
      mem.Weight[1] = mem.Volume * g1 * sum;
      mem.Weight[2] = mem.Volume * g2 * sum;
      mem.LawIndex = posterior[e] ? 1 : 0;
      mem.Wrinkle[0] = mem.Wrinkle[1] = 0.0;
      mem.Element = e;
      for (int k = 0; k < 3; ++k)
      {
        nodeArea[mem.Node[k]] += mem.Area / 3.0;
      }
      membranes.push_back(mem);
    }
    withoutFibre += fibreMissing ? 1 : 0;
  }
  if (withoutFibre > 0)
  {
    warnings.push_back(std::to_string(withoutFibre) +
                       " leaflet elements have no fibre direction: their first edge is used");
  }
  return membranes;
}

namespace
{
/// The material part of a membrane's stiffness, majorised corner by corner: the
/// energy V W(x) has the stiffness V Gᵀ H G, G = [G₀ G₁ G₂] the strain's
/// gradient (x = (E11, E22, E12), δE11 = a_k f₀·δu_k, δE22 = b_k f₁·δu_k, δE12 =
/// ½ (b_k f₀ + a_k f₁)·δu_k, a_k and b_k the corner's shape gradients along the
/// fibre frame, g_k = |(a_k, b_k)|). By Cauchy–Schwarz, |Σ G_k u_k|²_H ≤ (Σ g_l)
/// Σ |G_k u_k|²_H / g_k, so the blocks V (Σ g_l / g_k) G_kᵀ H G_k = Weight_k /
/// g_k² G_kᵀ H G_k bound it from above. Unlike a norm of H times the gradients,
/// they follow H's directions: a membrane wrinkled into uniaxial tension is
/// stiff along its tension only.
/// The blocks bound the stiffness where the membrane is; the relaxation's masses
/// must also hold it one iteration on, where the Fung law has stiffened and a
/// wrinkled membrane may have turned taut. Twice the blocks: with them alone the
/// dilated sample's P2 resection with a ring stalls in its first load step.
constexpr double BlockMargin = 2.0;

inline void MaterialBlocks(const Membrane& mem,
                           const MembraneResponse& r,
                           const Point3& f0,
                           const Point3& f1,
                           Sym3 block[3])
{
  // Every row of G_k is a combination of f₀ and f₁, so G_kᵀ H G_k = [f₀ f₁] T_k
  // [f₀ f₁]ᵀ with T_k = L_kᵀ H L_k, L_k = [[a, 0], [0, b], [b/2, a/2]].
  const double a[3] = { -(mem.Inv[0] + mem.Inv[2]), mem.Inv[0], mem.Inv[2] };
  const double b[3] = { -(mem.Inv[1] + mem.Inv[3]), mem.Inv[1], mem.Inv[3] };
  const double* h = r.Hessian; // 00, 11, 22, 01, 02, 12
  const double f00[6] = { f0.x() * f0.x(), f0.y() * f0.y(), f0.z() * f0.z(),
                          f0.x() * f0.y(), f0.x() * f0.z(), f0.y() * f0.z() };
  const double f11[6] = { f1.x() * f1.x(), f1.y() * f1.y(), f1.z() * f1.z(),
                          f1.x() * f1.y(), f1.x() * f1.z(), f1.y() * f1.z() };
  const double f01[6] = { 2.0 * f0.x() * f1.x(),
                          2.0 * f0.y() * f1.y(),
                          2.0 * f0.z() * f1.z(),
                          f0.x() * f1.y() + f1.x() * f0.y(),
                          f0.x() * f1.z() + f1.x() * f0.z(),
                          f0.y() * f1.z() + f1.y() * f0.z() };
  for (int k = 0; k < 3; ++k)
  {
    const double ak = a[k], bk = b[k], g2 = ak * ak + bk * bk;
    if (!(g2 > 0.0))
    {
      block[k] = Sym3();
      continue;
    }
    // H L_k, by columns (f₀'s and f₁'s coefficients).
    const double c0[3] = { h[0] * ak + h[4] * 0.5 * bk,
                           h[3] * ak + h[5] * 0.5 * bk,
                           h[4] * ak + h[2] * 0.5 * bk };
    const double c1[3] = { h[3] * bk + h[4] * 0.5 * ak,
                           h[1] * bk + h[5] * 0.5 * ak,
                           h[5] * bk + h[2] * 0.5 * ak };
    const double factor = BlockMargin * mem.Weight[k] / g2;
    const double t00 = factor * (ak * c0[0] + 0.5 * bk * c0[2]);
    const double t11 = factor * (bk * c1[1] + 0.5 * ak * c1[2]);
    const double t01 = factor * (ak * c1[0] + 0.5 * bk * c1[2]);
    for (int j = 0; j < 6; ++j)
    {
      block[k].m[j] = t00 * f00[j] + t11 * f11[j] + t01 * f01[j];
    }
  }
}

/// s(t) = 3 t² − 2 t³ of @p t clamped to [0, 1].
double SmoothStep(double t)
{
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

/// One membrane's internal force and follower load on its corners at @p x, its
/// current unit normal, and, when @p bounds, its corners' stiffness bounds,
/// block[k] + I × isotropic[k].
inline void MembraneForce(Membrane& mem,
                          const Law& law,
                          bool fung,
                          double wrinkle,
                          const PressureLoad& pressureLoad,
                          double eversible,
                          const std::vector<Point3>& x,
                          bool bounds,
                          Point3 force[3],
                          Sym3 block[3],
                          double isotropic[3],
                          Point3& normal)
{
  MembraneResponse r;
  const Point3& x0 = x[mem.Node[0]];
  const Point3 d1 = x[mem.Node[1]] - x0;
  const Point3 d2 = x[mem.Node[2]] - x0;
  const double pressure = pressureLoad.Pressure;
  const Point3 f0 = d1 * mem.Inv[0] + d2 * mem.Inv[2];
  const Point3 f1 = d1 * mem.Inv[1] + d2 * mem.Inv[3];
  Respond(
    law, fung, wrinkle, f0.squaredNorm(), f1.squaredNorm(), f0.dot(f1), mem.Wrinkle, r, bounds);
  const Point3 p0 = f0 * r.S11 + f1 * r.S12;
  const Point3 p1 = f0 * r.S12 + f1 * r.S22;
  const Point3 area2 = d1.cross(d2); // twice the area vector, ventricular normal
  const double share =
    eversible > 0.0 ? pressureLoad.Share(x0 + (d1 + d2) / 3.0, area2, eversible) : 1.0;
  const Point3 load = area2 * (-pressure * share / 6.0);
  const Point3 g1 = (p0 * mem.Inv[0] + p1 * mem.Inv[1]) * mem.Volume;
  const Point3 g2 = (p0 * mem.Inv[2] + p1 * mem.Inv[3]) * mem.Volume;
  force[0] = g1 + g2 + load;
  force[1] = load - g1;
  force[2] = load - g2;
  const double twiceArea = area2.norm();
  normal = twiceArea > 0.0 ? Point3(area2 / twiceArea) : Point3::UnitZ();
  if (bounds)
  {
    // ‖S‖ (bounded by its absolute entries), and the follower load's p ×
    // perimeter / 6 (about 0.6 p √(2 A) for a fair triangle).
    const double geometric = std::fabs(r.S11) + std::fabs(r.S22) + 2.0 * std::fabs(r.S12);
    const double follower = 0.6 * pressure * std::sqrt(twiceArea);
    // The wrinkles' own stiffness (and, for the Yeoh law, the law's tangent
    // norm): in the membrane's plane.
    double plane = r.CompressionNorm * (r.C11 + r.C22);
    if (r.HasHessian)
    {
      MaterialBlocks(mem, r, f0, f1, block); // sets every block
    }
    else
    {
      for (int k = 0; k < 3; ++k)
      {
        block[k] = Sym3();
      }
      plane += r.TangentNorm * (r.C11 + r.C22);
    }
    for (int k = 0; k < 3; ++k)
    {
      block[k].AddProjected(mem.Weight[k] * plane, normal, true);
      isotropic[k] = mem.Weight[k] * geometric + follower;
    }
  }
}
} // namespace

double PressureLoad::Share(const Point3& centre, const Point3& area, double eversible) const
{
  if (!this->UnloadAtrialFacing)
  {
    return 1.0;
  }
  const double length = area.norm();
  if (!(length > 0.0))
  {
    return 1.0;
  }
  const double facing =
    SmoothStep((area.dot(this->Atrial) / length - AtrialFacingOnset) / (1.0 - AtrialFacingOnset));
  if (facing == 0.0)
  {
    return 1.0;
  }
  const double height = (centre - this->Origin).dot(this->Atrial);
  const double above =
    this->Band > 0.0 ? SmoothStep(height / this->Band) : (height > 0.0 ? 1.0 : 0.0);
  return 1.0 - eversible * facing * above;
}

std::vector<double> EversibleWeights(const std::vector<Membrane>& membranes,
                                     const std::vector<Point3>& x,
                                     const std::vector<int>& annulus,
                                     const std::vector<int>& freeEdge)
{
  ShellTopology topology;
  for (const Membrane& mem : membranes)
  {
    topology.AddFace(mem.Node, 3);
  }
  topology.Finish();
  const std::vector<double> fromAnnulus = topology.DistancesFrom(annulus, x);
  std::vector<double> fromEdge;
  double largest = 0.0;
  if (!freeEdge.empty())
  {
    fromEdge = topology.DistancesFrom(freeEdge, x);
  }
  for (double d : fromAnnulus)
  {
    if (std::isfinite(d))
    {
      largest = std::max(largest, d);
    }
  }
  auto position = [&](int node)
  {
    const double da = fromAnnulus[node];
    if (!std::isfinite(da))
    {
      return 1.0; // a piece no annulus holds
    }
    if (!fromEdge.empty() && std::isfinite(fromEdge[node]))
    {
      const double sum = da + fromEdge[node];
      return sum > 0.0 ? da / sum : 1.0;
    }
    return largest > 0.0 ? da / largest : 1.0;
  };
  std::vector<double> weights;
  weights.reserve(membranes.size());
  for (const Membrane& mem : membranes)
  {
    const double sigma =
      (position(mem.Node[0]) + position(mem.Node[1]) + position(mem.Node[2])) / 3.0;
    weights.push_back(SmoothStep((sigma - 0.25) / 0.25));
  }
  return weights;
}

void AddMembraneForces(std::vector<Membrane>& membranes,
                       const std::vector<Law>& laws,
                       bool fung,
                       double wrinkle,
                       const PressureLoad& load,
                       const std::vector<Point3>& x,
                       NodalForces& forces,
                       std::vector<Point3>& normals)
{
  const bool bounds = forces.Bounds;
  Point3 force[3];
  Sym3 block[3];
  double isotropic[3];
  for (std::size_t t = 0; t < membranes.size(); ++t)
  {
    Membrane& mem = membranes[t];
    MembraneForce(mem,
                  laws[mem.LawIndex],
                  fung,
                  wrinkle,
                  load,
                  load.Eversible ? (*load.Eversible)[t] : 1.0,
                  x,
                  bounds,
                  force,
                  block,
                  isotropic,
                  normals[t]);
    for (int k = 0; k < 3; ++k)
    {
      forces.R[mem.Node[k]] += force[k];
    }
    if (bounds)
    {
      for (int k = 0; k < 3; ++k)
      {
        Sym3& b = forces.Bound[mem.Node[k]];
        b.Add(block[k]);
        b.AddIsotropic(isotropic[k]);
      }
    }
  }
}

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
                   std::vector<Point3>& normals)
{
  for (int t = begin; t < end; ++t)
  {
    Membrane& mem = membranes[t];
    MembraneForce(mem,
                  laws[mem.LawIndex],
                  fung,
                  wrinkle,
                  load,
                  load.Eversible ? (*load.Eversible)[t] : 1.0,
                  x,
                  bounds,
                  &slots.Force[3 * t],
                  &slots.Block[3 * t],
                  &slots.Isotropic[3 * t],
                  normals[t]);
  }
}

void MembraneResults(const std::vector<Membrane>& membranes,
                     const std::vector<Law>& laws,
                     bool fung,
                     double wrinkle,
                     const std::vector<Point3>& x,
                     int elements,
                     std::vector<double>& stress,
                     std::vector<double>& strain)
{
  stress.assign(elements, 0.0);
  strain.assign(elements, 0.0);
  std::vector<double> area(elements, 0.0);
  MembraneResponse r;
  for (const Membrane& mem : membranes)
  {
    const Point3& x0 = x[mem.Node[0]];
    const Point3 d1 = x[mem.Node[1]] - x0;
    const Point3 d2 = x[mem.Node[2]] - x0;
    const Point3 f0 = d1 * mem.Inv[0] + d2 * mem.Inv[2];
    const Point3 f1 = d1 * mem.Inv[1] + d2 * mem.Inv[3];
    double cache[2] = { mem.Wrinkle[0], mem.Wrinkle[1] };
    Respond(
      laws[mem.LawIndex], fung, wrinkle, f0.squaredNorm(), f1.squaredNorm(), f0.dot(f1), cache, r);
    double principalStress = 0.0, principalStrain = 0.0;
    PrincipalValues(r, principalStress, principalStrain);
    stress[mem.Element] += mem.Area * principalStress;
    strain[mem.Element] += mem.Area * principalStrain;
    area[mem.Element] += mem.Area;
  }
  for (int e = 0; e < elements; ++e)
  {
    if (area[e] > 0.0)
    {
      stress[e] /= area[e];
      strain[e] /= area[e];
    }
  }
}
} // namespace mitral::closure
