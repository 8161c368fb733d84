# Unit tests of the VTK-free algorithms (no VTK, no ParaView runtime).
set(core_tests
  TestCubicSpline
  TestLeafletSurface
  TestGridRelaxation
  TestAbaqusDeck
  TestChordaeTopology
  TestChordaeBuilder
  TestChordaeEditing
  TestFrdResults
  TestFuzzRegressions
  TestSurfaceColumns
  TestResectionPresets
  TestClosureMeasures
  TestAnnulusHeight
  TestModelPacking
  TestClosureSolver
  TestMembraneMaterial
  TestClosureElements
  TestClosureThreads
  TestEdgeToEdgeStitch
  TestSystolicChordLength
  TestAnnuloplastyRing
  TestSlicerMarkups
  TestShellTopology
  TestBoxGrid
  TestDeckModelBuilder
  TestSurfaceCut
  TestScallopClefts
  TestAnnularPlication
  TestSutureLineFollowing)
foreach(test IN LISTS core_tests)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE MitralKit::Core)
  add_test(NAME core.${test} COMMAND ${test})
endforeach()
# The resection core (cut, suture pairs, pruned chordae, measures) on hand-checkable leaflets
# and the analytic valve.
add_executable(TestResection TestResection.cxx)
target_link_libraries(TestResection PRIVATE MitralKit::Core)
add_test(NAME core.TestResection COMMAND TestResection)

# Filter tests: link the filter module and VTK only.
set(filter_tests
  TestPointCloudToLeafletFilter
  TestChordaeGeneratorFilter
  TestValveMetricsFilter
  TestValveClosureArrays
  TestBadInputMatrix
  TestMeshTransfer)
foreach(test IN LISTS filter_tests)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE MitralKit::Filters MitralKit::Core VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel)
  add_test(NAME filters.${test} COMMAND ${test} "${PROJECT_SOURCE_DIR}/Data")
endforeach()

# The varied-valve family (Testing/ValveFamily), written once per test run, and the filter
# tests that run on it.
set(MITRALKIT_FAMILY_DIR "${CMAKE_BINARY_DIR}/valve_family")
add_test(NAME family.Generate
  COMMAND /usr/bin/python3 "${PROJECT_SOURCE_DIR}/Testing/ValveFamily/valve_family.py"
          --out "${MITRALKIT_FAMILY_DIR}")
set_tests_properties(family.Generate PROPERTIES FIXTURES_SETUP valve_family)
foreach(test IN ITEMS TestValveFamily TestRigidMotion)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE MitralKit::Filters MitralKit::Core VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel VTK::nlohmannjson)
endforeach()
add_test(NAME filters.TestValveFamily COMMAND TestValveFamily "${MITRALKIT_FAMILY_DIR}")
add_test(NAME filters.TestRigidMotion
  COMMAND TestRigidMotion "${PROJECT_SOURCE_DIR}/Data" "${MITRALKIT_FAMILY_DIR}")
set_tests_properties(filters.TestValveFamily filters.TestRigidMotion
  PROPERTIES FIXTURES_REQUIRED valve_family)
# Resection (the presets' plication on the family and a moved pose) and edge-to-edge repair (the
# samples, the family and a moved pose).
foreach(test IN ITEMS TestResectionClipFilter TestEdgeToEdgeRepairFilter)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE MitralKit::Filters MitralKit::Core VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel VTK::nlohmannjson)
  add_test(NAME filters.${test}
    COMMAND ${test} "${PROJECT_SOURCE_DIR}/Data" "${MITRALKIT_FAMILY_DIR}")
  set_tests_properties(filters.${test} PROPERTIES FIXTURES_REQUIRED valve_family)
endforeach()

# The column count read from the cloud's order, on the samples and the valve family.
add_executable(TestCloudOrdering TestCloudOrdering.cxx)
target_link_libraries(TestCloudOrdering PRIVATE MitralKit::Filters MitralKit::Core VTK::CommonCore
  VTK::CommonDataModel VTK::CommonExecutionModel VTK::nlohmannjson)
add_test(NAME filters.TestCloudOrdering
  COMMAND TestCloudOrdering "${PROJECT_SOURCE_DIR}/Data" "${MITRALKIT_FAMILY_DIR}")
set_tests_properties(filters.TestCloudOrdering PROPERTIES FIXTURES_REQUIRED valve_family)

# Import from 3D Slicer: the markups reader and SurfaceToPointCloud write and read .mrk.json, STL
# and legacy VTK files in their own scratch folder.
set(import_tests
  TestSlicerMarkupsReader
  TestSurfaceToPointCloudFilter)
foreach(test IN LISTS import_tests)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE MitralKit::Filters MitralKit::Core VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOGeometry VTK::IOLegacy)
  add_test(NAME filters.${test}
    COMMAND ${test} "${PROJECT_SOURCE_DIR}/Data" "${CMAKE_CURRENT_BINARY_DIR}/${test}.files")
endforeach()

# SurfaceToPointCloud on the varied-valve family: mesh, surface and annulus, cloud, mesh again.
add_executable(TestSurfaceImportFamily TestSurfaceImportFamily.cxx)
target_link_libraries(TestSurfaceImportFamily PRIVATE MitralKit::Filters MitralKit::Core
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersGeometry
  VTK::nlohmannjson)
add_test(NAME filters.TestSurfaceImportFamily
  COMMAND TestSurfaceImportFamily "${MITRALKIT_FAMILY_DIR}"
          "${CMAKE_CURRENT_BINARY_DIR}/TestSurfaceImportFamily.files")
set_tests_properties(filters.TestSurfaceImportFamily PROPERTIES FIXTURES_REQUIRED valve_family)

# Annuloplasty on the samples and the valve family (rigid motion, posterior band, bad input).
add_executable(TestAnnuloplastyFilter TestAnnuloplastyFilter.cxx)
target_link_libraries(TestAnnuloplastyFilter PRIVATE MitralKit::Filters MitralKit::Core
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::nlohmannjson)
add_test(NAME filters.TestAnnuloplastyFilter
  COMMAND TestAnnuloplastyFilter "${PROJECT_SOURCE_DIR}/Data" "${MITRALKIT_FAMILY_DIR}")
set_tests_properties(filters.TestAnnuloplastyFilter PROPERTIES FIXTURES_REQUIRED valve_family)
# ChordaeEdit on the samples, a moved pose and the valve family, with ValveClosure before and
# after the cut and the neochordae.
add_executable(TestChordaeEditFilter TestChordaeEditFilter.cxx)
target_link_libraries(TestChordaeEditFilter PRIVATE MitralKit::Filters MitralKit::Core
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::nlohmannjson)
add_test(NAME filters.TestChordaeEditFilter
  COMMAND TestChordaeEditFilter "${PROJECT_SOURCE_DIR}/Data" "${MITRALKIT_FAMILY_DIR}")
set_tests_properties(filters.TestChordaeEditFilter PROPERTIES FIXTURES_REQUIRED valve_family)
# ScallopClefts on the normal sample, with chordae before and after, both decks, and the family.
add_executable(TestScallopCleftsFilter TestScallopCleftsFilter.cxx)
target_link_libraries(TestScallopCleftsFilter PRIVATE MitralKit::Filters MitralKit::Core
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::nlohmannjson)
add_test(NAME filters.TestScallopCleftsFilter
  COMMAND TestScallopCleftsFilter "${PROJECT_SOURCE_DIR}/Data" "${MITRALKIT_FAMILY_DIR}")
set_tests_properties(filters.TestScallopCleftsFilter PROPERTIES FIXTURES_REQUIRED valve_family)
# ValveClosure at its defaults on the valve family (23 of its 28 members; --all for every one):
# full pressure, finite, no penetration, the closed members coapt without an orifice.
add_executable(TestValveClosureFamily TestValveClosureFamily.cxx)
target_link_libraries(TestValveClosureFamily PRIVATE MitralKit::Filters MitralKit::Core
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::nlohmannjson)
add_test(NAME filters.TestValveClosureFamily
  COMMAND TestValveClosureFamily "${MITRALKIT_FAMILY_DIR}")
set_tests_properties(filters.TestValveClosureFamily PROPERTIES FIXTURES_REQUIRED valve_family)
