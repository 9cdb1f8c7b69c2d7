# libFuzzer targets for the three text readers a user's files reach: the scenario loader
# (INI text plus command-line keys and overrides), the friction coefficient expression, and
# the trace CSV reader. Built only with SLIDERLAB_FUZZ=ON (clang); scripts/fuzz.sh runs them.
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cc)
foreach(source ${fuzz_sources})
  get_filename_component(stem ${source} NAME_WE)
  add_executable(${stem} ${source})
  target_link_libraries(${stem} PRIVATE sliderlab_warnings sliderlab_scenario sliderlab_report
                        sliderlab_friction)
  target_compile_definitions(${stem} PRIVATE SLIDERLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${stem} PRIVATE -fsanitize=fuzzer)
endforeach()
