// `sliderlab render ...`: the render command of the sliderlab-render executable beside this
// one (app/render_request.h), so that sliderlab itself never links libOSMesa.
#pragma once

#include <string>
#include <vector>

namespace sliderlab::cli {

// args are the words after "render"; returns sliderlab-render's exit status (it prints the
// help, messages and errors itself). Throws std::runtime_error when it cannot be started.
int render_main(const std::vector<std::string>& args);

}  // namespace sliderlab::cli
