find_package(GTest REQUIRED)
include(GoogleTest)

# The paths every test needs, in one generated file (not in each test's flags).
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_paths.cc CONTENT
"#include \"test_paths.h\"
namespace sliderlab::testing {
const std::string& source_dir_path() {
  static const std::string path = \"${PROJECT_SOURCE_DIR}\";
  return path;
}
const std::string& sliderlab_binary_path() {
  static const std::string path = \"$<TARGET_FILE:sliderlab>\";
  return path;
}
}  // namespace sliderlab::testing
")
add_library(sliderlab_test_paths STATIC ${CMAKE_CURRENT_BINARY_DIR}/test_paths.cc)
target_include_directories(sliderlab_test_paths PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The headers nearly every test reads, compiled once per suite (GoogleTest alone is about a
# second of each test file's compile time); test_paths.h is in it, so it reaches every file.
set(sliderlab_test_pch <algorithm> <cmath> <filesystem> <fstream> <optional> <sstream>
    <stdexcept> <string> <vector> <gtest/gtest.h> ${CMAKE_CURRENT_SOURCE_DIR}/test_paths.h)

# One test executable per folder of tests/ (every *_test.cc in it), linking the libraries
# its tests use and nothing above them. Only the suites that start the sliderlab binary
# wait for it (NEEDS_BINARY); COST starts the suites with the longest tests first (ctest
# runs the highest first), since a fresh build folder has no timings of its own.
function(sliderlab_test_suite folder)
  cmake_parse_arguments(arg "NEEDS_BINARY" "COST" "LIBRARIES;PCH" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  set(suite ${folder}_tests)
  add_executable(${suite} ${sources})
  target_include_directories(${suite} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${suite} PRIVATE sliderlab_warnings ${arg_LIBRARIES}
                        sliderlab_test_paths GTest::gtest GTest::gtest_main)
  target_precompile_headers(${suite} PRIVATE ${sliderlab_test_pch} ${arg_PCH})
  # test code is mostly GoogleTest's assertion macros, which -O3 spends twice -O1's time
  # on; the libraries under test keep the build type's flags
  target_compile_options(${suite} PRIVATE $<$<CONFIG:Release>:-O1>)
  if(arg_NEEDS_BINARY)
    add_dependencies(${suite} sliderlab)
  endif()
  if(NOT arg_COST)
    set(arg_COST 0)
  endif()
  gtest_discover_tests(${suite} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "DISPLAY=" COST
                       ${arg_COST})
endfunction()

set(scenario_pch ${CMAKE_CURRENT_SOURCE_DIR}/test_support.h)
sliderlab_test_suite(util LIBRARIES sliderlab_util)
sliderlab_test_suite(friction LIBRARIES sliderlab_friction)
sliderlab_test_suite(report LIBRARIES sliderlab_report)
sliderlab_test_suite(control LIBRARIES sliderlab_control sliderlab_scenario PCH ${scenario_pch})
sliderlab_test_suite(sim LIBRARIES sliderlab_sim sliderlab_scenario PCH ${scenario_pch} COST 20)
sliderlab_test_suite(scenario LIBRARIES sliderlab_scenario NEEDS_BINARY PCH ${scenario_pch}
                     COST 20)
sliderlab_test_suite(sweep LIBRARIES sliderlab_sweep PCH ${scenario_pch})
sliderlab_test_suite(check LIBRARIES sliderlab_check PCH ${scenario_pch})
set(cli_libraries sliderlab_cli)
if(TARGET sliderlab_render)
  # the render command runs in process here, as sliderlab-render runs it
  set(cli_libraries sliderlab_render_entry)
  sliderlab_test_suite(render LIBRARIES sliderlab_render_entry NEEDS_BINARY
                       PCH ${scenario_pch} COST 50)
endif()
sliderlab_test_suite(cli LIBRARIES ${cli_libraries} NEEDS_BINARY PCH ${scenario_pch} COST 50)
sliderlab_test_suite(hostile LIBRARIES sliderlab_util NEEDS_BINARY COST 100)

# Sweeps and runs over many processes, for real: a local single-node Slurm cluster (root,
# Debian slurm-wlm and munge) and GNU parallel, checked byte for byte against one process.
# Exit 77 (skipped) without the tools, or before sliderlab has `sweep --shard` and `merge`.
foreach(mode slurm_run slurm_sweep parallel_run parallel_sweep)
  add_test(NAME cluster_${mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/cluster_test.sh ${mode}
                   $<TARGET_FILE:sliderlab>)
  # one cluster at a time (the daemons of two would compete for the cores); the timeout is
  # above the sum of the script's own, so its trap always stops the daemons
  set_tests_properties(cluster_${mode} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180
                       RESOURCE_LOCK sliderlab_cluster)
endforeach()

# The report page in a real headless browser (Debian's chromium): every image and video
# resolves, no console message, the screenshot kept in build/artifacts/report.png. Exit 77
# (skipped) without chromium.
add_test(NAME report_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/report_browser_test.sh
                 $<TARGET_FILE:sliderlab> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/artifacts)
set_tests_properties(report_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 COST 100)

# Every chapter-4 claim (scenarios/thesis [claim] sections: observer on against off, and the
# rest), checked against the verdict this testbed expects; exit 4 names the claims that moved.
add_test(NAME check_thesis_claims COMMAND $<TARGET_FILE:sliderlab> check scenarios/thesis -q
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(check_thesis_claims PROPERTIES COST 100)
# and the studies beyond the thesis (a real servo's sensor)
add_test(NAME check_study_claims COMMAND $<TARGET_FILE:sliderlab> check scenarios/studies -q
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The source folders' include layers (tests/layers/layers_test.py holds the table): no
# folder includes one above it, and no folder-level include cycle.
add_test(NAME include_layers COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/layers_test.py
                                     ${PROJECT_SOURCE_DIR})
