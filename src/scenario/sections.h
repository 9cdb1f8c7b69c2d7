// A scenario file's named sections, split from the scenario's own keys: `[case NAME]`
// (keys set over the scenario), `[claim NAME]` (a thesis claim about the cases),
// `[import NAME]` (the cases of another scenario file, for claims across experiments) and
// `[sweep NAME]` (a small grid over the scenario whose points a claim reads as a whole).
//
//   file text → [split at the section headers] → the scenario's text (every other line,
//     section lines blanked) for the key parser; cases, claims, imports and sweeps, in
//     file order, each with its keys
//
// The split is here, before Boost.Program_options, because a case sets keys of other
// sections (`observer.enabled = false` inside `[case uncompensated]`), which an INI
// section cannot hold. A case or claim line that is not `key = value`, a key a case or
// claim cannot hold, a name given twice (cases, imports and sweeps share one set of names,
// the first word of a claim's names), is a one-line error naming the file, the section and
// the key.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace sliderlab::scenario {

struct CaseSection {
  std::string name;     // a word: letters, digits, '_', not starting with a digit
  std::string meaning;  // one line (`meaning = ...`)
  std::string figure;   // the thesis figure it reproduces (`figure = Fig. 4.1`)
  std::vector<std::pair<std::string, std::string>> keys;  // scenario key, value, file order
};

struct ClaimSection {
  std::string name;
  std::string reference;     // `ref`: thesis section and figure, "4.1, Fig. 4.1"
  std::string text;          // the claim in words
  std::string expression;    // `expr`: over case.metric names
  bool expect_holds = true;  // `expect = holds | does_not_hold`
  std::string reason;        // `reason`: what is measured instead (required for does_not_hold)
};

// Claims read IMPORT.CASE.METRIC; the cases run with their own file's keys.
struct ImportSection {
  std::string name;
  std::string file;  // `file`: another scenario file, relative to this one's folder
};

// Claims read SWEEP.METRIC.STAT (check/sweep_summary.h).
struct SweepSection {
  std::string name;
  std::string meaning;            // one line
  std::string figure;             // the thesis figure the sweep reproduces
  std::vector<std::string> grid;  // `grid = observer.k=1:20:5`, as `sweep --grid`: one or two
  std::vector<std::pair<std::string, std::string>> keys;  // scenario keys under every point
};

struct ScenarioSections {
  std::string scenario_text;  // the file with every section's lines blanked
  std::vector<CaseSection> cases;
  std::vector<ClaimSection> claims;
  std::vector<ImportSection> imports;
  std::vector<SweepSection> sweeps;
};

// source names the file in errors. Throws ScenarioError.
ScenarioSections split_sections(const std::string& text, const std::string& source);

// The keys a case or claim may hold besides scenario keys, for `sliderlab keys`.
struct SectionKey {
  std::string key;
  std::string meaning;
};
const std::vector<SectionKey>& case_section_keys();    // meaning, figure (+ any scenario key)
const std::vector<SectionKey>& claim_section_keys();   // ref, text, expr, expect, reason
const std::vector<SectionKey>& import_section_keys();  // file
const std::vector<SectionKey>& sweep_section_keys();   // meaning, figure, grid (+ scenario keys)

}  // namespace sliderlab::scenario
