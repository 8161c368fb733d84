// SPDX-License-Identifier: BSD-3-Clause
// vtkChordaeEdit: the P2 chordae of the samples cut (exactly the chords inserting on the
// selected nodes, no dangling node or element), neochordae added (counts, ends, rest lengths,
// automatic length against an independent least-squares annulus plane), the same in a rigidly
// moved pose and on the valve family, the angle-range and point selections, ValveClosure
// before and after (a flail P2, then held by the neochordae) and bad input.
#include "FilterTestUtilities.h"
#include "TestHarness.h"
#include "ValveFamily.h"
#include "SystolicChordLength.h"

#include "vtkChordaeEdit.h"
#include "vtkChordaeGenerator.h"
#include "vtkPointCloudToLeaflet.h"
#include "vtkScallopClefts.h"
#include "vtkValveClosure.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <Eigen/Geometry>

#include <functional>
#include <iostream>
#include <map>
#include <set>

using mitraltest::CountMembers;
using mitraltest::FieldValue;

namespace
{
using Configure = std::function<void(vtkChordaeEdit*)>;

vtkSmartPointer<vtkUnstructuredGrid> WithChordae(vtkPolyData* cloud, int columns)
{
  vtkNew<vtkPointCloudToLeaflet> leaflet;
  leaflet->SetInputData(cloud);
  leaflet->SetCircumferentialPoints(columns);
  vtkNew<vtkChordaeGenerator> chordae;
  chordae->SetInputConnection(leaflet->GetOutputPort());
  chordae->Update();
  return chordae->GetOutput();
}

vtkSmartPointer<vtkUnstructuredGrid> Edit(vtkDataSet* valve,
                                          const Configure& configure,
                                          mitraltest::MessageCatcher* catcher = nullptr,
                                          vtkDataSet* selection = nullptr)
{
  vtkNew<vtkChordaeEdit> edit;
  edit->SetInputData(valve);
  if (selection)
  {
    edit->SetInputData(1, selection);
  }
  if (catcher)
  {
    catcher->Watch(edit);
  }
  configure(edit);
  edit->Update();
  return edit->GetOutput();
}

Eigen::Vector3d At(vtkDataSet* data, vtkIdType id)
{
  Eigen::Vector3d p;
  data->GetPoint(id, p.data());
  return p;
}

/// Per node: the line cells on it.
std::vector<std::vector<vtkIdType>> LinesOn(vtkDataSet* mesh)
{
  std::vector<std::vector<vtkIdType>> lines(static_cast<std::size_t>(mesh->GetNumberOfPoints()));
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    if (mesh->GetCellType(c) == VTK_LINE)
    {
      mesh->GetCellPoints(c, ids);
      lines[ids->GetId(0)].push_back(c);
      lines[ids->GetId(1)].push_back(c);
    }
  }
  return lines;
}

/// The free-edge nodes that carry a line (native chord or neochord).
std::set<Eigen::Index> NodesWithChord(vtkDataSet* mesh, const char* set = "ELSET_CHORDAE")
{
  std::set<Eigen::Index> nodes;
  vtkDataArray* freeEdge = mesh->GetPointData()->GetArray("NSET_FREE_EDGE");
  const auto lines = LinesOn(mesh);
  vtkDataArray* neo = mesh->GetCellData()->GetArray("ELSET_NEOCHORDAE");
  for (vtkIdType p = 0; freeEdge && p < mesh->GetNumberOfPoints(); ++p)
  {
    for (vtkIdType c : lines[p])
    {
      const bool isNeo = neo && neo->GetComponent(c, 0) == 1.0;
      if (freeEdge->GetComponent(p, 0) == 1.0 && (std::string(set) == "ELSET_NEOCHORDAE") == isNeo)
      {
        nodes.insert(p);
      }
    }
  }
  return nodes;
}

/// The output is a valid model: ids in range, arrays sized, every node on an element (tips
/// aside), each line in exactly one of CHORDAE_MAIN / _SUB / NEOCHORDAE, one node per tip set,
/// and every chorded free-edge node reaching a tip along lines.
void CheckConsistent(vtkUnstructuredGrid* out, const std::string& what, bool edited = true)
{
  const vtkIdType n = out->GetNumberOfPoints();
  CHECK(n > 0 && out->GetNumberOfCells() > 0);
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  vtkNew<vtkIdList> ids;
  bool inRange = true;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    out->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      inRange = inRange && ids->GetId(k) >= 0 && ids->GetId(k) < n;
      if (ids->GetId(k) >= 0 && ids->GetId(k) < n)
      {
        used[ids->GetId(k)] = 1;
      }
    }
  }
  CHECK(inRange);
  for (int a = 0; a < out->GetPointData()->GetNumberOfArrays(); ++a)
  {
    CHECK(out->GetPointData()->GetArray(a)->GetNumberOfTuples() == n);
  }
  for (int a = 0; a < out->GetCellData()->GetNumberOfArrays(); ++a)
  {
    CHECK(out->GetCellData()->GetArray(a)->GetNumberOfTuples() == out->GetNumberOfCells());
  }
  CHECK(CountMembers(out->GetPointData(), "NSET_PAPILLARY_1") == 1);
  CHECK(CountMembers(out->GetPointData(), "NSET_PAPILLARY_2") == 1);
  vtkDataArray* tip1 = out->GetPointData()->GetArray("NSET_PAPILLARY_1");
  vtkDataArray* tip2 = out->GetPointData()->GetArray("NSET_PAPILLARY_2");
  long floating = 0;
  for (vtkIdType p = 0; p < n; ++p)
  {
    const bool tip = tip1->GetComponent(p, 0) == 1.0 || tip2->GetComponent(p, 0) == 1.0;
    floating += !used[p] && !tip;
  }
  CHECK(floating == 0);
  vtkDataArray* sets[3] = { out->GetCellData()->GetArray("ELSET_CHORDAE_MAIN"),
                            out->GetCellData()->GetArray("ELSET_CHORDAE_SUB"),
                            out->GetCellData()->GetArray("ELSET_NEOCHORDAE") };
  CHECK(sets[0] && sets[1] && (!edited || (sets[2] && out->GetCellData()->GetArray("RestLength"))));
  long badMembership = 0;
  for (vtkIdType c = 0; sets[0] && sets[1] && c < out->GetNumberOfCells(); ++c)
  {
    int memberships = 0;
    for (vtkDataArray* set : sets)
    {
      memberships += set && set->GetComponent(c, 0) == 1.0;
    }
    badMembership += memberships != (out->GetCellType(c) == VTK_LINE ? 1 : 0);
  }
  CHECK(badMembership == 0);
  // Every chorded free-edge node reaches a tip along lines, not through the leaflet.
  const auto lines = LinesOn(out);
  vtkDataArray* freeEdge = out->GetPointData()->GetArray("NSET_FREE_EDGE");
  long hanging = 0, unreached = 0;
  for (vtkIdType p = 0; p < n; ++p)
  {
    if (freeEdge->GetComponent(p, 0) != 1.0 || lines[p].empty())
    {
      continue;
    }
    ++hanging;
    std::set<vtkIdType> seen{ p };
    std::vector<vtkIdType> stack{ p };
    bool reached = false;
    while (!stack.empty() && !reached)
    {
      const vtkIdType at = stack.back();
      stack.pop_back();
      reached = tip1->GetComponent(at, 0) == 1.0 || tip2->GetComponent(at, 0) == 1.0;
      for (vtkIdType c : lines[at])
      {
        out->GetCellPoints(c, ids);
        const vtkIdType other = ids->GetId(0) == at ? ids->GetId(1) : ids->GetId(0);
        if (seen.insert(other).second && freeEdge->GetComponent(other, 0) != 1.0)
        {
          stack.push_back(other);
        }
      }
    }
    unreached += !reached;
  }
  CHECK(hanging > 0 && unreached == 0);
  if (unreached || floating || badMembership || !inRange)
  {
    std::cerr << what << ": " << unreached << " unreached, " << floating << " floating, "
              << badMembership << " bad memberships\n";
  }
}

/// Free-edge nodes on a P2 element (candidates) and on P2 elements only (certain members).
void P2Nodes(vtkDataSet* valve, std::set<vtkIdType>& touching, std::set<vtkIdType>& inside)
{
  vtkDataArray* p2 = valve->GetCellData()->GetArray("ELSET_P2");
  vtkDataArray* freeEdge = valve->GetPointData()->GetArray("NSET_FREE_EDGE");
  std::map<vtkIdType, std::pair<int, int>> counts; // P2 cells, leaflet cells
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < valve->GetNumberOfCells(); ++c)
  {
    if (valve->GetCellType(c) == VTK_LINE)
    {
      continue;
    }
    valve->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      if (freeEdge->GetComponent(ids->GetId(k), 0) == 1.0)
      {
        auto& count = counts[ids->GetId(k)];
        count.first += p2->GetComponent(c, 0) == 1.0;
        ++count.second;
      }
    }
  }
  for (const auto& entry : counts)
  {
    if (entry.second.first > 0)
    {
      touching.insert(entry.first);
    }
    if (entry.second.first == entry.second.second)
    {
      inside.insert(entry.first);
    }
  }
}

/// The annulus plane of the valve frame (field data ValveFrame: its origin and +z).
std::pair<Eigen::Vector3d, Eigen::Vector3d> FramePlane(vtkDataSet* valve)
{
  vtkDataArray* frame = valve->GetFieldData()->GetArray("ValveFrame");
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int k = 0; frame && k < 16; ++k)
  {
    m(k / 4, k % 4) = frame->GetComponent(0, k);
  }
  const Eigen::Matrix3d axes = m.topLeftCorner<3, 3>();
  const Eigen::Vector3d origin = -axes.transpose() * m.topRightCorner<3, 1>();
  return { origin, axes.row(2).transpose() };
}

/// The estimated systolic position of every node of @p valve (SystolicChordLength), from its
/// leaflet cells, ANNULUS and FREE_EDGE sets and ValveFrame field data.
std::vector<mitral::Point3> SystolicPositions(vtkDataSet* valve)
{
  mitral::FEModel model;
  for (vtkIdType i = 0; i < valve->GetNumberOfPoints(); ++i)
  {
    model.Nodes.push_back(At(valve, i));
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < valve->GetNumberOfCells(); ++c)
  {
    valve->GetCellPoints(c, ids);
    const int type = valve->GetCellType(c);
    if (type == VTK_TRIANGLE || type == VTK_QUAD)
    {
      const mitral::ElementKind kind =
        type == VTK_TRIANGLE ? mitral::ElementKind::Triangle : mitral::ElementKind::Quad;
      model.AddElement(kind, {});
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        model.Connectivity.push_back(static_cast<int>(ids->GetId(k)));
      }
      model.Offsets.back() = static_cast<int>(model.Connectivity.size());
    }
  }
  for (const char* name : { "ANNULUS", "FREE_EDGE" })
  {
    vtkDataArray* set = valve->GetPointData()->GetArray((std::string("NSET_") + name).c_str());
    mitral::NamedIdSet members{ name, {} };
    for (vtkIdType i = 0; set && i < set->GetNumberOfTuples(); ++i)
    {
      if (set->GetComponent(i, 0) != 0.0)
      {
        members.second.push_back(static_cast<int>(i));
      }
    }
    model.NodeSets.push_back(members);
  }
  vtkDataArray* matrix = valve->GetFieldData()->GetArray("ValveFrame");
  double values[16];
  for (int k = 0; matrix && k < 16; ++k)
  {
    values[k] = matrix->GetComponent(0, k);
  }
  mitral::ValveFrame frame;
  CHECK(matrix && mitral::ValveFrame::FromMatrix(values, frame));
  return mitral::EstimateSystolicPositions(model, frame);
}

/// Height of @p x above the valve frame's annulus plane.
double Height(vtkDataSet* valve, const Eigen::Vector3d& x)
{
  const auto plane = FramePlane(valve);
  return (x - plane.first).dot(plane.second);
}

struct Neochord
{
  vtkIdType Tip = -1, Node = -1;
  double Rest = 0.0, Polyline = 0.0;
};

/// The neochordae of @p out, walked from their tip.
std::vector<Neochord> Neochordae(vtkUnstructuredGrid* out)
{
  std::vector<Neochord> found;
  vtkDataArray* neo = out->GetCellData()->GetArray("ELSET_NEOCHORDAE");
  vtkDataArray* rest = out->GetCellData()->GetArray("RestLength");
  vtkDataArray* freeEdge = out->GetPointData()->GetArray("NSET_FREE_EDGE");
  // Neochord cells come as chains of 6 in order from the tip.
  vtkNew<vtkIdList> ids;
  Neochord current;
  int inChain = 0;
  for (vtkIdType c = 0; neo && c < out->GetNumberOfCells(); ++c)
  {
    if (neo->GetComponent(c, 0) != 1.0)
    {
      continue;
    }
    out->GetCellPoints(c, ids);
    if (inChain == 0)
    {
      current = Neochord();
      current.Tip = ids->GetId(0);
    }
    current.Rest += rest->GetComponent(c, 0);
    current.Polyline += (At(out, ids->GetId(1)) - At(out, ids->GetId(0))).norm();
    if (++inChain == 6)
    {
      current.Node = ids->GetId(1);
      CHECK(freeEdge->GetComponent(current.Node, 0) == 1.0);
      found.push_back(current);
      inChain = 0;
    }
  }
  CHECK(inChain == 0);
  return found;
}

struct Closed
{
  std::map<std::string, double> Rows;
  double FreeEdgeP2Height = -HUGE_VAL; ///< the highest P2 free-edge node above the annulus plane
};

/// ValveClosure of @p valve: its measures and how high the free edge of P2 (the nodes
/// @p p2FreeEdge, leaflet ids, which no edit renumbers) rises.
Closed Close(vtkDataSet* valve, const std::set<vtkIdType>& p2FreeEdge)
{
  vtkNew<vtkValveClosure> closure;
  closure->SetInputData(valve);
  closure->Update();
  Closed closed;
  auto* table = vtkTable::SafeDownCast(closure->GetOutputDataObject(1));
  auto* names = table ? vtkStringArray::SafeDownCast(table->GetColumnByName("Measure")) : nullptr;
  auto* values = table ? vtkDoubleArray::SafeDownCast(table->GetColumnByName("Value")) : nullptr;
  for (vtkIdType r = 0; names && values && r < table->GetNumberOfRows(); ++r)
  {
    closed.Rows[names->GetValue(r)] = values->GetValue(r);
  }
  vtkUnstructuredGrid* out = closure->GetOutput();
  for (vtkIdType p : p2FreeEdge)
  {
    closed.FreeEdgeP2Height = std::max(closed.FreeEdgeP2Height, Height(out, At(out, p)));
  }
  return closed;
}

const Configure CutP2 = [](vtkChordaeEdit* e) { e->SetSegment("P2"); };

/// The P2 cut and P2 neochordae on one valve; returns the neochordae's node positions.
std::vector<Eigen::Vector3d> CheckP2(vtkUnstructuredGrid* valve, const std::string& what, int count)
{
  std::set<vtkIdType> touching, inside;
  P2Nodes(valve, touching, inside);
  const auto before = NodesWithChord(valve);
  auto cut = Edit(valve, CutP2);
  CheckConsistent(cut, what + " cut");
  const double cutCount = FieldValue(cut, "CutChordCount");
  // The point ids of the leaflet do not change (only chord nodes after them go).
  const auto after = NodesWithChord(cut);
  std::set<vtkIdType> lost;
  for (auto p : before)
  {
    if (!after.count(p))
    {
      lost.insert(p);
    }
  }
  CHECK(cutCount > 0 && static_cast<std::size_t>(cutCount) == lost.size());
  for (auto p : inside)
  {
    CHECK(lost.count(p) == 1); // every node wholly inside P2 lost its chord
  }
  for (auto p : lost)
  {
    CHECK(touching.count(p) == 1); // and none outside P2 did
  }
  CHECK(after.size() + lost.size() == before.size());
  CHECK(FieldValue(cut, "NeochordCount") == 0.0);
  CHECK(CountMembers(cut->GetCellData(), "ELSET_NEOCHORDAE") == 0);

  auto repaired = Edit(valve,
                       [count](vtkChordaeEdit* e)
                       {
                         e->SetSegment("P2");
                         e->AddNeochordaeOn();
                         e->SetNeochordCount(count);
                       });
  CheckConsistent(repaired, what + " repaired");
  CHECK(FieldValue(repaired, "CutChordCount") == cutCount);
  CHECK(FieldValue(repaired, "NeochordCount") == count);
  CHECK(CountMembers(repaired->GetCellData(), "ELSET_NEOCHORDAE") == 6 * count);
  CHECK(repaired->GetNumberOfPoints() == cut->GetNumberOfPoints() + 5 * count);
  CHECK_NEAR(FieldValue(repaired, "NeochordDiameter"), 0.35, 1e-12);
  CHECK_NEAR(FieldValue(repaired, "NeochordModulus"), 100.0, 1e-12);
  const std::vector<mitral::Point3> systole = SystolicPositions(valve);
  const std::vector<Neochord> chords = Neochordae(repaired);
  CHECK(chords.size() == static_cast<std::size_t>(count));
  std::vector<Eigen::Vector3d> nodes;
  double lengthSum = 0.0;
  for (const Neochord& chord : chords)
  {
    CHECK(lost.count(chord.Node) == 1); // attached to a node whose chord was cut
    const Eigen::Vector3d node = At(repaired, chord.Node);
    // The automatic length: from the tip to the node's estimated systolic position.
    const double expected = (systole[static_cast<std::size_t>(chord.Node)] - At(repaired, chord.Tip)).norm();
    CHECK_NEAR(chord.Rest, expected, 1e-6 * expected);
    CHECK_NEAR(chord.Polyline, chord.Rest, 1e-6 * expected); // laid slack at its length
    CHECK((node - At(repaired, chord.Tip)).norm() < chord.Rest);
    lengthSum += chord.Rest;
    nodes.push_back(node);
  }
  CHECK_NEAR(FieldValue(repaired, "NeochordLength"), lengthSum / count, 1e-6);
  return nodes;
}
}

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : "Data";
  const std::string familyDir = argc > 2 ? argv[2] : "";
  auto cloud = mitraltest::ReadCloudCsv(data + "/normal_valve.csv");
  auto valve = WithChordae(cloud, 36);
  CheckConsistent(valve, "generated", false);
  const std::vector<Eigen::Vector3d> nodes = CheckP2(valve, "normal", 3);

  // A rigidly moved pose: the same counts, the neochordae on the moved nodes.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(0.9, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
  pose.pretranslate(Eigen::Vector3d(41.0, -17.0, 120.0));
  auto moved = WithChordae(mitraltest::MovedCloud(cloud, pose), 36);
  const std::vector<Eigen::Vector3d> movedNodes = CheckP2(moved, "moved", 3);
  CHECK(movedNodes.size() == nodes.size());
  for (std::size_t k = 0; k < nodes.size() && k < movedNodes.size(); ++k)
  {
    CHECK((pose * nodes[k] - movedNodes[k]).norm() < 1e-6);
  }
  CHECK(FieldValue(Edit(moved, CutP2), "CutChordCount") ==
        FieldValue(Edit(valve, CutP2), "CutChordCount"));

  // The other samples and the family.
  for (const char* sample : { "dilated_annulus", "p2_prolapse" })
  {
    CheckP2(WithChordae(mitraltest::ReadCloudCsv(data + "/" + sample + ".csv"), 36), sample, 2);
  }
  const auto family = mitraltest::ReadFamily(familyDir);
  CHECK(!family.empty());
  for (const auto& member : family)
  {
    CheckP2(WithChordae(mitraltest::ReadCloudCsv(member.Csv), member.Columns), member.Name, 2);
  }

  // Angle range across 0 degrees: exactly the free-edge nodes with |θ| <= 15 (valve frame).
  auto range = Edit(valve,
                    [](vtkChordaeEdit* e)
                    {
                      e->SetSelection(vtkChordaeEdit::ANGLE_RANGE);
                      e->SetAngleRange(345.0, 15.0);
                    });
  CheckConsistent(range, "angle range");
  long expected = 0;
  {
    vtkDataArray* frame = valve->GetFieldData()->GetArray("ValveFrame");
    vtkDataArray* freeEdge = valve->GetPointData()->GetArray("NSET_FREE_EDGE");
    for (vtkIdType p = 0; frame && p < valve->GetNumberOfPoints(); ++p)
    {
      const Eigen::Vector3d x = At(valve, p);
      double v[2] = { 0.0, 0.0 };
      for (int r = 0; r < 2; ++r)
      {
        v[r] = frame->GetComponent(0, 4 * r + 3);
        for (int c = 0; c < 3; ++c)
        {
          v[r] += frame->GetComponent(0, 4 * r + c) * x[c];
        }
      }
      const double theta = std::atan2(v[1], v[0]) * 180.0 / mitral::Pi;
      expected += freeEdge->GetComponent(p, 0) == 1.0 && std::fabs(theta) <= 15.0;
    }
  }
  CHECK(expected >= 2 && FieldValue(range, "CutChordCount") == expected);

  // Point selection: three free-edge nodes by position and by vtkOriginalPointIds, and a node
  // off the free edge that does not count.
  std::vector<vtkIdType> picked;
  vtkDataArray* freeEdge = valve->GetPointData()->GetArray("NSET_FREE_EDGE");
  for (vtkIdType p = 0; p < valve->GetNumberOfPoints() && picked.size() < 3; ++p)
  {
    if (freeEdge->GetComponent(p, 0) == 1.0 && p % 2 == 1)
    {
      picked.push_back(p);
    }
  }
  vtkNew<vtkPolyData> byPosition;
  vtkNew<vtkPoints> selectedPoints;
  vtkNew<vtkIdTypeArray> original;
  original->SetName("vtkOriginalPointIds");
  for (vtkIdType p : picked)
  {
    selectedPoints->InsertNextPoint(valve->GetPoint(p));
    original->InsertNextValue(p);
  }
  selectedPoints->InsertNextPoint(valve->GetPoint(0)); // on the annulus
  original->InsertNextValue(0);
  byPosition->SetPoints(selectedPoints);
  const Configure pointMode = [](vtkChordaeEdit* e)
  { e->SetSelection(vtkChordaeEdit::POINT_SELECTION); };
  auto selectedCut = Edit(valve, pointMode, nullptr, byPosition);
  CheckConsistent(selectedCut, "point selection");
  CHECK(FieldValue(selectedCut, "CutChordCount") == 3.0);
  vtkNew<vtkPolyData> byIds;
  byIds->DeepCopy(byPosition);
  byIds->GetPointData()->AddArray(original);
  auto byIdCut = Edit(valve, pointMode, nullptr, byIds);
  CHECK(FieldValue(byIdCut, "CutChordCount") == 3.0);
  CHECK(byIdCut->GetNumberOfCells() == selectedCut->GetNumberOfCells());

  // Closure of the normal valve: intact, P2 chordae cut (flail), then neochordae on P2 at
  // their automatic length and at 15 mm (shorter than every tip-to-node distance: laid
  // straight, so a solver that takes the mesh as stress-free sees them taut at diastole).
  std::set<vtkIdType> touching, inside;
  P2Nodes(valve, touching, inside);
  const std::set<vtkIdType> p2FreeEdge = touching;
  auto neochordae = [](double length)
  {
    return [length](vtkChordaeEdit* e)
    {
      e->SetSegment("P2");
      e->AddNeochordaeOn();
      e->SetNeochordCount(4);
      e->SetNeochordLength(length);
    };
  };
  const Closed intact = Close(valve, p2FreeEdge);
  const Closed flail = Close(Edit(valve, CutP2), p2FreeEdge);
  const Closed automatic = Close(Edit(valve, neochordae(0.0)), p2FreeEdge);
  const Closed taut = Close(Edit(valve, neochordae(15.0)), p2FreeEdge);
  auto value = [](const Closed& closed, const char* name)
  {
    const auto found = closed.Rows.find(name);
    return found == closed.Rows.end() ? std::nan("") : found->second;
  };
  for (const auto& [name, closed] : { std::make_pair("intact", &intact),
                                      std::make_pair("P2 chordae cut", &flail),
                                      std::make_pair("4 neochordae, automatic length", &automatic),
                                      std::make_pair("4 neochordae, 15 mm", &taut) })
  {
    std::cout << "normal valve, " << name << ": ProlapseHeightP2 "
              << value(*closed, "ProlapseHeightP2") << " mm, P2 free edge up to "
              << closed->FreeEdgeP2Height << " mm, orifice "
              << value(*closed, "RegurgitantOrificeArea") << " mm2, "
              << value(*closed, "PressureReached") << " mmHg\n";
  }
  for (const Closed* closed : { &intact, &flail, &automatic, &taut })
  {
    CHECK(value(*closed, "Converged") == 1.0 && value(*closed, "PressureReached") == 120.0);
  }
  // What the solver shows: without its chordae the P2 free edge rises; neochordae that are
  // taut hold it back at least half way; at their automatic length (a sound chord's systolic
  // span) they hold it where the native chordae did.
  CHECK(flail.FreeEdgeP2Height > intact.FreeEdgeP2Height + 0.5);
  CHECK(flail.FreeEdgeP2Height - taut.FreeEdgeP2Height >
        0.5 * (flail.FreeEdgeP2Height - intact.FreeEdgeP2Height));
  CHECK(std::fabs(automatic.FreeEdgeP2Height - intact.FreeEdgeP2Height) < 0.5);
  // On the continuous leaflet the cut P2 is held by its neighbours' free edge (the promise is
  // asserted below, with the scallops separated by their clefts).
  const bool flails = value(flail, "ProlapseHeightP2") > 2.0 && value(intact, "ProlapseHeightP2") < 2.0;
  const bool heldBack = value(automatic, "ProlapseHeightP2") < 2.0;
  std::cout << "continuous posterior leaflet: cutting the P2 chordae "
            << (flails ? "gives" : "does not give") << " ProlapseHeightP2 > 2 mm"
            << (flails ? (heldBack ? "; neochordae bring it back below 2 mm"
                                   : "; neochordae do not bring it back")
                       : "")
            << "\n";

  // With the posterior scallops separated by clefts to half the leaflet's height
  // (ScallopClefts), the cut lets P2 fold back into the atrium on its own: a regurgitant
  // orifice opens where the continuous leaflet stayed closed, and neochordae close most of it.
  vtkNew<vtkScallopClefts> clefts;
  clefts->SetInputData(valve);
  clefts->Update();
  auto cleft = vtkSmartPointer<vtkUnstructuredGrid>::New();
  cleft->ShallowCopy(clefts->GetOutput());
  CHECK(FieldValue(cleft, "CleftCount") == 2.0);
  const Closed cleftIntact = Close(cleft, p2FreeEdge);
  const Closed cleftFlail = Close(Edit(cleft, CutP2), p2FreeEdge);
  const Closed cleftRepaired = Close(Edit(cleft, neochordae(0.0)), p2FreeEdge);
  for (const auto& [name, closed] :
       { std::make_pair("intact", &cleftIntact),
         std::make_pair("P2 chordae cut", &cleftFlail),
         std::make_pair("4 neochordae, automatic length", &cleftRepaired) })
  {
    std::cout << "normal valve with scallop clefts, " << name << ": ProlapseHeightP2 "
              << value(*closed, "ProlapseHeightP2") << " mm, FreeEdgeHeight "
              << value(*closed, "FreeEdgeHeight") << " mm, orifice "
              << value(*closed, "RegurgitantOrificeArea") << " mm2, coaptation "
              << value(*closed, "CoaptationArea") << " mm2, " << value(*closed, "PressureReached")
              << " mmHg\n";
    CHECK(value(*closed, "Converged") == 1.0 && value(*closed, "PressureReached") == 120.0);
  }
  const double flailOrifice = value(cleftFlail, "RegurgitantOrificeArea");
  CHECK(value(flail, "RegurgitantOrificeArea") < 2.0);
  CHECK(value(cleftIntact, "RegurgitantOrificeArea") < 5.0);
  CHECK(flailOrifice > 10.0);
  CHECK(value(cleftRepaired, "RegurgitantOrificeArea") < 0.25 * flailOrifice);
  // The clinical promise, on the leaflet divided into its scallops: the cut P2 flails, everted
  // into the atrium (its tissue above the annulus plane that faces the atrium carries no
  // pressure, ClosureSolver.h), and neochordae bring it back below 2 mm.
  CHECK(value(cleftIntact, "ProlapseHeightP2") < 2.0);
  CHECK(value(cleftFlail, "ProlapseHeightP2") > 2.0);
  CHECK(value(cleftFlail, "FreeEdgeHeight") > 2.0);
  CHECK(value(cleftRepaired, "ProlapseHeightP2") < 2.0);

  // Bad input: an error naming the problem, and an empty output.
  mitraltest::MessageCatcher* catcher = mitraltest::MessageCatcher::New();
  auto expectError = [&](vtkDataSet* input,
                         const Configure& configure,
                         const char* text,
                         vtkDataSet* selection = nullptr)
  {
    catcher->Clear();
    auto out = Edit(input, configure, catcher, selection);
    CHECK(out->GetNumberOfPoints() == 0 && out->GetNumberOfCells() == 0);
    CHECK(catcher->ErrorHas(text));
    if (!catcher->ErrorHas(text))
    {
      std::cerr << "expected '" << text << "', got '" << catcher->Error << "'\n";
    }
  };
  vtkNew<vtkPointCloudToLeaflet> bare;
  bare->SetInputData(cloud);
  bare->SetCircumferentialPoints(36);
  bare->Update();
  vtkUnstructuredGrid* leafletOnly = bare->GetOutput();
  expectError(leafletOnly, CutP2, "the input has none");
  expectError(
    leafletOnly,
    [](vtkChordaeEdit* e)
    {
      e->CutChordaeOff();
      e->AddNeochordaeOn();
      e->SetPapillaryTip(vtkChordaeEdit::TIP_2);
    },
    "NSET_PAPILLARY_2 is missing or empty");
  expectError(
    valve,
    [](vtkChordaeEdit* e)
    {
      e->AddNeochordaeOn();
      e->SetNeochordLength(-3.0);
    },
    "NeochordLength is -3 mm");
  expectError(
    valve, [](vtkChordaeEdit* e) { e->SetSegment("P4"); }, "Segment 'P4' is no");
  expectError(valve, pointMode, "0 selected points");
  vtkNew<vtkPolyData> nothing;
  expectError(valve, pointMode, "0 selected points", nothing);
  expectError(
    valve,
    [](vtkChordaeEdit* e)
    {
      e->SetSelection(vtkChordaeEdit::ANGLE_RANGE);
      e->SetAngleRange(3.0, 3.001);
    },
    "holds no free-edge node");
  expectError(
    valve,
    [](vtkChordaeEdit* e)
    {
      e->AddNeochordaeOn();
      e->SetNeochordCount(500);
    },
    "NeochordCount is 500");
  expectError(
    valve,
    [](vtkChordaeEdit* e)
    {
      e->AddNeochordaeOn();
      e->SetNeochordCount(0);
    },
    "NeochordCount is 0");
  vtkNew<vtkUnstructuredGrid> empty;
  expectError(empty, CutP2, "the input valve is empty");
  catcher->Delete();
  return mitraltest::Finish("TestChordaeEditFilter");
}
