# The plugin: the filter module (MITRALKIT_MODULE_FILE) and the proxy definitions of its
# filters (MITRALKIT_XML_DIR), both named by the top-level CMakeLists.txt.
paraview_add_plugin(MitralKit
  VERSION "${PROJECT_VERSION}"
  MODULES MitralKit::Filters
  MODULE_FILES "${MITRALKIT_MODULE_FILE}"
  SERVER_MANAGER_XML
    "${MITRALKIT_XML_DIR}/PointCloudToLeaflet.xml"
    "${MITRALKIT_XML_DIR}/ChordaeGenerator.xml"
    "${MITRALKIT_XML_DIR}/ResectionClip.xml"
    "${MITRALKIT_XML_DIR}/AbaqusWriter.xml"
    "${MITRALKIT_XML_DIR}/ValveMetrics.xml"
    "${MITRALKIT_XML_DIR}/CalculixResultsReader.xml"
    "${MITRALKIT_XML_DIR}/SlicerMarkupsReader.xml"
    "${MITRALKIT_XML_DIR}/SurfaceToPointCloud.xml"
    "${MITRALKIT_XML_DIR}/ValveClosure.xml"
    "${MITRALKIT_XML_DIR}/EdgeToEdgeRepair.xml"
    "${MITRALKIT_XML_DIR}/Annuloplasty.xml"
    "${MITRALKIT_XML_DIR}/ChordaeEdit.xml"
    "${MITRALKIT_XML_DIR}/ScallopClefts.xml"
    "${MITRALKIT_XML_DIR}/PlanRepair.xml")

# Plan Repair (XML/PlanRepair.xml) runs scripts/plan_repair.py, with the cohort.py it builds on,
# from the mitralkit Python package (lib/python/mitralkit, three folders above the plugin), in
# the build tree and installed.
foreach(script plan_repair cohort)
  configure_file("${PROJECT_SOURCE_DIR}/scripts/${script}.py"
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/python/mitralkit/${script}.py" COPYONLY)
  install(FILES "${PROJECT_SOURCE_DIR}/scripts/${script}.py"
    DESTINATION "${CMAKE_INSTALL_LIBDIR}/python/mitralkit" COMPONENT python)
endforeach()
