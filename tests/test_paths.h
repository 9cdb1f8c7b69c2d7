// Where this build's source tree and sliderlab binary are, for every test (force-included
// by tests/CMakeLists.txt). The paths live in one generated source file rather than in
// each test's compile flags, so a test compiles to the same object in any clone and a
// compiler cache can reuse it.
#pragma once

#include <string>

namespace sliderlab::testing {

const std::string& source_dir_path();
const std::string& sliderlab_binary_path();

}  // namespace sliderlab::testing

#define SLIDERLAB_SOURCE_DIR (::sliderlab::testing::source_dir_path())
#define SLIDERLAB_BINARY (::sliderlab::testing::sliderlab_binary_path())
