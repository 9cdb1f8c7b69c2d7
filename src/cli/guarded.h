// The one entry every command runs through: whatever escapes a command becomes one line
// on stderr and an exit code, so no exception ever aborts the program.
//
//   args → [command] → its exit code
//                    ↘ UsageError, ScenarioError, a malformed option value
//                        → "sliderlab COMMAND: message", exit 2 (bad input)
//                    ↘ std::bad_alloc → "sliderlab COMMAND: out of memory", exit 1
//                    ↘ any other exception → "sliderlab COMMAND: message", exit 1
//
// Commands throw rather than print and return, so the wording and the codes live here.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "cli/exit_codes.h"

namespace sliderlab::cli {

using CommandMain = std::function<int(const std::vector<std::string>&)>;

// Runs command_main(args) for the command named `command`; returns its exit code, or the
// code of the exception that escaped it after printing that exception's one line.
int run_guarded(std::string_view command, const CommandMain& command_main,
                const std::vector<std::string>& args);

// The one-line form of an exception's message: a leading "COMMAND: " already naming the
// command is dropped, line breaks become spaces, other control characters '?', and a
// word over 80 characters is cut to its start and its length.
std::string one_line(std::string_view command, std::string_view message);

// code, once everything printed has reached standard output; else (a full disk, a closed
// pipe) a one-line error and exit 1.
int checked_stdout(std::string_view command, int code);

}  // namespace sliderlab::cli
