// SPDX-License-Identifier: BSD-3-Clause
// Deck entry points: input validation, dialect dispatch and the atomic file write.
#include "AbaqusDeck.h"

#include "DeckSections.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sstream>
#include <streambuf>
#include <sys/stat.h>
#include <unistd.h>

namespace mitral
{

namespace
{
/// An output buffer that writes to a file descriptor in large chunks, remembering the first
/// failure (the deck is streamed: a deck of hundreds of MB never sits in memory whole).
class FileBuffer : public std::streambuf
{
public:
  explicit FileBuffer(int fd)
    : Fd(fd)
  {
    this->Pending.reserve(Chunk);
  }
  bool Flush()
  {
    std::size_t done = 0;
    while (this->Error == 0 && done < this->Pending.size())
    {
      const ssize_t n = ::write(this->Fd, this->Pending.data() + done, this->Pending.size() - done);
      if (n < 0 && errno == EINTR)
      {
        continue;
      }
      if (n <= 0)
      {
        this->Error = n < 0 ? errno : EIO;
        break;
      }
      done += static_cast<std::size_t>(n);
    }
    this->Written += done;
    this->Pending.clear();
    return this->Error == 0;
  }
  int Error = 0;
  std::size_t Written = 0;

protected:
  int_type overflow(int_type ch) override
  {
    if (!traits_type::eq_int_type(ch, traits_type::eof()))
    {
      this->Pending.push_back(traits_type::to_char_type(ch));
      if (this->Pending.size() >= Chunk && !this->Flush())
      {
        return traits_type::eof();
      }
    }
    return ch;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override
  {
    this->Pending.append(s, static_cast<std::size_t>(n));
    if (this->Pending.size() >= Chunk && !this->Flush())
    {
      return 0;
    }
    return n;
  }

private:
  static constexpr std::size_t Chunk = std::size_t(1) << 22;
  int Fd;
  std::string Pending;
};
}
bool WriteDeck(const FEModel& model,
               const DeckOptions& options,
               std::ostream& out,
               std::string* error)
{
  const std::vector<std::string> problems = ValidateDeckInput(model, options);
  if (!problems.empty())
  {
    if (error)
    {
      // The first problems in full; a thousand elements with the same fault need no thousand lines.
      constexpr std::size_t shown = 10;
      *error = "invalid deck input:";
      for (std::size_t k = 0; k < problems.size() && k < shown; ++k)
      {
        *error += "\n  " + problems[k];
      }
      if (problems.size() > shown)
      {
        *error += "\n  ... and " + std::to_string(problems.size() - shown) + " more";
      }
    }
    return false;
  }
  const deck::DeckPlan plan = deck::PlanDeck(model);
  const bool abaqus = options.Dialect == DeckDialect::Abaqus;
  const deck::ElementTypes types =
    abaqus ? deck::ElementTypes{ "S3R", "S4R", "T3D2" } : deck::CalculixElementTypes(options);
  deck::WriteHeading(out, model, plan, options, types);
  deck::WriteNodes(out, model);
  deck::WriteElements(out, model, plan, types);
  deck::WriteSets(out, model, plan, types);
  if (abaqus)
  {
    deck::WriteAbaqusBody(out, model, plan, options);
  }
  else
  {
    deck::WriteCalculixBody(out, model, plan, options);
  }
  return bool(out);
}

bool WriteTextFileAtomically(const std::string& path,
                             const std::function<bool(std::ostream&, std::string*)>& writeText,
                             std::string* error)
{
  auto fail = [&](const std::string& what, int code)
  {
    if (error)
    {
      *error = "cannot write " + deck::Quoted(path) + ": " + what + (code ? ": " : "") +
               (code ? std::strerror(code) : "");
    }
    return false;
  };
  if (path.empty() || path.back() == '/')
  {
    return fail("not a file name", 0);
  }
  const std::string::size_type slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? "." : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  std::string temporary = folder + (folder.back() == '/' ? "" : "/") + "." + name + ".XXXXXX";
  const int fd = ::mkstemp(&temporary[0]);
  if (fd < 0)
  {
    return fail("cannot create a temporary file in " + deck::Quoted(folder), errno);
  }
  auto abandon = [&](const std::string& what, int code)
  {
    ::close(fd);
    ::unlink(temporary.c_str());
    return fail(what, code);
  };
  struct stat existing;
  const mode_t mode = ::stat(path.c_str(), &existing) == 0 ? (existing.st_mode & 07777) : 0644;
  if (::fchmod(fd, mode) != 0)
  {
    return abandon("cannot set the permissions of " + deck::Quoted(temporary), errno);
  }
  // The text streams into the temporary file; the destination is only touched by the rename.
  FileBuffer buffer(fd);
  std::ostream text(&buffer);
  std::string reason;
  const bool produced = writeText(text, &reason) && text;
  if (!buffer.Flush() || (!produced && buffer.Error))
  {
    return abandon("write to " + deck::Quoted(temporary) + " failed",
                   buffer.Error ? buffer.Error : EIO);
  }
  if (!produced)
  {
    return abandon(reason.empty() ? std::string("the text could not be produced") : reason, 0);
  }
  if (::fsync(fd) != 0)
  {
    return abandon("fsync of " + deck::Quoted(temporary) + " failed", errno);
  }
  struct stat done;
  if (::fstat(fd, &done) != 0 || done.st_size != off_t(buffer.Written))
  {
    return abandon("the temporary file " + deck::Quoted(temporary) + " has the wrong size", errno);
  }
  if (::close(fd) != 0)
  {
    const int code = errno;
    ::unlink(temporary.c_str());
    return fail("closing " + deck::Quoted(temporary) + " failed", code);
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0)
  {
    const int code = errno;
    ::unlink(temporary.c_str());
    return fail("cannot rename the temporary file onto it", code);
  }
  const int folderFd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (folderFd >= 0)
  {
    ::fsync(folderFd); // makes the rename durable; the file is complete either way
    ::close(folderFd);
  }
  return true;
}

bool WriteDeckFile(const FEModel& model,
                   const DeckOptions& options,
                   const std::string& path,
                   std::string* error)
{
  // WriteDeck validates before it writes a byte; the deck streams into a temporary file
  // that replaces the destination only once complete.
  return WriteTextFileAtomically(
    path,
    [&](std::ostream& out, std::string* reason) { return WriteDeck(model, options, out, reason); },
    error);
}

namespace deck
{
namespace
{
void WriteOrientation(std::ostream& out, const FEModel& model, const DeckPlan& plan)
{
  out << "** Material axes per leaflet element: 1 = fibre (circumferential), 2 = cross-fibre\n"
      << "** (radial); Abaqus projects them onto each shell.\n"
      << "*DISTRIBUTION TABLE, NAME=LEAFLET_AXES_TABLE\nCOORD3D, COORD3D\n"
      << "*DISTRIBUTION, NAME=LEAFLET_AXES, LOCATION=ELEMENT, TABLE=LEAFLET_AXES_TABLE\n"
      << ", " << Numbers({ 1, 0, 0, 0, 1, 0 }) << "\n";
  std::string line;
  for (int e : plan.LeafletElements)
  {
    const Point3 a = model.FiberDirection[e].normalized();
    const Point3 b = model.CrossFiberDirection[e].normalized();
    line.clear();
    AppendId(line, e + 1);
    for (double v : { a.x(), a.y(), a.z(), b.x(), b.y(), b.z() })
    {
      line += ", ";
      AppendNumber(line, v);
    }
    line += '\n';
    out.write(line.data(), static_cast<std::streamsize>(line.size()));
  }
  out << "*ORIENTATION, NAME=ORI_LEAFLET, SYSTEM=RECTANGULAR\nLEAFLET_AXES\n3, 0.\n";
}

void WriteFungMaterial(std::ostream& out,
                       const std::string& name,
                       const FungLeaflet& f,
                       const DeckOptions& o)
{
  const double small = std::min(f.A1, f.A2);
  const double shear = o.FungShearFraction * small;
  const double outOfPlane = o.FungOutOfPlaneFraction * small;
  const double d = 2.0 / (o.BulkToShearRatio * FungShearModulus(f));
  out << "*MATERIAL, NAME=" << name << "\n"
      << "** Thesis eqs. 10-12: W = C/2 (exp(Q) - 1), Q = A1 E11^2 + A2 E22^2 + 2 A3 E11 E22 with\n"
      << "** C = " << Number(f.C) << " MPa, A1 = " << Number(f.A1) << ", A2 = " << Number(f.A2)
      << ", A3 = " << Number(f.A3) << ", mapped to c = C, b1111 = A1, b2222 = A2, b1122 = A3,\n"
      << "** b1212 = " << Number(o.FungShearFraction) << " min(A1, A2) (no shear data), b3333 = "
      << "b1313 = b2323 = " << Number(o.FungOutOfPlaneFraction) << " min(A1, A2), b1133 = b2233 "
      << "= 0,\n** D = 2 / (" << Number(o.BulkToShearRatio) << " mu). The orthotropic Q sums each "
      << "shear constant over both\n** orders, b1212 (E12^2 + E21^2) = 2 b1212 E12^2; the thesis "
      << "law has no shear term.\n"
      << "** Data lines b-first: b1111, b1122, b2222, b1133, b2233, b3333, b1212, b1313 / b2323, c, "
      << "D,\n** the order of two independent public writers and readers of Abaqus input (no copy "
      << "of\n** the manual's own list was found). Written in the keyword form of Abaqus 6.14; newer "
      << "releases\n** spell it DEFINITION=FUNG-ORTHOTROPIC.\n"
      << "*ANISOTROPIC HYPERELASTIC, FUNG-ORTHOTROPIC\n"
      << Numbers({ f.A1, f.A3, f.A2, 0, 0, outOfPlane, shear, outOfPlane }) << "\n"
      << Numbers({ outOfPlane, f.C, d }) << "\n";
}

void WriteMassAndDamping(std::ostream& out, const DeckOptions& o)
{
  out << "*DENSITY\n"
      << Number(o.Density) << "\n*DAMPING, ALPHA=" << Number(o.MassDampingAlpha) << "\n";
}

void WriteSectionsAndMaterials(std::ostream& out,
                               const FEModel& model,
                               const DeckPlan& plan,
                               const DeckOptions& o)
{
  std::vector<std::string> written;
  for (const Section& section : plan.Sections)
  {
    const bool leaflet = IsLeafletRole(section.Role);
    if (leaflet)
    {
      const FungLeaflet& fung = LeafletFung(o, section.Role);
      // Shells with anisotropic hyperelasticity need a given transverse shear stiffness:
      // K = 5/6 G t, G the Fung law's small-strain shear modulus.
      const double k = 5.0 / 6.0 * FungShearModulus(fung) * o.LeafletThickness;
      out << "** Leaflet section " << section.SetName << " (" << section.Elements.size()
          << " shells)\n*SHELL SECTION, ELSET=" << section.SetName
          << ", MATERIAL=" << section.Material << ", ORIENTATION=ORI_LEAFLET\n"
          << Number(o.LeafletThickness) << ", " << o.ShellSectionPoints << "\n"
          << "*TRANSVERSE SHEAR STIFFNESS\n"
          << Numbers({ k, k, 0 }) << "\n";
    }
    else
    {
      out << "** Chordae section " << section.SetName << " (" << section.Elements.size()
          << " trusses)\n*SOLID SECTION, ELSET=" << section.SetName
          << ", MATERIAL=" << section.Material << "\n"
          << Number(ChordaeFor(o, section.Role, model).Area) << "\n";
    }
    if (std::find(written.begin(), written.end(), section.Material) != written.end())
    {
      continue;
    }
    written.push_back(section.Material);
    if (leaflet)
    {
      WriteFungMaterial(out, section.Material, LeafletFung(o, section.Role), o);
    }
    else
    {
      const ChordaeMaterial chord = ChordaeFor(o, section.Role, model);
      out << "*MATERIAL, NAME=" << section.Material << "\n*ELASTIC\n"
          << Numbers({ chord.YoungsModulus, chord.PoissonRatio }) << "\n";
    }
    WriteMassAndDamping(out, o);
  }
}

void WriteLoadsAndContact(std::ostream& out, const DeckPlan& plan, const DeckOptions& o)
{
  out << "** Transvalvular pressure over one cycle, fraction of the peak (+ closes the valve).\n"
      << "*AMPLITUDE, NAME=CARDIAC_CYCLE, DEFINITION=TABULAR\n";
  for (const PressurePoint& p : o.PressureCurve)
  {
    out << Numbers({ p.Time, p.Fraction }) << "\n";
  }
  for (const RepairStep& step : plan.RepairSteps)
  {
    out << "*AMPLITUDE, NAME=" << step.Kind->Step << "_RAMP, DEFINITION=SMOOTH STEP\n"
        << Numbers({ 0, 0, o.SutureStepTime, 1 }) << "\n";
  }
  if (plan.LeafletElements.empty())
  {
    return;
  }
  out << "** Element normals point to the ventricle: the ventricular face is SPOS, and a\n"
      << "** positive pressure on it pushes the leaflets toward the atrium.\n"
      << "*SURFACE, TYPE=ELEMENT, NAME=" << VentricularSurfaceName << "\n"
      << LeafletSetName << ", SPOS\n"
      << "** Both faces (no face label) for leaflet self-contact.\n"
      << "*SURFACE, TYPE=ELEMENT, NAME=" << ContactSurfaceName << "\n"
      << LeafletSetName << "\n"
      << "*SURFACE INTERACTION, NAME=LEAFLET_FRICTION\n*FRICTION\n"
      << Number(o.FrictionCoefficient) << "\n"
      << "** General contact, enforced by the penalty method (its default in Abaqus/Explicit\n"
      << "** and Abaqus/Standard).\n"
      << "*CONTACT\n*CONTACT INCLUSIONS\n"
      << ContactSurfaceName << "\n"
      << "*CONTACT PROPERTY ASSIGNMENT\n, , LEAFLET_FRICTION\n";
}

void WriteProcedure(std::ostream& out, const std::string& name, double period, const DeckOptions& o)
{
  if (o.Procedure == StepProcedure::ExplicitDynamic)
  {
    out << "*STEP, NAME=" << name << ", NLGEOM=YES\n*DYNAMIC, EXPLICIT\n, " << Number(period)
        << "\n";
  }
  else
  {
    out << "*STEP, NAME=" << name << ", NLGEOM=YES, INC=1000000\n*DYNAMIC\n"
        << Numbers({ o.ImplicitInitialIncrement,
                     period,
                     o.ImplicitMinimumIncrement,
                     o.ImplicitMaximumIncrement })
        << "\n";
  }
}

void WriteOutput(std::ostream& out, const DeckPlan& plan, const DeckOptions& o)
{
  out << "*OUTPUT, FIELD, NUMBER INTERVAL=" << o.OutputIntervals << "\n*NODE OUTPUT\nU, V\n"
      << "** S of the T3D2 chordae is their axial truss stress.\n*ELEMENT OUTPUT\nS, LE\n";
  if (!plan.LeafletElements.empty())
  {
    out << "** CSTRESS: contact pressure CPRESS and shear CSHEAR.\n*CONTACT OUTPUT\nCSTRESS\n";
  }
  out << "*END STEP\n";
}
}

void WriteAbaqusBody(std::ostream& out,
                     const FEModel& model,
                     const DeckPlan& plan,
                     const DeckOptions& o)
{
  if (!plan.LeafletElements.empty())
  {
    WriteOrientation(out, model, plan);
  }
  WriteSectionsAndMaterials(out, model, plan, o);
  WriteLoadsAndContact(out, plan, o);
  out << "** Papillary tips carry trusses only, whose nodes have translations only.\n";
  WriteSupports(out, plan, LastFixedDof(o.Fixity), 3);
  // Each repair in a step of its own, at zero pressure; the earlier ones are held.
  for (std::size_t k = 0; k < plan.RepairSteps.size(); ++k)
  {
    const RepairStep& step = plan.RepairSteps[k];
    WriteProcedure(out, step.Kind->Step, o.SutureStepTime, o);
    WriteHeldRepairs(out, model, plan, k);
    out << "** " << step.Kind->Applied << "\n*BOUNDARY, AMPLITUDE=" << step.Kind->Step << "_RAMP\n";
    WriteRepairBoundary(out, model, step);
    WriteOutput(out, plan, o);
  }
  WriteProcedure(out, "CARDIAC_CYCLE", o.CycleStepTime, o);
  WriteHeldRepairs(out, model, plan, plan.RepairSteps.size());
  if (!plan.LeafletElements.empty())
  {
    out << "*DSLOAD, AMPLITUDE=CARDIAC_CYCLE\n"
        << VentricularSurfaceName << ", P, " << Number(o.PeakSystolicPressure) << "\n";
  }
  WriteOutput(out, plan, o);
}
}
}
