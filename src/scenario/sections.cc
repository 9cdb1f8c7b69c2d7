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

enum class Kind { scenario, case_section, claim_section, import_section, sweep_section };

// the section words and their kinds
Kind kind_of(const std::string& word) {
  if (word == "case") return Kind::case_section;
  if (word == "claim") return Kind::claim_section;
  if (word == "import") return Kind::import_section;
  if (word == "sweep") return Kind::sweep_section;
  return Kind::scenario;
}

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

void add_import_key(ImportSection& i, const std::string& key, const std::string& value,
                    const std::string& where) {
  if (key != "file")
    throw ScenarioError(where + ": unknown key '" + key + "' (an import holds file)");
  if (value.empty()) throw ScenarioError(where, key, "empty: name a scenario file");
  i.file = value;
}

void add_sweep_key(SweepSection& s, const std::string& key, const std::string& value,
                   const std::string& where) {
  if (key == "meaning")
    s.meaning = value;
  else if (key == "figure")
    s.figure = value;
  else if (key == "grid")
    s.grid.push_back(value);
  else if (is_scenario_key(key))
    s.keys.emplace_back(key, value);
  else
    throw ScenarioError(where + ": " + unknown_key_message(key) + " (a sweep holds meaning, " +
                        "figure, grid and scenario keys)");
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

// the kind of section ("case", "import", "sweep") that already holds the name, or ""
std::string holder_of(const ScenarioSections& out, const std::string& name) {
  const auto same = [&](const auto& s) { return s.name == name; };
  if (std::any_of(out.cases.begin(), out.cases.end(), same)) return "case";
  if (std::any_of(out.imports.begin(), out.imports.end(), same)) return "import";
  if (std::any_of(out.sweeps.begin(), out.sweeps.end(), same)) return "sweep";
  return "";
}

// a `[WORD NAME]` header: the name checked, the section started
void open_section(ScenarioSections& out, const std::string& word, const std::string& title,
                  Current& current, const std::string& source, int number) {
  const std::string name = trimmed_line(title.substr(word.size()));
  current.label = word + " '" + name + "'";
  if (!is_name(name))
    throw ScenarioError(source + ":" + std::to_string(number) + ": " + current.label + ": a " +
                        word + " name is a word of letters, digits and '_'");
  const auto same = [&](const auto& s) { return s.name == name; };
  const std::string holder =
      current.kind == Kind::claim_section
          ? (std::any_of(out.claims.begin(), out.claims.end(), same) ? word : "")
          : holder_of(out, name);
  if (holder == word) throw ScenarioError(source + ": " + current.label + ": defined twice");
  if (!holder.empty())
    throw ScenarioError(source + ": " + current.label + ": a " + holder +
                        " has that name (cases, imports and sweeps share their names)");
  if (current.kind == Kind::case_section)
    out.cases.push_back({name, {}, {}, {}});
  else if (current.kind == Kind::claim_section)
    out.claims.push_back({name, {}, {}, {}, true, {}});
  else if (current.kind == Kind::import_section)
    out.imports.push_back({name, {}});
  else
    out.sweeps.push_back({name, {}, {}, {}, {}});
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

const std::vector<SectionKey>& import_section_keys() {
  static const std::vector<SectionKey> keys = {
      {"file", "another scenario file (relative to this one): claims read NAME.CASE.METRIC"},
  };
  return keys;
}

const std::vector<SectionKey>& sweep_section_keys() {
  static const std::vector<SectionKey> keys = {
      {"meaning", "one line: what the sweep is"},
      {"figure", "the thesis figure the sweep reproduces"},
      {"grid", "an axis as `sweep --grid` takes it, once or twice: observer.k=1:20:5"},
      {"SECTION.KEY", "any scenario key, set under every point"},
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
    const std::string where = source + ": " + current.label;
    if (current.kind == Kind::claim_section) finish_claim(out.claims.back(), current.seen, where);
    if (current.kind == Kind::import_section && out.imports.back().file.empty())
      throw ScenarioError(where, "file", "missing");
    if (current.kind == Kind::sweep_section && out.sweeps.back().grid.empty())
      throw ScenarioError(where, "grid", "missing");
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
      current.kind = kind_of(word);
      if (current.kind != Kind::scenario) open_section(out, word, title, current, source, number);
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
    const bool repeatable = current.kind == Kind::sweep_section && key == "grid";
    if (!current.seen.insert(key).second && !repeatable)
      throw ScenarioError(where, key, "given more than once");
    if (current.kind == Kind::case_section)
      add_case_key(out.cases.back(), key, value, where);
    else if (current.kind == Kind::claim_section)
      add_claim_key(out.claims.back(), key, value, where);
    else if (current.kind == Kind::import_section)
      add_import_key(out.imports.back(), key, value, where);
    else
      add_sweep_key(out.sweeps.back(), key, value, where);
  }
  close();
  return out;
}

}  // namespace sliderlab::scenario
