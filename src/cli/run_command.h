// `sliderlab run`, `compare` and `sweep`: simulate scenarios into an output folder.
#pragma once

#include <string>
#include <vector>

namespace sliderlab::cli {

// exit codes shared by every command
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // an internal or I/O failure
inline constexpr int kExitBadInput = 2;  // unknown key, bad value, missing file
inline constexpr int kExitDiverged = 3;  // a run left its bounds

int run_main(const std::vector<std::string>& args);
int compare_main(const std::vector<std::string>& args);
int sweep_main(const std::vector<std::string>& args);
int keys_main(const std::vector<std::string>& args);

}  // namespace sliderlab::cli
