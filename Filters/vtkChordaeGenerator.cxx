// SPDX-License-Identifier: BSD-3-Clause
#include "vtkChordaeGenerator.h"

#include "ChordaeTopology.h"
#include "MitralArrays.h"
#include "MitralParallel.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

vtkStandardNewMacro(vtkChordaeGenerator);

namespace
{
const char* const GeneratedPointSets[] = { "NSET_PAPILLARY_1", "NSET_PAPILLARY_2" };
const char* const GeneratedCellSets[] = { "ELSET_CHORDAE_MAIN", "ELSET_CHORDAE_SUB" };

mitral::Point3 ToPoint(const double p[3])
{
  return { p[0], p[1], p[2] };
}

/// Chord elements whose interior crosses a leaflet element (touching at their own ends aside).
int CountChordsCrossingLeaflet(vtkStaticCellLocator* locator,
                               const mitral::Chordae& chordae,
                               const std::vector<mitral::Point3>& points)
{
  if (locator->GetDataSet()->GetNumberOfCells() == 0)
  {
    return 0;
  }
  const auto existing = static_cast<int>(points.size());
  auto at = [&](int id) -> const mitral::Point3&
  {
    return id < existing ? points[static_cast<std::size_t>(id)]
                         : chordae.NewNodes[static_cast<std::size_t>(id - existing)];
  };
  int crossing = 0;
  for (const mitral::Chord& chord : chordae.Chords)
  {
    for (std::size_t k = 0; k + 1 < chord.Nodes.size(); ++k)
    {
      const mitral::Point3 a = at(chord.Nodes[k]);
      const mitral::Point3 b = at(chord.Nodes[k + 1]);
      const double margin = std::min(0.05, 0.25 * (b - a).norm()); // mm kept off each end
      const mitral::Point3 d = (b - a).normalized() * margin;
      mitral::Point3 start = a + d;
      mitral::Point3 end = b - d;
      double t = 0.0;
      double x[3];
      double pcoords[3];
      int subId = 0;
      vtkIdType cellId = -1;
      if (locator->IntersectWithLine(start.data(), end.data(), 1e-9, t, x, pcoords, subId, cellId))
      {
        ++crossing;
        break;
      }
    }
  }
  return crossing;
}
}

vtkChordaeGenerator::vtkChordaeGenerator() = default;

int vtkChordaeGenerator::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkChordaeGenerator::RequestData(vtkInformation*,
                                     vtkInformationVector** inputVector,
                                     vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->Initialize();
  if (!input || input->GetNumberOfPoints() == 0)
  {
    if (!mitral::RunsInParallel())
    {
      vtkErrorMacro(<< "Cannot add chordae: the input mesh is empty.");
    }
    return 1;
  }
  const vtkIdType badPoint = mitral::FirstNonFinitePoint(input->GetPoints());
  if (badPoint >= 0)
  {
    const double* x = input->GetPoint(badPoint);
    vtkErrorMacro(<< "Cannot add chordae: node " << badPoint << " has a non-finite coordinate ("
                  << x[0] << ", " << x[1] << ", " << x[2] << ").");
    return 1;
  }
  vtkPointData* inPD = input->GetPointData();
  vtkCellData* inCD = input->GetCellData();
  vtkDataArray* freeEdge = inPD->GetArray("NSET_FREE_EDGE");
  if (!freeEdge)
  {
    vtkErrorMacro(<< "Cannot add chordae: the input has no NSET_FREE_EDGE point array; "
                     "apply Point Cloud To Leaflet (or keep the free-edge set) first.");
    return 1;
  }

  // Drop earlier chordae and the nodes only they used.
  const vtkIdType inPoints = input->GetNumberOfPoints();
  const vtkIdType inCells = input->GetNumberOfCells();
  vtkDataArray* oldMain = inCD->GetArray("ELSET_CHORDAE_MAIN");
  vtkDataArray* oldSub = inCD->GetArray("ELSET_CHORDAE_SUB");
  std::vector<char> usedByLeaflet(static_cast<std::size_t>(inPoints), 0);
  std::vector<char> usedByChord(static_cast<std::size_t>(inPoints), 0);
  std::vector<char> keepCell(static_cast<std::size_t>(inCells), 1);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < inCells; ++c)
  {
    const bool chord = mitral::InSet(oldMain, c) || mitral::InSet(oldSub, c);
    keepCell[static_cast<std::size_t>(c)] = !chord;
    input->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      (chord ? usedByChord : usedByLeaflet)[static_cast<std::size_t>(ids->GetId(k))] = 1;
    }
  }
  vtkDataArray* oldTips[2] = { inPD->GetArray(GeneratedPointSets[0]),
                               inPD->GetArray(GeneratedPointSets[1]) };
  std::vector<vtkIdType> newId(static_cast<std::size_t>(inPoints), -1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkPointData* outPD = output->GetPointData();
  for (const char* name : GeneratedPointSets)
  {
    outPD->CopyFieldOff(name);
  }
  outPD->CopyAllocate(inPD, inPoints);
  std::vector<mitral::Point3> nodes;
  nodes.reserve(static_cast<std::size_t>(inPoints));
  for (vtkIdType p = 0; p < inPoints; ++p)
  {
    const std::size_t k = static_cast<std::size_t>(p);
    const bool chordOnly = usedByChord[k] && !usedByLeaflet[k];
    const bool oldTip = mitral::InSet(oldTips[0], p) || mitral::InSet(oldTips[1], p);
    if (chordOnly || (oldTip && !usedByLeaflet[k]))
    {
      continue;
    }
    newId[k] = points->InsertNextPoint(input->GetPoint(p));
    outPD->CopyData(inPD, p, newId[k]);
    nodes.push_back(ToPoint(input->GetPoint(p)));
  }
  this->UpdateProgress(0.2);

  // Leaflet cells, renumbered, and the boundary edges that join two free-edge nodes.
  output->SetPoints(points);
  output->Allocate(inCells);
  vtkCellData* outCD = output->GetCellData();
  for (const char* name : GeneratedCellSets)
  {
    outCD->CopyFieldOff(name);
  }
  outCD->CopyAllocate(inCD, inCells);
  std::map<std::pair<vtkIdType, vtkIdType>, int> edgeUse;
  vtkNew<vtkIdList> renumbered;
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType c = 0; c < inCells; ++c)
  {
    if (!keepCell[static_cast<std::size_t>(c)])
    {
      continue;
    }
    input->GetCell(c, cell);
    input->GetCellPoints(c, ids);
    renumbered->SetNumberOfIds(ids->GetNumberOfIds());
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      renumbered->SetId(k, newId[static_cast<std::size_t>(ids->GetId(k))]);
    }
    const vtkIdType out = output->InsertNextCell(cell->GetCellType(), renumbered);
    outCD->CopyData(inCD, c, out);
    if (cell->GetCellDimension() == 2)
    {
      for (int e = 0; e < cell->GetNumberOfEdges(); ++e)
      {
        vtkCell* edge = cell->GetEdge(e);
        vtkIdType a = newId[static_cast<std::size_t>(edge->GetPointId(0))];
        vtkIdType b = newId[static_cast<std::size_t>(edge->GetPointId(1))];
        if (mitral::InSet(freeEdge, edge->GetPointId(0)) &&
            mitral::InSet(freeEdge, edge->GetPointId(1)))
        {
          ++edgeUse[{ std::min(a, b), std::max(a, b) }];
        }
      }
    }
  }
  std::vector<int> freeEdgeNodes;
  std::vector<mitral::Point3> freeEdgePoints;
  std::vector<mitral::Point3> annulusPoints;
  vtkDataArray* annulus = inPD->GetArray("NSET_ANNULUS");
  for (vtkIdType p = 0; p < inPoints; ++p)
  {
    const vtkIdType id = newId[static_cast<std::size_t>(p)];
    if (id >= 0 && mitral::InSet(freeEdge, p))
    {
      freeEdgeNodes.push_back(static_cast<int>(id));
      freeEdgePoints.push_back(nodes[static_cast<std::size_t>(id)]);
    }
    if (id >= 0 && mitral::InSet(annulus, p))
    {
      annulusPoints.push_back(nodes[static_cast<std::size_t>(id)]);
    }
  }
  std::vector<std::pair<int, int>> freeEdgeEdges;
  for (const auto& entry : edgeUse)
  {
    if (entry.second == 1)
    {
      freeEdgeEdges.emplace_back(static_cast<int>(entry.first.first),
                                 static_cast<int>(entry.first.second));
    }
  }
  // Everything directional comes from the valve's own frame.
  const mitral::ValveLandmarks landmarks = mitral::LandmarksOf(input);
  const mitral::ValveFrame& frame = landmarks.Frame;
  const std::vector<mitral::FreeEdgePiece> pieces = mitral::OrderFreeEdge(
    freeEdgeNodes, freeEdgeEdges, nodes, frame.Origin, frame.Z(), frame.X());
  this->UpdateProgress(0.4);

  // Papillary tips and the chordae.
  mitral::ChordaeParameters parameters;
  parameters.MainChordGroupSize = this->MainChordGroupSize;
  parameters.ElementsPerChord = this->ElementsPerChord;
  parameters.BranchFraction = this->BranchFraction;
  if (this->AutoPlacePapillaryMuscles)
  {
    if (annulusPoints.size() < 3)
    {
      vtkErrorMacro(<< "Cannot place the papillary muscles automatically: the input has "
                    << annulusPoints.size()
                    << " NSET_ANNULUS nodes (at least 3 are needed); set PapillaryMuscle1/2.");
      output->Initialize();
      return 1;
    }
    parameters.PapillaryTips =
      mitral::EstimatePapillaryTips(landmarks, annulusPoints, freeEdgePoints);
  }
  else
  {
    parameters.PapillaryTips = { ToPoint(this->PapillaryMuscle1), ToPoint(this->PapillaryMuscle2) };
  }
  std::string error;
  if (!mitral::ValidateChordae(pieces, parameters, &error))
  {
    vtkErrorMacro(<< "Cannot add chordae: " << error << ".");
    output->Initialize();
    return 1;
  }
  for (int k = 0; k < 2; ++k)
  {
    const double height = frame.Height(parameters.PapillaryTips[k]);
    if (height >= 0.0)
    {
      vtkWarningMacro(<< "PapillaryMuscle" << k + 1 << " ("
                      << parameters.PapillaryTips[k].transpose() << ") lies " << height
                      << " mm on or above the annulus plane; papillary tips belong below it, "
                         "in the ventricle (toward -z).");
    }
  }
  vtkNew<vtkUnstructuredGrid> leaflet;
  leaflet->SetPoints(points);
  leaflet->SetCells(output->GetCellTypesArray(), output->GetCells());
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(leaflet);
  locator->BuildLocator();
  mitral::Chordae chordae = mitral::BuildChordae(nodes, pieces, parameters);
  int crossing = CountChordsCrossingLeaflet(locator, chordae, nodes);
  // Automatic tips whose chordae pass through the leaflet (a wide, dilated annulus) are brought
  // toward the valve axis in steps until no chord crosses.
  for (int step = 1; this->AutoPlacePapillaryMuscles && crossing > 0 && step <= 8; ++step)
  {
    mitral::ChordaeParameters moved = parameters;
    moved.PapillaryTips =
      mitral::EstimatePapillaryTips(landmarks, annulusPoints, freeEdgePoints, 1.0 - 0.1 * step);
    mitral::Chordae candidate = mitral::BuildChordae(nodes, pieces, moved);
    const int candidateCrossing = CountChordsCrossingLeaflet(locator, candidate, nodes);
    if (candidateCrossing < crossing)
    {
      parameters = moved;
      chordae = std::move(candidate);
      crossing = candidateCrossing;
    }
  }
  if (crossing > 0)
  {
    vtkWarningMacro(<< crossing << " of " << chordae.Chords.size()
                    << " chordae cross the leaflet surface; check the papillary tip positions.");
  }
  this->UpdateProgress(0.7);

  // Assemble: new nodes and truss elements, with every other array nulled on them.
  for (const mitral::Point3& p : chordae.NewNodes)
  {
    const vtkIdType id = points->InsertNextPoint(p.data());
    outPD->NullData(id);
  }
  const vtkIdType pointCount = points->GetNumberOfPoints();
  vtkSmartPointer<vtkUnsignedCharArray> tips[2] = {
    mitral::NewSetArray(GeneratedPointSets[0], pointCount),
    mitral::NewSetArray(GeneratedPointSets[1], pointCount)
  };
  tips[0]->SetValue(chordae.TipNodes[0], 1);
  tips[1]->SetValue(chordae.TipNodes[1], 1);
  const vtkIdType leafletCells = output->GetNumberOfCells();
  double lengthSum = 0.0;
  double lengthMin = HUGE_VAL;
  double lengthMax = 0.0;
  double mainMin = HUGE_VAL;
  double mainMax = 0.0;
  int mainCount = 0;
  std::vector<char> isMain;
  for (const mitral::Chord& chord : chordae.Chords)
  {
    for (std::size_t k = 0; k + 1 < chord.Nodes.size(); ++k)
    {
      const vtkIdType line[2] = { chord.Nodes[k], chord.Nodes[k + 1] };
      const vtkIdType id = output->InsertNextCell(VTK_LINE, 2, line);
      outCD->NullData(id);
      isMain.push_back(chord.Main);
    }
    lengthSum += chord.Length;
    lengthMin = std::min(lengthMin, chord.Length);
    lengthMax = std::max(lengthMax, chord.Length);
    if (chord.Main)
    {
      ++mainCount;
      mainMin = std::min(mainMin, chord.Length);
      mainMax = std::max(mainMax, chord.Length);
    }
  }
  output->GetPointData()->AddArray(tips[0]);
  output->GetPointData()->AddArray(tips[1]);
  const vtkIdType cellCount = output->GetNumberOfCells();
  auto mainSet = mitral::NewSetArray(GeneratedCellSets[0], cellCount);
  auto subSet = mitral::NewSetArray(GeneratedCellSets[1], cellCount);
  for (std::size_t k = 0; k < isMain.size(); ++k)
  {
    (isMain[k] ? mainSet : subSet)->SetValue(leafletCells + static_cast<vtkIdType>(k), 1);
  }
  output->GetCellData()->AddArray(mainSet);
  output->GetCellData()->AddArray(subSet);

  vtkFieldData* fieldData = output->GetFieldData();
  fieldData->ShallowCopy(input->GetFieldData());
  const int chordCount = static_cast<int>(chordae.Chords.size());
  mitral::SetFieldValue(fieldData, "ChordCount", chordCount);
  mitral::SetFieldValue(fieldData, "CrossingChordCount", crossing);
  mitral::SetFieldValue(fieldData, "MainChordCount", mainCount);
  mitral::SetFieldValue(fieldData, "SubChordCount", chordCount - mainCount);
  mitral::SetFieldValue(fieldData, "ChordLengthMin", lengthMin);
  mitral::SetFieldValue(fieldData, "ChordLengthMean", lengthSum / std::max(chordCount, 1));
  mitral::SetFieldValue(fieldData, "ChordLengthMax", lengthMax);
  mitral::SetFieldValue(fieldData, "MainChordLengthMin", mainMin);
  mitral::SetFieldValue(fieldData, "MainChordLengthMax", mainMax);
  mitral::SetFieldVector(fieldData, "PapillaryTip1", parameters.PapillaryTips[0].data());
  mitral::SetFieldVector(fieldData, "PapillaryTip2", parameters.PapillaryTips[1].data());
  output->Squeeze();
  this->UpdateProgress(1.0);
  return 1;
}

void vtkChordaeGenerator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PapillaryMuscle1: " << this->PapillaryMuscle1[0] << " "
     << this->PapillaryMuscle1[1] << " " << this->PapillaryMuscle1[2] << "\n";
  os << indent << "PapillaryMuscle2: " << this->PapillaryMuscle2[0] << " "
     << this->PapillaryMuscle2[1] << " " << this->PapillaryMuscle2[2] << "\n";
  os << indent << "AutoPlacePapillaryMuscles: " << this->AutoPlacePapillaryMuscles << "\n";
  os << indent << "MainChordGroupSize: " << this->MainChordGroupSize << "\n";
  os << indent << "ElementsPerChord: " << this->ElementsPerChord << "\n";
  os << indent << "BranchFraction: " << this->BranchFraction << "\n";
}
