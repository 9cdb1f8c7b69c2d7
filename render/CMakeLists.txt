# Off-screen rendering of traces: OSMesa (llvmpipe, no display), DejaVu text via stb_truetype,
# PNG via libpng, mp4 via an ffmpeg child process.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

# the drawing
file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER render_sources EXCLUDE REGEX "/(frame_timeline|render_check)\\.cc$")
add_library(sliderlab_render STATIC ${render_sources})
sliderlab_include_root(sliderlab_render render)
# never add -lGL here: linked together with OSMesa it renders nothing
target_link_libraries(sliderlab_render
  PUBLIC sliderlab_util sliderlab_report sliderlab_render_check
  PRIVATE sliderlab_warnings PkgConfig::OSMESA PkgConfig::STB PNG::PNG Threads::Threads)
