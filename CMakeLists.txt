cmake_minimum_required(VERSION 3.25)
project(sliderlab VERSION 0.1.0 LANGUAGES CXX)

option(SLIDERLAB_WERROR "Treat compiler warnings as errors" OFF)
option(SLIDERLAB_TESTS "Build the tests" ON)
option(SLIDERLAB_BENCH "Build the benchmarks" ON)
option(SLIDERLAB_RENDER "Build the OSMesa renderer" ON)
option(SLIDERLAB_SANITIZE "Build everything with AddressSanitizer and UBSan (build-asan)" OFF)
option(SLIDERLAB_FUZZ "Build only the libFuzzer targets, with clang (build-fuzz)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)  # clang-tidy (scripts/tidy.sh) reads it

# lld links the hundred-odd test binaries (each with the whole library set, 70 MB under
# ASan) in a third of ld.bfd's time; the linker does not change what the code computes
option(SLIDERLAB_LLD "Link with lld where the compiler takes -fuse-ld=lld" ON)
if(SLIDERLAB_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=lld sliderlab_have_lld)
  if(sliderlab_have_lld)
    add_link_options(-fuse-ld=lld)
  endif()
endif()

# ASan + UBSan over every target; a finding aborts (no recovery), so ctest sees it fail
set(sliderlab_sanitizer_flags -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
if(SLIDERLAB_SANITIZE)
  # -Og after the build type's flags: instrumented code compiles in half -O1's time (a
  # GoogleTest file 7 s against 16 s, nlohmann::json users 11 s against 26 s) and runs the
  # suite in about the same; -g1 (line tables) gives the reports file:line at a fraction
  # of the compile time of -g
  add_compile_options(${sliderlab_sanitizer_flags} -Og -g1
                      # GCC warns falsely on instrumented code
                      $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(${sliderlab_sanitizer_flags})
endif()
if(SLIDERLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SLIDERLAB_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # the libraries carry coverage counters; only the fuzz targets link libFuzzer's main
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all -g)
  add_link_options(-fsanitize=address,undefined)
  set(SLIDERLAB_TESTS OFF)
  set(SLIDERLAB_BENCH OFF)
  set(SLIDERLAB_RENDER OFF)
endif()

find_package(PkgConfig REQUIRED)
# Bullet in double precision; Debian's BulletConfig.cmake is broken, pkg-config is not.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3.10 REQUIRED)

add_library(sliderlab_warnings INTERFACE)
target_compile_options(sliderlab_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wconversion -Wno-sign-conversion
                       # GCC 12 reports std::string operator+ falsely (GCC bug 105329)
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(SLIDERLAB_WERROR)
  target_compile_options(sliderlab_warnings INTERFACE -Werror)
endif()

# Each library's include root holds its own folder only (a link to it, so "sim/x.h" names
# the source file), and a target sees the roots of what it links: a header of a library
# not linked, or above, does not compile.
function(sliderlab_include_root target folder)
  get_filename_component(leaf ${folder} NAME)
  set(root ${PROJECT_BINARY_DIR}/include/${leaf})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${root}/${leaf} SYMBOLIC)
  target_include_directories(${target} PUBLIC ${root})
endfunction()

# One library per folder of src/, sources picked up by name so a new block is one file.
function(sliderlab_library name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*.cc)
  add_library(${name} STATIC ${sources})
  sliderlab_include_root(${name} ${folder})
  target_link_libraries(${name} PRIVATE sliderlab_warnings PUBLIC ${ARGN})
endfunction()

# util: number formatting, atomic files, child processes, the named registry; under everything
find_package(Threads REQUIRED)
sliderlab_library(sliderlab_util src/util Threads::Threads)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
sliderlab_library(sliderlab_friction src/friction sliderlab_util PkgConfig::MUPARSER)
# control: fixed compensation evaluates the identified friction model
sliderlab_library(sliderlab_control src/control sliderlab_util sliderlab_friction Eigen3::Eigen)
# report writes what friction computes (its curves) as CSV
# sim owns the rows a run makes (sim/trace.h); it writes and measures nothing
sliderlab_library(sliderlab_sim src/sim sliderlab_util sliderlab_control sliderlab_friction
                  PkgConfig::BULLET)
# report writes and measures the rows sim makes, and the curves friction computes
sliderlab_library(sliderlab_report src/report sliderlab_util sliderlab_friction sliderlab_sim
                  Eigen3::Eigen nlohmann_json::nlohmann_json)
sliderlab_library(sliderlab_scenario src/scenario sliderlab_util sliderlab_sim sliderlab_report
                  Boost::program_options)
# sweep: grids, the point pool, rows on disk, resume, shards and merge; its manifest
# records the version
sliderlab_library(sliderlab_sweep src/sweep sliderlab_scenario sliderlab_report
                  nlohmann_json::nlohmann_json)
target_compile_definitions(sliderlab_sweep PRIVATE SLIDERLAB_VERSION="${PROJECT_VERSION}")
# check: a scenario's claims ([claim] sections) evaluated on its cases' metrics (muparser);
# no printing, so the check command and the HTML report share it
sliderlab_library(sliderlab_check src/check sliderlab_scenario sliderlab_sweep sliderlab_report
                  PkgConfig::MUPARSER nlohmann_json::nlohmann_json)

# the checks of a render, without GL, built with rendering or not: the application layer
# refuses bad render options with these and never links libOSMesa (whose LLVM costs every
# process ~70 ms and ~50 MB at start)
add_library(sliderlab_render_check STATIC render/frame_timeline.cc render/render_check.cc)
sliderlab_include_root(sliderlab_render_check render)
target_link_libraries(sliderlab_render_check PUBLIC sliderlab_util sliderlab_report
                      PRIVATE sliderlab_warnings)

if(SLIDERLAB_RENDER AND EXISTS ${PROJECT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()

if(SLIDERLAB_FUZZ)
  # the parsers need only util, friction, report, sim and scenario: no commands, no render
  add_subdirectory(tests/fuzz)
  return()
endif()

# app: one typed function per capability (run, compare, sweep, merge, check, report, design,
# analyze, friction curve, render request), no argv and no printing: what every front end
# calls
sliderlab_library(sliderlab_app src/app sliderlab_scenario sliderlab_sweep sliderlab_check
                  sliderlab_report sliderlab_render_check nlohmann_json::nlohmann_json)

# the commands as a library (tests call them in process), main.cc alone as the executable
file(GLOB cli_sources CONFIGURE_DEPENDS src/cli/*.cc)
# main.cc is the executable; render_entry.cc and render_main.cc are sliderlab-render's
list(FILTER cli_sources EXCLUDE REGEX "/(main|render_entry|render_main)\\.cc$")
add_library(sliderlab_cli STATIC ${cli_sources})
sliderlab_include_root(sliderlab_cli src/cli)
target_link_libraries(sliderlab_cli PRIVATE sliderlab_warnings PUBLIC sliderlab_app)
if(TARGET sliderlab_render)
  # the drawing runs in sliderlab-render, started beside sliderlab
  target_compile_definitions(sliderlab_cli PUBLIC SLIDERLAB_HAVE_RENDER=1)
endif()
if(TARGET sliderlab_render)
  # `render` and `lanes` as commands (tests call them in process), and the executable
  # sliderlab starts beside itself to run them: the only command code that links OSMesa
  add_library(sliderlab_render_entry STATIC src/cli/render_entry.cc)
  target_link_libraries(sliderlab_render_entry PUBLIC sliderlab_render sliderlab_cli
                        PRIVATE sliderlab_warnings)
  add_executable(sliderlab-render src/cli/render_main.cc)
  target_link_libraries(sliderlab-render PRIVATE sliderlab_warnings sliderlab_render_entry)
  # beside sliderlab, where it looks for it (as installed)
  set_target_properties(sliderlab-render PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                    ${PROJECT_BINARY_DIR})
endif()
add_executable(sliderlab src/cli/main.cc)
target_link_libraries(sliderlab PRIVATE sliderlab_warnings sliderlab_cli)
target_compile_definitions(sliderlab PRIVATE SLIDERLAB_VERSION="${PROJECT_VERSION}")
install(TARGETS sliderlab RUNTIME DESTINATION bin)
if(TARGET sliderlab-render)
  add_dependencies(sliderlab sliderlab-render)  # a built sliderlab can always render
  install(TARGETS sliderlab-render RUNTIME DESTINATION bin)
endif()

if(SLIDERLAB_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SLIDERLAB_BENCH)
  add_subdirectory(bench)
endif()
