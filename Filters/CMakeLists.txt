# Thin VTK wrappers around the algorithms of Core/; one class per filter.
set(classes
  vtkPointCloudToLeaflet
  vtkChordaeGenerator
  vtkResectionClip
  vtkAbaqusWriter
  vtkValveMetrics
  vtkCalculixResultsReader
  vtkSlicerMarkupsReader
  vtkSurfaceToPointCloud
  vtkValveClosure
  vtkEdgeToEdgeRepair
  vtkAnnuloplasty
  vtkChordaeEdit
  vtkScallopClefts)

vtk_module_add_module(MitralKit::Filters
  CLASSES ${classes}
  SOURCES MitralArrays.cxx MitralDeckModel.cxx MitralParallel.cxx MeshTransfer.cxx
  PRIVATE_HEADERS MitralArrays.h MitralDeckModel.h MitralParallel.h MeshTransfer.h)
vtk_module_link(MitralKit::Filters PRIVATE MitralKit::Core)
# The JSON side of the markups reader.
vtk_module_sources(MitralKit::Filters PRIVATE SlicerMarkupsJson.cxx SlicerMarkupsJson.h)
# The pipeline side of the closure solve: time steps, the closed valve's arrays, its table.
vtk_module_sources(MitralKit::Filters PRIVATE ValveClosureArrays.cxx ValveClosureArrays.h)
vtk_module_definitions(MitralKit::Filters PRIVATE MITRALKIT_VERSION="${PROJECT_VERSION}")
