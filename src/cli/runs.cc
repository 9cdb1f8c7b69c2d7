#include "cli/runs.h"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "cli/output_folder.h"
#include "cli/render_command.h"
#include "report/comparison.h"
#include "report/metric_table.h"
#include "report/plot.h"
#include "scenario/build.h"
#include "scenario/describe.h"
#include "scenario/unused.h"
#include "sim/measured_run.h"
#include "util/atomic_file.h"
#include "util/work_limits.h"

namespace sliderlab::cli {
namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

void print_usage(const RunsCommand& command, const po::options_description& options) {
  std::cout << "usage: sliderlab " << command.name << " SCENARIO.ini [options]" << command.synopsis
            << " [--section.key=value ...]\n\n"
            << command.writes << "\n"
            << "Any scenario key can be set as --section.key=value (see `sliderlab keys`).\n\n"
            << options << "\nexit codes: " << command.exit_codes << "\n";
}

std::string seconds_or_dash(const std::optional<double>& t) {
  if (!t) return "not settled";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f s", *t);
  return buffer;
}

std::string hertz_or_dash(const std::optional<double>& f) {
  if (!f) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g Hz", *f);
  return buffer;
}

// one stated warning per given key that no run reads (on stderr, even with --quiet)
void warn_unused(const std::vector<Run>& runs) {
  std::vector<const scenario::Scenario*> scenarios;
  scenarios.reserve(runs.size());
  for (const Run& run : runs) scenarios.push_back(&run.scenario);
  for (const scenario::UnusedKey& u : scenario::unused_in_all(scenarios))
    std::cerr << scenario::warning_line(u) << "\n";
}

}  // namespace

po::options_description runs_options(const RunsCommand& command) {
  po::options_description d(command.name + " options");
  const std::string out_default =
      "output folder (default out/<scenario.name>" + command.folder_suffix + ")";
  d.add_options()("help,h", "this help")("out,o", po::value<std::string>(), out_default.c_str())(
      "quiet,q", po::bool_switch(),
      "no progress and no summary (errors and warnings of unused keys still go to stderr)")(
      "force", po::bool_switch(), "allow 100 times the usual ticks and delay slots");
  if (command.shows_runs)
    d.add_options()("render", po::bool_switch(),
                    "render the run to PNG frames and an mp4 in OUT/render at the end")(
        "render-width", po::value<int>()->default_value(1280), "frame width, px")(
        "render-height", po::value<int>()->default_value(720), "frame height, px")(
        "render-fps", po::value<double>()->default_value(30), "video frames per second")(
        "render-speed", po::value<double>()->default_value(1),
        "simulated seconds per video second")("no-plot", po::bool_switch(),
                                              "skip the gnuplot figure")(
        "trace-every", po::value<long>()->default_value(1),
        "write every N-th row to trace.csv (and the last); metrics and plots use every tick");
  return d;
}

std::optional<ParsedRuns> parse_runs(const RunsCommand& command,
                                     const po::options_description& options,
                                     const std::vector<std::string>& args) {
  CommandLine line = parse_command_line(args, options);
  const po::variables_map& vm = line.options;
  if (vm.count("help")) {
    print_usage(command, options);
    return std::nullopt;
  }
  ParsedRuns parsed;
  RunsOptions& o = parsed.options;
  o.scenario_keys = line.scenario_keys;
  if (!line.file) throw UsageError("missing SCENARIO.ini (see --help)");
  o.scenario = *line.file;
  o.out_given = vm.count("out") > 0;
  if (o.out_given) o.out = vm["out"].as<std::string>();
  o.quiet = vm["quiet"].as<bool>();
  if (vm["force"].as<bool>()) util::lift_work_limits();
  if (command.shows_runs) {
    o.render = vm["render"].as<bool>();
    o.render_options.width = vm["render-width"].as<int>();
    o.render_options.height = vm["render-height"].as<int>();
    o.render_options.fps = vm["render-fps"].as<double>();
    o.render_options.speed = vm["render-speed"].as<double>();
#ifndef SLIDERLAB_HAVE_RENDER
    if (o.render) throw UsageError("command line: --render: built without rendering");
#endif
    o.plot = !vm["no-plot"].as<bool>();
    o.trace_every = vm["trace-every"].as<long>();
    if (o.trace_every < 1)
      throw UsageError("command line: --trace-every: must be a whole number >= 1, not " +
                       std::to_string(o.trace_every));
  }
  parsed.values = std::move(line.options);
  return parsed;
}

scenario::LoadOptions load_options(const RunsOptions& options) {
  scenario::LoadOptions load;
  load.command_line = options.scenario_keys;
  return load;
}

fs::path prepare_output(const RunsCommand& command, RunsOptions& options,
                        const std::vector<Run>& runs) {
  const scenario::Scenario& first = runs.front().scenario;
  fs::path out =
      options.out_given ? options.out : default_output_folder(first.name, command.folder_suffix);
  check_output_folder(out);
  // designs are checked while loading; building here catches the rest before any output
  for (const Run& run : runs) scenario::build_simulation(run.scenario);
  warn_unused(runs);
#ifdef SLIDERLAB_HAVE_RENDER
  if (options.render) {
    // the render options, checked against a stand-in trace of the run's length
    options.render_options.out_dir = out / "render";
    report::Trace span;
    span.rows.resize(2);
    span.rows[1].t = first.duration - first.dt;
    try {
      render::validate_render({{first.name, span}}, options.render_options);
    } catch (const std::runtime_error& e) {
      throw UsageError(std::string("command line: --render-*: ") + e.what());
    }
  }
#endif
  // gnuplot starts while the runs simulate (its start-up is longer than a 4.1 run)
  if (options.plot && command.shows_runs) report::start_gnuplot_early();
  return out;
}

namespace {

sim::SetupBuilder builder(const scenario::Scenario& s) {
  return [&s] { return scenario::build_simulation(s); };
}

long planned_ticks(const scenario::Scenario& s) {
  return sim::Simulation::planned_ticks(s.duration, s.dt);
}

}  // namespace

report::Metrics simulate_metrics(const scenario::Scenario& s) {
  return sim::simulate_measured(builder(s), tracked_signal(s), s.delay);
}

void simulate_all(std::vector<Run>& runs) {
  for (Run& run : runs) run.metrics = simulate_metrics(run.scenario);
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

namespace {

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
  report::TraceWriter trace(dir / "trace.csv", outputs.trace_every, scenario::trace_extras(s));
  std::optional<report::PlotRecorder> plot;
  if (outputs.plot && report::plotting_available())
    plot.emplace(run.name, s.observer_enabled, tracked_signal(s),
                 report::PlotAxis::of_run(planned_ticks(s), s.dt));
  std::optional<sim::BenchmarkWatch> watch;
  if (s.benchmark.kind != sim::BenchmarkKind::none)
    watch.emplace(s.benchmark, s.spring_with_anchor(), s.dt);
  report::TraceSinks rows(
      {&trace, plot ? &*plot : nullptr, outputs.overlay, watch ? &*watch : nullptr});
  run.metrics = sim::simulate_measured(builder(s), tracked_signal(s), s.delay, &rows);
  trace.commit();
  run.dir = dir;
  std::string metrics = report::metrics_json(run.metrics);
  if (watch) {
    run.benchmark = watch->quantities();
    metrics = sim::with_benchmark(metrics, *run.benchmark);
  }
  util::write_file_atomically(dir / "metrics.json", metrics);
  util::write_file_atomically(dir / "scenario.ini", s.resolved_ini);
  if (plot) report::plot_recorded({&*plot}, plot_title(run), dir / "plot.png");
}

void print_summary(const Run& run, const fs::path& dir) {
  const report::Metrics& m = run.metrics;
  const scenario::Scenario& s = run.scenario;
  const bool position = m.tracked == report::TrackedSignal::position;
  std::printf("%s%s%s\n", s.name.c_str(), run.name.empty() ? "" : " / ", run.name.c_str());
  if (!s.description.empty()) std::printf("  %s\n", s.description.c_str());
  std::printf("  %s, %.4g s at dt = %.4g s\n", scenario::describe_run(s).c_str(), s.duration, s.dt);
  std::printf("  IAE %.5g   ISE %.5g", m.iae, m.ise);
  if (m.overshoot_pct)
    std::printf("   settling (2 %%) %s   overshoot %.3g %%",
                seconds_or_dash(m.settling_time_2pct).c_str(), *m.overshoot_pct);
  std::printf("\n");
  if (m.settled && !*m.settled) std::printf("  not settled: %s\n", m.not_settled.c_str());
  std::printf("  steady-state error %.3g %s (max %.3g in the last 10 %%)\n", m.steady_state_error,
              position ? "m" : "m/s", m.max_tail_error);
  std::printf("  tail p-p: e %.3g %s, v %.3g m/s, u %.3g N, F_hat %.3g N; e at %s\n",
              m.tail_error_pp, position ? "m" : "m/s", m.tail_velocity_pp, m.tail_u_pp,
              m.tail_f_hat_pp, hertz_or_dash(m.tail_error_frequency_hz).c_str());
  std::printf("  effort: u RMS %.3g N, peak %.3g N, total variation %.3g N\n", m.u_rms, m.u_peak,
              m.u_total_variation);
  if (run.benchmark) std::fputs(sim::benchmark_summary(*run.benchmark).c_str(), stdout);
  if (m.stalled) std::printf("  STALLED: %s\n", m.stall.c_str());
  if (m.diverged) std::printf("  DIVERGED: %s\n", m.divergence.c_str());
  std::printf("  -> %s\n", dir.string().c_str());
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

void render_runs(const std::vector<Run>& runs, const RunsOptions& options) {
  if (!options.render) return;
#ifdef SLIDERLAB_HAVE_RENDER
  std::vector<RenderLaneFolder> lanes;  // the folders write_run filled
  lanes.reserve(runs.size());
  for (const Run& run : runs)
    lanes.push_back({run.name.empty() ? run.scenario.name : run.name, run.dir});
  render_lane_folders(lanes, options.render_options, options.quiet);
#else
  (void)runs;
#endif
}

int exit_code(const std::vector<Run>& runs) {
  for (const Run& run : runs)
    if (run.metrics.diverged) return kExitDiverged;
  return kExitOk;
}

report::TrackedSignal tracked_signal(const scenario::Scenario& s) {
  return s.position_mode() ? report::TrackedSignal::position : report::TrackedSignal::velocity;
}

}  // namespace sliderlab::cli
