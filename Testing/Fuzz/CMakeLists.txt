# The libFuzzer target over the VTK-free core (FuzzValveCore.cxx). scripts/fuzz.sh builds it
# with clang, ASan and UBSan outside this build's toolchain; the test replays the seed corpus
# (each input once, a fixed seed, no random mutation: the same work every run). Random fuzzing
# is only `bash scripts/fuzz.sh SECONDS`. The test is left out where clang++-14 or its libFuzzer
# runtime (libclang-rt-14-dev) is missing.
find_program(MITRALKIT_FUZZ_CXX NAMES clang++-14 DOC "clang++ with libFuzzer, for fuzz.* tests")
if(MITRALKIT_FUZZ_CXX)
  execute_process(COMMAND "${MITRALKIT_FUZZ_CXX}" -print-resource-dir
    OUTPUT_VARIABLE fuzz_resource_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
if(NOT MITRALKIT_FUZZ_CXX OR
   NOT EXISTS "${fuzz_resource_dir}/lib/linux/libclang_rt.fuzzer-${CMAKE_SYSTEM_PROCESSOR}.a")
  message(STATUS "clang++-14 with libFuzzer not found: fuzz.CorpusReplay is left out")
  return()
endif()

add_test(NAME fuzz.CorpusReplay
  COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/fuzz.sh" replay "${CMAKE_BINARY_DIR}/fuzz")
set_tests_properties(fuzz.CorpusReplay PROPERTIES
  TIMEOUT 1800
  LABELS fuzz
  ENVIRONMENT "FUZZ_CXX=${MITRALKIT_FUZZ_CXX}"
  PASS_REGULAR_EXPRESSION "fuzz\\.sh: PASSED replay of [0-9]+ corpus inputs")
