# libFuzzer targets (README "Fuzzing and sanitizers"): configured by the top-level
# RAILFREQ_BUILD_FUZZERS option (preset fuzz, clang only); fuzz/run.sh builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RAILFREQ_BUILD_FUZZERS needs clang (libFuzzer): use the fuzz preset")
endif()
set(RAILFREQ_FUZZ_TARGETS full_deck flex_deck lateral_deck half_deck vehicle_deck
    fixed_format profile delta_r track_spectrum cli_values)
add_library(railfreq_fuzz_support STATIC fuzz_support.cc)
target_compile_options(railfreq_fuzz_support PRIVATE ${RAILFREQ_WARNINGS})
add_custom_target(railfreq_fuzzers)
foreach(target ${RAILFREQ_FUZZ_TARGETS})
  add_executable(${target}_fuzzer ${target}_fuzzer.cc)
  target_include_directories(${target}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/src
                                                      ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target}_fuzzer PRIVATE railfreq::railfreq railfreq_fuzz_support
                                                 CLI11::CLI11)
  target_compile_options(${target}_fuzzer PRIVATE ${RAILFREQ_WARNINGS})
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target}_fuzzer PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  add_dependencies(railfreq_fuzzers ${target}_fuzzer)
endforeach()
