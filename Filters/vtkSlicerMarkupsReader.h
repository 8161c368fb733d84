// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicerMarkupsReader
 * @brief   Reads a 3D Slicer markups file (.mrk.json): the control points of one curve, closed
 *          curve or point list, e.g. the annulus a SlicerHeart user traced.
 *
 * The file is Slicer's markups JSON (schema markups-schema-v1.0.x): a top-level object with
 * "@schema" and "markups", a list of markups, each with "type" (Curve, ClosedCurve, Fiducial
 * (point list), Line, Angle, Plane, ROI), "coordinateSystem" ("LPS", the default, or "RAS"),
 * "coordinateUnits" ("mm", the default, or "um") and "controlPoints" (objects with "position"
 * [x, y, z], "label", "positionStatus", ...).
 *
 * Output: a vtkPolyData of the markup's defined control points in file order (points whose
 * positionStatus is "undefined" or "missing" are skipped with a warning), in mm, with one
 * polyline through them (closed for a ClosedCurve) for a curve, one vertex per point for a
 * point list, the point array Label (strings) and the field data MarkupType, MarkupName and
 * CoordinateSystem (strings) and MarkupIndex.
 *
 * Coordinates are converted to OutputCoordinateSystem: LPS (the default; what Slicer 4.11 and
 * later write for models and markups, so the output matches an STL exported from Slicer) or
 * RAS; RAS = (−x, −y, z) of LPS.
 *
 * The reader parses the file (SlicerMarkupsJson.h); what the values mean, the markup chosen and
 * the conversion are mitral::ChooseMarkup and mitral::ReadMarkupPoints (Core/SlicerMarkups.h).
 *
 * Errors (vtkErrorMacro, empty output): no file name, a missing or unreadable file, malformed
 * JSON (with the line and column), no markups, MarkupIndex out of range, a markup of another
 * type (named), a curve with fewer than 3 defined points, a position that is not three finite
 * numbers, an unknown coordinate system.
 */
#ifndef vtkSlicerMarkupsReader_h
#define vtkSlicerMarkupsReader_h

#include "MitralKitFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class MITRALKITFILTERS_EXPORT vtkSlicerMarkupsReader : public vtkPolyDataAlgorithm
{
public:
  static vtkSlicerMarkupsReader* New();
  vtkTypeMacro(vtkSlicerMarkupsReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum CoordinateSystems
  {
    LPS = 0,
    RAS = 1
  };

  ///@{
  /// The markups file (.mrk.json).
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// Index of the markup to read in the file's "markups" list; -1 (default) reads the first
  /// curve, closed curve or point list.
  vtkSetClampMacro(MarkupIndex, int, -1, VTK_INT_MAX);
  vtkGetMacro(MarkupIndex, int);
  ///@}

  ///@{
  /// Coordinate system of the output points: LPS (default) or RAS. An out-of-range value is
  /// reported and ignored.
  void SetOutputCoordinateSystem(int system);
  vtkGetMacro(OutputCoordinateSystem, int);
  void SetOutputCoordinateSystemToLPS() { this->SetOutputCoordinateSystem(LPS); }
  void SetOutputCoordinateSystemToRAS() { this->SetOutputCoordinateSystem(RAS); }
  ///@}

  /// True when @p name opens and holds a JSON object that mentions "markups".
  static int CanReadFile(const char* name);

protected:
  vtkSlicerMarkupsReader();
  ~vtkSlicerMarkupsReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  int MarkupIndex = -1;
  int OutputCoordinateSystem = LPS;

private:
  vtkSlicerMarkupsReader(const vtkSlicerMarkupsReader&) = delete;
  void operator=(const vtkSlicerMarkupsReader&) = delete;
};

#endif
