#include "scenario/cases.h"

#include "scenario/sections.h"

namespace sliderlab::scenario {

const std::vector<Case>& known_cases() {
  static const std::vector<Case> cases = {
      {"no_friction",
       "friction off, observer off",
       {{"friction.model", "none"}, {"observer.enabled", "false"}}},
      {"uncompensated", "friction on, observer off", {{"observer.enabled", "false"}}},
      {"compensated", "friction on, observer on", {{"observer.enabled", "true"}}},
      {"compensated_actuator",
       "observer on, F_hat applied after the delay",
       {{"observer.enabled", "true"}, {"observer.compensation", "actuator"}}},
      {"unmodified_observer",
       "observer on, integrating u(t) instead of u(t - Td)",
       {{"observer.enabled", "true"}, {"observer.input", "undelayed"}}},
  };
  return cases;
}

const std::vector<std::string>& default_case_names() {
  static const std::vector<std::string> names = {"no_friction", "uncompensated", "compensated"};
  return names;
}

const Case* find_case(std::string_view name) {
  for (const Case& c : known_cases())
    if (c.name == name) return &c;
  return nullptr;
}

const Case* CaseSet::find(std::string_view name) const {
  for (const Case& c : cases)
    if (c.name == name) return &c;
  return nullptr;
}

std::string CaseSet::names() const {
  std::string text;
  for (const Case& c : cases) text += (text.empty() ? "" : ", ") + c.name;
  return text;
}

CaseSet cases_of_text(const std::string& text, const std::string& source) {
  const ScenarioSections sections = split_sections(text, source);
  if (sections.cases.empty()) return {known_cases(), default_case_names(), false};
  CaseSet set;
  set.from_file = true;
  for (const CaseSection& c : sections.cases) {
    set.cases.push_back({c.name, c.meaning, c.keys, c.figure, source});
    set.defaults.push_back(c.name);
  }
  return set;
}

CaseSet cases_of(const std::filesystem::path& scenario_file) {
  return cases_of_text(read_scenario_text(scenario_file), scenario_file.string());
}

LoadOptions with_case(LoadOptions base, const Case& c) {
  base.overrides = c.keys;
  base.overrides_source = (c.file.empty() ? "" : c.file + ": ") + "case '" + c.name + "'";
  base.overrides_hint = "drop the key or pick cases with --cases";
  return base;
}

}  // namespace sliderlab::scenario
