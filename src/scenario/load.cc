#include "scenario/load.h"

#include <algorithm>
#include <boost/program_options.hpp>
#include <cctype>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "scenario/keys.h"
#include "scenario/sections.h"
#include "scenario/sources.h"
#include "scenario/validate.h"

namespace sliderlab::scenario {
namespace po = boost::program_options;

namespace {

// one instance for the program: parsed options keep a pointer to it
const po::options_description& description() {
  static const po::options_description d = [] {
    po::options_description all;
    for (const Binding& b : bindings()) all.add_options()(b.key.c_str(), po::value<std::string>());
    for (const auto& [key, spec] : friction_keys())
      all.add_options()(key.c_str(), po::value<std::string>());
    for (const auto& [alias, key] : friction_aliases())
      all.add_options()(alias.c_str(), po::value<std::string>());
    return all;
  }();
  return d;
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// the lowercase words of a text, split at anything not a letter or digit
std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out(1);
  for (const char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      out.back() += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.back().empty())
      out.emplace_back();
  }
  if (out.back().empty()) out.pop_back();
  return out;
}

// a key's meaning without the lists `keys` adds (choices, the models using it): the
// friction registry's own words, or the text before a list of choices
std::string gist(const KeyInfo& info) {
  const auto spec = friction_keys().find(info.key);
  if (spec != friction_keys().end()) return spec->second.meaning;
  return info.meaning.substr(0, std::min(info.meaning.find(':'), info.meaning.size()));
}

// keys of the same section whose meaning holds a word of the unknown name ("observer.gain":
// observer.k, "observer gain k"), most words first
std::vector<KeyInfo> keys_meaning(const std::string& key) {
  const std::string section = key.substr(0, key.find('.'));
  std::vector<std::string> sought;
  for (const std::string& w : words(key.substr(key.find('.') + 1)))
    if (w.size() >= 3) sought.push_back(w);
  std::vector<std::pair<size_t, KeyInfo>> scored;
  for (const KeyInfo& info : all_keys()) {
    if (info.key.substr(0, info.key.find('.')) != section) continue;
    const std::vector<std::string> meaning = words(gist(info));
    const auto hits = static_cast<size_t>(std::count_if(sought.begin(), sought.end(), [&](auto& w) {
      return std::find(meaning.begin(), meaning.end(), w) != meaning.end();
    }));
    if (hits > 0) scored.emplace_back(hits, info);
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<KeyInfo> found;
  found.reserve(scored.size());
  for (const auto& [hits, info] : scored) found.push_back(info);
  return found;
}

}  // namespace

// A near spelling (at most two edits) wins; else keys whose meaning names the word; else a
// spelling three edits away.
std::string unknown_key_message(std::string key) {
  while (!key.empty() && key.front() == '-') key.erase(key.begin());
  key = key.substr(0, key.find('='));
  std::string best;
  size_t best_distance = 4;
  for (const auto& info : all_keys()) {
    const size_t distance = edit_distance(key, info.key);
    if (distance < best_distance) best_distance = distance, best = info.key;
  }
  const std::string unknown = "unknown key '" + key + "'";
  const std::vector<KeyInfo> by_meaning =
      best_distance <= 2 ? std::vector<KeyInfo>{} : keys_meaning(key);
  if (by_meaning.empty()) return unknown + (best.empty() ? "" : " (did you mean '" + best + "'?)");
  constexpr size_t kMaxSuggestions = 3;
  std::string suggestions;
  for (size_t i = 0; i < std::min(by_meaning.size(), kMaxSuggestions); ++i)
    suggestions += std::string(i == 0 ? "" : " or ") + "'" + by_meaning[i].key + "' (" +
                   gist(by_meaning[i]) + ")";
  return unknown + " (did you mean " + suggestions + "?)";
}

namespace {

// an error quoting a binary file stays one readable line
std::string printable(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) == 0x7f) c = '?';
  return text;
}

// parses one source, remembering which keys it gave
po::parsed_options parse_source(const std::string& source, std::istream* file,
                                const std::vector<std::string>* args, Sources& sources) {
  const po::options_description& d = description();
  try {
    po::parsed_options parsed = file ? po::parse_config_file(*file, d, false)
                                     : po::command_line_parser(*args)
                                           .options(d)
                                           .style(po::command_line_style::default_style &
                                                  ~po::command_line_style::allow_guessing)
                                           .run();
    std::map<std::string, std::string> seen;  // key -> the name it was given by
    for (auto& option : parsed.options) {
      if (!option.position_key && option.string_key.empty()) continue;
      if (option.position_key >= 0)
        throw ScenarioError(source + ": unexpected argument '" +
                            (option.value.empty() ? "" : option.value.front()) +
                            "': write a key as --section.key=value");
      // a literature name is its key from here on
      const std::string as_given = option.string_key;
      if (const auto alias = friction_aliases().find(as_given); alias != friction_aliases().end())
        option.string_key = alias->second;
      const auto [first, fresh] = seen.emplace(option.string_key, as_given);
      if (!fresh) {
        const std::string& other = first->second != option.string_key ? first->second : as_given;
        throw ScenarioError(source, option.string_key,
                            other == option.string_key
                                ? "given more than once"
                                : "given more than once (" + other + " is another name for it)");
      }
      sources.note(option.string_key, source);
    }
    return parsed;
  } catch (const po::unknown_option& e) {
    throw ScenarioError(source + ": " + unknown_key_message(e.get_option_name()));
  } catch (const po::error& e) {
    throw ScenarioError(source + ": " + printable(e.what()));
  }
}

// no scenario comes near this; /dev/zero or a huge log given by mistake must not be read
constexpr std::uintmax_t kMaxFileBytes = 4 << 20;

// opens a file to parse; a folder opens as an empty stream, so it is refused by name, and
// a device or pipe could be endless, so only a regular file of a bounded size is read
std::ifstream open_file(const std::filesystem::path& path, const std::string& what) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (std::filesystem::is_directory(status))
    throw ScenarioError(printable(path.string()) + ": is a folder, not a " + what + " file");
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw ScenarioError(printable(path.string()) + ": is not a regular file, not a " + what +
                        " file");
  if (std::filesystem::exists(status) && std::filesystem::file_size(path, error) > kMaxFileBytes)
    throw ScenarioError(printable(path.string()) + ": larger than 4 MiB, not a " + what + " file");
  std::ifstream in(path);
  if (!in) throw ScenarioError(printable(path.string()) + ": cannot open " + what + " file");
  return in;
}

po::parsed_options parse_file(const std::filesystem::path& path, const std::string& what,
                              Sources& sources) {
  std::ifstream in = open_file(path, what);
  return parse_source(path.string(), &in, nullptr, sources);
}

std::vector<std::string> overrides_as_args(const LoadOptions& options) {
  std::vector<std::string> args;
  for (const auto& [key, value] : options.overrides) args.push_back("--" + key + "=" + value);
  return args;
}

// the mechanics a rig file may describe: the body, its friction and compliance
bool rig_section(const std::string& key) {
  const std::string head = key.substr(0, key.find('.'));
  for (const char* section : {"plant", "friction", "spring", "anchor", "load", "load_friction"})
    if (head == section) return true;
  return false;
}

// the rig file a scenario names: its keys join the sources below the scenario's
void load_rig(Scenario& s, po::variables_map& vm, const std::string& scenario_source,
              const std::filesystem::path& scenario_path, Sources& sources) {
  const std::string rig = vm["scenario.rig"].as<std::string>();
  const bool from_file = sources.of("scenario.rig") == scenario_source;
  const std::filesystem::path base = from_file ? scenario_path.parent_path() : "";
  s.rig_file = base / rig;
  std::error_code error;
  if (!std::filesystem::exists(s.rig_file, error)) {
    const std::string relative_to =
        from_file ? "the scenario file " + scenario_path.string() : "the current folder";
    throw ScenarioError(
        sources.of("scenario.rig"), "scenario.rig",
        "cannot open rig file '" + rig + "' (looked for " +
            std::filesystem::absolute(s.rig_file, error).lexically_normal().string() +
            ", relative to " + relative_to + ")");
  }
  Sources rig_sources;
  const auto parsed = parse_file(s.rig_file, "rig", rig_sources);
  for (const auto& option : parsed.options) {
    const std::string& key = option.string_key;
    if (!rig_section(key))
      throw ScenarioError(s.rig_file.string(), key,
                          "a rig file sets only [plant], [friction], [spring], [anchor], [load] "
                          "and [load_friction] keys");
    sources.note(key, s.rig_file.string());
  }
  po::store(parsed, vm);
}

// A rig's parameters for its own model stay unused when a stronger source switches the
// model; given alongside the switch, or above it, they are a mistake.
void drop_switched_away_parameters(Scenario& s, const FrictionSection& section,
                                   const Sources& sources) {
  const friction::ModelInfo& model = *friction::find_model(s.*section.model);
  auto& parameters = s.*section.parameters;
  for (auto it = parameters.begin(); it != parameters.end();) {
    const std::string key = section.name + "." + it->first;
    const bool used = std::any_of(model.parameters.begin(), model.parameters.end(),
                                  [&](const auto& p) { return p.key == it->first; });
    if (used) {
      ++it;
      continue;
    }
    sources.require(sources.rank(key) > sources.rank(section.name + ".model"), key,
                    "not a parameter of model '" + model.name + "'");
    it = parameters.erase(it);
  }
}

// the same value, read by the key's codec ("on" and "true" agree); text for friction keys
bool same_value(const std::string& key, const std::string& a, const std::string& b) {
  if (a == b) return true;
  for (const Binding& binding : bindings()) {
    if (binding.key != key || !binding.assign) continue;
    Scenario x, y;
    try {
      binding.assign(x, a, Sources());
      binding.assign(y, b, Sources());
    } catch (const ScenarioError&) {
      return false;
    }
    return binding.show(x) == binding.show(y);
  }
  return false;
}

// an override (a compare case, a sweep point) setting a key the command line gave otherwise
void refuse_clashes(const LoadOptions& options, const po::parsed_options& command_line) {
  for (const auto& option : command_line.options) {
    if (option.value.empty()) continue;
    for (const auto& [key, value] : options.overrides)
      if (key == option.string_key && !same_value(key, value, option.value.front()))
        throw ScenarioError(
            "command line", key,
            options.overrides_source + " sets it to " + value + "; " + options.overrides_hint);
  }
}

Scenario load_sources(const std::string* scenario_text, const std::string& scenario_source,
                      const std::filesystem::path& scenario_path, const LoadOptions& options) {
  Sources sources;
  po::variables_map vm;
  const auto overrides = overrides_as_args(options);
  po::store(parse_source(options.overrides_source, nullptr, &overrides, sources), vm);
  const po::parsed_options command_line =
      parse_source("command line", nullptr, &options.command_line, sources);
  refuse_clashes(options, command_line);
  po::store(command_line, vm);
  if (scenario_text) {
    // the file's own keys, without its [case] and [claim] sections (sections.h)
    std::istringstream scenario_stream(
        split_sections(*scenario_text, scenario_source).scenario_text);
    po::store(parse_source(scenario_source, &scenario_stream, nullptr, sources), vm);
  }

  Scenario s;
  s.file = scenario_path;
  if (vm.count("scenario.rig")) load_rig(s, vm, scenario_source, scenario_path, sources);

  const auto& friction = friction_keys();
  for (const auto& [key, value] : vm) {
    const std::string& text_value = value.as<std::string>();
    if (friction.count(key)) {
      (s.*friction_section_of(key)->parameters)[key.substr(key.find('.') + 1)] = text_value;
      continue;
    }
    for (const Binding& b : bindings())
      if (b.key == key && b.assign) b.assign(s, text_value, sources);
  }
  for (const FrictionSection& section : friction_sections())
    drop_switched_away_parameters(s, section, sources);
  s.designed_loops = std::make_shared<const std::vector<DesignedLoop>>(validate(s, sources));
  s.resolved_ini = resolved_ini(s);
  s.given = sources.all();
  return s;
}

}  // namespace

std::string read_scenario_text(const std::filesystem::path& file) {
  std::ifstream in = open_file(file, "scenario");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(printable(file.string()) + ": cannot read scenario file");
  return text.str();
}

Scenario load(const std::filesystem::path& file, const LoadOptions& options) {
  const std::string text = read_scenario_text(file);
  return load_sources(&text, file.string(), file, options);
}

Scenario load_text(const std::string& ini, const std::string& source_name,
                   const LoadOptions& options) {
  return load_sources(&ini, source_name, std::filesystem::path(source_name), options);
}

}  // namespace sliderlab::scenario
