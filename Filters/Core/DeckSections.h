// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DeckSections.h
 * @brief Internal to the deck writer: number and id formatting, the section plan (which element
 * goes into which section), and the deck blocks both dialects share.
 */
#ifndef MitralKit_DeckSections_h
#define MitralKit_DeckSections_h

#include "DeckOptions.h"
#include "FEModel.h"

#include <ostream>
#include <string>
#include <vector>

namespace mitral
{
namespace deck
{
/// Shortest text that reads back as exactly @p value, at most 20 characters (the Abaqus and
/// CalculiX field width; the rare value that needs more keeps 13 to 16 significant digits),
/// always with a decimal point or an exponent so that it reads as a real.
std::string Number(double value);
/// Appends Number(value) / the decimal id to @p out (the writers' hot paths).
void AppendNumber(std::string& out, double value);
void AppendId(std::string& out, int id);

/// @p text in single quotes, for messages.
inline std::string Quoted(const std::string& text)
{
  return "'" + text + "'";
}

/// Comma-separated numbers of a data line.
std::string Numbers(std::initializer_list<double> values);

/// Writes 1-based @p ids (already 1-based) 8 to a line.
void WriteIdLines(std::ostream& out, const std::vector<int>& ids);

/// Role of a section: which material and section card its elements get.
enum class SectionRole
{
  AnteriorLeaflet,
  PosteriorLeaflet,
  UnlabelledLeaflet, ///< leaflet elements in neither ANTERIOR nor POSTERIOR: anterior material
  MainChordae,       ///< trusses in CHORDAE_MAIN or in no chordae set
  SubChordae,        ///< trusses in CHORDAE_SUB
  Neochordae,        ///< trusses in NEOCHORDAE (artificial ePTFE chordae)
};

/// A group of elements that share one section card; every element is in exactly one.
struct Section
{
  SectionRole Role;
  std::string SetName;       ///< generated element set, e.g. SEC_ANTERIOR
  std::string Material;      ///< material name, e.g. LEAFLET_ANTERIOR
  std::vector<int> Elements; ///< 0-based, ascending
};

/// A repair step of the deck: its kind and the nodes it drives (0-based, ascending).
struct RepairStep
{
  const RepairMotionKind* Kind = nullptr;
  std::vector<int> Nodes;
};

/// What the deck is made of, derived once from the model.
struct DeckPlan
{
  std::vector<Section> Sections;          ///< non-empty sections only, in SectionRole order
  std::vector<int> LeafletElements;       ///< 0-based, ascending
  std::vector<int> SutureNodes;           ///< 0-based, ascending: CUT_EDGE_* members
  /// The repairs the model carries, in RepairMotionKinds order (suture, stitch, ring).
  std::vector<RepairStep> RepairSteps;
  std::vector<std::string> PapillarySets; ///< non-empty node sets PAPILLARY or PAPILLARY_*
  int Triangles = 0, Quads = 0, Trusses = 0;
};

DeckPlan PlanDeck(const FEModel& model);

/// Names the writer generates: user sets must not take them.
bool IsReservedName(const std::string& name);
constexpr const char* LeafletSetName = "LEAFLETS";
constexpr const char* VentricularSurfaceName = "VENTRICULAR";
constexpr const char* ContactSurfaceName = "LEAFLET_CONTACT";

/// Element type names of a dialect.
struct ElementTypes
{
  const char* Triangle;
  const char* Quad;
  const char* Chord;
  /// The neochordae are left out of the elements and sets: the body writes each as a cable.
  bool CableNeochordae = false;
  /// Every truss section (native chordae too) is left out and written as cables.
  bool CableChordae = false;
};

/// The CalculiX dialect's types: S3, S4, B31; neochordae as cables, and the native chordae
/// too with DeckOptions::CalculixChordaeCables.
ElementTypes CalculixElementTypes(const DeckOptions& options);

/// Whether @p section's elements are left out for @p types, to be written as cables.
bool WrittenAsCables(const Section& section, const ElementTypes& types);

/// The elements WriteElements and WriteSets leave out for @p types, ascending.
std::vector<int> OmittedElements(const DeckPlan& plan, const ElementTypes& types);

/// Small-strain shear modulus of a Fung leaflet matched on the equibiaxial membrane path:
/// the Fung law gives S = C (A1 + A2 + 2 A3) / 2 · E there, an incompressible isotropic
/// membrane S = 6 mu E, hence mu = C (A1 + A2 + 2 A3) / 12.
double FungShearModulus(const FungLeaflet& fung);
const FungLeaflet& LeafletFung(const DeckOptions& options, SectionRole role);
/// Material of a truss section; NEOCHORDAE take the model's neochord material when it names
/// one (modulus and a round section of its diameter), the options' Neochordae otherwise.
ChordaeMaterial ChordaeFor(const DeckOptions& options, SectionRole role, const FEModel& model);
inline bool IsLeafletRole(SectionRole role)
{
  return role <= SectionRole::UnlabelledLeaflet;
}

/// Boundary degrees of freedom: last one held (3 pinned, 6 encastre).
inline int LastFixedDof(BoundaryFixity fixity)
{
  return fixity == BoundaryFixity::Encastre ? 6 : 3;
}

// Blocks shared by both dialects.
void WriteHeading(std::ostream& out,
                  const FEModel& model,
                  const DeckPlan& plan,
                  const DeckOptions& options,
                  const ElementTypes& types);
void WriteNodes(std::ostream& out, const FEModel& model);
void WriteElements(std::ostream& out,
                   const FEModel& model,
                   const DeckPlan& plan,
                   const ElementTypes& types);
/// The model's non-empty sets, then the generated section sets and LEAFLETS, without the
/// elements @p types leaves out.
void WriteSets(std::ostream& out,
               const FEModel& model,
               const DeckPlan& plan,
               const ElementTypes& types);
/// Model-data *BOUNDARY on ANNULUS (up to @p annulusDof) and the papillary sets (up to
/// @p papillaryDof).
void WriteSupports(std::ostream& out, const DeckPlan& plan, int annulusDof, int papillaryDof);
/// Three *BOUNDARY lines per node of a repair step with its prescribed displacement.
void WriteRepairBoundary(std::ostream& out, const FEModel& model, const RepairStep& step);
/// The repair steps before step @p count of the plan, each held where it brought its nodes.
void WriteHeldRepairs(std::ostream& out, const FEModel& model, const DeckPlan& plan, std::size_t count);
/// Every node a repair step drives (0-based, ascending).
std::vector<int> RepairNodes(const DeckPlan& plan);

// Dialect bodies: everything after the sets.
void WriteAbaqusBody(std::ostream& out,
                     const FEModel& model,
                     const DeckPlan& plan,
                     const DeckOptions& options);
void WriteCalculixBody(std::ostream& out,
                       const FEModel& model,
                       const DeckPlan& plan,
                       const DeckOptions& options);
/// The CalculiX beam section direction 1 for the chordae of @p section: the candidate axis
/// least aligned with any of its elements. False when every candidate is within 2.6° of some
/// element.
bool ChooseBeamAxis(const FEModel& model, const Section& section, Point3& axis);
}
}

#endif
