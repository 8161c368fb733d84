// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicerMarkupsReader.h"

#include "SlicerMarkupsJson.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSlicerMarkupsReader);

namespace
{
vtkSmartPointer<vtkStringArray> NewStringField(const char* name, const std::string& value)
{
  auto array = vtkSmartPointer<vtkStringArray>::New();
  array->SetName(name);
  array->InsertNextValue(value);
  return array;
}
}

vtkSlicerMarkupsReader::vtkSlicerMarkupsReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkSlicerMarkupsReader::~vtkSlicerMarkupsReader()
{
  this->SetFileName(nullptr);
}

void vtkSlicerMarkupsReader::SetOutputCoordinateSystem(int system)
{
  if (system != LPS && system != RAS)
  {
    vtkErrorMacro(<< "OutputCoordinateSystem " << system
                  << " is not one of 0 (LPS) and 1 (RAS); it stays " << this->OutputCoordinateSystem
                  << ".");
    return;
  }
  if (system != this->OutputCoordinateSystem)
  {
    this->OutputCoordinateSystem = system;
    this->Modified();
  }
}

int vtkSlicerMarkupsReader::CanReadFile(const char* name)
{
  std::ifstream in(name ? name : "", std::ios::binary);
  if (!in)
  {
    return 0;
  }
  std::string head(65536, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::size_t first = head.find_first_not_of(" \t\r\n");
  return first != std::string::npos && head[first] == '{' &&
         head.find("\"markups\"") != std::string::npos;
}

int vtkSlicerMarkupsReader::RequestData(vtkInformation*,
                                        vtkInformationVector**,
                                        vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No FileName is set for the Slicer markups (.mrk.json).");
    return 1;
  }
  const std::string file = this->FileName;
  std::ifstream in(file, std::ios::binary);
  if (!in)
  {
    vtkErrorMacro(<< "Cannot open the Slicer markups file " << file
                  << ": it does not exist or is not readable.");
    return 1;
  }
  std::ostringstream contents;
  contents << in.rdbuf();
  const std::string text = contents.str();

  std::vector<mitral::MarkupDescription> markups;
  std::string error;
  if (!mitral::ParseMarkupsJson(text, file, markups, &error))
  {
    vtkErrorMacro(<< error);
    return 1;
  }
  std::vector<std::string> types;
  for (const mitral::MarkupDescription& markup : markups)
  {
    types.push_back(markup.Type);
  }
  const int index = mitral::ChooseMarkup(types, this->MarkupIndex, file, &error);
  if (index < 0)
  {
    vtkErrorMacro(<< error);
    return 1;
  }
  const mitral::MarkupDescription& markup = markups[static_cast<std::size_t>(index)];
  const std::string phrase = mitral::MarkupPhrase(index, markup.Type, markup.Name, file);
  mitral::MarkupPoints read;
  const bool ok = mitral::ReadMarkupPoints(
    markup,
    phrase,
    this->OutputCoordinateSystem == RAS ? mitral::MarkupFrame::RAS : mitral::MarkupFrame::LPS,
    read,
    &error);
  for (const std::string& warning : read.Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  if (!ok)
  {
    vtkErrorMacro(<< error);
    return 1;
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkStringArray> labels;
  labels->SetName("Label");
  for (std::size_t k = 0; k < read.Positions.size(); ++k)
  {
    points->InsertNextPoint(read.Positions[k].data());
    labels->InsertNextValue(read.Labels[k]);
  }
  const vtkIdType n = points->GetNumberOfPoints();
  output->SetPoints(points);
  output->GetPointData()->AddArray(labels);
  vtkNew<vtkCellArray> cells;
  if (read.Curve)
  {
    const bool closed = read.Closed;
    cells->InsertNextCell(static_cast<int>(n + (closed ? 1 : 0)));
    for (vtkIdType k = 0; k < n; ++k)
    {
      cells->InsertCellPoint(k);
    }
    if (closed)
    {
      cells->InsertCellPoint(0);
    }
    output->SetLines(cells);
  }
  else
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      cells->InsertNextCell(1, &k);
    }
    output->SetVerts(cells);
  }
  vtkFieldData* field = output->GetFieldData();
  field->AddArray(NewStringField("MarkupType", markup.Type));
  field->AddArray(NewStringField("MarkupName", markup.Name));
  field->AddArray(
    NewStringField("CoordinateSystem", this->OutputCoordinateSystem == RAS ? "RAS" : "LPS"));
  vtkNew<vtkIntArray> indexArray;
  indexArray->SetName("MarkupIndex");
  indexArray->InsertNextValue(index);
  field->AddArray(indexArray);
  return 1;
}

void vtkSlicerMarkupsReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "MarkupIndex: " << this->MarkupIndex << "\n";
  os << indent
     << "OutputCoordinateSystem: " << (this->OutputCoordinateSystem == RAS ? "RAS" : "LPS") << "\n";
}
