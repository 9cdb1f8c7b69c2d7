#include "sweep/sweep_outputs.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "report/plot.h"
#include "report/sweep_plot.h"
#include "util/atomic_file.h"

namespace sliderlab::sweep {
namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot read");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

void plot(const fs::path& out, const Manifest& manifest, const Table& table) {
  // zipped axes run along the first one; three or more axes have no figure
  std::vector<report::SweepPlotAxis> axes;
  for (const Axis& axis : manifest.axes) axes.push_back({axis.key, axis.values});
  if (manifest.zip) axes.resize(1);
  // a shard holds every N-th point: its figure would have holes, the merged one has none
  if (axes.size() > 2 || table.rows.empty() || manifest.shard.count > 1) return;
  const std::string metric = plotted_metric(table);
  const size_t column = table.column(metric);
  const size_t diverged = table.column("diverged");
  std::vector<double> values;
  for (const auto& row : table.rows)
    values.push_back(row[diverged] == "true" || row[column].empty()
                         ? std::numeric_limits<double>::quiet_NaN()
                         : std::strtod(row[column].c_str(), nullptr));
  report::plot_sweep(axes, values, metric,
                     manifest.scenario_name + ": " + metric + " over the grid", out / "sweep.png");
}

}  // namespace

std::string plotted_metric(const Table& table) {
  const size_t settling = table.column("settling_time_2pct");
  for (const auto& row : table.rows)
    if (!row[settling].empty()) return "settling_time_2pct";
  return "iae";
}

Table write_sweep_outputs(const fs::path& out, const Manifest& manifest, bool plot_it) {
  Table table = parse_table(read_file(out / "sweep.csv"));
  util::write_file_atomically(out / "sweep.md", markdown_table(manifest.scenario_name, table));
  if (plot_it && report::plotting_available()) plot(out, manifest, table);
  return table;
}

}  // namespace sliderlab::sweep
