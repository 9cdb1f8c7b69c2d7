#include "sweep/sweep_outputs.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>

#include "report/folder_layout.h"
#include "report/plot.h"
#include "report/sweep_plot.h"
#include "sweep/rank.h"
#include "sweep/sweep_table.h"
#include "util/atomic_file.h"

namespace sliderlab::sweep {
namespace fs = std::filesystem;
namespace layout = report::layout;

namespace {

// the figure's axes: zipped axes run along the first one; none for three or more axes or
// for a shard (every N-th point: its figure would have holes, the merged one has none)
std::vector<report::SweepPlotAxis> plot_axes(const Manifest& manifest) {
  std::vector<report::SweepPlotAxis> axes;
  for (const Axis& axis : manifest.axes) axes.push_back({axis.key, axis.values});
  if (manifest.zip) axes.resize(1);
  if (axes.size() > 2 || manifest.shard.count > 1) axes.clear();
  return axes;
}

double cell_value(const std::string& cell, bool diverged) {
  return diverged || cell.empty() ? std::numeric_limits<double>::quiet_NaN()
                                  : std::strtod(cell.c_str(), nullptr);
}

}  // namespace

SweepSummary write_sweep_outputs(const fs::path& out, const Manifest& manifest, bool plot,
                                 const std::string& rank_metric) {
  CsvReader csv(out / layout::kSweepTable);
  const size_t settling = csv.column("settling_time_2pct");
  const size_t iae = csv.column("iae");
  const size_t diverged = csv.column("diverged");
  std::optional<Ranking> ranking;
  if (!rank_metric.empty()) ranking.emplace(csv.header(), rank_metric);
  const std::vector<report::SweepPlotAxis> axes = plot_axes(manifest);
  const bool plotting = plot && !axes.empty() && report::plotting_available();
  // one number per point for the figure: the settling times, and IAE should none settle
  std::vector<double> settling_times, iaes;
  bool any_settled = false;
  SweepSummary summary;
  util::AtomicFile md(out / layout::kSweepMarkdown);
  const std::string head = markdown_head(manifest.scenario_name, csv.header());
  md.stream() << head;
  summary.small_table = head;
  for (std::vector<std::string> cells; csv.next(cells);) {
    const std::string row = markdown_row(csv.header(), cells);
    md.stream() << row;
    if (summary.points < kSmallTableRows) summary.small_table += row;
    const bool bad = cells[diverged] == "true";
    ++summary.points;
    summary.diverged += bad;
    if (ranking) ranking->add(cells);
    if (!plotting) continue;
    settling_times.push_back(cell_value(cells[settling], bad));
    iaes.push_back(cell_value(cells[iae], bad));
    any_settled = any_settled || !std::isnan(settling_times.back());
  }
  md.commit();
  if (summary.points > kSmallTableRows) summary.small_table.clear();
  if (plotting && summary.points > 0) {
    const std::string metric = any_settled ? "settling_time_2pct" : "iae";
    report::plot_sweep(axes, any_settled ? settling_times : iaes, metric,
                       manifest.scenario_name + ": " + metric + " over the grid",
                       out / layout::kSweepPlot);
  }
  if (ranking) summary.ranking = ranking->text();
  return summary;
}

}  // namespace sliderlab::sweep
