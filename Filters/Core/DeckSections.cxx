// SPDX-License-Identifier: BSD-3-Clause
// Deck blocks shared by the Abaqus and CalculiX dialects: numbers, ids, the section plan,
// heading, nodes, elements, sets and boundary conditions.
#include "DeckSections.h"

#include "AbaqusDeck.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <set>

namespace mitral
{
namespace deck
{
namespace
{
std::vector<int> SortedUnique(std::vector<int> ids)
{
  if (!std::is_sorted(ids.begin(), ids.end())) // sets read from a mesh come in order
  {
    std::sort(ids.begin(), ids.end());
  }
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

bool InSet(const std::vector<int>& sortedMembers, int id)
{
  return std::binary_search(sortedMembers.begin(), sortedMembers.end(), id);
}

std::vector<int> SortedMembers(const std::vector<NamedIdSet>& sets, const std::string& name)
{
  const std::vector<int>* found = FEModel::FindSet(sets, name);
  return found ? SortedUnique(*found) : std::vector<int>();
}

std::vector<int> OneBased(const std::vector<int>& ids)
{
  std::vector<int> deckIds = SortedUnique(ids);
  for (int& id : deckIds)
  {
    ++id;
  }
  return deckIds;
}

const char* TypeName(const ElementTypes& types, ElementKind kind)
{
  switch (kind)
  {
    case ElementKind::Triangle:
      return types.Triangle;
    case ElementKind::Quad:
      return types.Quad;
    case ElementKind::Truss:
      break;
  }
  return types.Chord;
}
}

void AppendNumber(std::string& out, double value)
{
  if (value == 0.0)
  {
    out += "0.";
    return;
  }
  // The shortest digits that read back exactly, laid out as printf's %g would at a precision
  // of at least 15 (what a deck reader expects); std::to_chars needs no locale.
  char sci[40];
  const std::to_chars_result shortest =
    std::to_chars(sci, sci + sizeof(sci) - 1, value, std::chars_format::scientific);
  const char* e = std::find(sci, shortest.ptr, 'e');
  char digits[24];
  int count = 0;
  for (const char* c = sci; c < e; ++c)
  {
    if (*c >= '0' && *c <= '9')
    {
      digits[count++] = *c;
    }
  }
  int exponent = 0; // to_chars writes e, a sign and at least two digits
  for (const char* c = e + 2; c < shortest.ptr; ++c)
  {
    exponent = 10 * exponent + (*c - '0');
  }
  if (e != shortest.ptr && e[1] == '-')
  {
    exponent = -exponent;
  }
  const int precision = std::max(count, 15);
  char text[64];
  char* t = text;
  if (value < 0.0)
  {
    *t++ = '-';
  }
  if (exponent < -4 || exponent >= precision)
  {
    t = std::copy(value < 0.0 ? sci + 1 : sci, shortest.ptr, t); // already %g's layout
  }
  else if (exponent >= 0)
  {
    for (int k = 0; k < std::max(count, exponent + 1); ++k)
    {
      if (k == exponent + 1)
      {
        *t++ = '.';
      }
      *t++ = k < count ? digits[k] : '0';
    }
  }
  else
  {
    *t++ = '0';
    *t++ = '.';
    t = std::fill_n(t, -exponent - 1, '0');
    t = std::copy(digits, digits + count, t);
  }
  std::size_t length = static_cast<std::size_t>(t - text);
  // Too long for a 20-character field: the most significant digits that fit.
  for (int p = 16; length > 20 && p > 1; --p)
  {
    std::to_chars_result r =
      std::to_chars(text, text + sizeof(text), value, std::chars_format::general, p);
    if (r.ptr - text > 20)
    {
      r = std::to_chars(text, text + sizeof(text), value, std::chars_format::scientific, p - 1);
    }
    length = static_cast<std::size_t>(r.ptr - text);
  }
  // A mantissa always has its point, "1.e-05" rather than "1e-05": ccx 2.20 reads a *SPRING
  // stiffness of "1e-05" as no data at all.
  const char* begin = text;
  const char* end = text + length;
  const char* mark = std::find_if(begin, end, [](char c) { return c == 'e' || c == 'E'; });
  const bool hasPoint = std::find(begin, mark, '.') != mark || std::find(begin, end, 'n') != end;
  out.append(begin, mark);
  if (!hasPoint)
  {
    out += '.';
  }
  out.append(mark, end);
}

std::string Number(double value)
{
  std::string text;
  AppendNumber(text, value);
  return text;
}

void AppendId(std::string& out, int id)
{
  char text[16];
  const std::to_chars_result r = std::to_chars(text, text + sizeof(text), id);
  out.append(text, r.ptr);
}

std::string Numbers(std::initializer_list<double> values)
{
  std::string line;
  for (double value : values)
  {
    line += (line.empty() ? "" : ", ") + Number(value);
  }
  return line;
}

void WriteIdLines(std::ostream& out, const std::vector<int>& ids)
{
  std::string text;
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    AppendId(text, ids[i]);
    text += (i + 1) % 8 == 0 || i + 1 == ids.size() ? "\n" : ", ";
  }
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

DeckPlan PlanDeck(const FEModel& model)
{
  const std::vector<int> anterior = SortedMembers(model.ElementSets, "ANTERIOR");
  const std::vector<int> posterior = SortedMembers(model.ElementSets, "POSTERIOR");
  const std::vector<int> sub = SortedMembers(model.ElementSets, "CHORDAE_SUB");
  const std::vector<int> neochordae = SortedMembers(model.ElementSets, "NEOCHORDAE");
  struct Role
  {
    SectionRole Kind;
    const char* SetName;
    const char* Material;
  };
  const Role roles[] = {
    { SectionRole::AnteriorLeaflet, "SEC_ANTERIOR", "LEAFLET_ANTERIOR" },
    { SectionRole::PosteriorLeaflet, "SEC_POSTERIOR", "LEAFLET_POSTERIOR" },
    { SectionRole::UnlabelledLeaflet, "SEC_LEAFLET", "LEAFLET_ANTERIOR" },
    { SectionRole::MainChordae, "SEC_CHORDAE_MAIN", "CHORDAE_MAIN" },
    { SectionRole::SubChordae, "SEC_CHORDAE_SUB", "CHORDAE_SUB" },
    { SectionRole::Neochordae, "SEC_NEOCHORDAE", "NEOCHORDAE_EPTFE" },
  };
  std::vector<Section> sections;
  for (const Role& role : roles)
  {
    sections.push_back({ role.Kind, role.SetName, role.Material, {} });
  }
  DeckPlan plan;
  for (int e = 0; e < model.GetNumberOfElements(); ++e)
  {
    const ElementKind kind = model.Kinds[e];
    SectionRole role = SectionRole::MainChordae;
    if (IsLeafletKind(kind))
    {
      plan.LeafletElements.push_back(e);
      role = InSet(anterior, e)    ? SectionRole::AnteriorLeaflet
             : InSet(posterior, e) ? SectionRole::PosteriorLeaflet
                                   : SectionRole::UnlabelledLeaflet;
      (kind == ElementKind::Triangle ? plan.Triangles : plan.Quads) += 1;
    }
    else
    {
      role = InSet(neochordae, e) ? SectionRole::Neochordae
             : InSet(sub, e)      ? SectionRole::SubChordae
                                  : SectionRole::MainChordae;
      ++plan.Trusses;
    }
    sections[static_cast<int>(role)].Elements.push_back(e);
  }
  for (Section& section : sections)
  {
    if (!section.Elements.empty())
    {
      plan.Sections.push_back(std::move(section));
    }
  }
  for (const NamedIdSet& set : model.NodeSets)
  {
    if (!set.second.empty() && (set.first == "PAPILLARY" || set.first.rfind("PAPILLARY_", 0) == 0))
    {
      plan.PapillarySets.push_back(set.first);
    }
  }
  for (const RepairMotionKind& kind : RepairMotionKinds())
  {
    if ((model.*kind.Field).empty())
    {
      continue;
    }
    std::set<int> driven;
    for (const NamedIdSet& set : model.NodeSets)
    {
      if (set.first.rfind(kind.SetPrefix, 0) == 0)
      {
        driven.insert(set.second.begin(), set.second.end());
      }
    }
    if (!driven.empty())
    {
      plan.RepairSteps.push_back({ &kind, std::vector<int>(driven.begin(), driven.end()) });
    }
    if (std::string(kind.Step) == "SUTURE")
    {
      plan.SutureNodes.assign(driven.begin(), driven.end());
    }
  }
  return plan;
}

bool IsReservedName(const std::string& name)
{
  return name.rfind("SEC_", 0) == 0 || name == LeafletSetName || name == VentricularSurfaceName ||
         name == ContactSurfaceName;
}

double FungShearModulus(const FungLeaflet& fung)
{
  return fung.C * (fung.A1 + fung.A2 + 2.0 * fung.A3) / 12.0;
}

const FungLeaflet& LeafletFung(const DeckOptions& options, SectionRole role)
{
  return role == SectionRole::PosteriorLeaflet ? options.PosteriorFung : options.AnteriorFung;
}

ChordaeMaterial ChordaeFor(const DeckOptions& options, SectionRole role, const FEModel& model)
{
  if (role != SectionRole::Neochordae)
  {
    return role == SectionRole::SubChordae ? options.SubChordae : options.MainChordae;
  }
  ChordaeMaterial neochord = options.Neochordae;
  if (model.NeochordModulus > 0.0 && model.NeochordDiameter > 0.0)
  {
    neochord.YoungsModulus = model.NeochordModulus;
    neochord.Area = 0.25 * Pi * model.NeochordDiameter * model.NeochordDiameter;
  }
  return neochord;
}

void WriteHeading(std::ostream& out,
                  const FEModel& model,
                  const DeckPlan& plan,
                  const DeckOptions& options,
                  const ElementTypes& types)
{
  const bool abaqus = options.Dialect == DeckDialect::Abaqus;
  out << "*HEADING\n"
      << "MitralKit " << options.ToolVersion << " mitral valve, "
      << (abaqus ? "Abaqus" : "CalculiX") << " deck: " << model.GetNumberOfNodes() << " nodes, "
      << plan.Triangles << " " << types.Triangle << ", " << plan.Quads << " " << types.Quad << ", "
      << plan.Trusses << " " << types.Chord << ", " << model.NodeSets.size() << " node sets, "
      << model.ElementSets.size() << " element sets, " << plan.SutureNodes.size()
      << " sutured nodes\n"
      << "** Units mm, N, MPa, tonne, s. Ids are 1-based. Written by MitralKit "
      << options.ToolVersion << ".\n";
}

void WriteNodes(std::ostream& out, const FEModel& model)
{
  out << "*NODE\n";
  std::string line;
  for (int n = 0; n < model.GetNumberOfNodes(); ++n)
  {
    const Point3& p = model.Nodes[n];
    line.clear();
    AppendId(line, n + 1);
    for (int a = 0; a < 3; ++a)
    {
      line += ", ";
      AppendNumber(line, p[a]);
    }
    line += '\n';
    out.write(line.data(), static_cast<std::streamsize>(line.size()));
  }
}

ElementTypes CalculixElementTypes(const DeckOptions& options)
{
  return ElementTypes{ "S3", "S4", "B31", true, options.CalculixChordaeCables };
}

bool WrittenAsCables(const Section& section, const ElementTypes& types)
{
  return (types.CableNeochordae && section.Role == SectionRole::Neochordae) ||
         (types.CableChordae && !IsLeafletRole(section.Role));
}

std::vector<int> OmittedElements(const DeckPlan& plan, const ElementTypes& types)
{
  std::vector<int> omitted;
  for (const Section& section : plan.Sections)
  {
    if (WrittenAsCables(section, types))
    {
      omitted.insert(omitted.end(), section.Elements.begin(), section.Elements.end());
    }
  }
  std::sort(omitted.begin(), omitted.end());
  return omitted;
}

void WriteElements(std::ostream& out,
                   const FEModel& model,
                   const DeckPlan& plan,
                   const ElementTypes& types)
{
  for (const Section& section : plan.Sections)
  {
    if (WrittenAsCables(section, types))
    {
      out << "** " << section.SetName << ": " << section.Elements.size()
          << " elements written as cables (below)\n";
      continue;
    }
    for (ElementKind kind : { ElementKind::Triangle, ElementKind::Quad, ElementKind::Truss })
    {
      std::vector<int> block;
      for (int e : section.Elements)
      {
        if (model.Kinds[e] == kind)
        {
          block.push_back(e);
        }
      }
      if (block.empty())
      {
        continue;
      }
      out << "** " << section.SetName << ": " << block.size() << " " << TypeName(types, kind)
          << "\n*ELEMENT, TYPE=" << TypeName(types, kind) << "\n";
      std::string line;
      for (int e : block)
      {
        line.clear();
        AppendId(line, e + 1);
        for (int k = model.Offsets[e]; k < model.Offsets[e + 1]; ++k)
        {
          line += ", ";
          AppendId(line, model.Connectivity[k] + 1);
        }
        line += '\n';
        out.write(line.data(), static_cast<std::streamsize>(line.size()));
      }
    }
  }
}

void WriteSets(std::ostream& out,
               const FEModel& model,
               const DeckPlan& plan,
               const ElementTypes& types)
{
  const std::vector<int> omitted = OmittedElements(plan, types);
  auto kept = [&omitted](const std::vector<int>& ids)
  {
    std::vector<int> left;
    std::set_difference(
      ids.begin(), ids.end(), omitted.begin(), omitted.end(), std::back_inserter(left));
    return left;
  };
  for (const auto& kind :
       { std::make_pair("NSET", &model.NodeSets), std::make_pair("ELSET", &model.ElementSets) })
  {
    const bool elements = kind.second == &model.ElementSets;
    for (const NamedIdSet& set : *kind.second)
    {
      const std::vector<int> members = elements ? kept(set.second) : set.second;
      if (members.empty())
      {
        out << "** " << set.first << (set.second.empty() ? " is empty" : " holds only cables")
            << ": a set needs members, so it is left out.\n";
        continue;
      }
      out << "*" << kind.first << ", " << kind.first << "=" << set.first << "\n";
      WriteIdLines(out, OneBased(members));
    }
  }
  out << "** Section sets: every element is in exactly one.\n";
  for (const Section& section : plan.Sections)
  {
    const std::vector<int> members = kept(section.Elements);
    if (members.empty())
    {
      continue;
    }
    out << "*ELSET, ELSET=" << section.SetName << "\n";
    WriteIdLines(out, OneBased(members));
  }
  if (!plan.LeafletElements.empty())
  {
    out << "*ELSET, ELSET=" << LeafletSetName << "\n";
    WriteIdLines(out, OneBased(plan.LeafletElements));
  }
}

void WriteSupports(std::ostream& out, const DeckPlan& plan, int annulusDof, int papillaryDof)
{
  out << "** Supports: the annulus and the papillary tips are held.\n*BOUNDARY\n"
      << "ANNULUS, 1, " << annulusDof << "\n";
  for (const std::string& name : plan.PapillarySets)
  {
    out << name << ", 1, " << papillaryDof << "\n";
  }
}

void WriteRepairBoundary(std::ostream& out, const FEModel& model, const RepairStep& step)
{
  const std::vector<Point3>& motion = model.*(step.Kind->Field);
  for (int n : step.Nodes)
  {
    const Point3& d = motion[n];
    for (int dof = 1; dof <= 3; ++dof)
    {
      out << n + 1 << ", " << dof << ", " << dof << ", " << Number(d[dof - 1]) << "\n";
    }
  }
}

void WriteHeldRepairs(std::ostream& out,
                      const FEModel& model,
                      const DeckPlan& plan,
                      std::size_t count)
{
  for (std::size_t k = 0; k < count; ++k)
  {
    out << "** " << plan.RepairSteps[k].Kind->Held << "\n*BOUNDARY\n";
    WriteRepairBoundary(out, model, plan.RepairSteps[k]);
  }
}

std::vector<int> RepairNodes(const DeckPlan& plan)
{
  std::set<int> nodes;
  for (const RepairStep& step : plan.RepairSteps)
  {
    nodes.insert(step.Nodes.begin(), step.Nodes.end());
  }
  return std::vector<int>(nodes.begin(), nodes.end());
}
}
}
