cmake_minimum_required(VERSION 3.25)
project(railfreq VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RAILFREQ_BUILD_TESTS "Build the GoogleTest suite" ON)

# --- Dependencies (Debian 12 packages) --------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)        # libeigen3-dev
find_package(fmt REQUIRED)                         # libfmt-dev
find_package(CLI11 REQUIRED)                       # libcli11-dev
find_package(nlohmann_json 3.10 REQUIRED)          # nlohmann-json3-dev
find_package(SUNDIALS 6 REQUIRED)                  # libsundials-dev (CVODE, time integration)
# SuiteSparse 5.12 in Debian 12 ships no CMake config: locate UMFPACK directly.
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)    # libsuitesparse-dev
find_library(AMD_LIBRARY amd REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(railfreq_umfpack INTERFACE)
target_include_directories(railfreq_umfpack INTERFACE ${UMFPACK_INCLUDE_DIR})
target_link_libraries(railfreq_umfpack INTERFACE ${UMFPACK_LIBRARY} ${AMD_LIBRARY}
                      ${SUITESPARSECONFIG_LIBRARY})
# LAPACK's band LU (zgbtrf) for the finite-element track; liblapack-dev (SuiteSparse needs it).
find_package(LAPACK REQUIRED)

set(RAILFREQ_WARNINGS -Wall -Wextra)

# --- Sanitizers and fuzzing (own binary dir build-asan, preset asan; README "Fuzzing and
# sanitizers"). Empty by default: the normal build is unchanged.
set(RAILFREQ_SANITIZE "" CACHE STRING
    "Sanitizers for every target, e.g. address,undefined (empty: none)")
if(RAILFREQ_SANITIZE)
  add_compile_options(-fsanitize=${RAILFREQ_SANITIZE} -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${RAILFREQ_SANITIZE})
  if(RAILFREQ_SANITIZE MATCHES "undefined")
    add_compile_options(-fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/tests/sanitizers/ubsan_ignorelist.txt)
  endif()
endif()
option(RAILFREQ_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (clang only)" OFF)
# A sanitizer build at -O1 took ~45 min on 2 cores; at -O0 a file compiles about 3x faster
# but the numerical code runs many times slower. With this option (preset asan) the test
# files and the programs are compiled at -O0, the library at the build type's -O1, and the
# library is a shared one whose inline functions bind inside it
# (-fvisibility-inlines-hidden): linked statically, the linker kept the -O0 copies of Eigen's
# inline templates that the test files also emit, and the library's time-domain code ran
# ~70x slower than in the release build instead of ~10x (README "Fuzzing and sanitizers").
option(RAILFREQ_FAST_SANITIZER_BUILD "-O0 tests and programs, shared -O1 library" OFF)
set(RAILFREQ_FAST_BUILD_OPTIONS "")
set(RAILFREQ_LIBRARY_TYPE "")   # the default: static
if(RAILFREQ_FAST_SANITIZER_BUILD)
  set(RAILFREQ_FAST_BUILD_OPTIONS -O0)
  set(RAILFREQ_LIBRARY_TYPE SHARED)
endif()

# --- Library -------------------------------------------------------------------
file(GLOB_RECURSE RAILFREQ_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cc)
# The embedded default deck of railfreq-stability (app/stability_default_deck.h).
set(RAILFREQ_EMBED_FILES ${PROJECT_SOURCE_DIR}/inputs/stability/manchester_vehicle1.deck
    ${PROJECT_SOURCE_DIR}/inputs/stability/manchester_vehicle1.inc
    ${PROJECT_SOURCE_DIR}/inputs/lateral/profiles/MBench_S1002_v3.prw
    ${PROJECT_SOURCE_DIR}/inputs/lateral/profiles/MBench_UIC60_v3.prr)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RAILFREQ_EMBED_FILES})
file(READ ${PROJECT_SOURCE_DIR}/inputs/stability/manchester_vehicle1.deck RAILFREQ_EMBED_DECK)
file(READ ${PROJECT_SOURCE_DIR}/inputs/stability/manchester_vehicle1.inc RAILFREQ_EMBED_VEHICLE)
file(READ ${PROJECT_SOURCE_DIR}/inputs/lateral/profiles/MBench_S1002_v3.prw RAILFREQ_EMBED_WHEEL)
file(READ ${PROJECT_SOURCE_DIR}/inputs/lateral/profiles/MBench_UIC60_v3.prr RAILFREQ_EMBED_RAIL)
configure_file(${PROJECT_SOURCE_DIR}/src/app/stability_default_deck_data.cc.in
               ${PROJECT_BINARY_DIR}/generated/stability_default_deck_data.cc @ONLY)
add_library(railfreq ${RAILFREQ_LIBRARY_TYPE} ${RAILFREQ_SOURCES}
            ${PROJECT_BINARY_DIR}/generated/stability_default_deck_data.cc)
add_library(railfreq::railfreq ALIAS railfreq)
target_include_directories(railfreq PUBLIC ${PROJECT_SOURCE_DIR}/include
                                    PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(railfreq PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
                               PRIVATE railfreq_umfpack LAPACK::LAPACK CLI11::CLI11 SUNDIALS::cvode_shared
                                       SUNDIALS::nvecserial_shared
                                       SUNDIALS::sunmatrixdense_shared
                                       SUNDIALS::sunlinsoldense_shared)
target_compile_options(railfreq PRIVATE ${RAILFREQ_WARNINGS})
if(RAILFREQ_FAST_SANITIZER_BUILD)
  target_compile_options(railfreq PRIVATE -fvisibility-inlines-hidden)
endif()
if(RAILFREQ_BUILD_FUZZERS)
  # Coverage feedback for the fuzz targets (fuzz/CMakeLists.txt), which link this library;
  # the tests and programs of the same build run it too (the sanitizer runtime has the hooks).
  target_compile_options(railfreq PRIVATE -fsanitize=fuzzer-no-link)
endif()

# --- Programs: one thin executable per TSC program ---------------------------------
file(GLOB RAILFREQ_PROGRAMS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/programs/*.cc)
foreach(program_source ${RAILFREQ_PROGRAMS})
  get_filename_component(program_name ${program_source} NAME_WE)
  add_executable(railfreq-${program_name} ${program_source}
                 ${PROJECT_SOURCE_DIR}/programs/support/allocator_tuning.cc)
  target_link_libraries(railfreq-${program_name} PRIVATE railfreq::railfreq CLI11::CLI11)
  # The program layer's own headers (src/app/): not part of the public include/ tree.
  target_include_directories(railfreq-${program_name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(railfreq-${program_name} PRIVATE ${RAILFREQ_WARNINGS} ${RAILFREQ_FAST_BUILD_OPTIONS})
  set_target_properties(railfreq-${program_name} PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  install(TARGETS railfreq-${program_name} RUNTIME DESTINATION bin)
endforeach()

# --- Tests ------------------------------------------------------------------------------
if(RAILFREQ_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)                     # libgtest-dev
  include(GoogleTest)
  file(GLOB_RECURSE RAILFREQ_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*_test.cc)
  file(GLOB_RECURSE RAILFREQ_TEST_SUPPORT CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/support/*.cc)
  add_executable(railfreq_tests ${RAILFREQ_TEST_SOURCES} ${RAILFREQ_TEST_SUPPORT})
  target_include_directories(railfreq_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests
                                                    ${PROJECT_SOURCE_DIR}/src)
  # SUNDIALS and UMFPACK: tests of the solver wrappers call them directly (needed when the
  # library is a shared one, as in the asan preset).
  target_link_libraries(railfreq_tests PRIVATE railfreq::railfreq railfreq_umfpack
                        SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                        SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
                        GTest::gtest GTest::gtest_main)
  target_compile_options(railfreq_tests PRIVATE ${RAILFREQ_WARNINGS} ${RAILFREQ_FAST_BUILD_OPTIONS})
  target_compile_definitions(railfreq_tests PRIVATE
    RAILFREQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RAILFREQ_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(railfreq_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60)
  # The layout rules of ARCHITECTURE.md: layer order of the includes, file and function
  # lengths (tests/layout/check_layout.py), and the checker's own tests.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)    # python3
  foreach(rule includes files functions)
    add_test(NAME LayoutTest.${rule}
             COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/layout/check_layout.py
                     ${PROJECT_SOURCE_DIR} ${rule})
  endforeach()
  add_test(NAME LayoutTest.CheckerCatchesViolations
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/layout/check_layout_test.py)
  # railfreq-stability --export-matrices against scipy's eigenvalues of the exported M, C, K
  # (python3-numpy, python3-scipy: .ci/setup). The first python3 that has both: the one
  # found above, else Debian's /usr/bin/python3 (a pyenv or venv python3 may lack them);
  # without either the test is skipped (code 77).
  set(RAILFREQ_SCIPY_PYTHON ${Python3_EXECUTABLE})
  foreach(candidate ${Python3_EXECUTABLE} /usr/bin/python3)
    execute_process(COMMAND ${candidate} -c "import numpy, scipy.io"
                    RESULT_VARIABLE scipy_missing OUTPUT_QUIET ERROR_QUIET)
    if(scipy_missing EQUAL 0)
      set(RAILFREQ_SCIPY_PYTHON ${candidate})
      break()
    endif()
  endforeach()
  foreach(deck embedded series)
    add_test(NAME ExportMatricesTest.EigenvaluesMatchScipy_${deck}
             COMMAND ${RAILFREQ_SCIPY_PYTHON} ${PROJECT_SOURCE_DIR}/tests/programs/export_matrices_test.py
                     --bin ${PROJECT_BINARY_DIR}/bin --deck ${deck})
    set_tests_properties(ExportMatricesTest.EigenvaluesMatchScipy_${deck} PROPERTIES
                         SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
  # Issue 15: every reproducer of ../shared/robustness ends quickly with its documented exit
  # code and a located message (skipped, code 77, when that folder is not beside the clone).
  set(RAILFREQ_REPRODUCERS_SANITIZED "")
  if(RAILFREQ_SANITIZE MATCHES "address")
    set(RAILFREQ_REPRODUCERS_SANITIZED --sanitized)   # ASan's memory cap, not RLIMIT_AS
  endif()
  add_test(NAME RobustnessTest.SharedReproducers
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/robustness/run_reproducers.py
                   --bin ${PROJECT_BINARY_DIR}/bin
                   --shared ${PROJECT_SOURCE_DIR}/../shared/robustness
                   ${RAILFREQ_REPRODUCERS_SANITIZED}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(RobustnessTest.SharedReproducers PROPERTIES SKIP_RETURN_CODE 77
                       TIMEOUT 600)
endif()

# --- Benchmarks (outside the test suite; bench/run.sh reports ratios) --------------
option(RAILFREQ_BUILD_BENCH "Build Google Benchmark programs in bench/" OFF)
if(RAILFREQ_BUILD_BENCH)
  find_package(benchmark REQUIRED)                 # libbenchmark-dev
  add_executable(railfreq_bench ${PROJECT_SOURCE_DIR}/bench/frequency_response_bench.cc)
  target_link_libraries(railfreq_bench PRIVATE railfreq::railfreq benchmark::benchmark)
  # One timed run of the FE track per process (bench/track_fe_scaling.sh: peak RSS per size).
  add_executable(railfreq_track_fe_scaling ${PROJECT_SOURCE_DIR}/bench/track_fe_scaling.cc)
  target_link_libraries(railfreq_track_fe_scaling PRIVATE railfreq::railfreq)
  # FASTSIM's exact Jacobian against 13 plain calls of central differences (ratio printed).
  add_executable(railfreq_fastsim_jacobian_bench
                 ${PROJECT_SOURCE_DIR}/bench/fastsim_jacobian_bench.cc)
  target_link_libraries(railfreq_fastsim_jacobian_bench PRIVATE railfreq::railfreq)
endif()

# --- libFuzzer targets (fuzz/; README "Fuzzing and sanitizers") ------------------------------
if(RAILFREQ_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
