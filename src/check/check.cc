#include "check/check.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <thread>

#include "check/claim.h"
#include "check/sweep_summary.h"
#include "scenario/measure.h"
#include "sweep/grid.h"
#include "sweep/point_runner.h"
#include "sweep/sweep_error.h"
#include "util/interrupt.h"
#include "util/natural_order.h"

namespace sliderlab::check {

namespace fs = std::filesystem;

namespace {

// a file without cases runs the built-in defaults and the built-ins its claims name,
// in the built-in order
std::vector<scenario::Case> cases_to_run(const scenario::CaseSet& set,
                                         const std::vector<std::string>& named) {
  if (set.from_file) return set.cases;
  std::vector<scenario::Case> chosen;
  for (const scenario::Case& c : set.cases) {
    const auto is = [&](const std::string& n) { return n == c.name; };
    if (std::any_of(set.defaults.begin(), set.defaults.end(), is) ||
        std::any_of(named.begin(), named.end(), is))
      chosen.push_back(c);
  }
  return chosen;
}

// the case names a claim's expression uses
std::vector<std::string> cases_named(const std::vector<std::string>& names) {
  std::vector<std::string> cases;
  cases.reserve(names.size());
  for (const std::string& name : names) cases.push_back(name.substr(0, name.find('.')));
  return cases;
}

// a claim name's first word: the case, import or sweep it reads
std::string first_word(const std::string& name) {
  return name.substr(0, name.find('.'));
}

// the cases --cases picks, each checked: unknown or given twice is bad input
std::vector<scenario::Case> picked_cases(const scenario::CaseSet& set,
                                         const std::vector<std::string>& names,
                                         const std::string& source) {
  std::vector<scenario::Case> picked;
  for (const std::string& name : names) {
    const std::string shown = name.size() > 40 ? name.substr(0, 40) + "..." : name;
    const scenario::Case* c = set.find(name);
    if (!c)
      throw scenario::ScenarioError(source + ": --cases: unknown case '" + shown +
                                    "' (cases: " + set.names() + ")");
    if (std::any_of(picked.begin(), picked.end(),
                    [&](const scenario::Case& p) { return p.name == name; }))
      throw scenario::ScenarioError(source + ": --cases: '" + shown + "' is given twice");
    picked.push_back(*c);
  }
  return picked;
}

// an [import NAME] section's file, its cases read
struct ImportedFile {
  std::string name;
  fs::path path;
  scenario::CaseSet set;
  std::vector<std::string> case_names() const {
    std::vector<std::string> names;
    for (const scenario::Case& c : set.cases) names.push_back(c.name);
    return names;
  }
};

std::vector<ImportedFile> imported_files(const fs::path& scenario_file,
                                         const std::vector<scenario::ImportSection>& imports) {
  std::vector<ImportedFile> files;
  for (const scenario::ImportSection& i : imports) {
    const fs::path path = scenario_file.parent_path() / i.file;
    try {
      files.push_back({i.name, path, scenario::cases_of(path)});
    } catch (const scenario::ScenarioError& e) {
      throw scenario::ScenarioError(scenario_file.string() + ": import '" + i.name +
                                    "': file: " + e.what());
    }
  }
  return files;
}

// a [sweep NAME] section's grid parsed and bounded, each point's scenario loaded
PreparedSweep prepare_sweep(const fs::path& scenario_file, const scenario::SweepSection& s,
                            const scenario::LoadOptions& base) {
  const std::string where = scenario_file.string() + ": sweep '" + s.name + "'";
  PreparedSweep prepared{s, {}, {}, {}, {}, {}};
  const sweep::GridSource source = sweep::GridSource::in_file(where + ": grid");
  std::vector<sweep::Axis> axes;
  if (s.grid.size() > 2)
    throw scenario::ScenarioError(where, "grid",
                                  "one or two axes, not " + std::to_string(s.grid.size()));
  try {
    for (const std::string& word : s.grid)
      axes.push_back(sweep::parse_axis(word, kMaxCheckSweepPoints, source));
    const sweep::Grid grid(axes, false, source);
    if (grid.size() > kMaxCheckSweepPoints)
      throw scenario::ScenarioError(where, "grid",
                                    std::to_string(grid.size()) +
                                        " points; a [sweep] runs at most " +
                                        std::to_string(kMaxCheckSweepPoints));
    prepared.keys = grid.keys();
    for (const sweep::Axis& a : grid.axes()) prepared.axis_lengths.push_back(a.values.size());
    for (size_t i = 0; i < grid.size(); ++i) prepared.values.push_back(grid.point(i));
  } catch (const sweep::SweepInputError& e) {
    throw scenario::ScenarioError(e.what());
  }
  for (const auto& [key, value] : s.keys)
    if (std::find(prepared.keys.begin(), prepared.keys.end(), key) != prepared.keys.end())
      throw scenario::ScenarioError(where, key, "set and swept; drop one");
  for (const std::vector<std::string>& point : prepared.values) {
    scenario::LoadOptions load = base;
    load.overrides = s.keys;
    for (size_t a = 0; a < point.size(); ++a)
      load.overrides.emplace_back(prepared.keys[a], point[a]);
    load.overrides_source = where;
    load.overrides_hint = "drop the key from the command line";
    prepared.points.push_back(scenario::load(scenario_file, load));
  }
  return prepared;
}

// the points of a sweep on every core: each is computed from its index alone
size_t sweep_jobs() {
  return std::max(1u, std::thread::hardware_concurrency());
}

SweepResult run_sweep(const PreparedSweep& s, const CheckOptions& options) {
  SweepResult result{
      s.section.name, s.section.meaning, s.section.figure, s.keys, s.axis_lengths, s.values, {},
      s.metrics_read};
  result.metrics.resize(s.points.size());
  sweep::run_rows(
      0, s.points.size(), {.jobs = sweep_jobs()},
      [&](size_t row) {
        result.metrics[row] = scenario::measure(s.points[row]).metrics;
        return sweep::PointOutcome{};
      },
      [&](size_t, sweep::PointOutcome&&) {
        if (options.point_done) options.point_done();
      });
  return result;
}

// SWEEP.METRIC.STAT for every metric and statistic
std::map<std::string, double> sweep_values(const SweepResult& s,
                                           const std::vector<size_t>& axis_lengths) {
  std::map<std::string, std::vector<double>> per_metric;
  for (const report::Metrics& m : s.metrics)
    for (const auto& [metric, value] : metric_values(m)) per_metric[metric].push_back(value);
  std::map<std::string, double> values;
  for (const auto& [metric, points] : per_metric)
    for (const auto& [stat, value] : sweep_stats(axis_lengths, points))
      values[s.name + "." + metric + "." + stat] = value;
  return values;
}

}  // namespace

bool ScenarioCheck::as_expected() const {
  return std::all_of(claims.begin(), claims.end(),
                     [](const ClaimResult& c) { return c.as_expected(); });
}

PreparedCheck prepare_check(const fs::path& scenario_file, const CheckOptions& options) {
  const std::string text = scenario::read_scenario_text(scenario_file);
  const std::string source = scenario_file.string();
  const scenario::ScenarioSections sections = scenario::split_sections(text, source);
  const scenario::CaseSet set = scenario::cases_of_text(text, source);
  const std::vector<scenario::Case> picked = picked_cases(set, options.cases, source);
  const std::vector<ImportedFile> imports = imported_files(scenario_file, sections.imports);
  ClaimScope scope;
  for (const scenario::Case& c : set.cases) scope.cases.push_back(c.name);
  for (const ImportedFile& i : imports) scope.imports[i.name] = i.case_names();
  for (const scenario::SweepSection& s : sections.sweeps) scope.sweeps.push_back(s.name);
  PreparedCheck prepared{scenario_file, {}, {}, {}, 0};
  // every claim's names checked against what the file offers; with --cases, a claim
  // naming a case left out is skipped
  std::vector<std::vector<std::string>> names_of;
  for (const scenario::ClaimSection& claim : sections.claims) {
    const std::string where = source + ": claim '" + claim.name + "': expr";
    std::vector<std::string> names;
    try {
      names = claim_names(claim.expression);
    } catch (const std::invalid_argument& e) {
      throw scenario::ScenarioError(where + ": " + e.what());
    }
    if (const auto unknown = unknown_name(names, scope))
      throw scenario::ScenarioError(where + ": " + *unknown);
    const bool runs = std::all_of(names.begin(), names.end(), [&](const std::string& n) {
      const std::string first = first_word(n);
      const bool own =
          std::find(scope.cases.begin(), scope.cases.end(), first) != scope.cases.end();
      return !own || options.cases.empty() ||
             std::any_of(picked.begin(), picked.end(),
                         [&](const scenario::Case& c) { return c.name == first; });
    });
    if (!runs) {
      ++prepared.skipped_claims;
      continue;
    }
    prepared.claims.push_back(claim);
    names_of.push_back(names);
  }
  std::vector<std::string> named;  // first words, in first-use order
  for (const auto& names : names_of)
    for (const std::string& n : names) named.push_back(n.substr(0, n.rfind('.')));
  scenario::LoadOptions load;
  load.command_line = options.command_line;
  const std::vector<scenario::Case> own =
      options.cases.empty() ? cases_to_run(set, cases_named(named)) : picked;
  for (const scenario::Case& c : own)
    prepared.cases.push_back(
        {c.name, c, scenario::load(scenario_file, scenario::with_case(load, c)), scenario_file});
  for (const ImportedFile& i : imports)
    for (const scenario::Case& c : i.set.cases) {
      const std::string label = i.name + "." + c.name;
      if (std::find(named.begin(), named.end(), label) == named.end()) continue;
      prepared.cases.push_back(
          {label, c, scenario::load(i.path, scenario::with_case(load, c)), i.path});
    }
  for (const scenario::SweepSection& s : sections.sweeps) {
    std::vector<std::string> metrics;  // "SWEEP.METRIC" names read METRIC of the sweep
    for (const std::string& n : named)
      if (first_word(n) == s.name && n.size() > s.name.size() + 1) {
        const std::string metric = n.substr(s.name.size() + 1);
        if (std::find(metrics.begin(), metrics.end(), metric) == metrics.end())
          metrics.push_back(metric);
      }
    if (metrics.empty()) continue;
    prepared.sweeps.push_back(prepare_sweep(scenario_file, s, load));
    prepared.sweeps.back().metrics_read = std::move(metrics);
  }
  // designs and friction laws are checked before anything runs
  for (const PreparedCase& c : prepared.cases) scenario::build_simulation(c.scenario);
  for (const PreparedSweep& s : prepared.sweeps)
    for (const scenario::Scenario& point : s.points) scenario::build_simulation(point);
  return prepared;
}

ScenarioCheck run_check(const PreparedCheck& prepared, const CheckOptions& options) {
  ScenarioCheck result;
  result.path = prepared.path.string();
  result.skipped_claims = prepared.skipped_claims;
  if (!prepared.cases.empty()) {
    result.name = prepared.cases.front().scenario.name;
    result.description = prepared.cases.front().scenario.description;
  }
  std::map<std::string, double> values;
  for (const PreparedCase& c : prepared.cases) {
    util::throw_if_interrupted();
    const report::Metrics metrics =
        options.run_case ? options.run_case(c) : scenario::measure(c.scenario).metrics;
    result.case_names.push_back(c.label);
    result.cases.push_back({c.label, c.c.meaning, c.c.figure, metrics});
    for (const auto& [metric, value] : metric_values(metrics))
      values[c.label + "." + metric] = value;
  }
  for (const PreparedSweep& s : prepared.sweeps) {
    result.sweeps.push_back(run_sweep(s, options));
    for (const auto& [name, value] : sweep_values(result.sweeps.back(), s.axis_lengths))
      values[name] = value;
  }
  for (const scenario::ClaimSection& claim : prepared.claims) {
    ClaimValue value;
    try {
      value = evaluate_claim(claim.expression, values);
    } catch (const std::invalid_argument& e) {
      throw scenario::ScenarioError(result.path + ": claim '" + claim.name +
                                    "': expr: " + e.what());
    }
    result.claims.push_back({claim.name, claim.reference, claim.text, claim.expression,
                             claim.reason, claim.expect_holds, value.holds, value.margin});
  }
  return result;
}

std::vector<fs::path> scenario_files(const fs::path& file_or_folder) {
  std::error_code error;
  if (!fs::is_directory(file_or_folder, error)) return {file_or_folder};
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(file_or_folder))
    if (entry.path().extension() == ".ini" && entry.is_regular_file())
      files.push_back(entry.path());
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    return util::natural_less(a.filename().string(), b.filename().string());
  });
  if (files.empty())
    throw scenario::ScenarioError(file_or_folder.string() + ": no scenario (*.ini) files");
  return files;
}

}  // namespace sliderlab::check
