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

# Every *_test.cc below tests/ is one test binary; the scenario folder is handed to them.
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
if(NOT TARGET sliderlab_render)
  list(FILTER test_sources EXCLUDE REGEX "/render/")
endif()
# The longest binaries start first (ctest runs the highest COST first): a fresh build folder
# has no timing data of its own, and a long test started last would run alone at the end.
set(long_running_tests hostile_catalogue_test measured_run_test check_command_test
                       report_command_test render_entry_test signal_exit_test sweep_command_test)
foreach(source ${test_sources})
  get_filename_component(stem ${source} NAME_WE)
  set(test_cost 0)
  if(stem IN_LIST long_running_tests)
    set(test_cost 100)
  endif()
  add_executable(${stem} ${source})
  target_include_directories(${stem} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${stem} PRIVATE sliderlab_warnings sliderlab_scenario sliderlab_report
                        sliderlab_cli sliderlab_test_paths GTest::gtest GTest::gtest_main)
  target_compile_options(${stem} PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/test_paths.h)
  if(TARGET sliderlab_render)
    target_link_libraries(${stem} PRIVATE sliderlab_render_entry)
    target_compile_definitions(${stem} PRIVATE SLIDERLAB_HAVE_RENDER=1)
  endif()
  add_dependencies(${stem} sliderlab)
  gtest_discover_tests(${stem} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "DISPLAY=" COST
                       ${test_cost})
endforeach()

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
