#include "check/check.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <stdexcept>

#include "check/claim.h"
#include "sweep/point_measure.h"
#include "util/interrupt.h"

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

// "4_2_pp" before "4_10_fixed": runs of digits compare as numbers, so sections keep the
// thesis' order
bool natural_less(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) &&
        std::isdigit(static_cast<unsigned char>(b[j]))) {
      size_t i_end = i, j_end = j;
      while (i_end < a.size() && std::isdigit(static_cast<unsigned char>(a[i_end]))) ++i_end;
      while (j_end < b.size() && std::isdigit(static_cast<unsigned char>(b[j_end]))) ++j_end;
      const std::string x = a.substr(i, i_end - i), y = b.substr(j, j_end - j);
      if (x.size() != y.size()) return x.size() < y.size();
      if (x != y) return x < y;
      i = i_end, j = j_end;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i, ++j;
    }
  }
  return a.size() - i < b.size() - j;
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
  PreparedCheck prepared{scenario_file, {}, {}, sections.claims};
  // every claim's names, checked against every case the file offers
  std::vector<std::string> offered, named;
  for (const scenario::Case& c : set.cases) offered.push_back(c.name);
  for (const scenario::ClaimSection& claim : sections.claims) {
    const std::string where = source + ": claim '" + claim.name + "': expr";
    std::vector<std::string> names;
    try {
      names = claim_names(claim.expression);
    } catch (const std::invalid_argument& e) {
      throw scenario::ScenarioError(where + ": " + e.what());
    }
    if (const auto unknown = unknown_name(names, offered))
      throw scenario::ScenarioError(where + ": " + *unknown + " (cases: " + set.names() + ")");
    for (const std::string& c : cases_named(names)) named.push_back(c);
  }
  scenario::LoadOptions load;
  load.command_line = options.command_line;
  for (const scenario::Case& c : cases_to_run(set, named)) {
    prepared.scenarios.push_back(scenario::load(scenario_file, scenario::with_case(load, c)));
    prepared.cases.push_back(c);
  }
  // designs and friction laws are checked before anything runs
  for (const scenario::Scenario& s : prepared.scenarios) scenario::build_simulation(s);
  return prepared;
}

ScenarioCheck run_check(const PreparedCheck& prepared, const CheckOptions& options) {
  ScenarioCheck result;
  result.path = prepared.path.string();
  if (!prepared.scenarios.empty()) {
    result.name = prepared.scenarios.front().name;
    result.description = prepared.scenarios.front().description;
  }
  std::map<std::string, std::map<std::string, double>> values;
  for (size_t i = 0; i < prepared.cases.size(); ++i) {
    util::throw_if_interrupted();
    const scenario::Case& c = prepared.cases[i];
    const scenario::Scenario& s = prepared.scenarios[i];
    const report::Metrics metrics =
        options.run_case ? options.run_case(c.name, s) : sweep::measure_point(s);
    result.case_names.push_back(c.name);
    result.cases.push_back({c.name, c.meaning, c.figure, metrics});
    values[c.name] = metric_values(metrics);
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
    return natural_less(a.filename().string(), b.filename().string());
  });
  if (files.empty())
    throw scenario::ScenarioError(file_or_folder.string() + ": no scenario (*.ini) files");
  return files;
}

}  // namespace sliderlab::check
