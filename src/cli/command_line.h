// `sliderlab COMMAND [FILE] [options] [--section.key=value ...]`: the command's own
// options (no guessing of abbreviations), one positional file, and every other word kept
// for the scenario parser, which rejects what it does not know.
#pragma once

#include <boost/program_options.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sliderlab::cli {

// A command line that cannot be used as given: exit 2 with this one-line message.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CommandLine {
  boost::program_options::variables_map options;
  std::optional<std::string> file;
  std::vector<std::string> scenario_keys;
};

// Throws boost::program_options::error for a malformed value of the command's options.
CommandLine parse_command_line(const std::vector<std::string>& args,
                               const boost::program_options::options_description& options);

}  // namespace sliderlab::cli
