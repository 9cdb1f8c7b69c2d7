#include "app/run.h"

#include <algorithm>

#include "report/comparison.h"
#include "report/folder_layout.h"
#include "report/metric_table.h"
#include "report/trace.h"
#include "scenario/build.h"
#include "scenario/describe.h"
#include "scenario/measure.h"
#include "scenario/unused.h"
#include "sim/simulation.h"
#include "util/atomic_file.h"

namespace sliderlab::app {
namespace fs = std::filesystem;
namespace layout = report::layout;

namespace {

long planned_ticks(const scenario::Scenario& s) {
  return sim::Simulation::planned_ticks(s.duration, s.dt);
}

// what the figure shows: scenario, case, friction and its zero-speed rule, observer
std::string plot_title(const Run& run) {
  const scenario::Scenario& s = run.scenario;
  return s.name + (run.name.empty() ? "" : " / " + run.name) + ": " + s.friction_model +
         " friction (" + std::string(util::enum_name(s.zero_speed)) + "), observer " +
         (s.observer_enabled ? "on" : "off");
}

}  // namespace

void write_run(Run& run, const fs::path& dir, const RunOutputs& outputs) {
  const scenario::Scenario& s = run.scenario;
  fs::create_directories(dir);
  report::TraceWriter trace(dir / layout::kTrace, outputs.trace_every, scenario::trace_extras(s));
  std::optional<report::PlotRecorder> plot;
  if (outputs.plot && report::plotting_available())
    plot.emplace(run.name, s.observer_enabled, scenario::tracked_signal(s),
                 report::PlotAxis::of_run(planned_ticks(s), s.dt));
  sim::TraceSinks rows({&trace, plot ? &*plot : nullptr, outputs.overlay});
  scenario::Measurement measured = scenario::measure(s, &rows);
  trace.commit();
  run.metrics = std::move(measured.metrics);
  run.benchmark = measured.benchmark;
  run.dir = dir;
  std::string metrics = report::metrics_json(run.metrics);
  if (run.benchmark) metrics = sim::with_benchmark(metrics, *run.benchmark);
  util::write_file_atomically(dir / layout::kMetrics, metrics);
  util::write_file_atomically(dir / layout::kResolvedScenario, s.resolved_ini);
  if (plot) report::plot_recorded({&*plot}, plot_title(run), dir / layout::kPlot);
}

void measure_run(Run& run) {
  scenario::Measurement measured = scenario::measure(run.scenario);
  run.metrics = std::move(measured.metrics);
  run.benchmark = measured.benchmark;
}

std::vector<std::string> check_runs(const std::vector<Run>& runs) {
  // designs are checked while loading; building catches the rest before any output
  for (const Run& run : runs) scenario::build_simulation(run.scenario);
  std::vector<const scenario::Scenario*> scenarios;
  scenarios.reserve(runs.size());
  for (const Run& run : runs) scenarios.push_back(&run.scenario);
  std::vector<std::string> warnings;
  for (const scenario::UnusedKey& u : scenario::unused_in_all(scenarios))
    warnings.push_back(scenario::warning_line(u));
  return warnings;
}

report::PlotAxis plot_axis(const std::vector<Run>& runs) {
  double end = 0;
  for (const Run& run : runs) {
    const report::PlotAxis axis =
        report::PlotAxis::of_run(planned_ticks(run.scenario), run.scenario.dt);
    end = std::max(end, axis.t1);
  }
  return report::PlotAxis::spanning(0.0, end);
}

std::string write_table(const fs::path& out, const std::string& stem,
                        const std::vector<std::string>& label_columns,
                        const std::vector<std::vector<std::string>>& labels,
                        const std::vector<Run>& runs) {
  fs::create_directories(out);
  // a benchmark's quantities follow the metrics, as columns of the first run's kind (a
  // case of another kind leaves them empty)
  const sim::BenchmarkKind kind = runs.front().scenario.benchmark.kind;
  const std::vector<std::string> extra = sim::benchmark_columns(kind);
  std::vector<report::CaseMetrics> table;
  table.reserve(runs.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    const auto& benchmark = runs[i].benchmark;
    table.push_back({labels[i], runs[i].metrics,
                     benchmark && benchmark->kind == kind
                         ? sim::benchmark_cells(*benchmark)
                         : std::vector<std::string>(extra.size())});
  }
  util::write_file_atomically(out / (stem + ".csv"),
                              report::comparison_csv(label_columns, table, extra));
  std::string markdown =
      report::comparison_markdown(runs.front().scenario.name, label_columns, table, extra);
  util::write_file_atomically(out / (stem + ".md"), markdown);
  return markdown;
}

bool any_diverged(const std::vector<Run>& runs) {
  return std::any_of(runs.begin(), runs.end(), [](const Run& r) { return r.metrics.diverged; });
}

}  // namespace sliderlab::app
