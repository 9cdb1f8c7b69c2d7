#include "cli/run_command.h"

#include <boost/program_options.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include "cli/command_line.h"
#include "report/comparison.h"
#include "report/metrics.h"
#include "report/plot.h"
#include "scenario/scenario.h"
#include "util/atomic_file.h"
#ifdef SLIDERLAB_HAVE_RENDER
#include "render/render.h"
#endif

namespace sliderlab::cli {
namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

enum class Mode { run, compare, sweep };

const char* mode_name(Mode mode) {
  return mode == Mode::run ? "run" : mode == Mode::compare ? "compare" : "sweep";
}

// one axis of a sweep: a scenario key and the values it takes
struct GridAxis {
  std::string key;
  std::vector<std::string> values;
};

struct CommonOptions {
  bool help = false;
  std::string scenario;
  std::string out;
  bool render = false;
#ifdef SLIDERLAB_HAVE_RENDER
  render::RenderOptions render_options;  // out_dir set once the output folder is known
#endif
  bool plot = true;
  bool quiet = false;
  bool traces = true;                      // sweep: keep every point's folder only on request
  std::vector<std::string> cases;          // compare
  std::vector<GridAxis> grid;              // sweep
  std::vector<std::string> scenario_args;  // --section.key=value
};

// A compare case: a name and the keys it sets over the scenario.
struct CaseSpec {
  std::string name;
  std::string meaning;
  std::vector<std::pair<std::string, std::string>> keys;
};

const std::vector<CaseSpec>& known_cases() {
  static const std::vector<CaseSpec> cases = {
      {"no_friction",
       "friction off, observer off",
       {{"friction.model", "none"}, {"observer.enabled", "false"}}},
      {"uncompensated", "friction on, observer off", {{"observer.enabled", "false"}}},
      {"compensated", "friction on, observer on", {{"observer.enabled", "true"}}},
      {"compensated_actuator",
       "observer on, F_hat applied after the delay",
       {{"observer.enabled", "true"}, {"observer.compensation", "actuator"}}},
      {"unmodified_observer",
       "observer on, integrating u(t) instead of u(t - Td)",
       {{"observer.enabled", "true"}, {"observer.input", "undelayed"}}},
  };
  return cases;
}

std::string case_names() {
  std::string names;
  for (const auto& c : known_cases()) names += (names.empty() ? "" : ", ") + c.name;
  return names;
}

std::vector<std::string> split(const std::string& list, char separator) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t at = list.find(separator, start);
    parts.push_back(list.substr(start, at - start));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

po::options_description command_options(Mode mode) {
  po::options_description d(std::string(mode_name(mode)) + " options");
  const std::string out_default = std::string("output folder (default out/<scenario.name>") +
                                  (mode == Mode::run ? "" : std::string("-") + mode_name(mode)) +
                                  ")";
  d.add_options()("help,h", "this help")("out,o", po::value<std::string>(), out_default.c_str())(
      "quiet,q", po::bool_switch(), "print nothing but errors");
  if (mode != Mode::sweep)
    d.add_options()("render", po::bool_switch(),
                    "render the run to PNG frames and an mp4 in OUT/render at the end")(
        "render-width", po::value<int>()->default_value(1280), "frame width, px")(
        "render-height", po::value<int>()->default_value(720), "frame height, px")(
        "render-fps", po::value<double>()->default_value(30), "video frames per second")(
        "render-speed", po::value<double>()->default_value(1),
        "simulated seconds per video second")("no-plot", po::bool_switch(),
                                              "skip the gnuplot figure");
  if (mode == Mode::compare)
    d.add_options()("cases", po::value<std::string>(),
                    ("comma-separated cases (default no_friction,uncompensated,compensated); "
                     "known: " +
                     case_names())
                        .c_str());
  if (mode == Mode::sweep)
    d.add_options()("grid", po::value<std::vector<std::string>>(),
                    "KEY=V1,V2,...: a scenario key and its values; repeat for more axes (every "
                    "combination runs)")("traces", po::bool_switch(),
                                         "keep every point's trace and metrics in OUT/point_NNN/");
  return d;
}

void print_usage(Mode mode) {
  std::cout << "usage: sliderlab " << mode_name(mode) << " SCENARIO.ini [options]"
            << (mode == Mode::sweep ? " --grid KEY=V1,V2,..." : "")
            << " [--section.key=value ...]\n\n";
  switch (mode) {
    case Mode::run:
      std::cout << "Runs the scenario headless; writes OUT/trace.csv, OUT/metrics.json, "
                   "OUT/scenario.ini (every key as used) and OUT/plot.png.\n";
      break;
    case Mode::compare:
      std::cout << "Runs the scenario once per case into OUT/<case>/ and writes "
                   "OUT/comparison.csv and OUT/comparison.md.\n";
      break;
    case Mode::sweep:
      std::cout << "Runs the scenario at every point of a grid of key values and writes the "
                   "metrics of each point to OUT/sweep.csv and OUT/sweep.md.\n";
      break;
  }
  std::cout << "Any scenario key can be set as --section.key=value (see `sliderlab keys`).\n\n"
            << command_options(mode) << "\nexit codes: 0 ok, 2 bad input, 3 diverged\n";
}

CommonOptions parse_common(const std::vector<std::string>& args, Mode mode) {
  const CommandLine line = parse_command_line(args, command_options(mode));
  const po::variables_map& vm = line.options;
  CommonOptions options;
  if (vm.count("help")) {
    options.help = true;
    return options;
  }
  options.scenario_args = line.scenario_keys;
  if (!line.file) throw UsageError("missing SCENARIO.ini (see --help)");
  options.scenario = *line.file;
  if (vm.count("out")) options.out = vm["out"].as<std::string>();
  options.quiet = vm["quiet"].as<bool>();
  if (mode != Mode::sweep) {
    options.render = vm["render"].as<bool>();
#ifdef SLIDERLAB_HAVE_RENDER
    options.render_options.width = vm["render-width"].as<int>();
    options.render_options.height = vm["render-height"].as<int>();
    options.render_options.fps = vm["render-fps"].as<double>();
    options.render_options.speed = vm["render-speed"].as<double>();
#endif
    options.plot = !vm["no-plot"].as<bool>();
  }
  if (mode == Mode::compare) {
    const std::string list =
        vm.count("cases") ? vm["cases"].as<std::string>() : "no_friction,uncompensated,compensated";
    for (const std::string& name : split(list, ',')) {
      bool known = false;
      for (const auto& c : known_cases()) known = known || c.name == name;
      if (!known)
        throw UsageError("command line: --cases: unknown case '" + name + "' (" + case_names() +
                         ")");
      options.cases.push_back(name);
    }
  }
  if (mode == Mode::sweep) {
    options.traces = vm["traces"].as<bool>();
    if (!vm.count("grid")) throw UsageError("command line: --grid: at least one axis is needed");
    for (const std::string& axis : vm["grid"].as<std::vector<std::string>>()) {
      const size_t equals = axis.find('=');
      if (equals == std::string::npos || equals == 0 || equals + 1 == axis.size())
        throw UsageError("command line: --grid: '" + axis + "' is not KEY=V1,V2,...");
      options.grid.push_back({axis.substr(0, equals), split(axis.substr(equals + 1), ',')});
    }
  }
  return options;
}

report::TrackedSignal tracked_signal(const scenario::Scenario& s) {
  return s.control_mode == "position" ? report::TrackedSignal::position
                                      : report::TrackedSignal::velocity;
}

struct CaseRun {
  std::string name;
  scenario::Scenario scenario;
  sim::RunResult result;
  report::Metrics metrics;
};

CaseRun simulate(const std::string& name, scenario::Scenario s) {
  CaseRun run{name, std::move(s), {}, {}};
  sim::Simulation simulation(scenario::build_simulation(run.scenario));
  run.result = simulation.run();
  run.metrics = sim::measure(run.result, tracked_signal(run.scenario), run.scenario.delay);
  return run;
}

void write_case(const CaseRun& run, const fs::path& dir, bool plot) {
  fs::create_directories(dir);
  report::write_trace_csv(run.result.trace, dir / "trace.csv");
  util::write_file_atomically(dir / "metrics.json", report::metrics_json(run.metrics));
  util::write_file_atomically(dir / "scenario.ini", run.scenario.resolved_ini);
  if (plot && report::plotting_available())
    report::plot_cases(
        {{run.name, dir / "trace.csv"}},
        run.name.empty() ? run.scenario.name : run.scenario.name + " (" + run.name + ")",
        tracked_signal(run.scenario), dir / "plot.png");
}

std::string seconds_or_dash(const std::optional<double>& t) {
  if (!t) return "not settled";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f s", *t);
  return buffer;
}

void print_summary(const CaseRun& run, const fs::path& dir) {
  const report::Metrics& m = run.metrics;
  const bool position = m.tracked == report::TrackedSignal::position;
  std::printf("%s%s%s\n", run.scenario.name.c_str(), run.name.empty() ? "" : " / ",
              run.name.c_str());
  if (!run.scenario.description.empty()) std::printf("  %s\n", run.scenario.description.c_str());
  const bool open_loop = run.scenario.controller_type == "open_loop";
  std::printf("  %s, %s friction (%s), observer %s, %.4g s at dt = %.4g s\n",
              open_loop  ? "open-loop drive"
              : position ? "position control"
                         : "velocity control",
              run.scenario.friction_model.c_str(), run.scenario.zero_speed.c_str(),
              run.scenario.observer_enabled ? "on" : "off", run.scenario.duration, run.scenario.dt);
  std::printf("  IAE %.5g   ISE %.5g", m.iae, m.ise);
  if (m.overshoot_pct)
    std::printf("   settling (2 %%) %s   overshoot %.3g %%",
                seconds_or_dash(m.settling_time_2pct).c_str(), *m.overshoot_pct);
  std::printf("\n");
  std::printf("  steady-state error %.3g %s (max %.3g in the last 10 %%)\n", m.steady_state_error,
              position ? "m" : "m/s", m.max_tail_error);
  if (m.diverged) std::printf("  DIVERGED: %s\n", m.divergence.c_str());
  std::printf("  -> %s\n", dir.string().c_str());
}

#ifdef SLIDERLAB_HAVE_RENDER
void render_cases(const std::vector<CaseRun>& runs, const render::RenderOptions& options,
                  bool quiet) {
  std::vector<render::Lane> lanes;
  for (const CaseRun& run : runs)
    lanes.push_back({run.name.empty() ? run.scenario.name : run.name, run.result.trace});
  const render::RenderResult result = render::render_lanes(lanes, options);
  if (!quiet)
    std::printf("rendered %d frames%s%s\n", result.frames, result.video.empty() ? "" : " -> ",
                result.video.string().c_str());
}
#endif

// every combination of the grid's values, the first axis slowest
std::vector<std::vector<std::string>> grid_points(const std::vector<GridAxis>& grid) {
  std::vector<std::vector<std::string>> points = {{}};
  for (const GridAxis& axis : grid) {
    std::vector<std::vector<std::string>> next;
    for (const auto& point : points)
      for (const std::string& value : axis.values) {
        next.push_back(point);
        next.back().push_back(value);
      }
    points = std::move(next);
  }
  return points;
}

fs::path output_folder(const CommonOptions& options, Mode mode, const scenario::Scenario& s) {
  if (!options.out.empty()) return options.out;
  return fs::path("out") / (s.name + (mode == Mode::run ? "" : std::string("-") + mode_name(mode)));
}

int execute(const std::vector<std::string>& args, Mode mode) {
  CommonOptions options;
  std::vector<std::pair<std::string, scenario::Scenario>> cases;
  std::vector<std::vector<std::string>> points;  // sweep: each case's grid values
  try {
    options = parse_common(args, mode);
    if (options.help) {
      print_usage(mode);
      return kExitOk;
    }
#ifndef SLIDERLAB_HAVE_RENDER
    if (options.render) throw UsageError("command line: --render: built without rendering");
#endif
    scenario::LoadOptions load;
    load.command_line = options.scenario_args;
    if (mode == Mode::run) {
      cases.emplace_back("", scenario::load(options.scenario, load));
    } else if (mode == Mode::compare) {
      for (const std::string& name : options.cases) {
        for (const auto& c : known_cases())
          if (c.name == name) load.overrides = c.keys;
        load.overrides_source = "case " + name;
        cases.emplace_back(name, scenario::load(options.scenario, load));
      }
    } else {
      points = grid_points(options.grid);
      load.overrides_source = "command line: --grid";
      for (size_t i = 0; i < points.size(); ++i) {
        load.overrides.clear();
        for (size_t a = 0; a < options.grid.size(); ++a)
          load.overrides.emplace_back(options.grid[a].key, points[i][a]);
        char name[32];
        std::snprintf(name, sizeof name, "point_%03zu", i);
        cases.emplace_back(name, scenario::load(options.scenario, load));
      }
    }
    // designs are checked while loading; building here catches the rest before any output
    for (const auto& [name, s] : cases) scenario::build_simulation(s);
#ifdef SLIDERLAB_HAVE_RENDER
    if (options.render) {
      // the render options, checked against a stand-in trace of the run's length
      const scenario::Scenario& s = cases.front().second;
      options.render_options.out_dir = output_folder(options, mode, s) / "render";
      report::Trace span;
      span.rows.resize(2);
      span.rows[1].t = s.duration - s.dt;
      try {
        render::validate_render({{s.name, span}}, options.render_options);
      } catch (const std::runtime_error& e) {
        throw UsageError(std::string("command line: --render-*: ") + e.what());
      }
    }
#endif
  } catch (const std::exception& e) {
    std::cerr << "sliderlab: " << e.what() << "\n";
    return kExitBadInput;
  }

  const scenario::Scenario& first = cases.front().second;
  const fs::path out = output_folder(options, mode, first);
  try {
    std::vector<CaseRun> runs;
    for (auto& [name, s] : cases) runs.push_back(simulate(name, s));
    bool diverged = false;
    for (const CaseRun& run : runs) {
      diverged = diverged || run.result.diverged;
      if (mode == Mode::sweep && !options.traces) continue;
      const fs::path dir = mode == Mode::run ? out : out / run.name;
      write_case(run, dir, options.plot && mode != Mode::sweep);
      if (!options.quiet && mode != Mode::sweep) print_summary(run, dir);
    }
    if (mode != Mode::run) {
      fs::create_directories(out);
      std::vector<std::string> columns = {"case"};
      if (mode == Mode::sweep) {
        columns.clear();
        for (const GridAxis& axis : options.grid) columns.push_back(axis.key);
      }
      std::vector<report::CaseMetrics> table;
      for (size_t i = 0; i < runs.size(); ++i)
        table.push_back({mode == Mode::sweep ? points[i] : std::vector<std::string>{runs[i].name},
                         runs[i].metrics});
      const std::string stem = mode == Mode::sweep ? "sweep" : "comparison";
      util::write_file_atomically(out / (stem + ".csv"), report::comparison_csv(columns, table));
      const std::string markdown = report::comparison_markdown(first.name, columns, table);
      util::write_file_atomically(out / (stem + ".md"), markdown);
      if (mode == Mode::compare && options.plot && report::plotting_available()) {
        std::vector<report::PlotCase> plots;
        for (const CaseRun& run : runs) plots.push_back({run.name, out / run.name / "trace.csv"});
        report::plot_cases(plots, first.name, tracked_signal(first), out / "comparison.png");
      }
      if (!options.quiet) std::cout << (mode == Mode::compare ? "\n" : "") << markdown;
    }
#ifdef SLIDERLAB_HAVE_RENDER
    if (options.render) render_cases(runs, options.render_options, options.quiet);
#endif
    return diverged ? kExitDiverged : kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "sliderlab: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace

int run_main(const std::vector<std::string>& args) {
  return execute(args, Mode::run);
}
int compare_main(const std::vector<std::string>& args) {
  return execute(args, Mode::compare);
}
int sweep_main(const std::vector<std::string>& args) {
  return execute(args, Mode::sweep);
}

int keys_main(const std::vector<std::string>& args) {
  if (!args.empty() && args[0] != "--help" && args[0] != "-h") {
    std::cerr << "sliderlab: keys takes no arguments\n";
    return kExitBadInput;
  }
  std::printf("%-34s %-12s %-10s %s\n", "key", "default", "unit", "meaning");
  for (const auto& key : scenario::all_keys())
    std::printf("%-34s %-12s %-10s %s\n", key.key.c_str(),
                key.default_value.empty() ? "-" : key.default_value.c_str(),
                key.unit.empty() ? "-" : key.unit.c_str(), key.meaning.c_str());
  return kExitOk;
}

}  // namespace sliderlab::cli
