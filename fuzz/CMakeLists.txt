# libFuzzer targets (README "Fuzzing and sanitizers"): configured by the top-level
# RAILFREQ_BUILD_FUZZERS option (preset asan, clang only); fuzz/run.sh builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RAILFREQ_BUILD_FUZZERS needs clang (libFuzzer): use the asan preset")
endif()

# The readers and what they link, compiled again with coverage feedback for libFuzzer
# (-fsanitize=fuzzer-no-link): about 70 of the library's 150 files, so the targets build
# without the numerical modules (analysis, linearize, timesim, studies, report), and the
# library the tests use stays uninstrumented. A static library: only what a target
# references is linked.
set(src ${PROJECT_SOURCE_DIR}/src)
file(GLOB_RECURSE RAILFREQ_FUZZ_LIBRARY_SOURCES CONFIGURE_DEPENDS
     ${src}/core/*.cc ${src}/units/*.cc ${src}/deck/*.cc ${src}/contact/*.cc ${src}/psd/*.cc
     ${src}/model/*.cc ${src}/general_vehicle/*.cc ${src}/tsc/*_deck.cc)
list(FILTER RAILFREQ_FUZZ_LIBRARY_SOURCES EXCLUDE REGEX
     "general_vehicle/(general_vehicle|vehicle_equilibrium|vehicle_system)\\.cc$")
list(APPEND RAILFREQ_FUZZ_LIBRARY_SOURCES ${src}/tsc/internal/deck_gravity.cc
     ${src}/tsc/internal/plausibility.cc
     ${src}/analysis/critical_speed.cc ${src}/analysis/complex_modes.cc
     ${src}/analysis/mode_tracking.cc ${src}/linearize/linear_system.cc
     ${src}/tsc/internal/random_track_cards.cc ${src}/sweep/parameter_range.cc
     ${src}/app/cli_parsers.cc)
add_library(railfreq_fuzz_readers STATIC ${RAILFREQ_FUZZ_LIBRARY_SOURCES} fuzz_support.cc)
target_include_directories(railfreq_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR}/include ${src}
                                                        ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(railfreq_fuzz_readers PUBLIC Eigen3::Eigen fmt::fmt
                      nlohmann_json::nlohmann_json CLI11::CLI11 railfreq_umfpack)
target_compile_options(railfreq_fuzz_readers PRIVATE ${RAILFREQ_WARNINGS}
                       -fsanitize=fuzzer-no-link)

set(RAILFREQ_FUZZ_TARGETS full_deck flex_deck lateral_deck half_deck vehicle_deck
    fixed_format profile delta_r track_spectrum cli_values)
add_custom_target(railfreq_fuzzers)
foreach(target ${RAILFREQ_FUZZ_TARGETS})
  add_executable(${target}_fuzzer ${target}_fuzzer.cc)
  target_link_libraries(${target}_fuzzer PRIVATE railfreq_fuzz_readers)
  target_compile_options(${target}_fuzzer PRIVATE ${RAILFREQ_WARNINGS} -fsanitize=fuzzer)
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target}_fuzzer PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  add_dependencies(railfreq_fuzzers ${target}_fuzzer)
endforeach()
