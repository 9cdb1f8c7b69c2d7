// The exit codes of every sliderlab command, in one place.
#pragma once

namespace sliderlab::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;        // an internal or I/O failure
inline constexpr int kExitBadInput = 2;       // unknown key, bad value, missing file
inline constexpr int kExitDiverged = 3;       // a run left its bounds
inline constexpr int kExitUnexpected = 4;     // check: a claim's verdict is not the expected one
inline constexpr int kExitInterrupted = 130;  // SIGINT (128 + 2); SIGTERM gives 143

}  // namespace sliderlab::cli
