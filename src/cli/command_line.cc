#include "cli/command_line.h"

namespace sliderlab::cli {
namespace po = boost::program_options;

CommandLine parse_command_line(const std::vector<std::string>& args,
                               const po::options_description& options) {
  po::options_description positional_holder;
  positional_holder.add_options()("file", po::value<std::string>());
  po::options_description all;
  all.add(options).add(positional_holder);
  po::positional_options_description positional;
  positional.add("file", 1);
  const po::parsed_options parsed =
      po::command_line_parser(args)
          .options(all)
          .positional(positional)
          .style(po::command_line_style::default_style & ~po::command_line_style::allow_guessing)
          .allow_unregistered()
          .run();
  CommandLine line;
  po::store(parsed, line.options);
  po::notify(line.options);
  if (line.options.count("file")) line.file = line.options["file"].as<std::string>();
  // extra positional words go along too, so the scenario parser names them
  line.scenario_keys = po::collect_unrecognized(parsed.options, po::include_positional);
  return line;
}

}  // namespace sliderlab::cli
