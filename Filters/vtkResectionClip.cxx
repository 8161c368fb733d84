// SPDX-License-Identifier: BSD-3-Clause
#include "vtkResectionClip.h"

#include "ChordaeTopology.h"
#include "LeafletMesh.h"
#include "MeshQuality.h"
#include "MitralArrays.h"
#include "MitralParallel.h"
#include "ResectionPresets.h"
#include "ShellTopology.h"
#include "SurfaceCut.h"
#include "SuturePairing.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

vtkStandardNewMacro(vtkResectionClip);

namespace
{
using mitral::Point3;
const char* const SutureArrays[] = { "NSET_CUT_EDGE_1", "NSET_CUT_EDGE_2", "SutureDisplacement" };

Point3 ToPoint(const double p[3])
{
  return { p[0], p[1], p[2] };
}

bool IsSetArray(const char* name)
{
  return name && (std::string(name).rfind("NSET_", 0) == 0);
}

/// Point data over the input nodes and the nodes the cut made: copies, then interpolates each
/// new node along its edge (node sets: member only when both ends are).
void BuildAllPointData(vtkPointData* in, const mitral::SurfaceCut& cut, vtkPointData* all)
{
  const vtkIdType total = static_cast<vtkIdType>(cut.Nodes.size());
  for (const char* name : SutureArrays)
  {
    all->CopyFieldOff(name);
  }
  all->CopyAllocate(in, total);
  for (vtkIdType p = 0; p < cut.InputNodeCount; ++p)
  {
    all->CopyData(in, p, p);
  }
  for (std::size_t k = 0; k < cut.NewNodes.size(); ++k)
  {
    const mitral::EdgePoint& e = cut.NewNodes[k];
    const vtkIdType id = cut.InputNodeCount + static_cast<vtkIdType>(k);
    for (int a = 0; a < all->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* array = all->GetArray(a);
      if (!array)
      {
        continue;
      }
      array->InsertTuple(id, array->GetTuple(e.A)); // grows the array to this node
      for (int c = 0; c < array->GetNumberOfComponents(); ++c)
      {
        const double va = array->GetComponent(e.A, c);
        const double vb = array->GetComponent(e.B, c);
        array->SetComponent(
          id, c, IsSetArray(array->GetName()) ? std::min(va, vb) : (1.0 - e.T) * va + e.T * vb);
      }
    }
  }
}

struct Frame
{
  Point3 Centre;
  Point3 Axis;
};

/// The shell topology of @p faces.
mitral::ShellTopology TopologyOf(const std::vector<mitral::CutFace>& faces)
{
  mitral::ShellTopology topology;
  for (const mitral::CutFace& face : faces)
  {
    topology.AddFace(face.Nodes.data(), face.Nodes.size());
  }
  topology.Finish();
  return topology;
}

/// Length of the boundary edges of @p faces whose both ends are in @p set.
double SetBoundaryLength(const std::vector<mitral::CutFace>& faces,
                         const std::vector<Point3>& nodes,
                         vtkDataArray* set)
{
  return mitral::ShellTopology::Length(
    TopologyOf(faces).BoundaryEdgesWithin([set](int id) { return mitral::InSet(set, id); }), nodes);
}

int CountPieces(const std::vector<mitral::CutFace>& faces, std::size_t nodeCount)
{
  return TopologyOf(faces).CountPieces(nodeCount);
}

double FacesArea(const std::vector<mitral::CutFace>& faces, const std::vector<Point3>& nodes)
{
  double area = 0.0;
  for (const mitral::CutFace& face : faces)
  {
    std::vector<Point3> corners;
    for (int id : face.Nodes)
    {
      corners.push_back(nodes[static_cast<std::size_t>(id)]);
    }
    area += mitral::PolygonArea(corners.data(), static_cast<int>(corners.size()));
  }
  return area;
}
}

vtkResectionClip::vtkResectionClip()
{
  this->SetNumberOfOutputPorts(2);
}

void vtkResectionClip::SetTechnique(int technique)
{
  if (technique != QUADRANGULAR && technique != TRIANGULAR)
  {
    vtkErrorMacro(<< "Technique " << technique
                  << " is not one of 0 (Quadrangular) and 1 (Triangular); it stays "
                  << this->Technique << ".");
    return;
  }
  if (technique != this->Technique)
  {
    this->Technique = technique;
    this->Modified();
  }
}

int vtkResectionClip::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

void vtkResectionClip::SetSegment(int segment)
{
  if (segment < CUSTOM || segment > SEGMENT_P3)
  {
    vtkErrorMacro(<< "Segment " << segment << " is neither 0 (custom box or planes) nor 1-6 (A1, "
                  << "A2, A3, P1, P2, P3); kept " << this->Segment << ".");
    return;
  }
  if (segment != this->Segment)
  {
    this->Segment = segment;
    this->Modified();
  }
}

std::vector<mitral::HalfSpace> vtkResectionClip::SegmentRegion(vtkPointSet* input,
                                                               std::ostringstream& bad) const
{
  std::vector<Point3> annulus, freeEdge;
  vtkDataArray* annulusSet = input->GetPointData()->GetArray("NSET_ANNULUS");
  vtkDataArray* freeEdgeSet = input->GetPointData()->GetArray("NSET_FREE_EDGE");
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    if (annulusSet && annulusSet->GetTuple1(p) != 0.0)
    {
      annulus.push_back(ToPoint(input->GetPoint(p)));
    }
    if (freeEdgeSet && freeEdgeSet->GetTuple1(p) != 0.0)
    {
      freeEdge.push_back(ToPoint(input->GetPoint(p)));
    }
  }
  const auto segment = static_cast<mitral::Segment>(this->Segment - SEGMENT_A1);
  mitral::SegmentResection placed;
  std::string error;
  if (!mitral::PlaceSegmentResection(mitral::LandmarksOf(input), annulus, freeEdge, segment,
        this->Technique == TRIANGULAR ? mitral::ResectionShape::Triangular
                                      : mitral::ResectionShape::Quadrangular,
        this->SegmentWidth, placed, &error))
  {
    bad << "the " << mitral::SegmentName(segment) << " preset cannot be placed: " << error;
    return {};
  }
  return placed.Region;
}

int vtkResectionClip::RequestData(vtkInformation*,
                                  vtkInformationVector** inputVector,
                                  vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkUnstructuredGrid* removedOutput = vtkUnstructuredGrid::GetData(outputVector, 1);
  output->Initialize();
  removedOutput->Initialize();
  if (!input || input->GetNumberOfCells() == 0)
  {
    if (!mitral::RunsInParallel())
    {
      vtkErrorMacro(<< "Cannot resect: the input mesh has no elements.");
    }
    return 1;
  }

  const vtkIdType badPoint = mitral::FirstNonFinitePoint(input->GetPoints());
  if (badPoint >= 0)
  {
    const double* x = input->GetPoint(badPoint);
    vtkErrorMacro(<< "Cannot resect: node " << badPoint << " has a non-finite coordinate (" << x[0]
                  << ", " << x[1] << ", " << x[2] << ").");
    return 1;
  }
  // The region to remove, as half-spaces.
  std::vector<mitral::HalfSpace> region;
  std::ostringstream bad;
  auto finite = [](const double v[3])
  { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); };
  if (this->Segment != CUSTOM)
  {
    region = this->SegmentRegion(input, bad);
  }
  else if (this->Technique == QUADRANGULAR)
  {
    if (!finite(this->BoxCenter) || !finite(this->BoxSize) || !finite(this->BoxRotation))
    {
      bad << "BoxCenter, BoxSize and BoxRotation must be finite numbers";
    }
    else if (!(this->BoxSize[0] > 0.0 && this->BoxSize[1] > 0.0 && this->BoxSize[2] > 0.0))
    {
      bad << "the resection box is degenerate: BoxSize is (" << this->BoxSize[0] << ", "
          << this->BoxSize[1] << ", " << this->BoxSize[2] << ") mm; every edge must be > 0";
    }
    else
    {
      region = mitral::BoxRegion(
        ToPoint(this->BoxCenter), ToPoint(this->BoxSize), ToPoint(this->BoxRotation));
    }
  }
  else
  {
    const Point3 n1 = ToPoint(this->Plane1Normal);
    const Point3 n2 = ToPoint(this->Plane2Normal);
    if (!finite(this->Plane1Origin) || !finite(this->Plane2Origin) || !n1.allFinite() ||
        !n2.allFinite())
    {
      bad << "the plane origins and normals must be finite numbers";
    }
    else if (n1.norm() == 0.0 || n2.norm() == 0.0)
    {
      bad << "Plane" << (n1.norm() == 0.0 ? 1 : 2) << "Normal is the zero vector";
    }
    else if (n1.normalized().cross(n2.normalized()).norm() < 1e-6)
    {
      bad << "the two planes are parallel or coincident (normals (" << n1.transpose() << ") and ("
          << n2.transpose() << ")); a triangular resection needs two planes meeting in a line";
    }
    else
    {
      region.push_back({ ToPoint(this->Plane1Origin), n1.normalized() });
      region.push_back({ ToPoint(this->Plane2Origin), n2.normalized() });
    }
  }
  if (region.empty())
  {
    vtkErrorMacro(<< "Cannot resect: " << bad.str() << ".");
    return 1;
  }

  // Split the input into leaflet (2-D) elements and the rest (chordae and others).
  const vtkIdType inPoints = input->GetNumberOfPoints();
  const vtkIdType inCells = input->GetNumberOfCells();
  std::vector<Point3> nodes(static_cast<std::size_t>(inPoints));
  for (vtkIdType p = 0; p < inPoints; ++p)
  {
    nodes[static_cast<std::size_t>(p)] = ToPoint(input->GetPoint(p));
  }
  std::vector<int> offsets{ 0 };
  std::vector<int> connectivity;
  std::vector<vtkIdType> leafletCell;
  std::vector<vtkIdType> otherCells;
  std::vector<char> leafletNode(static_cast<std::size_t>(inPoints), 0);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < inCells; ++c)
  {
    const int type = input->GetCellType(c);
    input->GetCellPoints(c, ids);
    if (type == VTK_TRIANGLE || type == VTK_QUAD || type == VTK_POLYGON)
    {
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        connectivity.push_back(static_cast<int>(ids->GetId(k)));
        leafletNode[static_cast<std::size_t>(ids->GetId(k))] = 1;
      }
      offsets.push_back(static_cast<int>(connectivity.size()));
      leafletCell.push_back(c);
    }
    else
    {
      otherCells.push_back(c);
    }
  }
  if (leafletCell.empty())
  {
    vtkErrorMacro(<< "Cannot resect: the input has no shell (triangle or quad) elements.");
    return 1;
  }
  this->UpdateProgress(0.1);

  mitral::SurfaceCut cut =
    mitral::CutSurface(nodes, offsets, connectivity, region, this->SnapTolerance);
  this->UpdateProgress(0.5);
  if (cut.Removed.empty())
  {
    vtkWarningMacro(
      << "The resection region removes no tissue; the leaflet passes through unchanged "
         "and no cut sets are made. Move the "
      << (this->Technique == QUADRANGULAR ? "box" : "planes") << " onto the leaflet.");
    output->ShallowCopy(input);
    return 1;
  }
  if (cut.Kept.empty())
  {
    vtkErrorMacro(<< "The resection region removes the whole leaflet (" << leafletCell.size()
                  << " elements); shrink the "
                  << (this->Technique == QUADRANGULAR ? "box" : "wedge") << ".");
    return 1;
  }

  // Suture sides and pairs.
  vtkPointData* inPD = input->GetPointData();
  vtkDataArray* annulusSet = inPD->GetArray("NSET_ANNULUS");
  std::vector<Point3> annulusNodes;
  for (vtkIdType p = 0; p < inPoints; ++p)
  {
    if (mitral::InSet(annulusSet, p))
    {
      annulusNodes.push_back(nodes[static_cast<std::size_t>(p)]);
    }
  }
  // The valve's own axis when the leaflet carries its frame; otherwise the annulus plane.
  std::pair<Point3, Point3> plane = mitral::FitPlane(annulusNodes.size() >= 3 ? annulusNodes : nodes);
  mitral::ValveLandmarks landmarks;
  if (mitral::GetValveLandmarks(input->GetFieldData(), landmarks))
  {
    plane = { landmarks.Frame.Origin, landmarks.Frame.Z() };
  }
  Point3 regionCentre = Point3::Zero();
  double regionWeight = 0.0;
  for (const mitral::CutFace& face : cut.Removed)
  {
    for (int id : face.Nodes)
    {
      regionCentre += cut.Nodes[static_cast<std::size_t>(id)];
      regionWeight += 1.0;
    }
  }
  regionCentre /= regionWeight;
  std::vector<char> isFreeEdge(cut.Nodes.size(), 0);
  vtkNew<vtkPointData> allPD;
  BuildAllPointData(inPD, cut, allPD);
  vtkDataArray* allFreeEdge = allPD->GetArray("NSET_FREE_EDGE");
  for (std::size_t p = 0; p < cut.Nodes.size(); ++p)
  {
    isFreeEdge[p] = mitral::InSet(allFreeEdge, static_cast<vtkIdType>(p));
  }
  mitral::SutureSides sides;
  std::string why;
  const std::vector<std::vector<int>> chains = mitral::FindCutChains(cut.Kept, cut.OnPlane);
  const bool paired = mitral::MakeSutureSides(
    chains, cut.Nodes, isFreeEdge, { plane.first, plane.second, regionCentre }, sides, &why);
  if (paired)
  {
    const std::size_t before = cut.NewNodes.size();
    mitral::EqualizeSutureSides(sides, cut);
    if (cut.NewNodes.size() != before)
    {
      BuildAllPointData(inPD, cut, allPD); // nodes were inserted on the shorter side
    }
  }
  else
  {
    vtkWarningMacro(<< "No suture pairs: " << why << ".");
  }
  this->UpdateProgress(0.7);

  // Which chordae survive: a group (the chords joined through their interior nodes, tips aside)
  // goes when one of its leaflet attachments was removed.
  std::vector<char> keptNode(cut.Nodes.size(), 0);
  for (const mitral::CutFace& face : cut.Kept)
  {
    for (int id : face.Nodes)
    {
      keptNode[static_cast<std::size_t>(id)] = 1;
    }
  }
  vtkDataArray* tipSets[2] = { inPD->GetArray("NSET_PAPILLARY_1"),
                               inPD->GetArray("NSET_PAPILLARY_2") };
  std::vector<int> group(static_cast<std::size_t>(inPoints));
  std::iota(group.begin(), group.end(), 0);
  std::function<int(int)> find = [&](int x)
  {
    return group[static_cast<std::size_t>(x)] == x
             ? x
             : group[static_cast<std::size_t>(x)] = find(group[static_cast<std::size_t>(x)]);
  };
  auto joins = [&](vtkIdType p)
  {
    return !leafletNode[static_cast<std::size_t>(p)] && !mitral::InSet(tipSets[0], p) &&
           !mitral::InSet(tipSets[1], p);
  };
  for (vtkIdType c : otherCells)
  {
    input->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      for (vtkIdType j = 0; j < ids->GetNumberOfIds(); ++j)
      {
        if (joins(ids->GetId(k)) && joins(ids->GetId(j)))
        {
          group[static_cast<std::size_t>(find(static_cast<int>(ids->GetId(k))))] =
            find(static_cast<int>(ids->GetId(j)));
        }
      }
    }
  }
  // Each cell's group is the group of its first joining node (or its own id when none).
  auto cellGroup = [&](vtkIdType c)
  {
    input->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      if (joins(ids->GetId(k)))
      {
        return find(static_cast<int>(ids->GetId(k)));
      }
    }
    return -1 - static_cast<int>(c);
  };
  std::set<int> lostGroups;
  for (vtkIdType c : otherCells)
  {
    input->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      const vtkIdType p = ids->GetId(k);
      if (leafletNode[static_cast<std::size_t>(p)] && !keptNode[static_cast<std::size_t>(p)])
      {
        lostGroups.insert(cellGroup(c));
      }
    }
  }
  std::vector<vtkIdType> keptOther;
  for (vtkIdType c : otherCells)
  {
    if (!lostGroups.count(cellGroup(c)))
    {
      keptOther.push_back(c);
      input->GetCellPoints(c, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        keptNode[static_cast<std::size_t>(ids->GetId(k))] = 1;
      }
    }
  }

  // Assemble output 0.
  std::vector<vtkIdType> outId(cut.Nodes.size(), -1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(allPD, static_cast<vtkIdType>(cut.Nodes.size()));
  for (std::size_t p = 0; p < cut.Nodes.size(); ++p)
  {
    if (keptNode[p])
    {
      outId[p] = points->InsertNextPoint(cut.Nodes[p].data());
      outPD->CopyData(allPD, static_cast<vtkIdType>(p), outId[p]);
    }
  }
  output->SetPoints(points);
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyAllocate(inCD, static_cast<vtkIdType>(cut.Kept.size() + keptOther.size()));
  output->Allocate(static_cast<vtkIdType>(cut.Kept.size() + keptOther.size()));
  vtkNew<vtkIdList> corners;
  mitral::QualitySummary quality;
  for (const mitral::CutFace& face : cut.Kept)
  {
    const vtkIdType parent = leafletCell[static_cast<std::size_t>(face.Parent)];
    corners->SetNumberOfIds(static_cast<vtkIdType>(face.Nodes.size()));
    std::vector<Point3> xyz;
    for (std::size_t k = 0; k < face.Nodes.size(); ++k)
    {
      corners->SetId(static_cast<vtkIdType>(k), outId[static_cast<std::size_t>(face.Nodes[k])]);
      xyz.push_back(cut.Nodes[static_cast<std::size_t>(face.Nodes[k])]);
    }
    quality.Add(xyz.data(), static_cast<int>(xyz.size()));
    const int type = face.Original ? input->GetCellType(parent) : VTK_TRIANGLE;
    outCD->CopyData(inCD, parent, output->InsertNextCell(type, corners));
  }
  for (vtkIdType c : keptOther)
  {
    input->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      ids->SetId(k, outId[static_cast<std::size_t>(ids->GetId(k))]);
    }
    outCD->CopyData(inCD, c, output->InsertNextCell(input->GetCellType(c), ids));
  }

  // Suture sets and displacements.
  const vtkIdType outPoints = points->GetNumberOfPoints();
  auto edge1 = mitral::NewSetArray("NSET_CUT_EDGE_1", outPoints);
  auto edge2 = mitral::NewSetArray("NSET_CUT_EDGE_2", outPoints);
  vtkNew<vtkDoubleArray> displacement;
  displacement->SetName("SutureDisplacement");
  displacement->SetNumberOfComponents(3);
  displacement->SetNumberOfTuples(outPoints);
  displacement->Fill(0.0);
  std::size_t pairs = 0;
  if (paired)
  {
    pairs = sides.Side1.size();
    for (std::size_t k = 0; k < pairs; ++k)
    {
      const int a = sides.Side1[k];
      const int b = sides.Side2[k];
      const Point3 middle =
        0.5 * (cut.Nodes[static_cast<std::size_t>(a)] + cut.Nodes[static_cast<std::size_t>(b)]);
      edge1->SetValue(outId[static_cast<std::size_t>(a)], 1);
      edge2->SetValue(outId[static_cast<std::size_t>(b)], 1);
      const Point3 da = middle - cut.Nodes[static_cast<std::size_t>(a)];
      const Point3 db = middle - cut.Nodes[static_cast<std::size_t>(b)];
      displacement->SetTypedTuple(outId[static_cast<std::size_t>(a)], da.data());
      displacement->SetTypedTuple(outId[static_cast<std::size_t>(b)], db.data());
    }
  }
  outPD->AddArray(edge1);
  outPD->AddArray(edge2);
  outPD->AddArray(displacement);

  // Removed tissue (output 1), for display.
  {
    std::vector<vtkIdType> removedId(cut.Nodes.size(), -1);
    vtkNew<vtkPoints> removedPoints;
    removedPoints->SetDataTypeToDouble();
    vtkPointData* removedPD = removedOutput->GetPointData();
    removedPD->CopyAllocate(allPD);
    removedOutput->SetPoints(removedPoints);
    removedOutput->Allocate(static_cast<vtkIdType>(cut.Removed.size()));
    vtkCellData* removedCD = removedOutput->GetCellData();
    removedCD->CopyAllocate(inCD, static_cast<vtkIdType>(cut.Removed.size()));
    for (const mitral::CutFace& face : cut.Removed)
    {
      corners->SetNumberOfIds(static_cast<vtkIdType>(face.Nodes.size()));
      for (std::size_t k = 0; k < face.Nodes.size(); ++k)
      {
        vtkIdType& id = removedId[static_cast<std::size_t>(face.Nodes[k])];
        if (id < 0)
        {
          id = removedPoints->InsertNextPoint(
            cut.Nodes[static_cast<std::size_t>(face.Nodes[k])].data());
          removedPD->CopyData(allPD, face.Nodes[k], id);
        }
        corners->SetId(static_cast<vtkIdType>(k), id);
      }
      const vtkIdType parent = leafletCell[static_cast<std::size_t>(face.Parent)];
      const int type = face.Original ? input->GetCellType(parent) : VTK_TRIANGLE;
      removedCD->CopyData(inCD, parent, removedOutput->InsertNextCell(type, corners));
    }
  }

  // Measures.
  vtkFieldData* fieldData = output->GetFieldData();
  fieldData->ShallowCopy(input->GetFieldData());
  const double removedArea = FacesArea(cut.Removed, cut.Nodes);
  mitral::SetFieldValue(fieldData, "RemovedArea", removedArea);
  mitral::SetFieldValue(fieldData, "LeafletArea", FacesArea(cut.Kept, cut.Nodes));
  mitral::SetFieldValue(fieldData,
                        "AnnulusPerimeter",
                        SetBoundaryLength(cut.Kept, cut.Nodes, allPD->GetArray("NSET_ANNULUS")));
  mitral::SetFieldValue(
    fieldData, "FreeEdgePerimeter", SetBoundaryLength(cut.Kept, cut.Nodes, allFreeEdge));
  mitral::SetFieldValue(
    fieldData, "CutEdge1Length", paired ? mitral::PolylineLength(sides.Side1, cut.Nodes) : 0.0);
  mitral::SetFieldValue(
    fieldData, "CutEdge2Length", paired ? mitral::PolylineLength(sides.Side2, cut.Nodes) : 0.0);
  mitral::SetFieldValue(fieldData, "SuturePairCount", static_cast<double>(pairs));
  mitral::SetFieldValue(
    fieldData,
    "SnappedNodeCount",
    static_cast<double>(std::set<int>(cut.SnappedNodes.begin(), cut.SnappedNodes.end()).size()));
  mitral::SetFieldValue(fieldData, "MinimumAngle", quality.MinimumAngle);
  if (quality.MinimumAngle < 1.0)
  {
    vtkWarningMacro(<< "The cut left a degenerate element: the smallest angle of the repaired "
                       "leaflet is "
                    << quality.MinimumAngle
                    << " degrees. A solver will reject it; move the cut off the commissure or "
                       "change SnapTolerance ("
                    << this->SnapTolerance << ").");
  }
  mitral::SetFieldValue(fieldData, "MaximumAspectRatio", quality.MaximumAspectRatio);
  removedOutput->GetFieldData()->ShallowCopy(fieldData);

  const int pieces = CountPieces(cut.Kept, cut.Nodes.size());
  if (pieces > 1)
  {
    vtkWarningMacro(<< "The resection leaves the leaflet in " << pieces << " disconnected pieces.");
  }
  output->Squeeze();
  this->UpdateProgress(1.0);
  return 1;
}

void vtkResectionClip::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto print = [&](const char* name, const double v[3])
  { os << indent << name << ": " << v[0] << " " << v[1] << " " << v[2] << "\n"; };
  os << indent << "Technique: " << (this->Technique == QUADRANGULAR ? "Quadrangular" : "Triangular")
     << "\n";
  print("BoxCenter", this->BoxCenter);
  print("BoxSize", this->BoxSize);
  print("BoxRotation", this->BoxRotation);
  print("Plane1Origin", this->Plane1Origin);
  print("Plane1Normal", this->Plane1Normal);
  print("Plane2Origin", this->Plane2Origin);
  print("Plane2Normal", this->Plane2Normal);
  os << indent << "SnapTolerance: " << this->SnapTolerance << "\n";
  static const char* const segments[] = { "custom", "A1", "A2", "A3", "P1", "P2", "P3" };
  os << indent << "Segment: " << segments[this->Segment] << "\n";
  os << indent << "SegmentWidth: " << this->SegmentWidth << " mm\n";
}
