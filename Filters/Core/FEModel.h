// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FEModel.h
 * @brief The plain finite-element model a deck is written from: nodes, shell and truss
 * elements, named sets, material axes and the suture's prescribed motion.
 *
 * Ids are 0-based here and written 1-based (node i becomes node i + 1, element e becomes
 * element e + 1). Set names follow the conventions: upper case [A-Z0-9_], e.g. ANNULUS,
 * FREE_EDGE, PAPILLARY_1, CUT_EDGE_1 (node sets) and ANTERIOR, POSTERIOR, A1..P3,
 * CHORDAE_MAIN, CHORDAE_SUB (element sets).
 */
#ifndef MitralKit_FEModel_h
#define MitralKit_FEModel_h

#include "CubicSpline.h"
#include "ValveFrame.h"

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace mitral
{
/// Leaflet shells (Triangle, Quad) and chordae (Truss, two nodes).
enum class ElementKind
{
  Triangle,
  Quad,
  Truss,
};

/// Number of nodes of an element of @p kind.
inline int NodesPerElement(ElementKind kind)
{
  return kind == ElementKind::Triangle ? 3 : (kind == ElementKind::Quad ? 4 : 2);
}

inline bool IsLeafletKind(ElementKind kind)
{
  return kind != ElementKind::Truss;
}

using NamedIdSet = std::pair<std::string, std::vector<int>>;

struct FEModel
{
  std::vector<Point3> Nodes;        ///< mm
  std::vector<ElementKind> Kinds;   ///< per element
  std::vector<int> Offsets;         ///< size elements + 1, into Connectivity
  std::vector<int> Connectivity;    ///< 0-based node ids
  std::vector<NamedIdSet> NodeSets; ///< 0-based node ids
  std::vector<NamedIdSet> ElementSets;
  /// Per element local material axes (unit, circumferential and radial); zero on trusses.
  /// May be empty when no material direction is known.
  std::vector<Point3> FiberDirection, CrossFiberDirection;
  /// Per node displacement (mm) that closes the resection; empty when there is no suture.
  std::vector<Point3> SutureDisplacement;
  /// Per node displacement (mm) of the annulus beside a quadrangular resection, its share of
  /// closing the annulus gap (point data PlicationDisplacement); empty when there is none.
  std::vector<Point3> PlicationDisplacement;
  /// Per node displacement (mm) that brings each edge-to-edge stitch pair together (point
  /// data StitchDisplacement); empty when there is no stitch.
  std::vector<Point3> StitchDisplacement;
  /// Per node displacement (mm) of the annulus onto an annuloplasty ring (point data
  /// AnnulusDisplacement); empty when there is no ring.
  std::vector<Point3> AnnulusDisplacement;
  /// Material of the NEOCHORDAE trusses when the mesh names one (field data NeochordModulus,
  /// MPa, and NeochordDiameter, mm); 0 leaves the writer's default.
  double NeochordModulus = 0.0;
  double NeochordDiameter = 0.0;
  /// The valve frame and commissure angles, when the mesh carries them (field data ValveFrame
  /// and CommissureAngles); measures otherwise derive them from the ANNULUS and ANTERIOR sets.
  ValveLandmarks Landmarks;
  bool HasLandmarks = false;

  int GetNumberOfElements() const { return static_cast<int>(this->Kinds.size()); }
  int GetNumberOfNodes() const { return static_cast<int>(this->Nodes.size()); }

  /// Appends an element and returns its 0-based id.
  int AddElement(ElementKind kind, std::initializer_list<int> nodes)
  {
    if (this->Offsets.empty())
    {
      this->Offsets.push_back(0);
    }
    this->Kinds.push_back(kind);
    this->Connectivity.insert(this->Connectivity.end(), nodes.begin(), nodes.end());
    this->Offsets.push_back(static_cast<int>(this->Connectivity.size()));
    return static_cast<int>(this->Kinds.size()) - 1;
  }

  /// The set called @p name, or nullptr.
  static const std::vector<int>* FindSet(const std::vector<NamedIdSet>& sets,
                                         const std::string& name)
  {
    for (const NamedIdSet& set : sets)
    {
      if (set.first == name)
      {
        return &set.second;
      }
    }
    return nullptr;
  }
};

/// A repair whose prescribed motion the decks apply in a step of its own before the cardiac
/// cycle, and hold from then on; ValveClosure applies it at zero pressure and holds it.
struct RepairMotionKind
{
  const char* Step;      ///< deck step name, e.g. SUTURE
  const char* ArrayName; ///< the point-data vector that carries it, e.g. SutureDisplacement
  /// Node sets whose members the step drives (every set whose name starts with this); a node
  /// the motion moves must be in one of them.
  const char* SetPrefix;
  const char* Applied; ///< deck comment of the step
  const char* Held;    ///< deck comment of the steps after it
  std::vector<Point3> FEModel::*Field;
};

/// The repairs in the order the decks apply them: the suture of a resection and its annular
/// plication, then the edge-to-edge stitch, then the annuloplasty ring (surgeons place the ring
/// last).
inline const std::vector<RepairMotionKind>& RepairMotionKinds()
{
  static const std::vector<RepairMotionKind> kinds{
    { "SUTURE", "SutureDisplacement", "CUT_EDGE",
      "Suture: each cut-edge node moves onto its partner across the resection.",
      "The suture is held.", &FEModel::SutureDisplacement },
    { "PLICATION", "PlicationDisplacement", "PLICATION",
      "Annular plication: the annulus beside the resection takes its share of closing the gap.",
      "The plication is held.", &FEModel::PlicationDisplacement },
    { "STITCH", "StitchDisplacement", "STITCH_",
      "Edge-to-edge stitch: each stitched free-edge node moves to its pair's midpoint.",
      "The stitch is held.", &FEModel::StitchDisplacement },
    { "ANNULOPLASTY", "AnnulusDisplacement", "ANNULUS",
      "Annuloplasty: each annulus node the ring covers moves onto the ring.",
      "The ring is held.", &FEModel::AnnulusDisplacement },
  };
  return kinds;
}
}

#endif
