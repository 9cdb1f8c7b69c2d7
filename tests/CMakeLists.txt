find_package(GTest REQUIRED)
include(GoogleTest)

# Every *_test.cc below tests/ is one test binary; the scenario folder is handed to them.
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
if(NOT TARGET sliderlab_render)
  list(FILTER test_sources EXCLUDE REGEX "/render/")
endif()
foreach(source ${test_sources})
  get_filename_component(stem ${source} NAME_WE)
  add_executable(${stem} ${source})
  target_include_directories(${stem} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${stem} PRIVATE sliderlab_warnings sliderlab_scenario sliderlab_report
                        sliderlab_cli GTest::gtest GTest::gtest_main)
  if(TARGET sliderlab_render)
    target_link_libraries(${stem} PRIVATE sliderlab_render)
    target_compile_definitions(${stem} PRIVATE SLIDERLAB_HAVE_RENDER=1)
  endif()
  target_compile_definitions(${stem} PRIVATE
    SLIDERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SLIDERLAB_BINARY="$<TARGET_FILE:sliderlab>")
  add_dependencies(${stem} sliderlab)
  gtest_discover_tests(${stem} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "DISPLAY=")
endforeach()
