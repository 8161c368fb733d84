// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MeshTransfer.h
 * @brief Building a filter's output grid from id maps: attribute tuples copied in bulk (one
 * typed copy per array, not one virtual call per tuple and array) and cells set from plain
 * connectivity in one go.
 */
#ifndef MeshTransfer_h
#define MeshTransfer_h

#include "SurfaceCut.h"

#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkType.h"

#include <vector>

class vtkDataSetAttributes;
class vtkPointSet;
class vtkUnstructuredGrid;

namespace mitral
{
/// Makes tuple k of @p to a copy of tuple @p sources[k] of @p from, for every array @p to copies
/// (arrays switched off with CopyFieldOff stay out). @p to is allocated here; its earlier
/// contents go.
void CopyTuples(vtkDataSetAttributes* from,
                const std::vector<vtkIdType>& sources,
                vtkDataSetAttributes* to);

/// Appends @p count tuples to every array of @p data, as NullData would one by one: zeros, or
/// empty strings. Returns the id of the first new tuple.
vtkIdType AppendNullTuples(vtkDataSetAttributes* data, vtkIdType count);

/// True for the cell types a leaflet is made of: triangles, quads and polygons.
bool IsShellCell(int type);

/// A mesh's cells split into shells (IsShellCell) and the others (chordae trusses and the like),
/// each list in compressed form (cell e has the corners Connectivity[Offsets[e] .. Offsets[e + 1]))
/// with the input cell ids.
struct ShellSplit
{
  std::vector<int> ShellConnectivity;
  std::vector<int> ShellOffsets{ 0 };
  std::vector<vtkIdType> ShellIds;
  std::vector<int> OtherConnectivity;
  std::vector<int> OtherOffsets{ 0 };
  std::vector<vtkIdType> OtherIds;
};
ShellSplit SplitShells(vtkPointSet* mesh);

/// The values of node set NSET_... @p name (first component) over the nodes of @p mesh; empty
/// when the mesh has no such array.
std::vector<double> PointSetValues(vtkPointSet* mesh, const char* name);

/// An output grid assembled from source nodes (numbered 0 .. count - 1, e.g. the nodes of a
/// SurfaceCut) and source cells: every node it meets becomes the next output node, every cell
/// the next output cell; Fill then writes the points, the cells and their attribute tuples.
class GridBuilder
{
public:
  explicit GridBuilder(std::size_t sourceNodes)
    : OutId(sourceNodes, -1)
  {
  }

  /// The output id of source node @p source, which becomes the next output node if it is new.
  vtkIdType AddNode(vtkIdType source);

  /// Adds every source node k with @p keep[k] non-zero, in order (AddNode).
  void AddNodes(const std::vector<char>& keep);

  /// Appends the faces of a cut surface, each with its parent input cell
  /// (@p shellIds[face.Parent]) as the source of its cell data: a kept original face with the
  /// input's cell type, a split one as a triangle.
  void AddFaces(const std::vector<CutFace>& faces,
                vtkPointSet* input,
                const std::vector<vtkIdType>& shellIds);

  /// Appends input cell @p cell of @p input (its nodes numbered as the source nodes).
  void AddCell(vtkPointSet* input, vtkIdType cell);

  /// The source node of each output node, in output order.
  const std::vector<vtkIdType>& Nodes() const { return this->Sources; }

  /// Makes @p grid the points @p positions[Nodes()[k]] (double precision) with point data from
  /// @p pointData, and the cells with cell data from @p cellData.
  void Fill(vtkUnstructuredGrid* grid,
            const std::vector<Point3>& positions,
            vtkDataSetAttributes* pointData,
            vtkDataSetAttributes* cellData) const;

private:
  void AddCorners(int type, const vtkIdType* corners, std::size_t count, vtkIdType parent);

  std::vector<vtkIdType> OutId;
  std::vector<vtkIdType> Sources;
  std::vector<unsigned char> Types;
  std::vector<vtkIdType> Offsets{ 0 };
  std::vector<vtkIdType> Connectivity;
  std::vector<vtkIdType> Parents;
  vtkNew<vtkIdList> Scratch;
};

/// The values @p values[ids[k]], in the order of @p ids.
template<typename T>
std::vector<T> Gathered(const std::vector<T>& values, const std::vector<vtkIdType>& ids)
{
  std::vector<T> picked;
  picked.reserve(ids.size());
  for (const vtkIdType id : ids)
  {
    picked.push_back(values[static_cast<std::size_t>(id)]);
  }
  return picked;
}
}

#endif
