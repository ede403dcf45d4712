# libFuzzer targets (README "Fuzzing and sanitizers"): configured by the top-level
# RAILFREQ_BUILD_FUZZERS option (preset asan, clang only); fuzz/run.sh builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RAILFREQ_BUILD_FUZZERS needs clang (libFuzzer): use the asan preset")
endif()

# The targets link the library itself: with RAILFREQ_BUILD_FUZZERS the top level compiles
# it with coverage feedback (-fsanitize=fuzzer-no-link), so the one sanitizer build (preset
# asan, build-asan) serves the test suite, the programs and the fuzz targets (a separate
# instrumented copy of the readers cost ~85 more objects). fuzz_support.cc is the targets'
# shared code.
add_library(railfreq_fuzz_support STATIC fuzz_support.cc)
target_include_directories(railfreq_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR}/src
                                                        ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(railfreq_fuzz_support PUBLIC railfreq::railfreq railfreq_umfpack CLI11::CLI11)
target_compile_options(railfreq_fuzz_support PRIVATE ${RAILFREQ_WARNINGS} -fsanitize=fuzzer-no-link)

set(RAILFREQ_FUZZ_TARGETS full_deck flex_deck lateral_deck half_deck vehicle_deck
    fixed_format profile delta_r track_spectrum cli_values)
add_custom_target(railfreq_fuzzers)
foreach(target ${RAILFREQ_FUZZ_TARGETS})
  add_executable(${target}_fuzzer ${target}_fuzzer.cc)
  target_link_libraries(${target}_fuzzer PRIVATE railfreq_fuzz_support)
  target_compile_options(${target}_fuzzer PRIVATE ${RAILFREQ_WARNINGS} -fsanitize=fuzzer)
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target}_fuzzer PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  add_dependencies(railfreq_fuzzers ${target}_fuzzer)
endforeach()
