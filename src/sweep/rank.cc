#include "sweep/rank.h"

#include <algorithm>
#include <cstdlib>

#include "sweep/sweep_error.h"
#include "sweep/sweep_table.h"

namespace sliderlab::sweep {
namespace {

bool is_number_metric(const std::string& name) {
  const std::vector<std::string>& metrics = metric_columns();
  return name != "settled" && name != "stalled" && name != "diverged" &&
         std::find(metrics.begin(), metrics.end(), name) != metrics.end();
}

// a benchmark's quantity (sim/benchmark_quantities.h): a column only where one is set
bool is_benchmark_column(const std::string& name) {
  return name.starts_with("benchmark_");
}

size_t position(const std::vector<std::string>& header, const std::string& name) {
  const auto at = std::find(header.begin(), header.end(), name);
  if (at == header.end()) throw SweepInputError("no column '" + name + "' in the sweep's CSV");
  return static_cast<size_t>(at - header.begin());
}

}  // namespace

void check_rank_metric(const std::string& metric) {
  if (is_number_metric(metric) || is_benchmark_column(metric)) return;
  std::string known;
  for (const std::string& name : metric_columns())
    if (is_number_metric(name)) known += (known.empty() ? "" : ", ") + name;
  known += ", benchmark_<quantity> with a benchmark";
  throw SweepInputError("command line: --rank: unknown metric '" + metric + "' (" + known + ")");
}

Ranking::Ranking(std::vector<std::string> header, std::string metric, size_t top)
    : header_(std::move(header)), metric_(std::move(metric)), top_(top) {
  check_rank_metric(metric_);
  column_ = position(header_, metric_);
  diverged_ = position(header_, "diverged");
}

void Ranking::add(const std::vector<std::string>& cells) {
  ++rows_;
  if (cells.size() != header_.size() || cells[diverged_] == "true" || cells[column_].empty()) {
    ++left_out_;
    return;
  }
  const double value = std::strtod(cells[column_].c_str(), nullptr);
  // rows come in point order: after the equal ones keeps ties in point order
  const auto at = std::upper_bound(best_.begin(), best_.end(), value,
                                   [](double v, const Entry& e) { return v < e.value; });
  if (static_cast<size_t>(at - best_.begin()) >= top_) return;
  std::string line = "point " + cells[0] + ":";
  for (size_t c = 1; c < label_columns(header_); ++c) line += " " + header_[c] + "=" + cells[c];
  best_.insert(at, {value, line + "  " + metric_ + " = " + cells[column_]});
  if (best_.size() > top_) best_.pop_back();
}

std::string Ranking::text() const {
  std::string out = "best " + std::to_string(best_.size()) + " of " + std::to_string(rows_) +
                    " points by " + metric_ + " (lowest first; " + std::to_string(left_out_) +
                    " diverged or without a value left out):\n";
  for (size_t i = 0; i < best_.size(); ++i)
    out += "  " + std::to_string(i + 1) + ". " + best_[i].line + "\n";
  return out;
}

}  // namespace sliderlab::sweep
