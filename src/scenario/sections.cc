#include "scenario/sections.h"

#include <algorithm>
#include <boost/algorithm/string/classification.hpp>
#include <boost/algorithm/string/trim.hpp>
#include <cctype>
#include <set>
#include <sstream>

#include "scenario/keys.h"
#include "scenario/load.h"

namespace sliderlab::scenario {

namespace {

// spaces, tabs and a CR (a file saved on Windows) around a line or a value
std::string trimmed_line(const std::string& text) {
  return boost::algorithm::trim_copy_if(text, boost::algorithm::is_any_of(" \t\r"));
}

// a name that is a folder name and an expression variable alike
bool is_name(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name.front()))) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

bool is_scenario_key(const std::string& key) {
  const auto& b = bindings();
  return std::any_of(b.begin(), b.end(), [&](const Binding& x) { return x.key == key; }) ||
         friction_keys().count(key) > 0 || friction_aliases().count(key) > 0;
}

std::string key_list(const std::vector<SectionKey>& keys) {
  std::string list;
  for (const SectionKey& k : keys) list += (list.empty() ? "" : ", ") + k.key;
  return list;
}

enum class Kind { scenario, case_section, claim_section };

// the section being read: its kind, where it is reported, the keys it was given
struct Current {
  Kind kind = Kind::scenario;
  std::string label;  // "case 'NAME'"
  std::set<std::string> seen;
};

void add_case_key(CaseSection& c, const std::string& key, const std::string& value,
                  const std::string& where) {
  if (key == "meaning")
    c.meaning = value;
  else if (key == "figure")
    c.figure = value;
  else if (is_scenario_key(key))
    c.keys.emplace_back(key, value);
  else
    throw ScenarioError(where + ": " + unknown_key_message(key) + " (a case holds meaning, " +
                        "figure and scenario keys)");
}

void add_claim_key(ClaimSection& c, const std::string& key, const std::string& value,
                   const std::string& where) {
  if (key == "ref")
    c.reference = value;
  else if (key == "text")
    c.text = value;
  else if (key == "expr")
    c.expression = value;
  else if (key == "reason")
    c.reason = value;
  else if (key == "expect" && (value == "holds" || value == "does_not_hold"))
    c.expect_holds = value == "holds";
  else if (key == "expect")
    throw ScenarioError(where, key, "'" + value + "' is not holds or does_not_hold");
  else
    throw ScenarioError(where + ": unknown key '" + key + "' (a claim holds " +
                        key_list(claim_section_keys()) + ")");
}

// a claim is complete: it can be evaluated and says what to expect and why
void finish_claim(const ClaimSection& c, const std::set<std::string>& seen,
                  const std::string& where) {
  for (const char* key : {"expr", "expect", "ref"})
    if (!seen.count(key)) throw ScenarioError(where, key, "missing");
  if (!c.expect_holds && c.reason.empty())
    throw ScenarioError(where, "reason",
                        "missing: a claim expected not to hold says what is measured instead");
}

}  // namespace

const std::vector<SectionKey>& case_section_keys() {
  static const std::vector<SectionKey> keys = {
      {"meaning", "one line: what the case is"},
      {"figure", "the thesis figure the case reproduces"},
      {"SECTION.KEY", "any scenario key, set over the scenario for this case"},
  };
  return keys;
}

const std::vector<SectionKey>& claim_section_keys() {
  static const std::vector<SectionKey> keys = {
      {"ref", "the thesis section and figure"},
      {"text", "the claim in words"},
      {"expr", "an expression over CASE.METRIC, e.g. compensated.iae < uncompensated.iae"},
      {"expect", "holds | does_not_hold: the verdict this testbed measures"},
      {"reason", "what is measured instead (required with does_not_hold)"},
  };
  return keys;
}

ScenarioSections split_sections(const std::string& text, const std::string& source) {
  ScenarioSections out;
  Current current;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  const auto close = [&] {
    if (current.kind == Kind::claim_section)
      finish_claim(out.claims.back(), current.seen, source + ": " + current.label);
  };
  while (std::getline(lines, line)) {
    ++number;
    const std::string content = trimmed_line(line.substr(0, line.find('#')));
    const bool header = !content.empty() && content.front() == '[' && content.back() == ']';
    const std::string title = header ? trimmed_line(content.substr(1, content.size() - 2)) : "";
    const std::string word = title.substr(0, title.find_first_of(" \t"));
    if (header) {
      close();
      current = Current{};
      if (word == "case" || word == "claim") {
        const std::string name = trimmed_line(title.substr(word.size()));
        current.kind = word == "case" ? Kind::case_section : Kind::claim_section;
        current.label = word + " '" + name + "'";
        if (!is_name(name))
          throw ScenarioError(source + ":" + std::to_string(number) + ": " + current.label +
                              ": a " + word + " name is a word of letters, digits and '_'");
        const auto same = [&](const auto& s) { return s.name == name; };
        if (word == "case" ? std::any_of(out.cases.begin(), out.cases.end(), same)
                           : std::any_of(out.claims.begin(), out.claims.end(), same))
          throw ScenarioError(source + ": " + current.label + ": defined twice");
        if (word == "case")
          out.cases.push_back({name, {}, {}, {}});
        else
          out.claims.push_back({name, {}, {}, {}, true, {}});
      }
    }
    if (current.kind == Kind::scenario) {
      out.scenario_text += line + "\n";
      continue;
    }
    out.scenario_text += "\n";  // the scenario parser sees the same line numbers
    if (content.empty() || header) continue;
    const std::string where = source + ": " + current.label;
    const auto equals = content.find('=');
    if (equals == std::string::npos)
      throw ScenarioError(source + ":" + std::to_string(number) + ": " + current.label +
                          ": expected key = value, not '" + content + "'");
    const std::string key = trimmed_line(content.substr(0, equals));
    const std::string value = trimmed_line(content.substr(equals + 1));
    if (!current.seen.insert(key).second) throw ScenarioError(where, key, "given more than once");
    if (current.kind == Kind::case_section)
      add_case_key(out.cases.back(), key, value, where);
    else
      add_claim_key(out.claims.back(), key, value, where);
  }
  close();
  return out;
}

}  // namespace sliderlab::scenario
