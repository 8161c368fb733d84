paraview_add_plugin(MitralKit
  VERSION "${PROJECT_VERSION}"
  MODULES MitralKit::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  SERVER_MANAGER_XML
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/PointCloudToLeaflet.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/ChordaeGenerator.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/ResectionClip.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/AbaqusWriter.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/ValveMetrics.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/CalculixResultsReader.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/SlicerMarkupsReader.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/SurfaceToPointCloud.xml")
