# pvpython, pvbatch, MPI and GUI tests. Each gets the plugin path and the data folder.
find_program(PVPYTHON pvpython REQUIRED)
find_program(PVBATCH pvbatch REQUIRED)

# Programs only some tests need. scripts/setup.sh installs them all, so CI runs every test; on
# a machine without one the tests that need it are added DISABLED (ctest reports them as
# "Not Run (Disabled)") and configuring names each such test and what it lacks.
find_program(XVFB_RUN xvfb-run DOC "xvfb-run, for the tests that render (pvbatch.Demo, gui.Smoke)")
find_program(MPIRUN mpirun DOC "mpirun, for the mpi.* tests")
find_program(PARAVIEW_GUI paraview DOC "the ParaView GUI, for gui.Smoke")
find_program(IMAGEMAGICK_IMPORT import DOC "ImageMagick's import, for gui.Smoke's screen capture")
find_program(CCX ccx DOC "CalculiX ccx, for the ccx.* tests, pvbatch.Demo and README example 3")
set(program_xvfb-run XVFB_RUN)
set(program_mpirun MPIRUN)
set(program_paraview PARAVIEW_GUI)
set(program_import IMAGEMAGICK_IMPORT)
set(program_ccx CCX)

# mitral_requires(TEST PROGRAM...): TEST is disabled, saying why, when a PROGRAM is missing.
function(mitral_requires test)
  set(missing "")
  foreach(program IN LISTS ARGN)
    if(NOT ${program_${program}})
      list(APPEND missing "${program}")
    endif()
  endforeach()
  if(missing)
    list(JOIN missing ", " missing)
    set_tests_properties(${test} PROPERTIES DISABLED TRUE)
    message(STATUS "${test} is disabled: ${missing} not found")
  endif()
endfunction()

# Every deck written by the tests that run, for decks.AllReadByMeshio. mitral_writes_decks(TEST
# FILE...) makes TEST a setup test of the fixture written_decks and adds its FILEs to the list;
# a disabled TEST adds nothing.
set(written_decks "")
function(mitral_writes_decks test)
  get_test_property(${test} DISABLED disabled)
  if(disabled)
    return()
  endif()
  set_property(TEST ${test} APPEND PROPERTY FIXTURES_SETUP written_decks)
  set(written_decks ${written_decks} ${ARGN} PARENT_SCOPE)
endfunction()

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
    set(arg_TIMEOUT 300)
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
mitral_python_test(pvpython.EdgeToEdgeRepair COMMAND "${PVPYTHON}" "${here}/TestEdgeToEdgeRepair.py"
  TIMEOUT 300)
mitral_python_test(pvpython.AbaqusWriter COMMAND "${PVPYTHON}" "${here}/TestAbaqusWriterPvpython.py")
mitral_python_test(pvpython.State COMMAND "${PVPYTHON}" "${here}/TestStatePvpython.py")
# ValveClosure on the three samples and a P2 resection (about 5 s a valve on 2 cores).
mitral_python_test(pvpython.ValveClosure COMMAND "${PVPYTHON}" "${here}/TestValveClosurePvpython.py"
  TIMEOUT 300)
mitral_python_test(pvpython.ChordaeEdit COMMAND "${PVPYTHON}" "${here}/TestChordaeEdit.py")
# A full disk and a read-only folder: on tmpfs mounts where this machine allows them, and the
# ways that need no mount (a file-size limit; a folder that cannot take a file) in any case.
mitral_python_test(pvpython.NoLostData COMMAND "${PVPYTHON}" "${here}/TestNoLostData.py")
mitral_python_test(pvpython.NoLostDataNoMount COMMAND "${PVPYTHON}" "${here}/TestNoLostData.py"
  ENV "MITRALKIT_NO_MOUNT=1")
# The README's examples; without ccx the one that solves a deck is left out, and says so.
mitral_python_test(pvpython.ReadmeExamples COMMAND "${PVPYTHON}" "${here}/TestReadmeExamples.py" "${PROJECT_SOURCE_DIR}" "${PVPYTHON}" "${plugin}" "${CCX}")
# ChordaeGenerator's papillary properties survive a saved and reloaded state: two pvpython
# sessions, one saving, one loading.
set(state_dir "${CMAKE_CURRENT_BINARY_DIR}/chordae_state")
mitral_python_test(pvpython.ChordaeStateRoundTrip
  COMMAND sh -c "rm -rf '${state_dir}' && mkdir -p '${state_dir}' && '${PVPYTHON}' '${here}/TestChordaeStateRoundTrip.py' save '${state_dir}' && '${PVPYTHON}' '${here}/TestChordaeStateRoundTrip.py' load '${state_dir}'"
  ENV "PYTHONPATH=${MITRALKIT_PYTHON_DIR}")

# Main-job demo under pvbatch (rendering needs X, hence xvfb-run), then a check of its files;
# run_demo.sh makes the run once more when it has lost its display.
set(demo_out "${CMAKE_CURRENT_BINARY_DIR}/demo")
mitral_python_test(pvbatch.Demo
  COMMAND sh "${here}/run_demo.sh" "${XVFB_RUN}" "${PVBATCH}" "${PVPYTHON}"
          "${PROJECT_SOURCE_DIR}/scripts/demo.py" "${PROJECT_SOURCE_DIR}/Data/p2_prolapse.csv"
          "${demo_out}" "${here}/TestPvbatchDemo.py"
  ENV "PV_PLUGIN_PATH=${MITRALKIT_PLUGIN_DIR}"
  TIMEOUT 480)
set_tests_properties(pvbatch.Demo PROPERTIES RESOURCE_LOCK xserver)
mitral_requires(pvbatch.Demo xvfb-run ccx)
mitral_writes_decks(pvbatch.Demo
  "${demo_out}/valve.inp" "${demo_out}/repaired_valve.inp" "${demo_out}/repaired_valve_ccx.inp")

# Two MPI ranks with ParaView's distributed pipeline; TIMEOUT guards against a spinning rank.
mitral_python_test(mpi.Leaflet2Ranks
  COMMAND "${MPIRUN}" --allow-run-as-root --oversubscribe -np 2 "${PVBATCH}" "${here}/TestMpiLeaflet.py"
  TIMEOUT 120)
mitral_requires(mpi.Leaflet2Ranks mpirun)

# GUI smoke test: the real paraview client under Xvfb with the plugin auto-loaded; the
# start-up script checks and renders, then the whole screen is captured and checked.
set(marker "${CMAKE_CURRENT_BINARY_DIR}/gui_smoke.ok")
set(gui_shot "${CMAKE_CURRENT_BINARY_DIR}/gui_smoke_screen.png")
mitral_python_test(gui.Smoke
  COMMAND sh -c "${XVFB_RUN} -a -n $(($$ % 500 + 100)) -s '-screen 0 1600x1000x24' sh '${here}/gui_session.sh' '${PARAVIEW_GUI}' '${here}/TestGuiSmoke.py' '${marker}' '${gui_shot}' && '${PVPYTHON}' '${here}/CheckScreenshot.py' '${gui_shot}' '${marker}.png'"
  ENV "PV_PLUGIN_PATH=${MITRALKIT_PLUGIN_DIR}" "MITRALKIT_GUI_MARKER=${marker}"
      "MITRALKIT_IMPORT=${IMAGEMAGICK_IMPORT}"
  TIMEOUT 180)
set_tests_properties(gui.Smoke PROPERTIES RESOURCE_LOCK xserver)
mitral_requires(gui.Smoke xvfb-run paraview import)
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
set(cohort_procedures none quadrangular-P2 triangular-A2)
list(JOIN cohort_procedures "," procedures)
mitral_python_test(mpi.Cohort2Ranks
  COMMAND sh -c "rm -rf '${cohort}' && '${MPIRUN}' --allow-run-as-root --oversubscribe -np 2 '${PVBATCH}' --symmetric '${PROJECT_SOURCE_DIR}/scripts/cohort.py' --clouds '${PROJECT_SOURCE_DIR}/Data' --procedures ${procedures} --out '${cohort}/parallel' && '${PVPYTHON}' '${PROJECT_SOURCE_DIR}/scripts/cohort.py' --clouds '${PROJECT_SOURCE_DIR}/Data' --procedures ${procedures} --out '${cohort}/serial' && '${PVPYTHON}' '${here}/TestCohortResults.py' '${cohort}/parallel' '${cohort}/serial' 9"
  ENV "PYTHONPATH=${MITRALKIT_PYTHON_DIR}"
  TIMEOUT 480)
set_tests_properties(mpi.DistributedDeck mpi.Cohort2Ranks PROPERTIES
  FAIL_REGULAR_EXPRESSION "Traceback|ERROR:|AssertionError|ERR\\|")
mitral_requires(mpi.DistributedDeck mpirun)
mitral_requires(mpi.Cohort2Ranks mpirun)
mitral_writes_decks(mpi.DistributedDeck "${dist}/parallel.inp" "${dist}/parallel_ccx.inp"
  "${dist}/serial.inp" "${dist}/serial_ccx.inp")
# cohort.py writes one deck per cloud in Data/ and procedure given, on each side.
file(GLOB cohort_clouds CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/Data/*.csv")
set(cohort_decks "")
foreach(cloud IN LISTS cohort_clouds)
  get_filename_component(valve "${cloud}" NAME_WE)
  foreach(procedure IN LISTS cohort_procedures)
    foreach(side parallel serial)
      list(APPEND cohort_decks "${cohort}/${side}/${valve}_${procedure}.inp")
    endforeach()
  endforeach()
endforeach()
mitral_writes_decks(mpi.Cohort2Ranks ${cohort_decks})

# The cohort on varied valves and bad clouds (empty, unordered, NaN): good cases done, bad ones
# reported, exit status 1 with the count, a rerun skips the done cases; then two ranks write
# the same CSV.
set(cohort_queue "${CMAKE_CURRENT_BINARY_DIR}/cohort_queue")
mitral_python_test(cohort.Queue
  COMMAND /usr/bin/python3 "${here}/TestCohortQueue.py" serial "${PVBATCH}"
          "${PROJECT_SOURCE_DIR}/scripts/cohort.py" "${CMAKE_BINARY_DIR}/valve_family" "${cohort_queue}"
  ENV "PYTHONPATH=${MITRALKIT_PYTHON_DIR}"
  TIMEOUT 420)
set_tests_properties(cohort.Queue PROPERTIES FIXTURES_REQUIRED valve_family
  FIXTURES_SETUP cohort_queue)
mitral_python_test(mpi.CohortQueue2Ranks
  COMMAND /usr/bin/python3 "${here}/TestCohortQueue.py" mpi "${PVBATCH}" "${MPIRUN}"
          "${PROJECT_SOURCE_DIR}/scripts/cohort.py" "${cohort_queue}"
  ENV "PYTHONPATH=${MITRALKIT_PYTHON_DIR}"
  TIMEOUT 180)
set_tests_properties(mpi.CohortQueue2Ranks PROPERTIES FIXTURES_REQUIRED cohort_queue)
# A flail P2 held by two neochordae on the family's dilated d01 and P1-prolapse p04: the closures
# whose residual rang under the follower pressure until a stagnating step got more damping.
mitral_python_test(closure.FlailNeochordae
  COMMAND /usr/bin/python3 "${PROJECT_SOURCE_DIR}/scripts/flail_family.py"
          "${CMAKE_BINARY_DIR}/valve_family" --only d01_dilated_p160_48x12,p04_prolapse_P1_40x9 --check
  ENV "PYTHONPATH=${MITRALKIT_PYTHON_DIR}"
  TIMEOUT 300)
set_tests_properties(closure.FlailNeochordae PROPERTIES FIXTURES_REQUIRED valve_family)
# cohort.Queue writes every repair procedure's deck, in both dialects, for the meshio check.
set(repair_decks "")
foreach(valve n02_dshape_24x8 a03_asym_70_285_30x10 x01_noisy_jitter_36x10 c03_closed_posed_40x10 traced_normal)
  foreach(procedure ring-auto ring-28 edge-to-edge-A2P2 neochordae-P2 rupture-P2 quadrangular-P2+ring-auto
                    rupture-P2+neochordae-P2+ring-auto clefts+rupture-P2)
    list(APPEND repair_decks "${cohort_queue}/repairs/${valve}_${procedure}.inp"
                             "${cohort_queue}/repairs_calculix/${valve}_${procedure}.inp")
  endforeach()
endforeach()
mitral_writes_decks(cohort.Queue ${repair_decks})
mitral_requires(mpi.CohortQueue2Ranks mpirun)

# CalculiX really solves the decks: the three sample valves, intact and after a P2 resection.
# ccx must print "Job finished", every suture pair close (< 1e-3 mm) and the pressure step reach
# its full load (run_ccx_check.py); the decks are written once by a fixture (which needs no ccx).
set(decks "${CMAKE_CURRENT_BINARY_DIR}/sample_decks")
mitral_python_test(ccx.WriteSampleDecks
  COMMAND sh -c "rm -rf '${decks}' && '${PVPYTHON}' '${here}/WriteSampleDecks.py' '${decks}'")
set_tests_properties(ccx.WriteSampleDecks PROPERTIES FIXTURES_SETUP sample_decks)
set(sample_decks "")
foreach(case normal_valve dilated_annulus p2_prolapse)
  foreach(variant "" "_p2_resection")
    list(APPEND sample_decks "${decks}/${case}${variant}.inp")
    add_test(NAME ccx.${case}${variant}
      COMMAND /usr/bin/python3 "${here}/run_ccx_check.py" "${decks}/${case}${variant}.inp" --ccx "${CCX}" --timeout 900)
    set_tests_properties(ccx.${case}${variant} PROPERTIES
      FIXTURES_REQUIRED sample_decks TIMEOUT 960 PASS_REGULAR_EXPRESSION "PASSED" LABELS ccx)
    mitral_requires(ccx.${case}${variant} ccx)
  endforeach()
endforeach()
# Repairs beyond resection on the normal valve: the A2-P2 stitch (its own step, the stitched
# nodes driven together and then held, before the pressure), a flail P2 (its chordae cut), P2
# neochordae (tension-only cables), the scallops separated by clefts and an annuloplasty ring
# (damped dynamic steps: the damping must have settled, carrying < 1 % of the load, at the end).
foreach(repair edge_to_edge rupture_p2 neochordae_p2 clefts ring)
  list(APPEND sample_decks "${decks}/normal_valve_${repair}.inp")
  add_test(NAME ccx.normal_valve_${repair}
    COMMAND /usr/bin/python3 "${here}/run_ccx_check.py" "${decks}/normal_valve_${repair}.inp" --ccx "${CCX}" --timeout 1800)
  set_tests_properties(ccx.normal_valve_${repair} PROPERTIES
    FIXTURES_REQUIRED sample_decks TIMEOUT 1860 PASS_REGULAR_EXPRESSION "PASSED" LABELS ccx)
  mitral_requires(ccx.normal_valve_${repair} ccx)
endforeach()
# The ring deck is the longest ccx run (455 s alone on 2 threads, 736-930 s beside the other
# tests in a clean-clone run): started first.
set_tests_properties(ccx.normal_valve_ring PROPERTIES COST 1000)
mitral_writes_decks(ccx.WriteSampleDecks ${sample_decks})
# ValveClosure beside ccx on the normal sample's own deck at 120 mmHg, meshed in quads (Yeoh,
# traced chordae as cables in both, no contact): both reach the pressure, the leaflets lie within
# 0.7 mm RMS of each other (measured 0.60: a regression bound, not the 0.5 mm target) and the
# regurgitant orifices within 10 % (67.3 and 66.3 mm2).
set(versus_dir "${CMAKE_CURRENT_BINARY_DIR}/closure_vs_ccx")
mitral_python_test(ccx.ClosureVsCcx
  COMMAND sh -c "rm -rf '${versus_dir}' && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/closure_vs_ccx.py' --out '${versus_dir}' --cases normal_valve --fractions 1.0 --elements quad --max-rms 0.7 --max-orifice-difference 0.1 && echo PASSED"
  ENV "PYTHONPATH=${MITRALKIT_PYTHON_DIR}"
  TIMEOUT 600)
set_tests_properties(ccx.ClosureVsCcx PROPERTIES LABELS ccx)
mitral_requires(ccx.ClosureVsCcx ccx)
mitral_writes_decks(ccx.ClosureVsCcx "${versus_dir}/normal_valve_1/job.inp")
set(reader_dir "${CMAKE_CURRENT_BINARY_DIR}/reader_check")
mitral_python_test(ccx.ResultsReader
  COMMAND sh -c "rm -rf '${reader_dir}' && '${PVPYTHON}' '${here}/TestCalculixReader.py' '${reader_dir}'"
  TIMEOUT 600)
mitral_requires(ccx.ResultsReader ccx)
mitral_writes_decks(ccx.ResultsReader "${reader_dir}/reader_check.inp")

# Deck validity: every deck the tests of this run wrote (the fixture written_decks, named file
# by file) is read by meshio.
add_test(NAME decks.AllReadByMeshio
  COMMAND /usr/bin/python3 "${here}/CheckAllDecks.py" ${written_decks})
set_tests_properties(decks.AllReadByMeshio PROPERTIES
  FIXTURES_REQUIRED written_decks PASS_REGULAR_EXPRESSION "PASSED" TIMEOUT 300)

# Import from 3D Slicer: .mrk.json through OpenDataFile, STL + annulus -> cloud -> leaflet.
mitral_python_test(pvpython.SlicerImport COMMAND "${PVPYTHON}" "${here}/TestSlicerImportPvpython.py")
# Annuloplasty on the dilated sample, then ValveClosure with and without the ring.
mitral_python_test(pvpython.Annuloplasty COMMAND "${PVPYTHON}" "${here}/TestAnnuloplasty.py"
  TIMEOUT 300)

# The plan's rules (the segment to treat, the ranking) on hand-made rows: no valve is closed.
mitral_python_test(plan.Rules
  COMMAND /usr/bin/python3 "${here}/TestPlanRules.py" "${PROJECT_SOURCE_DIR}/scripts"
  ENV "PYTHONPATH=${MITRALKIT_PYTHON_DIR}")

# Repair planning on each sample: every candidate closed and ranked, and the planning promise
# of that valve (a P2 repair above none on the P2 prolapse, a ring above none on the dilated
# annulus, no repair above every tissue-removing one on the normal valve).
foreach(case p2_prolapse dilated_annulus normal_valve)
  set(plan_out "${CMAKE_CURRENT_BINARY_DIR}/plan_${case}")
  mitral_python_test(plan.${case}
    COMMAND sh -c "rm -rf '${plan_out}' && /usr/bin/python3 '${here}/TestPlanRepair.py' /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/plan_repair.py' '${PROJECT_SOURCE_DIR}/Data/${case}.csv' '${plan_out}'"
    ENV "PYTHONPATH=${MITRALKIT_PYTHON_DIR}"
    TIMEOUT 900)
  set_tests_properties(plan.${case} PROPERTIES FAIL_REGULAR_EXPRESSION "FAILED|Traceback")
endforeach()

# Plan Repair, the filter the GUI offers, in pvpython with only the plugin loaded (it finds its
# Python package from the plugin's folder): on an active leaflet (the P2 promise), the cloud
# reader and a valve with chordae (the same closures), and a sphere (an error, an empty table).
set(plan_filter_out "${CMAKE_CURRENT_BINARY_DIR}/plan_filter")
mitral_python_test(plan.Filter
  COMMAND "${PVPYTHON}" "${here}/TestPlanRepairFilter.py" "${plan_filter_out}"
  TIMEOUT 900)
# The same filter in the real GUI under Xvfb, applied to the active cloud reader.
set(plan_marker "${CMAKE_CURRENT_BINARY_DIR}/gui_plan.ok")
set(plan_shot "${CMAKE_CURRENT_BINARY_DIR}/gui_plan_screen.png")
mitral_python_test(plan.Gui
  COMMAND sh -c "${XVFB_RUN} -a -n $(($$ % 500 + 100)) -s '-screen 0 1600x1000x24' sh '${here}/gui_session.sh' '${PARAVIEW_GUI}' '${here}/TestGuiPlanRepair.py' '${plan_marker}' '${plan_shot}' 600 && '${PVPYTHON}' '${here}/CheckScreenshot.py' '${plan_shot}' '${plan_marker}.png'"
  ENV "PV_PLUGIN_PATH=${MITRALKIT_PLUGIN_DIR}" "MITRALKIT_GUI_MARKER=${plan_marker}"
      "MITRALKIT_IMPORT=${IMAGEMAGICK_IMPORT}"
  TIMEOUT 720)
set_tests_properties(plan.Gui PROPERTIES RESOURCE_LOCK xserver)
mitral_requires(plan.Gui xvfb-run paraview import)
