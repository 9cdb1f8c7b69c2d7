// `sliderlab run`, `compare` and `sweep`: simulate scenarios into an output folder.
#pragma once

#include <string>
#include <vector>

#include "cli/exit_codes.h"

namespace sliderlab::cli {

int run_main(const std::vector<std::string>& args);
int compare_main(const std::vector<std::string>& args);
int sweep_main(const std::vector<std::string>& args);
int keys_main(const std::vector<std::string>& args);

}  // namespace sliderlab::cli
