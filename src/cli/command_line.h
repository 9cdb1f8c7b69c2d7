// `sliderlab COMMAND [FILE] [options] [--section.key=value ...]`: the command's own
// options (no guessing of abbreviations), one positional file, and every other word kept
// for the scenario parser, which rejects what it does not know. A command that reads
// only files (render) takes any number of them and no other words.
#pragma once

#include <boost/program_options.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/input_error.h"

namespace sliderlab::cli {

// A command line that cannot be used as given: exit 2 with this one-line message. The
// application layer's input error, so what it blames reaches the user the same way.
using UsageError = app::InputError;

// What the words besides the command's options are.
enum class Positionals {
  file_and_scenario_keys,  // one FILE; every other word goes to the scenario parser
  files_only,              // FILE...; any other word is an error
};

struct CommandLine {
  boost::program_options::variables_map options;
  std::optional<std::string> file;  // the first FILE
  std::vector<std::string> files;   // every FILE (files_only)
  std::vector<std::string> scenario_keys;
};

// Throws boost::program_options::error for a malformed value of the command's options
// (and, with files_only, for an unknown option); UsageError for a second FILE, the usual
// slip of a scenario key written "--key value" instead of "--key=value".
CommandLine parse_command_line(const std::vector<std::string>& args,
                               const boost::program_options::options_description& options,
                               Positionals positionals = Positionals::file_and_scenario_keys);

// "a,b,,c" → {"a", "b", "", "c"}: the values of a list option, empty ones kept.
std::vector<std::string> split_list(const std::string& list, char separator = ',');

// The arguments of a command that prints a reference table (keys, metrics): nothing or
// --help (the table is its own description) for text, --markdown for the docs' page.
// Returns whether Markdown was asked; throws UsageError naming anything else.
bool wants_markdown_table(const std::string& command, const std::vector<std::string>& args);

}  // namespace sliderlab::cli
