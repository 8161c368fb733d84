// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MitralArrays.h
 * @brief The set-array and field-data conventions shared by every MitralKit filter.
 *
 * A node set NAME is the point array NSET_<NAME>, an element set the cell array ELSET_<NAME>
 * (unsigned char, 1 = member).
 */
#ifndef MitralArrays_h
#define MitralArrays_h

#include "SurfaceCut.h"
#include "ValveFrame.h"
#include "ValveMeasures.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <string>
#include <vector>

class vtkDataObject;
class vtkDataSet;
class vtkDataSetAttributes;
class vtkFieldData;
class vtkPointData;
class vtkPoints;
class vtkPointSet;
class vtkTable;

namespace mitral
{
/// A zero-filled set membership array named @p name with @p count tuples.
vtkSmartPointer<vtkUnsignedCharArray> NewSetArray(const std::string& name, vtkIdType count);

/// A set membership array named @p name, one tuple per entry of @p members (non-zero = member).
vtkSmartPointer<vtkUnsignedCharArray> NewSetArray(const std::string& name,
                                                  const std::vector<char>& members);

/// A three-component double array named @p name, one tuple per vector of @p vectors.
vtkSmartPointer<vtkDoubleArray> NewVectorArray(const std::string& name,
                                               const std::vector<Point3>& vectors);

/// The points of an ordered cloud (conventions.md): a point set's points, or the x, y, z
/// columns of a table (names of one letter, either case). False with @p error naming what the
/// input is or which columns it has; an empty table gives no points and true.
bool ReadCloudPoints(vtkDataObject* input, std::vector<Point3>& points, std::string& error);

/// True when tuple @p id of set array @p set (may be null) is a member.
inline bool InSet(vtkDataArray* set, vtkIdType id)
{
  return set && set->GetComponent(id, 0) != 0.0;
}

/// Per tuple of set array @p set (may be null): 1 for a member, 0 otherwise; empty when @p set
/// is null. @p count is the number of tuples read.
std::vector<char> SetMembers(vtkDataArray* set, std::size_t count);

/// The points of @p data as plain points (double precision).
std::vector<Point3> NodesOf(vtkPointSet* data);

/// Fills @p out with point data over the nodes of @p cut: the input nodes' tuples copied from
/// @p in, each node the cut made interpolated along its edge (a node set, NSET_*, holds a new
/// node only when it holds both ends). Arrays switched off in @p out (CopyFieldOff) are left out.
void InterpolateCutPointData(vtkPointData* in, const SurfaceCut& cut, vtkPointData* out);

/// Id of the first point of @p points with a NaN or infinite coordinate, or -1.
vtkIdType FirstNonFinitePoint(vtkPoints* points);

/// Adds (or replaces) a one-value double array @p name in @p fieldData.
void SetFieldValue(vtkFieldData* fieldData, const char* name, double value);

/// Adds (or replaces) a one-tuple, three-component double array @p name in @p fieldData.
void SetFieldVector(vtkFieldData* fieldData, const char* name, const double value[3]);

/// Adds (or replaces) a double array @p name of @p count values (one component) in @p fieldData.
void SetFieldValues(vtkFieldData* fieldData, const char* name, const double* values, int count);

/// Writes the valve frame and the commissures as field data: ValveFrame (16 values, row-major
/// 4 × 4, input → valve coordinates), CommissureAngles (2, degrees, anterolateral first) and
/// AnteriorArcDegrees.
void SetValveLandmarks(vtkFieldData* fieldData, const ValveLandmarks& landmarks);

/// Reads what SetValveLandmarks wrote (the commissure points are left for the caller to find on
/// its annulus); false when the arrays are missing or the frame is not a rigid motion.
bool GetValveLandmarks(vtkFieldData* fieldData, ValveLandmarks& landmarks);

/// The landmarks of a valve mesh: from its field data when it carries them (the commissure
/// points are then the annulus points at the commissure angles), otherwise derived from its
/// NSET_ANNULUS, ELSET_ANTERIOR and NSET_FREE_EDGE sets. The sets are handed to the core rule
/// LandmarksOfSets, which FE models use too (LandmarksOfModel).
ValveLandmarks LandmarksOf(vtkDataSet* mesh);

/// Replaces @p table's contents by @p rows as the columns Measure, Value and Unit (the table
/// ValveMetrics and ValveClosure show in the spreadsheet view).
void FillMeasureTable(vtkTable* table, const std::vector<ValveMeasure>& rows);

/// The figures the repair filters leave as field data on the valve (ring size and the annulus
/// after the ring, the edge-to-edge stitch, cut chordae and neochordae), as measure rows in a
/// fixed order; a figure the mesh does not carry gives no row.
std::vector<ValveMeasure> RepairMeasures(vtkDataObject* mesh);
}

#endif
