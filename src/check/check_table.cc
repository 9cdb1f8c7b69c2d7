#include "check/check_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "check/claim.h"
#include "report/metric_table.h"
#include "report/metrics.h"
#include "util/markdown_cell.h"

namespace sliderlab::check {

namespace {

std::string significant(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%+.3g", x);
  return buffer;
}

using util::markdown_cell;

std::string padded(const std::string& text, size_t width) {
  return text + std::string(width > text.size() ? width - text.size() : 0, ' ');
}

size_t count_as_expected(const std::vector<ScenarioCheck>& checks, size_t* total) {
  size_t ok = 0;
  *total = 0;
  for (const ScenarioCheck& s : checks)
    for (const ClaimResult& c : s.claims) {
      ++*total;
      ok += c.as_expected() ? 1 : 0;
    }
  return ok;
}

}  // namespace

std::string verdict_word(bool holds) {
  return holds ? "holds" : "does not hold";
}

std::string margin_text(const std::optional<double>& margin) {
  return margin ? significant(*margin) : "-";
}

std::string claims_table(const std::vector<ScenarioCheck>& checks) {
  std::vector<std::vector<std::string>> rows = {
      {"claim", "thesis", "expected", "observed", "margin", ""}};
  for (const ScenarioCheck& s : checks)
    for (const ClaimResult& c : s.claims)
      rows.push_back({s.name + "/" + c.name, c.reference, verdict_word(c.expected_holds),
                      verdict_word(c.observed_holds), margin_text(c.margin),
                      c.as_expected() ? "" : "UNEXPECTED"});
  std::vector<size_t> widths(rows.front().size(), 0);
  for (const auto& row : rows)
    for (size_t i = 0; i < row.size(); ++i) widths[i] = std::max(widths[i], row[i].size());
  std::string out;
  for (const auto& row : rows) {
    std::string line;
    for (size_t i = 0; i < row.size(); ++i) line += padded(row[i], widths[i] + 2);
    line.erase(line.find_last_not_of(' ') + 1);
    out += line + "\n";
  }
  size_t total = 0;
  const size_t ok = count_as_expected(checks, &total);
  size_t skipped = 0;
  for (const ScenarioCheck& s : checks) skipped += s.skipped_claims;
  out += std::to_string(ok) + " of " + std::to_string(total) + " claims as expected" +
         (skipped ? ", " + std::to_string(skipped) + " skipped (naming a case --cases left out)"
                  : "") +
         "\n";
  return out;
}

std::string claims_json(const std::vector<ScenarioCheck>& checks) {
  nlohmann::ordered_json scenarios = nlohmann::ordered_json::array();
  for (const ScenarioCheck& s : checks) {
    nlohmann::ordered_json cases = nlohmann::ordered_json::array();
    for (const CaseResult& c : s.cases)
      cases.push_back(
          {{"name", c.name},
           {"meaning", c.meaning},
           {"figure", c.figure},
           {"metrics", nlohmann::ordered_json::parse(report::metrics_json(c.metrics))}});
    nlohmann::ordered_json sweeps = nlohmann::ordered_json::array();
    for (const SweepResult& w : s.sweeps) {
      nlohmann::ordered_json points = nlohmann::ordered_json::array();
      for (size_t i = 0; i < w.values.size(); ++i)
        points.push_back(
            {{"values", w.values[i]},
             {"metrics", nlohmann::ordered_json::parse(report::metrics_json(w.metrics[i]))}});
      sweeps.push_back(
          {{"name", w.name}, {"figure", w.figure}, {"keys", w.keys}, {"points", points}});
    }
    nlohmann::ordered_json claims = nlohmann::ordered_json::array();
    for (const ClaimResult& c : s.claims)
      claims.push_back({{"name", c.name},
                        {"reference", c.reference},
                        {"text", c.text},
                        {"expression", c.expression},
                        {"reason", c.reason},
                        {"expected", verdict_word(c.expected_holds)},
                        {"observed", verdict_word(c.observed_holds)},
                        {"margin", c.margin ? nlohmann::ordered_json(*c.margin) : nullptr},
                        {"as_expected", c.as_expected()}});
    scenarios.push_back({{"path", s.path},
                         {"name", s.name},
                         {"description", s.description},
                         {"cases", cases},
                         {"sweeps", sweeps},
                         {"claims", claims},
                         {"skipped_claims", s.skipped_claims}});
  }
  size_t total = 0;
  const size_t ok = count_as_expected(checks, &total);
  nlohmann::ordered_json doc = {{"scenarios", scenarios}, {"claims", total}, {"as_expected", ok}};
  return doc.dump(2) + "\n";
}

std::string claims_markdown(const std::vector<ScenarioCheck>& checks) {
  std::string out =
      "| thesis | command | what you see | verdict |\n"
      "|---|---|---|---|\n";
  for (const ScenarioCheck& s : checks)
    for (const ClaimResult& c : s.claims) {
      const std::string seen =
          c.text + (c.expected_holds ? "" : " — here: " + c.reason) + " (`" + c.expression + "`)";
      const std::string verdict = verdict_word(c.observed_holds) +
                                  (c.margin ? ", margin " + margin_text(c.margin) : "") +
                                  (c.as_expected() ? "" : " (UNEXPECTED)");
      out += "| " + markdown_cell(c.reference) + " | `sliderlab check " + markdown_cell(s.path) +
             "` | " + markdown_cell(seen) + " | " + markdown_cell(verdict) + " |\n";
    }
  return out;
}

}  // namespace sliderlab::check
