# pvpython, pvbatch, MPI and GUI tests. Each gets the plugin path and the data folder.
find_program(PVPYTHON pvpython REQUIRED)
find_program(PVBATCH pvbatch REQUIRED)
find_program(XVFB_RUN xvfb-run REQUIRED)
find_program(MPIRUN mpirun REQUIRED)
find_program(PARAVIEW_GUI paraview REQUIRED)

set(plugin "${MITRALKIT_PLUGIN_DIR}/MitralKit.so")
set(here "${CMAKE_CURRENT_SOURCE_DIR}")
# Each X test starts its own Xvfb at a display number drawn from its shell PID, so that
# concurrent xvfb-run calls (other jobs on the machine) do not race for the same display.
set(test_env
  "MITRALKIT_PLUGIN=${plugin}"
  "MITRALKIT_DATA=${PROJECT_SOURCE_DIR}/Data"
  "MITRALKIT_TESTS=${CMAKE_CURRENT_SOURCE_DIR}"
  "OMPI_ALLOW_RUN_AS_ROOT=1"
  "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  "OMPI_MCA_rmaps_base_oversubscribe=1")

function(mitral_python_test name)
  cmake_parse_arguments(arg "" "TIMEOUT" "COMMAND;ENV" ${ARGN})
  add_test(NAME ${name} COMMAND ${arg_COMMAND})
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 120)
  endif()
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "${test_env};${arg_ENV}"
    TIMEOUT ${arg_TIMEOUT}
    PASS_REGULAR_EXPRESSION "PASSED"
    FAIL_REGULAR_EXPRESSION "Traceback|ERROR:|AssertionError")
endfunction()

mitral_python_test(pvpython.PluginProxies COMMAND "${PVPYTHON}" "${here}/TestPluginProxies.py")
mitral_python_test(pvpython.Leaflet COMMAND "${PVPYTHON}" "${here}/TestLeafletPvpython.py")
mitral_python_test(pvpython.ResectionChain COMMAND "${PVPYTHON}" "${here}/TestResectionChainPvpython.py")
mitral_python_test(pvpython.AbaqusWriter COMMAND "${PVPYTHON}" "${here}/TestAbaqusWriterPvpython.py")
mitral_python_test(pvpython.State COMMAND "${PVPYTHON}" "${here}/TestStatePvpython.py")
mitral_python_test(pvpython.NoLostData COMMAND "${PVPYTHON}" "${here}/TestNoLostData.py")
mitral_python_test(pvpython.ReadmeExamples COMMAND "${PVPYTHON}" "${here}/TestReadmeExamples.py" "${PROJECT_SOURCE_DIR}" "${PVPYTHON}" "${plugin}")

# Main-job demo under pvbatch (rendering needs X, hence xvfb-run), then a check of its files.
set(demo_out "${CMAKE_CURRENT_BINARY_DIR}/demo")
mitral_python_test(pvbatch.Demo
  COMMAND sh -c "rm -rf '${demo_out}' && ${XVFB_RUN} -a -n $(($$ % 500 + 100)) -s '-screen 0 1280x1024x24' '${PVBATCH}' '${PROJECT_SOURCE_DIR}/scripts/demo.py' --case '${PROJECT_SOURCE_DIR}/Data/p2_prolapse.csv' --out '${demo_out}' && '${PVPYTHON}' '${here}/TestPvbatchDemo.py' '${demo_out}'"
  ENV "PV_PLUGIN_PATH=${MITRALKIT_PLUGIN_DIR}"
  TIMEOUT 180)
set_tests_properties(pvbatch.Demo PROPERTIES RESOURCE_LOCK xserver)

# Two MPI ranks with ParaView's distributed pipeline; TIMEOUT guards against a spinning rank.
mitral_python_test(mpi.Leaflet2Ranks
  COMMAND "${MPIRUN}" --allow-run-as-root --oversubscribe -np 2 "${PVBATCH}" "${here}/TestMpiLeaflet.py"
  TIMEOUT 120)

# GUI smoke test: the real paraview client under Xvfb with the plugin auto-loaded; the
# start-up script checks and renders, then the whole screen is captured and checked.
set(marker "${CMAKE_CURRENT_BINARY_DIR}/gui_smoke.ok")
set(gui_shot "${CMAKE_CURRENT_BINARY_DIR}/gui_smoke_screen.png")
mitral_python_test(gui.Smoke
  COMMAND sh -c "${XVFB_RUN} -a -n $(($$ % 500 + 100)) -s '-screen 0 1600x1000x24' sh '${here}/gui_session.sh' '${PARAVIEW_GUI}' '${here}/TestGuiSmoke.py' '${marker}' '${gui_shot}' && '${PVPYTHON}' '${here}/CheckScreenshot.py' '${gui_shot}' '${marker}.png'"
  ENV "PV_PLUGIN_PATH=${MITRALKIT_PLUGIN_DIR}" "MITRALKIT_GUI_MARKER=${marker}"
  TIMEOUT 180)
set_tests_properties(gui.Smoke PROPERTIES RESOURCE_LOCK xserver)
# Under MPI no rank may report an error: the empty ranks must pass quietly.
set_tests_properties(mpi.Leaflet2Ranks PROPERTIES
  FAIL_REGULAR_EXPRESSION "Traceback|ERROR:|AssertionError|ERR\\|")

# ParaView's distributed pipeline (reader data on rank 0, rank 1 empty) writes the serial deck.
set(dist "${CMAKE_CURRENT_BINARY_DIR}/distributed")
mitral_python_test(mpi.DistributedDeck
  COMMAND sh -c "rm -rf '${dist}' && mkdir -p '${dist}' && '${MPIRUN}' --allow-run-as-root --oversubscribe -np 2 '${PVBATCH}' '${here}/TestDistributedDeck.py' write '${dist}/parallel.inp' && '${PVPYTHON}' '${here}/TestDistributedDeck.py' write '${dist}/serial.inp' && '${PVPYTHON}' '${here}/TestDistributedDeck.py' compare '${dist}/parallel.inp' '${dist}/serial.inp'"
  TIMEOUT 180)

# A cohort spread over two ranks (pvbatch --symmetric) gives the serial run's decks and metrics.
set(cohort "${CMAKE_CURRENT_BINARY_DIR}/cohort")
mitral_python_test(mpi.Cohort2Ranks
  COMMAND sh -c "rm -rf '${cohort}' && '${MPIRUN}' --allow-run-as-root --oversubscribe -np 2 '${PVBATCH}' --symmetric '${PROJECT_SOURCE_DIR}/scripts/cohort.py' --clouds '${PROJECT_SOURCE_DIR}/Data' --out '${cohort}/parallel' && '${PVPYTHON}' '${PROJECT_SOURCE_DIR}/scripts/cohort.py' --clouds '${PROJECT_SOURCE_DIR}/Data' --out '${cohort}/serial' && '${PVPYTHON}' '${here}/TestCohortResults.py' '${cohort}/parallel' '${cohort}/serial' 9"
  ENV "PYTHONPATH=${MITRALKIT_PYTHON_DIR}"
  TIMEOUT 180)
set_tests_properties(mpi.DistributedDeck mpi.Cohort2Ranks PROPERTIES
  FAIL_REGULAR_EXPRESSION "Traceback|ERROR:|AssertionError|ERR\\|")

# CalculiX really solves the decks: the three sample valves, intact and after a P2 resection.
# ccx must print "Job finished", every suture pair close (< 1e-3 mm) and the pressure step reach
# its full load (run_ccx_check.py); the decks are written once by a fixture.
find_program(CCX ccx REQUIRED)
set(decks "${CMAKE_CURRENT_BINARY_DIR}/sample_decks")
mitral_python_test(ccx.WriteSampleDecks COMMAND "${PVPYTHON}" "${here}/WriteSampleDecks.py" "${decks}")
set_tests_properties(ccx.WriteSampleDecks PROPERTIES FIXTURES_SETUP sample_decks)
foreach(case normal_valve dilated_annulus p2_prolapse)
  foreach(variant "" "_p2_resection")
    add_test(NAME ccx.${case}${variant}
      COMMAND /usr/bin/python3 "${here}/run_ccx_check.py" "${decks}/${case}${variant}.inp" --ccx "${CCX}" --timeout 900)
    set_tests_properties(ccx.${case}${variant} PROPERTIES
      FIXTURES_REQUIRED sample_decks TIMEOUT 960 PASS_REGULAR_EXPRESSION "PASSED" LABELS ccx)
  endforeach()
endforeach()
mitral_python_test(ccx.ResultsReader
  COMMAND "${PVPYTHON}" "${here}/TestCalculixReader.py" "${CMAKE_CURRENT_BINARY_DIR}/reader_check"
  TIMEOUT 600)

# Deck validity: after the tests that write decks, every .inp they left is read by meshio.
add_test(NAME decks.AllReadByMeshio COMMAND /usr/bin/python3 "${here}/CheckAllDecks.py" "${CMAKE_CURRENT_BINARY_DIR}" 20)
set_tests_properties(decks.AllReadByMeshio PROPERTIES
  DEPENDS "pvbatch.Demo;mpi.DistributedDeck;mpi.Cohort2Ranks;ccx.WriteSampleDecks;ccx.ResultsReader"
  PASS_REGULAR_EXPRESSION "PASSED" TIMEOUT 300)

# Import from 3D Slicer: .mrk.json through OpenDataFile, STL + annulus -> cloud -> leaflet.
mitral_python_test(pvpython.SlicerImport COMMAND "${PVPYTHON}" "${here}/TestSlicerImportPvpython.py")
