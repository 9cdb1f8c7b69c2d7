// Runs a program found on PATH with an argument vector (never a shell), optionally
// feeding it text on standard input.
#pragma once

#include <string>
#include <vector>

namespace sliderlab::report {

bool program_on_path(const std::string& name);
// Returns the exit status (127 when it could not start); stdout and stderr are discarded
// unless keep_output, in which case they pass through.
int run_program(const std::vector<std::string>& argv, const std::string& stdin_text,
                bool keep_output = false);

}  // namespace sliderlab::report
