// Checked scenarios as text: the terminal table, the JSON document and the README table.
//
//   ScenarioCheck... → claim rows (scenario/claim, thesis reference, expected, observed,
//     margin) → aligned text | JSON | Markdown (thesis section, command, what you see,
//     verdict)
//
// The three are views of one result, so the README's table is the check's own output
// (`sliderlab check --markdown`), never a copy kept by hand.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "check/check.h"

namespace sliderlab::check {

// "holds" / "does not hold"
std::string verdict_word(bool holds);

// a margin at 3 significant digits with its sign ("+3.81", "-0.0123"), "-" for none
std::string margin_text(const std::optional<double>& margin);

// One line per claim, aligned, and a last line counting the claims as expected.
std::string claims_table(const std::vector<ScenarioCheck>& checks);

// {"scenarios": [{path, name, description, cases: [{name, meaning, figure, metrics}],
//   sweeps: [{name, figure, keys, points: [{values, metrics}]}], claims: [{name, reference,
//   text, expression, reason, expected, observed, margin, as_expected}], skipped_claims}],
//   "claims": N, "as_expected": N}
std::string claims_json(const std::vector<ScenarioCheck>& checks);

// The README's table: | thesis | command | what you see | verdict |, one row per claim.
std::string claims_markdown(const std::vector<ScenarioCheck>& checks);

}  // namespace sliderlab::check
