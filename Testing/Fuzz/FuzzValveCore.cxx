// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target over the VTK-free core. The input bytes become a point cloud (sane or not:
// NaN, infinities, huge, tiny and coincident coordinates all occur), which is driven through
// the whole chain the filters run: cloud -> spline surface -> leaflet mesh and measures ->
// chordae on the intact free edge -> a box or wedge resection with suture pairing -> chordae
// on the repaired free edge -> the filters' arrays -> FEModel (BuildDeckModel, the core of
// MitralDeckModel) -> Abaqus and CalculiX decks -> valve measures, then,
// as the input's last byte chooses, the closure solve and the Slicer import (FuzzRepairs.h).
// The same bytes are also parsed as a CalculiX .frd result file.
//
// Every step must either report its error or produce usable output; besides the sanitizers,
// the target aborts when a step breaks its documented contract (an error without a message,
// ids out of range, suture sides of unequal length, a deck claimed written but empty).
//
// Input layout (a byte past the end reads as 0; see README.md for the flags):
//   0 columns   1 rows   2 circumferential resolution   3 radial resolution
//   4 flags A   5 flags B   6 coordinate scale exponent   7 anterior arc
//   8 main chord group size   9 elements per chord   10 branch fraction
//   11-13 region centre   14-16 region size   17-19 region rotation   20 snap fraction
//   21-22 duplicated point (from, to)   23-28 papillary tips   29 extra points
//   30... the coordinates, three values a point, then option and model mutations.
#include "AbaqusDeck.h"
#include "ChordaeBuilder.h"
#include "ChordaeTopology.h"
#include "DeckModelBuilder.h"
#include "DeckOptions.h"
#include "FrdResults.h"
#include "FuzzRepairs.h"
#include "LeafletBuilder.h"
#include "LeafletMesh.h"
#include "LeafletSurface.h"
#include "MeshQuality.h"
#include "Resection.h"
#include "SurfaceCut.h"
#include "SuturePairing.h"
#include "ValveMeasures.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace
{
using mitral::Pi;
using mitral::Point3;

constexpr int MaxCloudPoints = 2048;
constexpr int MaxCircumferential = 32;
constexpr int MaxRadial = 12;

// Flags A.
constexpr unsigned QuadElements = 1u << 0;
constexpr unsigned ValveBase = 1u << 1; // coordinates perturb a valve-shaped cloud
constexpr unsigned EncodingShift = 2;   // 2 bits: int8, int16, double, int16
constexpr unsigned RawPointCount = 1u << 4;
constexpr unsigned DuplicatePoint = 1u << 5;
constexpr unsigned TipsFromInput = 1u << 6;
constexpr unsigned TwoPlanes = 1u << 7;
// Flags B.
constexpr unsigned Encastre = 1u << 0;
constexpr unsigned ImplicitSteps = 1u << 1;
constexpr unsigned NeoHookeLaw = 1u << 2;
constexpr unsigned NoResection = 1u << 3;
constexpr unsigned MutateOptions = 1u << 4;
constexpr unsigned CorruptModel = 1u << 5;
constexpr unsigned DropFibres = 1u << 6;
constexpr unsigned NoCellSets = 1u << 7;

/// A contract the core documents was broken: report it and crash, so libFuzzer keeps the input.
void Require(bool ok, const char* what)
{
  if (!ok)
  {
    std::fprintf(stderr, "FuzzValveCore: contract violated: %s\n", what);
    std::abort();
  }
}

class ByteReader
{
public:
  ByteReader(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  std::uint8_t U8() { return this->At < this->Size ? this->Data[this->At++] : 0; }
  int S8()
  {
    const int v = this->U8();
    return v < 128 ? v : v - 256;
  }
  int S16()
  {
    const int lo = this->U8();
    const int hi = this->U8();
    const int v = lo | (hi << 8);
    return v < 32768 ? v : v - 65536;
  }
  double F64()
  {
    std::uint64_t bits = 0;
    for (int k = 0; k < 8; ++k)
    {
      bits |= static_cast<std::uint64_t>(this->U8()) << (8 * k);
    }
    double value = 0.0;
    std::memcpy(&value, &bits, sizeof(value));
    return value;
  }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t At = 0;
};

/// A valve-like cloud point: a saddle-shaped elliptic annulus with leaflets hanging inward.
Point3 ValveShape(int column, int columns, int row, int rows)
{
  const double theta = 2.0 * Pi * column / std::max(columns, 1);
  const double s = rows > 1 ? static_cast<double>(row) / (rows - 1) : 0.0;
  const Point3 radial(std::cos(theta), std::sin(theta), 0.0);
  const Point3 annulus(14.0 * radial.x(), 17.0 * radial.y(), 3.0 * std::cos(2.0 * theta));
  const double length = 11.6 + 3.75 * std::cos(theta) + 4.6 * std::cos(2.0 * theta);
  return annulus + s * length * Point3(-0.42 * radial.x(), -0.42 * radial.y(), -0.9) +
         std::sin(Pi * s) * radial;
}

/// A shell surface over its own node list: faces, per-node annulus / free-edge membership and
/// per-face parent element of the leaflet mesh; after a resection also the suture displacement
/// of each node (empty otherwise).
struct Shells
{
  std::vector<Point3> Nodes;
  std::vector<std::vector<int>> Faces;
  std::vector<int> Parents;
  std::vector<char> Annulus;
  std::vector<char> FreeEdge;
  std::vector<Point3> SutureDisplacement;
};

struct ChordaeInput
{
  mitral::ChordaeParameters Parameters;
  bool ManualTips = false;
};

/// The chordae of @p surface through mitral::AddChordae, the entry point vtkChordaeGenerator
/// calls; false when it refused.
bool AddChordae(const Shells& surface, ChordaeInput input, mitral::Chordae& chordae)
{
  mitral::ChordaeInput mesh;
  mesh.Nodes = surface.Nodes;
  for (const std::vector<int>& face : surface.Faces)
  {
    mesh.AddCell(face, true);
  }
  mesh.FreeEdge = surface.FreeEdge;
  mesh.Annulus = surface.Annulus;
  input.Parameters.AutoPlacePapillaryMuscles = !input.ManualTips;
  mitral::ChordaeResult result = mitral::AddChordae(mesh, input.Parameters);
  if (!result.Ok())
  {
    return false;
  }
  for (const std::string& warning : result.Warnings)
  {
    Require(!warning.empty(), "AddChordae returned an empty warning");
  }
  // Nothing to replace on a fresh surface: every node and face is kept, in order.
  Require(result.Nodes.size() == surface.Nodes.size() &&
            result.KeptCells.size() == surface.Faces.size(),
          "AddChordae dropped nodes or faces of a surface without chordae");
  chordae = std::move(result.Chordae);
  const std::size_t total = surface.Nodes.size() + chordae.NewNodes.size();
  const auto inRange = [total](int id) { return id >= 0 && static_cast<std::size_t>(id) < total; };
  // Every free-edge node receives exactly one chord: a main chord starts on it, a sub chord ends.
  std::vector<int> served(surface.Nodes.size(), 0);
  for (const mitral::Chord& chord : chordae.Chords)
  {
    Require(chord.Nodes.size() == static_cast<std::size_t>(input.Parameters.ElementsPerChord) + 1,
            "a chord has the wrong number of nodes");
    for (int id : chord.Nodes)
    {
      Require(inRange(id), "a chord uses a node id out of range");
    }
    const int leaflet = chord.Main ? chord.Nodes.front() : chord.Nodes.back();
    Require(static_cast<std::size_t>(leaflet) < surface.Nodes.size(),
            "a chord does not end on a leaflet node");
    ++served[static_cast<std::size_t>(leaflet)];
  }
  for (std::size_t p = 0; p < surface.Nodes.size(); ++p)
  {
    Require(served[p] == (surface.FreeEdge[p] ? 1 : 0),
            "a free-edge node has no chord or several, or a chord ends off the free edge");
  }
  for (int tip : chordae.TipNodes)
  {
    Require(inRange(tip), "a papillary tip id is out of range");
  }
  Require(result.Elements.size() == chordae.Chords.size() *
                                      static_cast<std::size_t>(input.Parameters.ElementsPerChord),
          "AddChordae's truss elements do not match its chords");
  return true;
}

/// The repaired leaflet as vtkResectionClip writes it: the kept nodes in their order (@p newId:
/// cut node -> shell node, -1 where not kept) with the sets the resection carried onto them, and
/// the kept faces.
Shells KeptShells(const mitral::ResectionResult& result, std::vector<int>& newId)
{
  const mitral::SurfaceCut& cut = result.Cut;
  Require(result.KeptNode.size() == cut.Nodes.size(), "Resect: KeptNode does not cover every node");
  Require(result.SutureDisplacement.size() == cut.Nodes.size(),
          "Resect: SutureDisplacement does not cover every node");
  for (const std::vector<double>* set : { &result.Annulus, &result.FreeEdge })
  {
    Require(set->size() == cut.Nodes.size(), "Resect: a carried set does not cover every node");
  }
  for (std::size_t k = 0; k < cut.NewNodes.size(); ++k)
  {
    const mitral::EdgePoint& e = cut.NewNodes[k];
    const std::size_t p = static_cast<std::size_t>(cut.InputNodeCount) + k;
    Require(e.A >= 0 && e.B >= 0 && static_cast<std::size_t>(e.A) < p &&
              static_cast<std::size_t>(e.B) < p,
            "a new node of the cut lies on an edge of later nodes");
  }
  Shells shells;
  newId.assign(cut.Nodes.size(), -1);
  for (std::size_t p = 0; p < cut.Nodes.size(); ++p)
  {
    if (result.KeptNode[p])
    {
      newId[p] = static_cast<int>(shells.Nodes.size());
      shells.Nodes.push_back(cut.Nodes[p]);
      shells.Annulus.push_back(result.Annulus[p] != 0.0);
      shells.FreeEdge.push_back(result.FreeEdge[p] != 0.0);
      shells.SutureDisplacement.push_back(result.SutureDisplacement[p]);
    }
  }
  for (const mitral::CutFace& face : cut.Kept)
  {
    std::vector<int> ids;
    for (int id : face.Nodes)
    {
      Require(newId[static_cast<std::size_t>(id)] >= 0, "a kept face uses a node that is not kept");
      ids.push_back(newId[static_cast<std::size_t>(id)]);
    }
    shells.Faces.push_back(std::move(ids));
    shells.Parents.push_back(face.Parent);
  }
  return shells;
}

void CheckFaces(const std::vector<mitral::CutFace>& faces,
                const mitral::SurfaceCut& cut,
                const mitral::LeafletMesh& mesh)
{
  for (const mitral::CutFace& face : faces)
  {
    Require(face.Parent >= 0 && face.Parent < mesh.GetNumberOfElements(),
            "a cut face has no parent element");
    const std::size_t corners = face.Nodes.size();
    Require(corners == 3 ||
              (face.Original && corners == static_cast<std::size_t>(mesh.NodesPerElement)),
            "a cut face is neither a triangle nor an untouched input element");
    for (int id : face.Nodes)
    {
      Require(id >= 0 && static_cast<std::size_t>(id) < cut.Nodes.size(),
              "a cut face uses a node id out of range");
    }
  }
}

void CheckCut(const mitral::SurfaceCut& cut, const mitral::LeafletMesh& mesh)
{
  Require(cut.InputNodeCount == static_cast<int>(mesh.Grid.Nodes.size()),
          "CutSurface lost the input node count");
  Require(cut.Nodes.size() == static_cast<std::size_t>(cut.InputNodeCount) + cut.NewNodes.size(),
          "the cut's node list and its new-node origins disagree");
  Require(cut.OnPlane.size() == cut.Nodes.size(), "OnPlane does not cover every node");
  for (const Point3& node : cut.Nodes)
  {
    Require(node.allFinite(), "the cut made a non-finite node from finite ones");
  }
  CheckFaces(cut.Kept, cut, mesh);
  CheckFaces(cut.Removed, cut, mesh);
}

/// Both deck dialects into memory; each either writes a deck or says why not.
void WriteDecks(const mitral::FEModel& model, mitral::DeckOptions options)
{
  for (mitral::DeckDialect dialect : { mitral::DeckDialect::Abaqus, mitral::DeckDialect::CalculiX })
  {
    options.Dialect = dialect;
    std::ostringstream deck;
    std::string error;
    if (mitral::WriteDeck(model, options, deck, &error))
    {
      Require(deck.str().rfind("*HEADING", 0) == 0, "WriteDeck succeeded without a deck");
    }
    else
    {
      Require(!error.empty(), "WriteDeck failed without a message");
    }
  }
}

/// The fixed-size header of an input (bytes 0-29, see README.md).
struct Header
{
  int ColumnsByte = 0;
  int RowsByte = 0;
  int Circumferential = 0;
  int Radial = 0;
  unsigned FlagsA = 0;
  unsigned FlagsB = 0;
  double Scale = 1.0;
  double AnteriorArc = 120.0;
  ChordaeInput Chordae;
  int Region[9] = {};
  double SnapFraction = 0.0;
  int DuplicateFrom = 0;
  int DuplicateTo = 0;
  int Tips[6] = {};
  int ExtraPoints = 0;
};

Header ReadHeader(ByteReader& in)
{
  Header h;
  h.ColumnsByte = in.U8();
  h.RowsByte = in.U8();
  h.Circumferential = in.U8() % (MaxCircumferential + 1);
  h.Radial = in.U8() % (MaxRadial + 1);
  h.FlagsA = in.U8();
  h.FlagsB = in.U8();
  h.Scale = std::ldexp(1.0, static_cast<int>(in.U8()) - 160);
  h.AnteriorArc = 1.0 + 358.0 * in.U8() / 255.0; // strictly inside (0, 360)
  h.Chordae.Parameters.MainChordGroupSize = in.U8() % 9;
  h.Chordae.Parameters.ElementsPerChord = in.U8() % 9;
  h.Chordae.Parameters.BranchFraction = in.U8() / 255.0;
  h.Chordae.ManualTips = (h.FlagsA & TipsFromInput) != 0;
  for (int& b : h.Region)
  {
    b = in.S8();
  }
  h.SnapFraction = in.U8() / 512.0;
  h.DuplicateFrom = in.U8();
  h.DuplicateTo = in.U8();
  for (int& b : h.Tips)
  {
    b = in.S8();
  }
  h.ExtraPoints = in.U8();
  return h;
}

/// The cloud's points and its column count, sane or not.
std::vector<Point3> ReadCloud(ByteReader& in, const Header& h, int& columns)
{
  columns = (h.ColumnsByte & 0x80) ? (h.ColumnsByte & 0x7f) : 8 + h.ColumnsByte % 9;
  int rows = (h.RowsByte & 0x80) ? (h.RowsByte & 0x7f) : 4 + h.RowsByte % 13;
  rows = std::max(std::min(rows, MaxCloudPoints / std::max(columns, 1)), 1);
  int count = std::max(columns, 1) * rows;
  if (h.FlagsA & RawPointCount)
  {
    count = std::min(count + h.ExtraPoints % std::max(columns, 1), MaxCloudPoints);
  }
  const unsigned encoding = (h.FlagsA >> EncodingShift) & 3u;
  std::vector<Point3> points(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k)
  {
    Point3 p = (h.FlagsA & ValveBase) ? ValveShape(k / rows, columns, k % rows, rows)
                                      : Point3(Point3::Zero());
    for (int a = 0; a < 3; ++a)
    {
      switch (encoding)
      {
        case 0:
          p[a] += h.Scale * in.S8();
          break;
        case 2:
          p[a] += in.F64();
          break;
        default:
          p[a] += h.Scale * in.S16();
          break;
      }
    }
    points[static_cast<std::size_t>(k)] = p;
  }
  if ((h.FlagsA & DuplicatePoint) && count > 0)
  {
    points[static_cast<std::size_t>(h.DuplicateTo % count)] =
      points[static_cast<std::size_t>(h.DuplicateFrom % count)];
  }
  return points;
}

/// Cloud -> surface -> mesh as vtkPointCloudToLeaflet runs it (BuildLeafletFromPoints, the
/// column count read from the order when it is 0); false where a step refused.
bool MakeMesh(const std::vector<Point3>& points,
              int columns,
              const Header& h,
              mitral::LeafletMesh& mesh)
{
  double lastProgress = 0.0;
  auto progress = [&](double fraction)
  {
    Require(fraction >= lastProgress && fraction <= 1.0, "progress went backwards or past 1");
    lastProgress = fraction;
  };
  mitral::LeafletParameters parameters;
  parameters.CircumferentialResolution = h.Circumferential;
  parameters.RadialResolution = h.Radial;
  parameters.Shape =
    (h.FlagsA & QuadElements) ? mitral::ElementShape::Quad : mitral::ElementShape::Triangle;
  parameters.AnteriorArc = h.AnteriorArc;
  mitral::Leaflet leaflet;
  std::string error;
  if (!mitral::BuildLeafletFromPoints(points, columns, parameters, leaflet, &error, progress))
  {
    Require(!error.empty(), "BuildLeafletFromPoints failed without a message");
    return false;
  }
  const mitral::CloudShape& shape = leaflet.Shape;
  Require(columns == 0 ? shape.Columns >= 8 && shape.Rows >= 4 &&
                           static_cast<std::size_t>(shape.Columns) * shape.Rows == points.size()
                       : shape.Columns == 0,
          "BuildLeafletFromPoints reported the cloud's shape wrongly");
  const mitral::LeafletGrid& grid = leaflet.Mesh.Grid;
  Require(grid.Columns == h.Circumferential && grid.Rows == h.Radial &&
            grid.Nodes.size() == static_cast<std::size_t>(h.Circumferential) * h.Radial,
          "BuildLeaflet made a grid of the wrong size");
  for (const Point3& node : grid.Nodes)
  {
    Require(node.allFinite(), "BuildLeaflet succeeded with a non-finite node");
  }
  Require(std::isfinite(leaflet.TraceResidual), "BuildLeaflet: non-finite trace residual");
  mesh = leaflet.Mesh;
  const auto elements = static_cast<std::size_t>(mesh.GetNumberOfElements());
  Require(mesh.Segments.size() == elements && mesh.FiberDirection.size() == elements &&
            mesh.CrossFiberDirection.size() == elements,
          "BuildLeafletMesh: per-element arrays disagree with the element count");
  for (int id : mesh.Connectivity)
  {
    Require(id >= 0 && id < static_cast<int>(mesh.Grid.Nodes.size()),
            "BuildLeafletMesh: node id out of range");
  }
  Require(leaflet.Quality.Elements == static_cast<long>(elements),
          "BuildLeaflet: the quality summary does not cover every element");
  return true;
}

/// The intact leaflet as shells.
Shells IntactShells(const mitral::LeafletMesh& mesh)
{
  Shells intact;
  intact.Nodes = mesh.Grid.Nodes;
  const int n = mesh.NodesPerElement;
  for (int e = 0; e < mesh.GetNumberOfElements(); ++e)
  {
    intact.Faces.emplace_back(mesh.Connectivity.begin() + e * n,
                              mesh.Connectivity.begin() + (e + 1) * n);
    intact.Parents.push_back(e);
  }
  for (std::size_t p = 0; p < intact.Nodes.size(); ++p)
  {
    intact.Annulus.push_back(mesh.IsAnnulusNode(static_cast<int>(p)));
    intact.FreeEdge.push_back(mesh.IsFreeEdgeNode(static_cast<int>(p)));
  }
  return intact;
}

/// The axis-aligned bounding box of @p points (not empty): its centre and edge lengths.
void BoundingBox(const std::vector<Point3>& points, Point3& centre, Point3& extent)
{
  Point3 low = points.front();
  Point3 high = low;
  for (const Point3& p : points)
  {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  centre = 0.5 * (low + high);
  extent = high - low;
}

/// Three signed bytes as a vector in 1 / @p divisor of the box's edge lengths.
Point3 InBox(const int bytes[3], const Point3& extent, double divisor)
{
  return Point3(bytes[0], bytes[1], bytes[2]).cwiseProduct(extent) / divisor;
}

/// The region the header describes, made and checked as the filter does (none where refused).
std::vector<mitral::HalfSpace> Region(const Header& h, const std::vector<Point3>& nodes)
{
  Point3 middle;
  Point3 extent;
  BoundingBox(nodes, middle, extent);
  const Point3 centre = middle + InBox(h.Region, extent, 256.0);
  const Point3 a(h.Region[3], h.Region[4], h.Region[5]);
  const Point3 b(h.Region[6], h.Region[7], h.Region[8]);
  std::vector<mitral::HalfSpace> region;
  std::string error;
  // A wedge: two planes through points near the centre, normals from the bytes; or a box.
  const bool made =
    (h.FlagsA & TwoPlanes)
      ? mitral::MakeWedgeResectionRegion(centre, a, centre + 0.01 * extent, b, region, &error)
      : mitral::MakeBoxResectionRegion(
          centre, a.cwiseAbs().cwiseProduct(extent) / 64.0, b * (180.0 / 128.0), region, &error);
  Require(made == !region.empty(), "a resection region builder disagrees with its own result");
  Require(made || !error.empty(), "a resection region was refused without a reason");
  return region;
}

/// The resection through mitral::Resect, the entry point vtkResectionClip calls. Returns the
/// kept shells (the intact ones when nothing is cut) and, when @p paired, the suture sides as ids
/// of those shells.
Shells Resect(const Header& h,
              const mitral::LeafletMesh& mesh,
              mitral::SutureSides& sides,
              bool& paired)
{
  paired = false;
  const std::vector<mitral::HalfSpace> region = Region(h, mesh.Grid.Nodes);
  if ((h.FlagsB & NoResection) || region.empty())
  {
    return IntactShells(mesh);
  }
  mitral::ResectionInput input;
  input.Nodes = mesh.Grid.Nodes;
  for (int e = 0; e < mesh.GetNumberOfElements(); ++e)
  {
    input.ShellOffsets.push_back((e + 1) * mesh.NodesPerElement);
  }
  input.ShellConnectivity = mesh.Connectivity;
  for (int p = 0; p < static_cast<int>(mesh.Grid.Nodes.size()); ++p)
  {
    input.Annulus.push_back(mesh.IsAnnulusNode(p) ? 1.0 : 0.0);
    input.FreeEdge.push_back(mesh.IsFreeEdgeNode(p) ? 1.0 : 0.0);
  }
  mitral::ResectionOptions options;
  options.Region = region;
  options.SnapFraction = h.SnapFraction;
  const mitral::ResectionResult result = mitral::Resect(input, options);
  if (result.Outcome == mitral::ResectionOutcome::NoShells)
  {
    Require(mesh.GetNumberOfElements() == 0, "Resect found no shells in a meshed leaflet");
    return IntactShells(mesh);
  }
  CheckCut(result.Cut, mesh);
  if (result.Outcome != mitral::ResectionOutcome::Resected)
  {
    return IntactShells(mesh); // the filter passes the leaflet through or refuses
  }
  for (const std::vector<int>& chain : result.CutChains)
  {
    Require(chain.size() >= 2, "FindCutChains returned a chain of fewer than 2 nodes");
    for (int id : chain)
    {
      Require(id >= 0 && static_cast<std::size_t>(id) < result.Cut.Nodes.size(),
              "FindCutChains returned a node id out of range");
    }
  }
  paired = result.Paired;
  if (paired)
  {
    Require(result.Sides.Side1.size() == result.Sides.Side2.size(),
            "EqualizeSutureSides left sides of different lengths");
    Require(result.Measures.SuturePairCount == static_cast<int>(result.Sides.Side1.size()),
            "Resect counts suture pairs other than its sides hold");
    sides = result.Sides;
  }
  else
  {
    Require(!result.NoPairReason.empty(), "MakeSutureSides failed without a reason");
  }
  std::vector<int> shellId;
  Shells kept = KeptShells(result, shellId);
  if (paired)
  {
    for (std::vector<int>* side : { &sides.Side1, &sides.Side2 })
    {
      for (int& id : *side)
      {
        Require(id >= 0 && static_cast<std::size_t>(id) < shellId.size() &&
                  shellId[static_cast<std::size_t>(id)] >= 0,
                "a suture node is not on the kept surface");
        id = shellId[static_cast<std::size_t>(id)];
      }
    }
  }
  return kept;
}

/// The arrays the filters leave on the repaired valve, as plain arrays: vtkPointCloudToLeaflet's
/// NSET_ANNULUS, NSET_FREE_EDGE, ELSET_ANTERIOR, ELSET_POSTERIOR, ELSET_A1 ... ELSET_P3 and
/// material axes, vtkResectionClip's NSET_CUT_EDGE_1 / _2 and SutureDisplacement (when it
/// paired the sides), then vtkChordaeGenerator's trusses (after the shells, their nodes after
/// the leaflet's), NSET_PAPILLARY_1 / _2, ELSET_CHORDAE_MAIN / _SUB and zero axes on trusses.
mitral::DeckModelInput DeckInput(const Shells& surface,
                                 const mitral::LeafletMesh& mesh,
                                 const mitral::Chordae* chordae,
                                 const mitral::SutureSides* sides)
{
  mitral::DeckModelInput input;
  input.Points = surface.Nodes;
  if (chordae)
  {
    input.Points.insert(input.Points.end(), chordae->NewNodes.begin(), chordae->NewNodes.end());
  }
  const std::size_t points = input.Points.size();
  const std::size_t shells = surface.Faces.size();
  std::size_t trusses = 0;
  if (chordae)
  {
    for (const mitral::Chord& chord : chordae->Chords)
    {
      trusses += chord.Nodes.size() - 1;
    }
  }
  const std::size_t cells = shells + trusses;
  // Room for every set first: the references below stay valid.
  input.NodeSets.reserve(6);
  input.ElementSets.reserve(4 + mitral::SegmentCount);
  auto pointSet = [&](const char* name) -> std::vector<unsigned char>&
  {
    input.NodeSets.push_back({ name, std::vector<unsigned char>(points, 0) });
    return input.NodeSets.back().Members;
  };
  auto cellSet = [&](const std::string& name) -> std::vector<unsigned char>&
  {
    input.ElementSets.push_back({ name, std::vector<unsigned char>(cells, 0) });
    return input.ElementSets.back().Members;
  };
  std::vector<unsigned char>& annulus = pointSet("ANNULUS");
  std::vector<unsigned char>& freeEdge = pointSet("FREE_EDGE");
  for (std::size_t p = 0; p < surface.Nodes.size(); ++p)
  {
    annulus[p] = surface.Annulus[p] ? 1 : 0;
    freeEdge[p] = surface.FreeEdge[p] ? 1 : 0;
  }
  input.CellVectors = { { mitral::FiberDirectionArray, {} },
                        { mitral::CrossFiberDirectionArray, {} } };
  std::vector<Point3>& fibre = input.CellVectors[0].Values;
  std::vector<Point3>& crossFibre = input.CellVectors[1].Values;
  std::vector<unsigned char>& anterior = cellSet("ANTERIOR");
  std::vector<unsigned char>& posterior = cellSet("POSTERIOR");
  std::vector<std::vector<unsigned char>*> segments;
  for (int s = 0; s < mitral::SegmentCount; ++s)
  {
    segments.push_back(&cellSet(mitral::SegmentName(static_cast<mitral::Segment>(s))));
  }
  for (std::size_t f = 0; f < shells; ++f)
  {
    const std::vector<int>& face = surface.Faces[f];
    const auto parent = static_cast<std::size_t>(surface.Parents[f]);
    input.CellTypes.push_back(face.size() == 4 ? mitral::DeckQuad : mitral::DeckTriangle);
    if (input.CellOffsets.empty())
    {
      input.CellOffsets.push_back(0);
    }
    input.CellConnectivity.insert(input.CellConnectivity.end(), face.begin(), face.end());
    input.CellOffsets.push_back(static_cast<long long>(input.CellConnectivity.size()));
    fibre.push_back(mesh.FiberDirection[parent]);
    crossFibre.push_back(mesh.CrossFiberDirection[parent]);
    const mitral::Segment segment = mesh.Segments[parent];
    (mitral::IsAnterior(segment) ? anterior : posterior)[f] = 1;
    (*segments[static_cast<std::size_t>(segment)])[f] = 1;
  }
  if (sides)
  {
    std::vector<unsigned char>& side1 = pointSet("CUT_EDGE_1");
    std::vector<unsigned char>& side2 = pointSet("CUT_EDGE_2");
    for (std::size_t k = 0; k < sides->Side1.size(); ++k)
    {
      side1[static_cast<std::size_t>(sides->Side1[k])] = 1;
      side2[static_cast<std::size_t>(sides->Side2[k])] = 1;
    }
    std::vector<Point3> suture(points, Point3::Zero());
    std::copy(surface.SutureDisplacement.begin(), surface.SutureDisplacement.end(), suture.begin());
    input.PointVectors.push_back({ "SutureDisplacement", std::move(suture) });
  }
  if (chordae)
  {
    std::vector<unsigned char>& tip1 = pointSet("PAPILLARY_1");
    std::vector<unsigned char>& tip2 = pointSet("PAPILLARY_2");
    tip1[static_cast<std::size_t>(chordae->TipNodes[0])] = 1;
    tip2[static_cast<std::size_t>(chordae->TipNodes[1])] = 1;
    std::vector<unsigned char>& mainSet = cellSet("CHORDAE_MAIN");
    std::vector<unsigned char>& subSet = cellSet("CHORDAE_SUB");
    for (const mitral::Chord& chord : chordae->Chords)
    {
      for (std::size_t k = 0; k + 1 < chord.Nodes.size(); ++k)
      {
        (chord.Main ? mainSet : subSet)[input.CellTypes.size()] = 1;
        input.AddCell(mitral::DeckLine, { chord.Nodes[k], chord.Nodes[k + 1] });
        fibre.push_back(Point3::Zero());
        crossFibre.push_back(Point3::Zero());
      }
    }
  }
  return input;
}

/// The FE model of @p surface and @p chordae (when given) through mitral::BuildDeckModel, the
/// core MakeDeckModel calls on the filters' output; it must take the arrays the filters write.
mitral::FEModel MakeModel(const mitral::DeckModelInput& input)
{
  mitral::FEModel model;
  std::string error;
  Require(mitral::BuildDeckModel(input, model, &error),
          "BuildDeckModel refused the arrays the filters write");
  Require(model.GetNumberOfNodes() == static_cast<int>(input.Points.size()) &&
            model.GetNumberOfElements() == static_cast<int>(input.CellTypes.size()),
          "BuildDeckModel lost nodes or elements");
  return model;
}

/// The same corruption of a point id on the arrays: BuildDeckModel must refuse it, naming it,
/// exactly when it lies out of range.
void CheckCorruptInput(const mitral::DeckModelInput& input, std::size_t at, int id)
{
  mitral::DeckModelInput corrupt = input;
  corrupt.CellConnectivity[at] = id;
  mitral::FEModel model;
  std::string error;
  const bool inRange = id >= 0 && static_cast<std::size_t>(id) < input.Points.size();
  Require(mitral::BuildDeckModel(corrupt, model, &error) == inRange,
          "BuildDeckModel took a point id out of range, or refused one in range");
  Require(inRange || (!error.empty() && model.Nodes.empty()),
          "BuildDeckModel refused a point id without a message or left a model");
}

/// Deck options from the flags, then (by flag) mutated options and a corrupted model (and the
/// same corruption of its arrays), so that the deck validation sees bad input too.
void MutateAndWriteDecks(ByteReader& in,
                         const Header& h,
                         const mitral::DeckModelInput& input,
                         mitral::FEModel model)
{
  mitral::DeckOptions options;
  options.Fixity =
    (h.FlagsB & Encastre) ? mitral::BoundaryFixity::Encastre : mitral::BoundaryFixity::Pinned;
  options.Procedure = (h.FlagsB & ImplicitSteps) ? mitral::StepProcedure::Implicit
                                                 : mitral::StepProcedure::ExplicitDynamic;
  options.CalculixLaw = (h.FlagsB & NeoHookeLaw) ? mitral::CalculixLeafletLaw::NeoHooke
                                                 : mitral::CalculixLeafletLaw::Yeoh;
  if (h.FlagsB & NoCellSets)
  {
    model.ElementSets.clear();
  }
  if (h.FlagsB & DropFibres)
  {
    model.FiberDirection.clear();
    model.CrossFiberDirection.clear();
  }
  if (h.FlagsB & MutateOptions)
  {
    options.LeafletThickness = in.F64();
    options.PeakSystolicPressure = in.F64();
    options.AnteriorFung.A3 = in.F64();
    options.MainChordae.PoissonRatio = in.F64();
    options.ShellSectionPoints = in.S16();
    options.OutputIntervals = in.S16();
    options.CalculixLeafletSpring = in.F64();
    options.PressureCurve.resize(static_cast<std::size_t>(in.U8() % 8));
    for (mitral::PressurePoint& point : options.PressureCurve)
    {
      point.Time = in.F64();
      point.Fraction = in.F64();
    }
  }
  if ((h.FlagsB & CorruptModel) && !model.Connectivity.empty())
  {
    const int low = in.U8();
    const int at = (low | in.U8() << 8) % static_cast<int>(model.Connectivity.size());
    model.Connectivity[static_cast<std::size_t>(at)] = in.S16();
    CheckCorruptInput(
      input, static_cast<std::size_t>(at), model.Connectivity[static_cast<std::size_t>(at)]);
    std::string name;
    for (int k = in.U8() % 6; k > 0; --k)
    {
      name += static_cast<char>(in.U8());
    }
    model.NodeSets.push_back({ name, { in.S16(), in.S16() } });
    model.ElementSets.push_back({ name, { in.S16() } });
  }
  WriteDecks(model, options);
}

/// The input read backwards from its third-last byte: the procedures' parameters, at places a
/// seed can set without knowing how much of the input the chain before them reads.
struct TailReader
{
  const std::uint8_t* Data;
  std::size_t Left;
  int U8() { return this->Left > 0 ? this->Data[--this->Left] : 0; }
};

void RunChain(ByteReader& in, unsigned laterSteps, TailReader tail)
{
  const Header h = ReadHeader(in);
  int columns = 0;
  const std::vector<Point3> points = ReadCloud(in, h, columns);
  mitral::LeafletMesh mesh;
  if (!MakeMesh(points, columns, h, mesh))
  {
    return;
  }
  ChordaeInput chordaeInput = h.Chordae;
  if (chordaeInput.ManualTips)
  {
    Point3 middle;
    Point3 extent;
    BoundingBox(mesh.Grid.Nodes, middle, extent);
    for (int t = 0; t < 2; ++t)
    {
      chordaeInput.Parameters.PapillaryTips[static_cast<std::size_t>(t)] =
        middle + InBox(h.Tips + 3 * t, extent, 64.0);
    }
  }
  mitral::Chordae intactChordae;
  AddChordae(IntactShells(mesh), chordaeInput, intactChordae);

  mitral::SutureSides sides;
  bool paired = false;
  const Shells surface = Resect(h, mesh, sides, paired);
  mitral::Chordae chordae;
  const bool withChordae = AddChordae(surface, chordaeInput, chordae);
  const mitral::DeckModelInput deckInput =
    DeckInput(surface, mesh, withChordae ? &chordae : nullptr, paired ? &sides : nullptr);
  const mitral::FEModel model = MakeModel(deckInput);
  // MeasureValve takes a model as the chain makes it (it does not check ids): before mutation.
  for (const mitral::ValveMeasure& measure : mitral::MeasureValve(model))
  {
    Require(!measure.Name.empty(), "MeasureValve returned an unnamed measure");
  }
  MutateAndWriteDecks(in, h, deckInput, model);
  const std::vector<std::vector<Point3>> motions = fuzzrepairs::FuzzProcedures(
    model, laterSteps >> 8, [&tail]() { return tail.U8(); }, Require);
  if (laterSteps & fuzzrepairs::Closure)
  {
    fuzzrepairs::FuzzClosure(model, laterSteps, [&in]() { return in.F64(); }, Require, motions);
  }
  if (laterSteps & fuzzrepairs::SurfaceImport)
  {
    fuzzrepairs::FuzzSurfaceImport(model, 8 + 8 * static_cast<int>((laterSteps >> 6) & 3u), 6, Require);
  }
}
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  ByteReader in(data, size);
  // The last two bytes choose the later steps: closure and import, procedures.
  const unsigned laterSteps = (size > 0 ? data[size - 1] : 0u) | (size > 1 ? data[size - 2] << 8 : 0u);
  RunChain(in, laterSteps, TailReader{ data, size > 2 ? size - 2 : 0 });

  // The same bytes as a CalculiX result file.
  std::istringstream text(std::string(reinterpret_cast<const char*>(data), size));
  mitral::FrdResults results;
  std::string error;
  if (mitral::ReadFrd(text, results, &error))
  {
    Require(results.NodeIds.size() == results.Nodes.size(), "ReadFrd: node ids and nodes differ");
    for (const mitral::FrdResultBlock& block : results.Blocks)
    {
      Require(block.Components.empty() ||
                block.Values.size() == block.NodeIds.size() * block.Components.size(),
              "ReadFrd: a result block's values do not fill its nodes");
    }
    results.Times();
  }
  else
  {
    Require(!error.empty(), "ReadFrd failed without a message");
  }
  return 0;
}
