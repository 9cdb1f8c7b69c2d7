#include "cli/command_line.h"

namespace sliderlab::cli {
namespace po = boost::program_options;

CommandLine parse_command_line(const std::vector<std::string>& args,
                               const po::options_description& options, Positionals positionals) {
  const bool files_only = positionals == Positionals::files_only;
  po::options_description positional_holder;
  if (files_only)
    positional_holder.add_options()("file", po::value<std::vector<std::string>>());
  else
    positional_holder.add_options()("file", po::value<std::string>());
  po::options_description all;
  all.add(options).add(positional_holder);
  po::positional_options_description positional;
  positional.add("file", files_only ? -1 : 1);
  po::command_line_parser parser(args);
  parser.options(all)
      .positional(positional)
      .style(po::command_line_style::default_style & ~po::command_line_style::allow_guessing);
  if (!files_only) parser.allow_unregistered();
  const po::parsed_options parsed = parser.run();
  CommandLine line;
  po::store(parsed, line.options);
  po::notify(line.options);
  if (files_only && line.options.count("file"))
    line.files = line.options["file"].as<std::vector<std::string>>();
  else if (line.options.count("file"))
    line.files = {line.options["file"].as<std::string>()};
  if (!line.files.empty()) line.file = line.files.front();
  // extra positional words go along too, so the scenario parser names them
  if (!files_only)
    line.scenario_keys = po::collect_unrecognized(parsed.options, po::include_positional);
  return line;
}

std::vector<std::string> split_list(const std::string& list, char separator) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t at = list.find(separator, start);
    parts.push_back(list.substr(start, at - start));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

}  // namespace sliderlab::cli
