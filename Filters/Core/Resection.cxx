// SPDX-License-Identifier: BSD-3-Clause
#include "Resection.h"

#include "AnnularPlication.h"
#include "ShellTopology.h"

#include <algorithm>
#include <set>
#include <sstream>

namespace mitral
{
namespace
{
bool IsMember(const std::vector<double>& set, std::size_t id)
{
  return !set.empty() && set[id] != 0.0;
}

double FacesArea(const std::vector<CutFace>& faces, const std::vector<Point3>& nodes)
{
  double area = 0.0;
  std::vector<Point3> corners;
  for (const CutFace& face : faces)
  {
    corners.clear();
    for (int id : face.Nodes)
    {
      corners.push_back(nodes[static_cast<std::size_t>(id)]);
    }
    area += PolygonArea(corners.data(), static_cast<int>(corners.size()));
  }
  return area;
}

ShellTopology TopologyOf(const std::vector<CutFace>& faces)
{
  ShellTopology topology;
  for (const CutFace& face : faces)
  {
    topology.AddFace(face.Nodes.data(), face.Nodes.size());
  }
  topology.Finish();
  return topology;
}

/// The centre of the removed tissue: the mean of its faces' corners (a node once per face).
Point3 RemovedCentre(const SurfaceCut& cut)
{
  Point3 centre = Point3::Zero();
  double weight = 0.0;
  for (const CutFace& face : cut.Removed)
  {
    for (int id : face.Nodes)
    {
      centre += cut.Nodes[static_cast<std::size_t>(id)];
      weight += 1.0;
    }
  }
  return centre / std::max(weight, 1.0);
}

/// The axis that names the suture sides: the valve frame's, else the fitted annulus plane's.
std::pair<Point3, Point3> SutureAxis(const ResectionInput& mesh)
{
  if (mesh.HasFrame)
  {
    return { mesh.FrameOrigin, mesh.FrameAxis };
  }
  std::vector<Point3> annulus;
  for (std::size_t p = 0; p < mesh.Nodes.size(); ++p)
  {
    if (IsMember(mesh.Annulus, p))
    {
      annulus.push_back(mesh.Nodes[p]);
    }
  }
  return FitPlane(annulus.size() >= 3 ? annulus : mesh.Nodes);
}

/// Marks the chordae that stay (their nodes too, in @p keptNode): a group goes when one of its
/// elements uses a leaflet node that is no longer kept.
void PruneChordae(const ResectionInput& mesh, ResectionResult& result)
{
  const std::size_t inputCount = mesh.Nodes.size();
  std::vector<char> leafletNode(inputCount, 0);
  for (int id : mesh.ShellConnectivity)
  {
    leafletNode[static_cast<std::size_t>(id)] = 1;
  }
  auto joins = [&](int p)
  {
    const auto id = static_cast<std::size_t>(p);
    return !leafletNode[id] && !IsMember(mesh.Papillary1, id) && !IsMember(mesh.Papillary2, id);
  };
  const int others = static_cast<int>(mesh.OtherOffsets.size()) - 1;
  // Calls @p visit with every node id of other element @p e.
  auto forCorners = [&mesh](int e, const auto& visit)
  {
    for (int k = mesh.OtherOffsets[static_cast<std::size_t>(e)];
         k < mesh.OtherOffsets[static_cast<std::size_t>(e) + 1];
         ++k)
    {
      visit(mesh.OtherConnectivity[static_cast<std::size_t>(k)]);
    }
  };
  // Groups: the pieces of the elements reduced to their joining nodes.
  ShellTopology joined;
  std::vector<int> joining;
  std::vector<int> firstJoining;
  for (int e = 0; e < others; ++e)
  {
    joining.clear();
    forCorners(e,
               [&](int p)
               {
                 if (joins(p))
                 {
                   joining.push_back(p);
                 }
               });
    firstJoining.push_back(joining.empty() ? -1 : joining.front());
    joined.AddFace(joining.data(), joining.size());
  }
  joined.Finish();
  const std::vector<int> piece = joined.Pieces(inputCount);
  auto group = [&](int e)
  {
    const int first = firstJoining[static_cast<std::size_t>(e)];
    return first >= 0 ? piece[static_cast<std::size_t>(first)] : -1 - e;
  };
  std::set<int> lost;
  for (int e = 0; e < others; ++e)
  {
    forCorners(e,
               [&](int p)
               {
                 if (leafletNode[static_cast<std::size_t>(p)] &&
                     !result.KeptNode[static_cast<std::size_t>(p)])
                 {
                   lost.insert(group(e));
                 }
               });
  }
  for (int e = 0; e < others; ++e)
  {
    if (!lost.count(group(e)))
    {
      result.KeptOtherElements.push_back(e);
      forCorners(e, [&](int p) { result.KeptNode[static_cast<std::size_t>(p)] = 1; });
    }
  }
  result.PrunedChordaeGroups = static_cast<int>(lost.size());
  result.PrunedElements = others - static_cast<int>(result.KeptOtherElements.size());
}

/// Side sets and the displacements that bring each pair to its midpoint.
void SutureMidpoints(ResectionResult& result)
{
  const std::vector<Point3>& nodes = result.Cut.Nodes;
  result.CutEdge1.assign(nodes.size(), 0);
  result.CutEdge2.assign(nodes.size(), 0);
  result.SutureDisplacement.assign(nodes.size(), Point3::Zero());
  if (!result.Paired)
  {
    return;
  }
  for (std::size_t k = 0; k < result.Sides.Side1.size(); ++k)
  {
    const auto a = static_cast<std::size_t>(result.Sides.Side1[k]);
    const auto b = static_cast<std::size_t>(result.Sides.Side2[k]);
    const Point3 middle = 0.5 * (nodes[a] + nodes[b]);
    result.CutEdge1[a] = 1;
    result.CutEdge2[b] = 1;
    result.SutureDisplacement[a] = middle - nodes[a];
    result.SutureDisplacement[b] = middle - nodes[b];
  }
}

/// The annular plication (AnnularPlication.h): the suture's closure of the annulus gap shared
/// along the kept annulus, when the cut opened it (one open chain of annulus boundary edges
/// whose two ends the suture moves); @p kept is the topology of the kept faces.
void PlicateAnnulus(const ResectionInput& mesh, const ShellTopology& kept, ResectionResult& result)
{
  const std::vector<Point3>& nodes = result.Cut.Nodes;
  result.PlicationDisplacement.assign(nodes.size(), Point3::Zero());
  result.Plication.assign(nodes.size(), 0);
  if (!result.Paired)
  {
    return;
  }
  const std::vector<std::vector<int>> chains = ShellTopology::Chains(kept.BoundaryEdgesWithin(
    [&result](int id) { return IsMember(result.Annulus, static_cast<std::size_t>(id)); }));
  if (chains.size() != 1 || chains.front().size() < 3 ||
      chains.front().front() == chains.front().back())
  {
    return; // the annulus is not cut open, or is in pieces
  }
  const std::vector<int>& chain = chains.front();
  const Point3& front = result.SutureDisplacement[static_cast<std::size_t>(chain.front())];
  const Point3& back = result.SutureDisplacement[static_cast<std::size_t>(chain.back())];
  std::vector<Point3> points;
  std::vector<double> angles;
  for (int id : chain)
  {
    points.push_back(nodes[static_cast<std::size_t>(id)]);
    if (mesh.HasCommissures)
    {
      angles.push_back(mesh.Frame.AngleDegrees(points.back()));
    }
  }
  const std::vector<Point3> share =
    SpreadPlication(points, FindPlicationStops(points, angles, mesh.CommissureAngles), front, back);
  for (std::size_t k = 1; k + 1 < chain.size(); ++k)
  {
    const auto id = static_cast<std::size_t>(chain[k]);
    if (share[k] != Point3::Zero() && result.SutureDisplacement[id] == Point3::Zero())
    {
      result.PlicationDisplacement[id] = share[k];
      result.Plication[id] = 1;
    }
  }
}

void Measure(const ShellTopology& kept, ResectionResult& result)
{
  const SurfaceCut& cut = result.Cut;
  ResectionMeasures& m = result.Measures;
  m.RemovedArea = FacesArea(cut.Removed, cut.Nodes);
  m.LeafletArea = FacesArea(cut.Kept, cut.Nodes);
  auto setBoundaryLength = [&](const std::vector<double>& set)
  {
    return ShellTopology::Length(
      kept.BoundaryEdgesWithin([&set](int id)
                               { return IsMember(set, static_cast<std::size_t>(id)); }),
      cut.Nodes);
  };
  m.AnnulusPerimeter = setBoundaryLength(result.Annulus);
  m.FreeEdgePerimeter = setBoundaryLength(result.FreeEdge);
  m.CutEdge1Length = result.Paired ? PolylineLength(result.Sides.Side1, cut.Nodes) : 0.0;
  m.CutEdge2Length = result.Paired ? PolylineLength(result.Sides.Side2, cut.Nodes) : 0.0;
  m.SuturePairCount = result.Paired ? static_cast<int>(result.Sides.Side1.size()) : 0;
  m.SnappedNodeCount =
    static_cast<int>(std::set<int>(cut.SnappedNodes.begin(), cut.SnappedNodes.end()).size());
  std::vector<Point3> corners;
  for (const CutFace& face : cut.Kept)
  {
    corners.clear();
    for (int id : face.Nodes)
    {
      corners.push_back(cut.Nodes[static_cast<std::size_t>(id)]);
    }
    m.Quality.Add(corners.data(), static_cast<int>(corners.size()));
  }
  result.Pieces = kept.CountPieces(cut.Nodes.size());
}
}

bool MakeBoxResectionRegion(const Point3& centre,
                            const Point3& size,
                            const Point3& rotationDegrees,
                            std::vector<HalfSpace>& region,
                            std::string* error)
{
  std::ostringstream why;
  region.clear();
  if (!centre.allFinite() || !size.allFinite() || !rotationDegrees.allFinite())
  {
    why << "BoxCenter, BoxSize and BoxRotation must be finite numbers";
  }
  else if (!(size.x() > 0.0 && size.y() > 0.0 && size.z() > 0.0))
  {
    why << "the resection box is degenerate: BoxSize is (" << size.x() << ", " << size.y() << ", "
        << size.z() << ") mm; every edge must be > 0";
  }
  else
  {
    region = BoxRegion(centre, size, rotationDegrees);
    return true;
  }
  if (error)
  {
    *error = why.str();
  }
  return false;
}

bool MakeWedgeResectionRegion(const Point3& origin1,
                              const Point3& normal1,
                              const Point3& origin2,
                              const Point3& normal2,
                              std::vector<HalfSpace>& region,
                              std::string* error)
{
  std::ostringstream why;
  region.clear();
  if (!origin1.allFinite() || !origin2.allFinite() || !normal1.allFinite() || !normal2.allFinite())
  {
    why << "the plane origins and normals must be finite numbers";
  }
  else if (normal1.norm() == 0.0 || normal2.norm() == 0.0)
  {
    why << "Plane" << (normal1.norm() == 0.0 ? 1 : 2) << "Normal is the zero vector";
  }
  else if (normal1.normalized().cross(normal2.normalized()).norm() < 1e-6)
  {
    why << "the two planes are parallel or coincident (normals (" << normal1.transpose()
        << ") and (" << normal2.transpose()
        << ")); a triangular resection needs two planes meeting in a line";
  }
  else
  {
    region.push_back({ origin1, normal1.normalized() });
    region.push_back({ origin2, normal2.normalized() });
    return true;
  }
  if (error)
  {
    *error = why.str();
  }
  return false;
}

bool MakeSegmentResectionRegion(const ResectionInput& mesh,
                                const ValveLandmarks& landmarks,
                                Segment segment,
                                ResectionShape shape,
                                double width,
                                std::vector<HalfSpace>& region,
                                std::vector<char>& removable,
                                std::string* error)
{
  std::vector<Point3> annulus;
  std::vector<Point3> freeEdge;
  for (std::size_t p = 0; p < mesh.Nodes.size(); ++p)
  {
    if (IsMember(mesh.Annulus, p))
    {
      annulus.push_back(mesh.Nodes[p]);
    }
    if (IsMember(mesh.FreeEdge, p))
    {
      freeEdge.push_back(mesh.Nodes[p]);
    }
  }
  std::vector<char> onShell(mesh.Nodes.size(), 0);
  for (const int node : mesh.ShellConnectivity)
  {
    onShell[static_cast<std::size_t>(node)] = 1;
  }
  std::vector<Point3> leafletNodes;
  for (std::size_t p = 0; p < mesh.Nodes.size(); ++p)
  {
    if (onShell[p])
    {
      leafletNodes.push_back(mesh.Nodes[p]);
    }
  }
  SegmentResection placed;
  std::string why;
  region.clear();
  removable.clear();
  if (!PlaceSegmentResection(
        landmarks, annulus, freeEdge, segment, shape, width, placed, &why, leafletNodes))
  {
    if (error)
    {
      *error = std::string("the ") + SegmentName(segment) + " preset cannot be placed: " + why;
    }
    return false;
  }
  region = placed.Region;
  const std::size_t shells = mesh.ShellOffsets.size() - 1;
  if (mesh.AnteriorShells.size() != shells || shells == 0)
  {
    return true; // the leaflets are not named: the side half-space keeps the cut on the segment
  }
  // The leaflets are named: the segment's own tissue is what its leaflet has inside the shape
  // (the region without the side half-space, the first one) and joined, inside it, to the node
  // there nearest the segment's annulus. The other leaflet, even where it lies on the segment's
  // side of the axis, and the own leaflet's tissue across the orifice stay.
  const std::vector<HalfSpace> shapeOnly(region.begin() + 1, region.end());
  std::vector<char> included(shells, 0);
  for (std::size_t e = 0; e < shells; ++e)
  {
    const std::vector<int> corners(mesh.ShellConnectivity.begin() + mesh.ShellOffsets[e],
                                   mesh.ShellConnectivity.begin() + mesh.ShellOffsets[e + 1]);
    included[e] = IsMember(mesh.AnteriorShells, e) == IsAnterior(segment) &&
                  OverlapsRegion(corners, mesh.Nodes, shapeOnly);
  }
  const ShellTopology inside(mesh.ShellOffsets,
                             mesh.ShellConnectivity,
                             [&included](int e)
                             { return included[static_cast<std::size_t>(e)] != 0; });
  const std::vector<int> piece = inside.Pieces(mesh.Nodes.size());
  const Point3 rim = LoopPointAtAngle(landmarks.Frame, annulus, placed.MiddleDegrees);
  int seed = -1;
  for (std::size_t p = 0; p < mesh.Nodes.size(); ++p)
  {
    const bool better =
      seed < 0 || (mesh.Nodes[p] - rim).squaredNorm() <
                    (mesh.Nodes[static_cast<std::size_t>(seed)] - rim).squaredNorm();
    if (piece[p] >= 0 && better)
    {
      seed = static_cast<int>(p);
    }
  }
  removable.assign(shells, 0);
  for (std::size_t e = 0; seed >= 0 && e < shells; ++e)
  {
    const auto first = static_cast<std::size_t>(mesh.ShellConnectivity[mesh.ShellOffsets[e]]);
    removable[e] = included[e] && piece[first] == piece[static_cast<std::size_t>(seed)];
  }
  region = shapeOnly;
  return true;
}

bool MakeResectionRegion(const ResectionRegionRequest& request,
                         const ResectionInput& mesh,
                         const ValveLandmarks& landmarks,
                         std::vector<HalfSpace>& region,
                         std::vector<char>& removable,
                         std::string* error)
{
  removable.clear();
  if (request.UseSegment)
  {
    return MakeSegmentResectionRegion(mesh,
                                      landmarks,
                                      request.OnSegment,
                                      request.Shape,
                                      request.SegmentWidth,
                                      region,
                                      removable,
                                      error);
  }
  if (request.Shape == ResectionShape::Quadrangular)
  {
    return MakeBoxResectionRegion(
      request.BoxCenter, request.BoxSize, request.BoxRotation, region, error);
  }
  return MakeWedgeResectionRegion(request.Plane1Origin,
                                  request.Plane1Normal,
                                  request.Plane2Origin,
                                  request.Plane2Normal,
                                  region,
                                  error);
}

std::vector<ValveMeasure> ResectionFigures(const ResectionMeasures& m)
{
  return { { "RemovedArea", m.RemovedArea, "mm2" },
           { "LeafletArea", m.LeafletArea, "mm2" },
           { "AnnulusPerimeter", m.AnnulusPerimeter, "mm" },
           { "FreeEdgePerimeter", m.FreeEdgePerimeter, "mm" },
           { "CutEdge1Length", m.CutEdge1Length, "mm" },
           { "CutEdge2Length", m.CutEdge2Length, "mm" },
           { "SuturePairCount", static_cast<double>(m.SuturePairCount), "" },
           { "SnappedNodeCount", static_cast<double>(m.SnappedNodeCount), "" },
           { "MinimumAngle", m.Quality.MinimumAngle, "deg" },
           { "MaximumAspectRatio", m.Quality.MaximumAspectRatio, "" } };
}

double ValueAtCutNode(const EdgePoint& where, double valueA, double valueB, bool isSet)
{
  return isSet ? std::min(valueA, valueB) : (1.0 - where.T) * valueA + where.T * valueB;
}

std::vector<double> SetValuesAtCut(const SurfaceCut& cut, const std::vector<double>& values)
{
  if (values.empty())
  {
    return {};
  }
  std::vector<double> all(values.begin(), values.begin() + cut.InputNodeCount);
  all.resize(cut.Nodes.size());
  for (std::size_t k = 0; k < cut.NewNodes.size(); ++k)
  {
    const EdgePoint& e = cut.NewNodes[k];
    all[static_cast<std::size_t>(cut.InputNodeCount) + k] = ValueAtCutNode(
      e, all[static_cast<std::size_t>(e.A)], all[static_cast<std::size_t>(e.B)], true);
  }
  return all;
}

ResectionResult Resect(const ResectionInput& mesh, const ResectionOptions& options)
{
  auto progress = [&options](double fraction)
  {
    if (options.Progress)
    {
      options.Progress(fraction);
    }
  };
  ResectionResult result;
  if (mesh.ShellOffsets.size() < 2)
  {
    result.Outcome = ResectionOutcome::NoShells;
    return result;
  }
  SurfaceCut& cut = result.Cut;
  cut = CutSurface(mesh.Nodes,
                   mesh.ShellOffsets,
                   mesh.ShellConnectivity,
                   options.Region,
                   options.SnapFraction,
                   options.Removable);
  progress(0.5);
  if (cut.Removed.empty())
  {
    result.Outcome = ResectionOutcome::NothingRemoved;
    return result;
  }
  if (cut.Kept.empty())
  {
    result.Outcome = ResectionOutcome::EverythingRemoved;
    return result;
  }
  result.Outcome = ResectionOutcome::Resected;

  // Suture sides and pairs.
  const std::pair<Point3, Point3> axis = SutureAxis(mesh);
  const std::vector<double> freeEdgeBefore = SetValuesAtCut(cut, mesh.FreeEdge);
  std::vector<char> isFreeEdge(cut.Nodes.size(), 0);
  for (std::size_t p = 0; p < cut.Nodes.size(); ++p)
  {
    isFreeEdge[p] = IsMember(freeEdgeBefore, p);
  }
  result.CutChains = FindCutChains(cut.Kept, cut.OnPlane);
  result.Paired = MakeSutureSides(result.CutChains,
                                  cut.Nodes,
                                  isFreeEdge,
                                  { axis.first, axis.second, RemovedCentre(cut) },
                                  result.Sides,
                                  &result.NoPairReason);
  if (result.Paired)
  {
    AlignSutureSides(result.Sides, cut); // may insert nodes on either side
    result.NoPairReason.clear();
  }
  progress(0.7);
  result.Annulus = SetValuesAtCut(cut, mesh.Annulus);
  result.FreeEdge = SetValuesAtCut(cut, mesh.FreeEdge);

  // What stays: the kept shells' nodes, then the chordae whose groups kept every attachment.
  result.KeptNode.assign(cut.Nodes.size(), 0);
  for (const CutFace& face : cut.Kept)
  {
    for (int id : face.Nodes)
    {
      result.KeptNode[static_cast<std::size_t>(id)] = 1;
    }
  }
  PruneChordae(mesh, result);
  SutureMidpoints(result);
  const ShellTopology kept = TopologyOf(cut.Kept);
  PlicateAnnulus(mesh, kept, result);
  Measure(kept, result);
  return result;
}
}
