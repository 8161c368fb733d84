// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAnnuloplasty.h"

#include "AnnuloplastyRing.h"
#include "FEModel.h"
#include "MeshTransfer.h"
#include "MitralArrays.h"
#include "MitralDeckModel.h"
#include "MitralParallel.h"
#include "ShellTopology.h"
#include "SutureLineFollowing.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyLine.h"
#include "vtkTubeFilter.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkAnnuloplasty);

namespace
{
using mitral::Point3;

/// A tube around the centre line @p line (input coordinates).
/// Per node, the motion the repairs before the ring prescribed (RepairMotionKinds up to the
/// ring's own, e.g. a resection's SutureDisplacement and PlicationDisplacement), where the input
/// has them.
std::vector<Point3> EarlierAnnulusMotion(vtkPointData* pd, vtkIdType count)
{
  std::vector<Point3> motion(static_cast<std::size_t>(count), Point3::Zero());
  for (const mitral::RepairMotionKind& kind : mitral::RepairMotionKinds())
  {
    if (kind.Field == &mitral::FEModel::AnnulusDisplacement)
    {
      break;
    }
    vtkDataArray* array = pd->GetArray(kind.ArrayName);
    for (vtkIdType p = 0; array && array->GetNumberOfComponents() == 3 && p < count; ++p)
    {
      motion[static_cast<std::size_t>(p)] += Point3(array->GetTuple3(p));
    }
  }
  return motion;
}

/// Moves the suture line of a resection before the ring with the ring (mitral::SutureLineShares):
/// each side of the cut is the chain of the kept leaflet's boundary edges between its nodes
/// (NSET_CUT_EDGE_1, NSET_CUT_EDGE_2); every node of it off the annulus whose share is not zero
/// gets its whole motion (the earlier repairs' and its share) in @p displacement, and is a member
/// of the returned set.
std::vector<char> FollowRingAlongSutureLine(vtkUnstructuredGrid* input,
                                            const mitral::RingValve& valve,
                                            const mitral::RingPlacement& ring,
                                            const std::vector<Point3>& earlier,
                                            std::vector<Point3>& displacement)
{
  const vtkIdType count = input->GetNumberOfPoints();
  std::vector<char> members(static_cast<std::size_t>(count), 0);
  vtkPointData* pd = input->GetPointData();
  vtkDataArray* freeEdge = pd->GetArray("NSET_FREE_EDGE");
  const auto& kinds = mitral::RepairMotionKinds();
  const auto suture = std::find_if(kinds.begin(),
                                   kinds.end(),
                                   [](const mitral::RepairMotionKind& kind)
                                   { return kind.Field == &mitral::FEModel::SutureDisplacement; });
  const std::string prefix = std::string("NSET_") + suture->SetPrefix;
  mitral::SutureLineInput line;
  line.AnnulusNodes = valve.AnnulusNodes;
  for (std::size_t k = 0; k < valve.AnnulusNodes.size(); ++k)
  {
    line.RingMotion.push_back(ring.Mapped.Covered[k] ? ring.Mapped.Displacement[k]
                                                     : Point3::Zero());
  }
  for (vtkIdType p = 0; p < count; ++p)
  {
    Point3 x;
    input->GetPoint(p, x.data());
    line.Nodes.push_back(x + earlier[static_cast<std::size_t>(p)]);
    if (mitral::InSet(freeEdge, p))
    {
      line.FreeEdgeNodes.push_back(static_cast<int>(p));
    }
  }
  const mitral::ShellSplit cells = mitral::SplitShells(input);
  const mitral::ShellTopology shells(cells.ShellOffsets, cells.ShellConnectivity);
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    const char* name = pd->GetArrayName(a);
    vtkDataArray* side = pd->GetArray(a);
    if (!name || std::string(name).rfind(prefix, 0) != 0 || !side)
    {
      continue;
    }
    const auto chains = mitral::ShellTopology::Chains(
      shells.BoundaryEdgesWithin([side](int node) { return mitral::InSet(side, node); }));
    line.Sides.insert(line.Sides.end(), chains.begin(), chains.end());
  }
  for (const std::pair<int, Point3>& share : mitral::SutureLineShares(line))
  {
    const auto node = static_cast<std::size_t>(share.first);
    displacement[node] = earlier[node] + share.second;
    members[node] = 1;
  }
  return members;
}

void MakeRingTube(const std::vector<Point3>& line, bool closed, double radius, vtkPolyData* tube)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkPolyLine> polyLine;
  for (const Point3& p : line)
  {
    polyLine->GetPointIds()->InsertNextId(points->InsertNextPoint(p.data()));
  }
  if (closed)
  {
    polyLine->GetPointIds()->InsertNextId(0);
  }
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(polyLine);
  vtkNew<vtkPolyData> centreLine;
  centreLine->SetPoints(points);
  centreLine->SetLines(lines);
  vtkNew<vtkTubeFilter> tuber;
  tuber->SetInputData(centreLine);
  tuber->SetRadius(radius);
  tuber->SetNumberOfSides(16);
  tuber->CappingOn();
  tuber->Update();
  tube->ShallowCopy(tuber->GetOutput());
}
}

vtkAnnuloplasty::vtkAnnuloplasty()
{
  this->SetNumberOfOutputPorts(2);
}

void vtkAnnuloplasty::SetRingType(int type)
{
  if (type != COMPLETE && type != POSTERIOR_BAND)
  {
    vtkErrorMacro(<< "RingType " << type
                  << " is not one of 0 (Complete) and 1 (PosteriorBand); it stays "
                  << this->RingType << ".");
    return;
  }
  if (type != this->RingType)
  {
    this->RingType = type;
    this->Modified();
  }
}

void vtkAnnuloplasty::SetRingShape(int shape)
{
  if (shape != SADDLE && shape != FLAT)
  {
    vtkErrorMacro(<< "RingShape " << shape << " is not one of 0 (Saddle) and 1 (Flat); it stays "
                  << this->RingShape << ".");
    return;
  }
  if (shape != this->RingShape)
  {
    this->RingShape = shape;
    this->Modified();
  }
}

int vtkAnnuloplasty::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkAnnuloplasty::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkAnnuloplasty::RequestData(vtkInformation*,
                                 vtkInformationVector** inputVector,
                                 vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* tube = vtkPolyData::GetData(outputVector, 1);
  output->Initialize();
  tube->Initialize();
  this->ChosenRingSize = 0.0;
  if (!input || input->GetNumberOfPoints() == 0 || input->GetNumberOfCells() == 0)
  {
    if (!mitral::RunsInParallel())
    {
      vtkErrorMacro(<< "Cannot place a ring: the input mesh is empty ("
                    << (input ? input->GetNumberOfPoints() : 0) << " nodes, "
                    << (input ? input->GetNumberOfCells() : 0) << " elements).");
    }
    return 1;
  }
  const vtkIdType badPoint = mitral::FirstNonFinitePoint(input->GetPoints());
  if (badPoint >= 0)
  {
    const double* x = input->GetPoint(badPoint);
    vtkErrorMacro(<< "Cannot place a ring: node " << badPoint << " has a non-finite coordinate ("
                  << x[0] << ", " << x[1] << ", " << x[2] << ").");
    return 1;
  }
  mitral::RingValve valve;
  vtkDataArray* annulusSet = input->GetPointData()->GetArray("NSET_ANNULUS");
  vtkDataArray* freeEdgeSet = input->GetPointData()->GetArray("NSET_FREE_EDGE");
  valve.HasAnnulusSet = annulusSet != nullptr;
  // A resection's suture and annular plication move the annulus first (their deck steps come
  // before the ring's): the ring is placed on the annulus where they leave it, and each annulus
  // node's AnnulusDisplacement is its whole motion from the input, which the ring step (and
  // ValveClosure) then prescribes in place of theirs.
  const std::vector<Point3> earlier =
    EarlierAnnulusMotion(input->GetPointData(), input->GetNumberOfPoints());
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    Point3 x;
    input->GetPoint(p, x.data());
    if (mitral::InSet(annulusSet, p))
    {
      valve.AnnulusNodes.push_back(static_cast<int>(p));
      valve.Annulus.push_back(x + earlier[static_cast<std::size_t>(p)]);
    }
    if (mitral::InSet(freeEdgeSet, p))
    {
      valve.FreeEdge.push_back(x);
    }
  }
  valve.Landmarks = mitral::LandmarksOf(input);
  this->UpdateProgress(0.2);
  mitral::RingOptions options;
  options.Type =
    this->RingType == POSTERIOR_BAND ? mitral::RingType::PosteriorBand : mitral::RingType::Complete;
  options.Shape = this->RingShape == FLAT ? mitral::RingShape::Flat : mitral::RingShape::Saddle;
  options.AutoSize = this->AutoSize;
  options.Size = this->RingSize;
  mitral::RingPlacement ring;
  std::string error;
  if (!mitral::PlaceRing(valve, options, ring, &error))
  {
    vtkErrorMacro(<< error);
    return 1;
  }
  this->UpdateProgress(0.5);

  // Output 0: the valve as it came, with the annulus motion.
  output->ShallowCopy(input);
  std::vector<Point3> displacement(static_cast<std::size_t>(input->GetNumberOfPoints()),
                                   Point3::Zero());
  for (std::size_t k = 0; k < valve.AnnulusNodes.size(); ++k)
  {
    const auto node = static_cast<std::size_t>(valve.AnnulusNodes[k]);
    displacement[node] =
      earlier[node] + (ring.Mapped.Covered[k] ? ring.Mapped.Displacement[k] : Point3::Zero());
  }
  // A resection's suture line follows the ring (SutureLineFollowing.h).
  const std::vector<char> sutureLine =
    FollowRingAlongSutureLine(input, valve, ring, earlier, displacement);
  const std::string sutureLineSet = std::string("NSET_") + mitral::RingSutureLineSet;
  if (std::find(sutureLine.begin(), sutureLine.end(), 1) != sutureLine.end())
  {
    output->GetPointData()->AddArray(mitral::NewSetArray(sutureLineSet, sutureLine));
  }
  else
  {
    output->GetPointData()->RemoveArray(sutureLineSet.c_str());
  }
  output->GetPointData()->AddArray(mitral::NewVectorArray("AnnulusDisplacement", displacement));
  for (const std::string& warning : ring.Warnings)
  {
    vtkWarningMacro(<< warning);
  }

  // The annulus after the ring, measured as ValveMetrics measures it (same frame).
  mitral::FEModel model;
  std::vector<mitral::ValveMeasure> after;
  if (mitral::MakeDeckModel(output, model, &error))
  {
    after = mitral::MeasureAfterRing(model, valve, ring);
  }
  else
  {
    vtkWarningMacro(<< "The annulus after the ring is not measured: " << error << ".");
  }
  vtkFieldData* fieldData = output->GetFieldData();
  mitral::SetFieldValue(fieldData, "RingSize", ring.Size);
  mitral::SetFieldValue(fieldData, "RingAnteroposteriorDiameter", ring.Ring.Anteroposterior);
  double largest = 0.0; // the whole motion, a resection's before the ring included
  for (const Point3& u : displacement)
  {
    largest = std::max(largest, u.norm());
  }
  mitral::SetFieldValue(fieldData, "MaximumAnnulusDisplacement", largest);
  if (this->AutoSize)
  {
    mitral::SetFieldValue(fieldData, "IntertrigonalDistance", ring.Sizing.IntertrigonalDistance);
    mitral::SetFieldValue(fieldData, "AnteriorLeafletHeight", ring.Sizing.AnteriorLeafletHeight);
    mitral::SetFieldValue(fieldData, "RingSizeByTrigones", ring.Sizing.SizeByTrigones);
    mitral::SetFieldValue(fieldData, "RingSizeByLeaflet", ring.Sizing.SizeByLeaflet);
  }
  const char* const measured[3][2] = {
    { "AnnulusPerimeter", "AnnulusPerimeterAfterRing" },
    { "AnteroposteriorDiameter", "AnteroposteriorDiameterAfterRing" },
    { "CommissuralDiameter", "CommissuralDiameterAfterRing" },
  };
  for (const auto& names : measured)
  {
    mitral::SetFieldValue(fieldData, names[1], mitral::FindMeasure(after, names[0]));
  }
  this->UpdateProgress(0.8);

  // Output 1: the ring, for display.
  MakeRingTube(ring.CentreLine, ring.Closed, this->TubeRadius, tube);
  tube->GetFieldData()->ShallowCopy(fieldData);
  this->ChosenRingSize = ring.Size;
  this->UpdateProgress(1.0);
  return 1;
}

void vtkAnnuloplasty::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RingType: " << (this->RingType == COMPLETE ? "Complete" : "PosteriorBand")
     << "\n";
  os << indent << "RingShape: " << (this->RingShape == SADDLE ? "Saddle" : "Flat") << "\n";
  os << indent << "RingSize: " << this->RingSize << " mm\n";
  os << indent << "AutoSize: " << (this->AutoSize ? "on" : "off") << "\n";
  os << indent << "TubeRadius: " << this->TubeRadius << " mm\n";
  os << indent << "ChosenRingSize: " << this->ChosenRingSize << " mm\n";
}
