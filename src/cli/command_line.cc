#include "cli/command_line.h"

#include <algorithm>

namespace sliderlab::cli {
namespace po = boost::program_options;

namespace {

// "--observer.k 10": the value belongs after an '='
std::string stray_word_message(const std::vector<std::string>& args, const std::string& word) {
  const auto at = std::find(args.begin(), args.end(), word);
  const std::string before = at == args.begin() || at == args.end() ? "" : *(at - 1);
  const bool after_key = before.rfind("--", 0) == 0 && before.find('=') == std::string::npos;
  return "command line: unexpected argument '" + word + "'" +
         (after_key ? " after " + before + ": write " + before + "=" + word
                    : ": write a scenario key as --section.key=value");
}

// "--ou": an option of this command written short (options are never guessed), a
// misspelt one, or a scenario key without its section
void reject_unknown_options(const std::vector<std::string>& words,
                            const po::options_description& options) {
  for (const std::string& word : words) {
    if (word.size() < 2 || word[0] != '-') continue;
    const std::string name = word.substr(0, word.find('='));
    const std::string bare = name.substr(name.find_first_not_of('-'));
    if (name.rfind("--", 0) == 0 && bare.find('.') != std::string::npos) continue;  // a key
    std::string matches;
    for (const auto& option : options.options()) {
      const std::string& full = option->long_name();
      if (!bare.empty() && full.rfind(bare, 0) == 0)
        matches += (matches.empty() ? "" : " or ") + ("--" + full);
    }
    const std::string shown = name.size() > 40 ? name.substr(0, 40) + "..." : name;
    throw UsageError("command line: unknown option '" + shown + "'" +
                     (matches.empty() ? " (see --help; a scenario key is --section.key=value)"
                                      : ": options are written in full, e.g. " + matches));
  }
}

}  // namespace

CommandLine parse_command_line(const std::vector<std::string>& args,
                               const po::options_description& options, Positionals positionals) {
  const bool files_only = positionals == Positionals::files_only;
  po::options_description positional_holder;
  positional_holder.add_options()("file", po::value<std::vector<std::string>>());
  po::options_description all;
  all.add(options).add(positional_holder);
  po::positional_options_description positional;
  positional.add("file", -1);
  po::command_line_parser parser(args);
  parser.options(all)
      .positional(positional)
      .style(po::command_line_style::default_style & ~po::command_line_style::allow_guessing);
  parser.allow_unregistered();
  const po::parsed_options parsed = parser.run();
  const std::vector<std::string> unregistered =
      po::collect_unrecognized(parsed.options, po::exclude_positional);
  reject_unknown_options(unregistered, options);
  if (files_only && !unregistered.empty())
    throw UsageError("command line: unexpected argument '" + unregistered.front() +
                     "' (this command takes folders and its options only)");
  CommandLine line;
  po::store(parsed, line.options);
  po::notify(line.options);
  if (line.options.count("file")) line.files = line.options["file"].as<std::vector<std::string>>();
  if (!line.files.empty()) line.file = line.files.front();
  if (files_only) return line;
  if (line.files.size() > 1) throw UsageError(stray_word_message(args, line.files[1]));
  line.scenario_keys = unregistered;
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

bool wants_markdown_table(const std::string& command, const std::vector<std::string>& args) {
  const bool markdown = !args.empty() && args[0] == "--markdown";
  if (args.size() > 1 || (!args.empty() && !markdown && args[0] != "--help" && args[0] != "-h"))
    throw UsageError("unexpected argument '" + args.back() + "' (" + command +
                     " takes --markdown or nothing)");
  return markdown;
}

}  // namespace sliderlab::cli
