// SPDX-License-Identifier: BSD-3-Clause
// Deck writer core: golden decks of a tiny valve in both dialects, numbers, section plan,
// every bad input, the atomic file write, and the valve-like model's deck.
//
// Usage: TestAbaqusDeck                  runs the checks
//        TestAbaqusDeck --write-valve-like DIR
//                                        also writes the valve-like decks (with and without a
//                                        resection, both dialects) into DIR for the ccx and
//                                        meshio checks of Testing/Python.
#include "AbaqusDeck.h"
#include "DeckSections.h"
#include "DeckTestModels.h"
#include "TestHarness.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

using namespace mitral;

namespace
{
std::string DataFolder()
{
  const std::string source = __FILE__; // .../Testing/Cxx/TestAbaqusDeck.cxx
  return source.substr(0, source.rfind("/Cxx/")) + "/Data/";
}

std::string ReadFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> Lines(const std::string& text)
{
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
  {
    lines.push_back(line);
  }
  return lines;
}

std::string Deck(const FEModel& model, const DeckOptions& options)
{
  std::ostringstream out;
  std::string error;
  const bool ok = WriteDeck(model, options, out, &error);
  CHECK(ok);
  if (!ok)
  {
    std::cerr << error << "\n";
  }
  return out.str();
}

void CompareToGolden(const std::string& deck, const std::string& goldenName)
{
  const std::string golden = ReadFile(DataFolder() + goldenName);
  CHECK(!golden.empty());
  const std::vector<std::string> expected = Lines(golden), actual = Lines(deck);
  int shown = 0;
  for (std::size_t i = 0; i < std::max(expected.size(), actual.size()) && shown < 5; ++i)
  {
    const std::string e = i < expected.size() ? expected[i] : "<end of golden>";
    const std::string a = i < actual.size() ? actual[i] : "<end of deck>";
    if (e != a)
    {
      std::cerr << goldenName << ":" << i + 1 << ": expected \"" << e << "\"\n"
                << std::string(goldenName.size() + 2 + std::to_string(i + 1).size(), ' ')
                << "  written  \"" << a << "\"\n";
      ++shown;
      ++mitraltest::Failures();
    }
  }
  std::cout << goldenName << ": " << actual.size() << " lines compared\n";
}

void TestGoldenDecks()
{
  DeckOptions options;
  CompareToGolden(Deck(mitraltest::TinyValve(), options), "tiny_valve.inp");
  options.Dialect = DeckDialect::CalculiX;
  CompareToGolden(Deck(mitraltest::TinyValve(), options), "tiny_valve_calculix.inp");
}

/// The Fung law's data lines in the order public Abaqus writers and readers use: the nine b
/// constants first (b1111, b1122, b2222, b1133, b2233, b3333, b1212, b1313 / b2323), then c and D.
void TestFungDataLineOrder()
{
  DeckOptions options;
  options.AnteriorFung = { 0.007, 210.0, 110.0, 30.0 };
  const std::vector<std::string> lines = Lines(Deck(mitraltest::TinyValve(), options));
  std::size_t keyword = 0;
  while (keyword < lines.size() && lines[keyword] != "*ANISOTROPIC HYPERELASTIC, FUNG-ORTHOTROPIC")
  {
    ++keyword;
  }
  CHECK(keyword + 2 < lines.size());
  if (keyword + 2 >= lines.size())
  {
    return;
  }
  const auto values = [](const std::string& line) {
    std::vector<double> numbers;
    std::istringstream in(line);
    for (std::string item; std::getline(in, item, ',');)
    {
      numbers.push_back(std::stod(item));
    }
    return numbers;
  };
  const std::vector<double> first = values(lines[keyword + 1]);
  const std::vector<double> second = values(lines[keyword + 2]);
  CHECK(first.size() == 8 && second.size() == 3);
  if (first.size() != 8 || second.size() != 3)
  {
    return;
  }
  const double small = 110.0;
  CHECK_NEAR(first[0], 210.0, 0.0);                                    // b1111 = A1
  CHECK_NEAR(first[1], 30.0, 0.0);                                     // b1122 = A3
  CHECK_NEAR(first[2], 110.0, 0.0);                                    // b2222 = A2
  CHECK_NEAR(first[3], 0.0, 0.0);                                      // b1133
  CHECK_NEAR(first[4], 0.0, 0.0);                                      // b2233
  CHECK_NEAR(first[5], options.FungOutOfPlaneFraction * small, 1e-12); // b3333
  CHECK_NEAR(first[6], options.FungShearFraction * small, 1e-12);      // b1212
  CHECK_NEAR(first[7], options.FungOutOfPlaneFraction * small, 1e-12); // b1313
  CHECK_NEAR(second[0], options.FungOutOfPlaneFraction * small, 1e-12); // b2323
  CHECK_NEAR(second[1], 0.007, 0.0);                                    // c = C
  const double mu = 0.007 * (210.0 + 110.0 + 2.0 * 30.0) / 12.0;
  CHECK_NEAR(second[2], 2.0 / (options.BulkToShearRatio * mu), 1e-12); // D
}

void TestNumbers()
{
  CHECK(deck::Number(0.0) == "0.");
  CHECK(deck::Number(-0.0) == "0.");
  CHECK(deck::Number(1.0) == "1.");
  CHECK(deck::Number(-3.0) == "-3.");
  CHECK(deck::Number(0.51) == "0.51");
  CHECK(deck::Number(1.1e-9) == "1.1e-09");
  CHECK(deck::Number(120.0 * 1.33322e-4) == "0.01599864");
  CHECK(deck::Number(1.0 / 3.0) == "0.3333333333333333");
  CHECK(deck::Number(100.0) == "100.");
  CHECK(deck::Number(1e20) == "1.e+20");
  CHECK(deck::Number(1e-5) == "1.e-05"); // ccx reads no *SPRING stiffness of "1e-05"
  CHECK(deck::Number(-2e-7) == "-2.e-07");
  // Random doubles over 24 decades: at most 20 characters, at least 14 significant digits
  // kept, and exact (shortest round trip) wherever 17 digits fit, e.g. for 0.1 <= |x| < 1000.
  unsigned long long state = 12345;
  auto next = [&state]()
  {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return state >> 11; // 53 random bits
  };
  int exact = 0, total = 0;
  for (int i = 0; i < 20000; ++i)
  {
    const double mantissa = double(next()) / double(1ull << 53) * 2.0 - 1.0;
    const int decade = int(next() % 25) - 12;
    const double value = mantissa * std::pow(10.0, decade);
    const std::string text = deck::Number(value);
    CHECK(text.size() <= 20);
    const double back = std::strtod(text.c_str(), nullptr);
    CHECK(std::fabs(back - value) <= 1e-13 * std::fabs(value));
    if (std::fabs(value) >= 0.1 && std::fabs(value) < 1000.0)
    {
      CHECK(back == value);
    }
    exact += back == value;
    ++total;
  }
  std::cout << "numbers: " << exact << " of " << total << " random doubles read back exactly\n";
  CHECK(deck::Number(-8.4983083464719694e-16) == "-8.498308346472e-16");
}

void TestSectionPlan()
{
  FEModel model = mitraltest::TinyValve();
  model.ElementSets[1].second.clear(); // the quad is in no leaflet set now
  const deck::DeckPlan plan = deck::PlanDeck(model);
  std::vector<int> sectionOf(model.GetNumberOfElements(), -1);
  for (std::size_t s = 0; s < plan.Sections.size(); ++s)
  {
    for (int e : plan.Sections[s].Elements)
    {
      CHECK(sectionOf[e] == -1); // in exactly one section
      sectionOf[e] = int(s);
    }
  }
  for (int s : sectionOf)
  {
    CHECK(s >= 0);
  }
  CHECK(plan.Sections.size() == 3);
  CHECK(plan.Sections[1].SetName == "SEC_LEAFLET");
  CHECK(plan.Sections[1].Material == "LEAFLET_ANTERIOR");
  CHECK(plan.SutureNodes == std::vector<int>({ 5, 6 }));
  const std::string text = Deck(model, DeckOptions());
  CHECK(text.find("*SHELL SECTION, ELSET=SEC_LEAFLET, MATERIAL=LEAFLET_ANTERIOR") !=
        std::string::npos);
  CHECK(text.find("LEAFLET_POSTERIOR") == std::string::npos);

  // An empty set is left out (a set needs members), and so are its supports.
  FEModel sparse = mitraltest::TinyValve();
  sparse.NodeSets[2].second.clear(); // PAPILLARY_1
  const std::string loose = Deck(sparse, DeckOptions());
  CHECK(loose.find("** PAPILLARY_1 is empty: a set needs members, so it is left out.\n") !=
        std::string::npos);
  CHECK(loose.find("NSET=PAPILLARY_1") == std::string::npos);
  CHECK(loose.find("PAPILLARY_1, 1, 3") == std::string::npos);

  // Without a suture there is no suture step, and the cycle starts at once.
  model.SutureDisplacement.clear();
  const std::string intact = Deck(model, DeckOptions());
  CHECK(intact.find("NAME=SUTURE") == std::string::npos);
  CHECK(intact.find("*STEP, NAME=CARDIAC_CYCLE, NLGEOM=YES") != std::string::npos);

  DeckOptions implicit;
  implicit.Procedure = StepProcedure::Implicit;
  implicit.Fixity = BoundaryFixity::Encastre;
  const std::string standard = Deck(mitraltest::TinyValve(), implicit);
  CHECK(standard.find("*DYNAMIC, EXPLICIT") == std::string::npos);
  CHECK(standard.find("*STEP, NAME=SUTURE, NLGEOM=YES, INC=1000000\n*DYNAMIC\n0.0001, 0.1, "
                      "1.e-09, 0.005\n") != std::string::npos);
  CHECK(standard.find("ANNULUS, 1, 6\nPAPILLARY_1, 1, 3\n") != std::string::npos);
}

/// Expects WriteDeck to refuse @p model / @p options with a message containing @p needle.
void ExpectRefused(const FEModel& model, const DeckOptions& options, const std::string& needle)
{
  std::ostringstream out;
  std::string error;
  const bool ok = WriteDeck(model, options, out, &error);
  CHECK(!ok);
  CHECK(out.str().empty());
  const bool named = error.find(needle) != std::string::npos;
  CHECK(named);
  if (ok || !named)
  {
    std::cerr << "  expected a message with \"" << needle << "\", got: " << error << "\n";
  }
}

void TestBadInput()
{
  const FEModel good = mitraltest::TinyValve();
  const DeckOptions options;
  CHECK(ValidateDeckInput(good, options).empty());

  ExpectRefused(FEModel(), options, "no elements");
  FEModel m = good;
  m.ElementSets[0].first = "anterior";
  ExpectRefused(m, options, "'anterior' is not a valid Abaqus name");
  m = good;
  m.NodeSets[0].first = "9LIVES";
  ExpectRefused(m, options, "'9LIVES' is not a valid Abaqus name");
  m = good;
  m.NodeSets[1].first = "FREE EDGE";
  ExpectRefused(m, options, "'FREE EDGE'");
  m = good;
  m.ElementSets.push_back({ "SEC_ANTERIOR", { 0 } });
  ExpectRefused(m, options, "'SEC_ANTERIOR' is reserved");
  m = good;
  m.FiberDirection[1] = Point3::Zero();
  ExpectRefused(m, options, "leaflet element 2: FiberDirection is missing or zero");
  m = good;
  m.CrossFiberDirection.clear();
  ExpectRefused(m, options, "leaflet element 1: CrossFiberDirection is missing or zero");
  m = good;
  m.CrossFiberDirection[2] = Point3(-2, 0, 0);
  ExpectRefused(m,
                options,
                "leaflet element 3: FiberDirection and CrossFiberDirection are "
                "parallel");
  m = good;
  m.FiberDirection.clear();
  m.CrossFiberDirection.clear();
  DeckOptions calculix;
  calculix.Dialect = DeckDialect::CalculiX;
  CHECK(ValidateDeckInput(m, calculix).empty()); // the isotropic substitute needs no axes
  m = good;
  m.Kinds[2] = ElementKind::Triangle; // a quad's 4 nodes declared as a triangle
  ExpectRefused(m, options, "element 3 has 4 nodes");
  m = good;
  m.Connectivity[0] = 42;
  ExpectRefused(m, options, "element 1 uses node 43, outside 1..10");
  m = good;
  m.ElementSets[1].second.push_back(0);
  ExpectRefused(m, options, "element 1 is in both ANTERIOR and POSTERIOR");
  m = good;
  m.NodeSets.erase(m.NodeSets.begin());
  ExpectRefused(m, options, "no ANNULUS node set");
  m = good;
  m.SutureDisplacement[4] = Point3(0, 0, 1);
  ExpectRefused(m, options, "node 5 has a non-zero SutureDisplacement but is in no CUT_EDGE node set");

  DeckOptions bad;
  bad.LeafletThickness = -0.51;
  ExpectRefused(good, bad, "leaflet thickness (mm) must be positive, got -0.51");
  bad = DeckOptions();
  bad.LeafletThickness = 0.0;
  ExpectRefused(good, bad, "leaflet thickness (mm) must be positive, got 0.");
  bad = DeckOptions();
  bad.MainChordae.YoungsModulus = -40.0;
  ExpectRefused(good, bad, "main chordae Young's modulus (MPa) must be positive, got -40.");
  bad = DeckOptions();
  bad.SubChordae.Area = 0.0;
  ExpectRefused(good, bad, "sub chordae area (mm^2) must be positive, got 0.");
  bad = DeckOptions();
  bad.Density = -1.1e-9;
  ExpectRefused(good, bad, "density (t/mm^3) must be positive, got -1.1e-09");
  bad = DeckOptions();
  bad.PosteriorFung.C = 0.0;
  ExpectRefused(good, bad, "posterior Fung C (MPa) must be positive, got 0.");
  bad = DeckOptions();
  bad.AnteriorFung.A3 = 500.0;
  ExpectRefused(good, bad, "anterior Fung A3 = 500. makes Q indefinite");
  bad = DeckOptions();
  bad.PressureCurve = { { 0.0, 0.0 }, { 0.5, 1.0 }, { 0.4, 0.0 } };
  ExpectRefused(good, bad, "pressure curve point 3 (0.4 s, 0.)");

  // Several problems are all reported, one line each.
  m = good;
  m.ElementSets[0].first = "bad name";
  bad = DeckOptions();
  bad.LeafletThickness = -1.0;
  const std::vector<std::string> problems = ValidateDeckInput(m, bad);
  CHECK(problems.size() == 2);
}

bool Exists(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}

std::vector<std::string> Entries(const std::string& folder)
{
  std::vector<std::string> names;
  if (DIR* dir = ::opendir(folder.c_str()))
  {
    while (dirent* entry = ::readdir(dir))
    {
      const std::string name = entry->d_name;
      if (name != "." && name != "..")
      {
        names.push_back(name);
      }
    }
    ::closedir(dir);
  }
  return names;
}

/// A model with every repair: the suture of TinyValve, an edge-to-edge stitch of the free-edge
/// nodes 5 and 8, an annuloplasty ring moving annulus node 4, and the chord as a neochord of
/// its own material. Both dialects apply them in the order suture, stitch, ring, each in its own
/// step, hold every earlier one, and give NEOCHORDAE its own section.
void TestRepairSteps()
{
  FEModel m = mitraltest::TinyValve();
  m.NodeSets.push_back({ "STITCH_ANTERIOR", { 4 } });
  m.NodeSets.push_back({ "STITCH_POSTERIOR", { 7 } });
  m.StitchDisplacement.assign(10, Point3::Zero());
  m.StitchDisplacement[4] = Point3(1.25, 0, 0);
  m.StitchDisplacement[7] = Point3(-1.25, 0, 0);
  m.AnnulusDisplacement.assign(10, Point3::Zero());
  m.AnnulusDisplacement[3] = Point3(-0.5, 0.25, 0);
  m.ElementSets[2] = { "NEOCHORDAE", { 3, 4 } };
  m.NeochordModulus = 60.0;
  m.NeochordDiameter = 0.5;

  const deck::DeckPlan plan = deck::PlanDeck(m);
  CHECK(plan.RepairSteps.size() == 3);
  CHECK(std::string(plan.RepairSteps[0].Kind->Step) == "SUTURE");
  CHECK(std::string(plan.RepairSteps[1].Kind->Step) == "STITCH");
  CHECK(plan.RepairSteps[1].Nodes == std::vector<int>({ 4, 7 }));
  CHECK(std::string(plan.RepairSteps[2].Kind->Step) == "ANNULOPLASTY");
  CHECK(plan.RepairSteps[2].Nodes == std::vector<int>({ 0, 1, 2, 3 }));
  CHECK(deck::RepairNodes(plan) == std::vector<int>({ 0, 1, 2, 3, 4, 5, 6, 7 }));
  CHECK(plan.Sections.back().Role == deck::SectionRole::Neochordae);
  const ChordaeMaterial neochord = deck::ChordaeFor(DeckOptions(), deck::SectionRole::Neochordae, m);
  CHECK_NEAR(neochord.YoungsModulus, 60.0, 1e-12);
  CHECK_NEAR(neochord.Area, 0.25 * Pi * 0.25, 1e-12);

  for (DeckDialect dialect : { DeckDialect::Abaqus, DeckDialect::CalculiX })
  {
    DeckOptions options;
    options.Dialect = dialect;
    std::ostringstream out;
    std::string error;
    CHECK(WriteDeck(m, options, out, &error));
    const std::string text = out.str();
    const std::string name = dialect == DeckDialect::Abaqus ? "Abaqus" : "CalculiX";
    // Steps in order, the cycle last.
    const std::size_t stitch = text.find("Edge-to-edge stitch: each stitched");
    const std::size_t ring = text.find("Annuloplasty: each annulus node the ring covers");
    const std::size_t suture = text.find("Suture: each cut-edge node");
    CHECK(suture != std::string::npos && stitch != std::string::npos && ring != std::string::npos);
    CHECK(suture < stitch && stitch < ring);
    // The stitch's motion of node 5 and the ring's of node 4 are written as given.
    CHECK(text.find("5, 1, 1, 1.25\n") != std::string::npos);
    CHECK(text.find("8, 1, 1, -1.25\n") != std::string::npos);
    CHECK(text.find("4, 1, 1, -0.5\n4, 2, 2, 0.25\n") != std::string::npos);
    // The cycle (last step) holds all three repairs.
    const std::size_t cycle = text.rfind("*STEP");
    CHECK(text.find("The suture is held.", cycle) != std::string::npos);
    CHECK(text.find("The stitch is held.", cycle) != std::string::npos);
    CHECK(text.find("The ring is held.", cycle) != std::string::npos);
    // The ring step (before the cycle) holds the stitch before it.
    CHECK(text.find("The stitch is held.", stitch) < cycle);
    if (dialect == DeckDialect::Abaqus)
    {
      CHECK(text.find("ELSET=SEC_NEOCHORDAE, MATERIAL=NEOCHORDAE_EPTFE") != std::string::npos);
      CHECK(text.find("*MATERIAL, NAME=NEOCHORDAE_EPTFE\n*ELASTIC\n60., 0.45\n") !=
            std::string::npos);
    }
    else
    {
      // CalculiX: each neochord a tension-only SPRINGA cable of the suture's E A / L, its chain
      // left out of the elements and sets.
      CHECK(text.find("*ELEMENT, TYPE=SPRINGA, ELSET=NEOCHORD_CABLE_") != std::string::npos);
      CHECK(text.find(", NONLINEAR\n0., ") != std::string::npos);
      CHECK(text.find("SEC_NEOCHORDAE: E = 60. MPa") != std::string::npos);
      CHECK(text.find("ELSET=SEC_NEOCHORDAE, MATERIAL=") == std::string::npos);
      CHECK(text.find("*ELSET, ELSET=NEOCHORDAE\n") == std::string::npos);
    }
    std::printf("repair steps (%s): suture, stitch and ring steps written and held\n", name.c_str());
  }

  FEModel bad = m;
  bad.StitchDisplacement[5] = Point3(0, 0, 1);
  ExpectRefused(bad, DeckOptions(), "node 6 has a non-zero StitchDisplacement but is in no STITCH_ node set");
  bad = m;
  bad.AnnulusDisplacement[8] = Point3(0, 0, 1);
  ExpectRefused(bad, DeckOptions(), "node 9 has a non-zero AnnulusDisplacement but is in no ANNULUS node set");
}

std::size_t Count(const std::string& text, const std::string& needle)
{
  std::size_t count = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1))
  {
    ++count;
  }
  return count;
}

/// CalculiX steps: damped dynamics from the ring on for a deck with a ring (Automatic), static
/// otherwise, and either one throughout when asked for.
void TestCalculixStepProcedures()
{
  FEModel ringed = mitraltest::TinyValve();
  ringed.AnnulusDisplacement.assign(10, Point3::Zero());
  ringed.AnnulusDisplacement[3] = Point3(-0.5, 0.25, 0);
  DeckOptions options;
  options.Dialect = DeckDialect::CalculiX;

  const std::string dynamic = Deck(ringed, options);
  CHECK(
    Count(dynamic, "*STEP, NLGEOM, INC=1000, AMPLITUDE=RAMP\n*DYNAMIC\n0.01, 1., 1.e-06, 0.05\n") ==
    2); // the ring, then the pressure
  // The tiny valve's suture before the ring stays static.
  CHECK(Count(dynamic, "*STATIC") == 1 && dynamic.find("*STATIC") < dynamic.find("*DYNAMIC"));
  // ccx needs energy output in the first step to follow a static step with a dynamic one.
  CHECK(Count(dynamic, "*EL FILE\nS, E, ENER\n") == 1 &&
        dynamic.find("*EL FILE\nS, E, ENER\n") < dynamic.find("*DYNAMIC"));
  // Every material with a density is damped, and the steps write the velocities.
  CHECK(Count(dynamic, "*DENSITY\n") >= 2);
  CHECK(Count(dynamic, "*DAMPING, ALPHA=10000.\n") == Count(dynamic, "*DENSITY\n"));
  CHECK(Count(dynamic, "\nU, RF, V\n") == 2);
  // The pressure rises over half its step and is held for the other half.
  const std::size_t amplitude = dynamic.find("*AMPLITUDE, NAME=SYSTOLE\n0., 0., 0.5, 1., 1., 1.\n");
  CHECK(amplitude != std::string::npos && amplitude < dynamic.find("*STEP"));
  CHECK(dynamic.find("*DLOAD, AMPLITUDE=SYSTOLE\nLEAFLETS, P, -0.01599864\n") >
        dynamic.rfind("*STEP"));

  options.CalculixProcedure = CalculixStepProcedure::Static;
  const std::string still = Deck(ringed, options);
  CHECK(Count(still, "*STEP, NLGEOM, INC=1000\n*STATIC\n") == 3);
  CHECK(Count(still, "*DYNAMIC") + Count(still, "*DAMPING") + Count(still, "*AMPLITUDE") +
          Count(still, "ENER") ==
        0);
  CHECK(still.find("*DLOAD\nLEAFLETS, P, -0.01599864\n") != std::string::npos);

  // Without a ring Automatic is static; DampedDynamic makes the suture and pressure steps
  // dynamic.
  options.CalculixProcedure = CalculixStepProcedure::Automatic;
  const std::string intact = Deck(mitraltest::TinyValve(), options);
  CHECK(Count(intact, "*STATIC") == 2 && Count(intact, "*DYNAMIC") == 0);
  options.CalculixProcedure = CalculixStepProcedure::DampedDynamic;
  options.CalculixMassDamping = 2500.0;
  const std::string damped = Deck(mitraltest::TinyValve(), options);
  CHECK(Count(damped, "*DYNAMIC") == 2 && Count(damped, "*STATIC") == 0);
  CHECK(Count(damped, "*DAMPING, ALPHA=2500.\n") == Count(damped, "*DENSITY\n"));

  options.CalculixMassDamping = 0.0;
  ExpectRefused(ringed, options, "CalculiX mass damping (1/s) must be positive, got 0.");
  std::printf("CalculiX steps: damped dynamic with a ring, static without, as asked otherwise\n");
}

void TestAtomicWrite()
{
  char pattern[] = "/tmp/mitralkit-deck-XXXXXX";
  const std::string folder = ::mkdtemp(pattern);
  const std::string path = folder + "/valve.inp";
  const FEModel model = mitraltest::TinyValve();
  const DeckOptions options;
  std::string error;

  // A good write replaces nothing, leaves only the deck, and holds what WriteDeck streams.
  CHECK(WriteDeckFile(model, options, path, &error));
  CHECK(ReadFile(path) == Deck(model, options));
  CHECK(Entries(folder) == std::vector<std::string>({ "valve.inp" }));

  // An injected failure half-way leaves the existing deck untouched and no temporary.
  std::ofstream(path) << "previous deck\n";
  const bool injected = WriteTextFileAtomically(
    path,
    [](std::ostream& out, std::string* reason)
    {
      out << "*HEADING\npartial";
      *reason = "injected failure";
      return false;
    },
    &error);
  CHECK(!injected);
  CHECK(error == "cannot write '" + path + "': injected failure");
  CHECK(ReadFile(path) == "previous deck\n");
  CHECK(Entries(folder) == std::vector<std::string>({ "valve.inp" }));

  // Bad input: no file, the existing one untouched.
  CHECK(!WriteDeckFile(FEModel(), options, path, &error));
  CHECK(error.find("no elements") != std::string::npos);
  CHECK(ReadFile(path) == "previous deck\n");
  CHECK(!WriteDeckFile(FEModel(), options, folder + "/new.inp", &error));
  CHECK(!Exists(folder + "/new.inp"));

  // A folder that does not exist: the error names the path and the system's reason.
  const std::string missing = folder + "/no/such/folder/valve.inp";
  CHECK(!WriteDeckFile(model, options, missing, &error));
  CHECK(error.find(missing) != std::string::npos);
  CHECK(error.find(std::strerror(ENOENT)) != std::string::npos);
  std::cout << "unwritable path: " << error << "\n";

  // The rename fails when the target is a folder: the folder and its content survive.
  const std::string target = folder + "/taken";
  ::mkdir(target.c_str(), 0755);
  std::ofstream(target + "/inside.txt") << "kept\n";
  CHECK(!WriteDeckFile(model, options, target, &error));
  CHECK(error.find("rename") != std::string::npos);
  CHECK(ReadFile(target + "/inside.txt") == "kept\n");
  CHECK(Entries(folder).size() == 2);

  // A read-only folder (not enforced for root, which may write anyway).
  const std::string locked = folder + "/locked";
  ::mkdir(locked.c_str(), 0755);
  std::ofstream(locked + "/valve.inp") << "previous deck\n";
  ::chmod(locked.c_str(), 0555);
  if (::geteuid() != 0)
  {
    CHECK(!WriteDeckFile(model, options, locked + "/valve.inp", &error));
    CHECK(error.find(std::strerror(EACCES)) != std::string::npos);
    CHECK(ReadFile(locked + "/valve.inp") == "previous deck\n");
    CHECK(Entries(locked).size() == 1);
  }
  else
  {
    std::cout << "read-only folder check skipped: running as root\n";
  }
  ::chmod(locked.c_str(), 0755);

  for (const std::string& file : { locked + "/valve.inp", target + "/inside.txt", path })
  {
    ::unlink(file.c_str());
  }
  ::rmdir(locked.c_str());
  ::rmdir(target.c_str());
  ::rmdir(folder.c_str());
}

int CountLinesStarting(const std::string& text, const std::string& prefix)
{
  int count = 0;
  for (const std::string& line : Lines(text))
  {
    count += line.rfind(prefix, 0) == 0;
  }
  return count;
}

/// The number of data lines in the blocks whose keyword line starts with @p keyword.
int CountDataLines(const std::string& text, const std::string& keyword)
{
  int count = 0;
  bool inside = false;
  for (const std::string& line : Lines(text))
  {
    if (line.rfind("*", 0) == 0)
    {
      inside = line.rfind(keyword, 0) == 0;
    }
    else if (inside && line.rfind("**", 0) != 0 && !line.empty())
    {
      ++count;
    }
  }
  return count;
}

/// CalculixChordaeCables on the valve-like model (24 main chordae, each two chains at its
/// branch node, and 96 sub chordae, of 6 elements): 144 tension-only SPRINGA cables of E A / L
/// and no beams; the 4 + 5 interior nodes of each main and sub chord held; the 24 branch nodes
/// get the stabilising springs beside the 1680 free leaflet nodes. The default deck keeps B31
/// beams and no cables.
void TestCableChordae()
{
  const FEModel model = mitraltest::ValveLike(false);
  DeckOptions options;
  options.Dialect = DeckDialect::CalculiX;
  const std::string beams = Deck(model, options);
  CHECK(CountDataLines(beams, "*ELEMENT, TYPE=B31") == 720);
  CHECK(CountLinesStarting(beams, "*ELEMENT, TYPE=SPRINGA") == 0);
  CHECK(CountDataLines(beams, "*ELEMENT, TYPE=SPRING1") == 3 * 1680);

  options.CalculixChordaeCables = true;
  const std::string cables = Deck(model, options);
  CHECK(cables.find("TYPE=B31") == std::string::npos);
  CHECK(cables.find("*BEAM SECTION") == std::string::npos);
  CHECK(cables.find("*ELSET, ELSET=CHORDAE_MAIN\n") == std::string::npos);
  CHECK(CountLinesStarting(cables, "*ELEMENT, TYPE=SPRINGA, ELSET=CHORD_CABLE_") == 144);
  CHECK(CountDataLines(cables, "*ELEMENT, TYPE=SPRING1") == 3 * (1680 + 24));
  CHECK(cables.find("The 24 branch nodes") != std::string::npos);
  // Each cable's law: slack (0) in compression, E A at one length of elongation; E A is
  // 40 MPa × 4 mm2 for main and sub chordae alike, L the chain's length.
  const std::vector<std::string> lines = Lines(cables);
  int laws = 0;
  for (std::size_t k = 0; k + 3 < lines.size(); ++k)
  {
    if (lines[k].rfind("*SPRING, ELSET=CHORD_CABLE_", 0) != 0)
    {
      continue;
    }
    ++laws;
    double f0, e0, f1, e1, f2, e2;
    CHECK(std::sscanf(lines[k + 1].c_str(), "%lf, %lf", &f0, &e0) == 2);
    CHECK(std::sscanf(lines[k + 2].c_str(), "%lf, %lf", &f1, &e1) == 2);
    CHECK(std::sscanf(lines[k + 3].c_str(), "%lf, %lf", &f2, &e2) == 2);
    CHECK(f0 == 0.0 && f1 == 0.0);
    CHECK_NEAR(f2, 160.0, 1e-9);
    CHECK(e0 < 0.0 && std::fabs(e1) < 1e-9 && std::fabs(e2 + e0) < 1e-9);
  }
  CHECK(laws == 144);
  // The chains' interior nodes, on no element now, are held in every degree of freedom.
  const std::size_t held = cables.find("The cables' interior nodes, on no element of this deck");
  CHECK(held != std::string::npos);
  int interior = 0;
  for (std::size_t k = 0; k < lines.size(); ++k)
  {
    if (lines[k].find("The cables' interior nodes") != std::string::npos)
    {
      for (std::size_t j = k + 1; j < lines.size() && lines[j][0] != '*'; ++j)
      {
        interior += lines[j].find(", 1, 6") != std::string::npos;
      }
    }
  }
  CHECK(interior == 24 * 4 + 96 * 5);
  std::printf("cable chordae: 144 SPRINGA cables, %d interior nodes held, 24 branch nodes "
              "sprung\n",
              interior);
}

/// CalculiX beams need one section axis that no chord of the section runs along; cables need
/// none. A papillary tip fanning chordae along all 13 candidate axes (the coordinate axes, the
/// face and the body diagonals) is refused as beams, and written as cables, or as neochordae
/// (always cables in this dialect).
void TestBeamAxisOnlyForBeams()
{
  FEModel m = mitraltest::TinyValve();
  const Point3 directions[] = {
    { 1, 0, 0 }, { 0, 1, 0 },  { 0, 0, 1 }, { 1, 1, 0 },  { 1, -1, 0 }, { 1, 0, 1 },  { 1, 0, -1 },
    { 0, 1, 1 }, { 0, 1, -1 }, { 1, 1, 1 }, { 1, 1, -1 }, { 1, -1, 1 }, { -1, 1, 1 },
  };
  std::vector<int>& chordae = m.ElementSets[2].second;
  for (const Point3& d : directions)
  {
    const int end = static_cast<int>(m.Nodes.size());
    m.Nodes.push_back(m.Nodes[9] - 2.0 * d.normalized());
    m.NodeSets[5].second.push_back(end);
    chordae.push_back(m.AddElement(ElementKind::Truss, { 9, end }));
  }
  m.FiberDirection.resize(m.Kinds.size(), Point3::Zero());
  m.CrossFiberDirection.resize(m.Kinds.size(), Point3::Zero());
  m.SutureDisplacement.resize(m.Nodes.size(), Point3::Zero());
  DeckOptions calculix;
  calculix.Dialect = DeckDialect::CalculiX;
  CHECK(ValidateDeckInput(m, calculix).size() == 1);
  ExpectRefused(m,
                calculix,
                "the chordae of SEC_CHORDAE_MAIN run in every direction: no CalculiX beam "
                "section axis fits them");
  DeckOptions cables = calculix;
  cables.CalculixChordaeCables = true;
  CHECK(ValidateDeckInput(m, cables).empty());
  CHECK(CountLinesStarting(Deck(m, cables), "*ELEMENT, TYPE=SPRINGA, ELSET=CHORD_CABLE_") == 14);
  m.ElementSets[2].first = "NEOCHORDAE";
  CHECK(ValidateDeckInput(m, calculix).empty());
  CHECK(ValidateDeckInput(m, DeckOptions()).empty()); // Abaqus trusses need no axis
}

void TestValveLike(const std::string& outputFolder)
{
  for (bool resect : { false, true })
  {
    const FEModel model = mitraltest::ValveLike(resect);
    std::cout << "valve-like" << (resect ? " resected" : "") << ": " << model.GetNumberOfNodes()
              << " nodes, " << model.GetNumberOfElements() << " elements\n";
    if (!resect)
    {
      CHECK(model.GetNumberOfNodes() == 2402);
      CHECK(model.GetNumberOfElements() == 3360 + 720);
    }
    else
    {
      CHECK(model.GetNumberOfNodes() == 2402 - 5 - 5);
      CHECK(model.GetNumberOfElements() == 3360 - 20 + 720 - 6);
    }
    for (DeckDialect dialect : { DeckDialect::Abaqus, DeckDialect::CalculiX })
    {
      DeckOptions options;
      options.Dialect = dialect;
      const std::string text = Deck(model, options);
      CHECK(CountLinesStarting(text, "*STEP") == (resect ? 2 : 1));
      if (!outputFolder.empty())
      {
        const std::string name = std::string("valve_like") + (resect ? "_resected" : "") +
                                 (dialect == DeckDialect::Abaqus ? "_abaqus.inp" : "_calculix.inp");
        std::string error;
        CHECK(WriteDeckFile(model, options, outputFolder + "/" + name, &error));
        std::cout << "wrote " << outputFolder << "/" << name << "\n";
      }
    }
  }
}
}

int main(int argc, char* argv[])
{
  std::string outputFolder;
  if (argc == 3 && std::string(argv[1]) == "--write-valve-like")
  {
    outputFolder = argv[2];
  }
  TestNumbers();
  TestFungDataLineOrder();
  TestGoldenDecks();
  TestSectionPlan();
  TestBadInput();
  TestRepairSteps();
  TestCalculixStepProcedures();
  TestAtomicWrite();
  TestCableChordae();
  TestBeamAxisOnlyForBeams();
  TestValveLike(outputFolder);
  return mitraltest::Finish("TestAbaqusDeck");
}
