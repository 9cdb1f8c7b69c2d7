#include "cli/run_command.h"

#include <boost/program_options.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include "cli/command_line.h"
#include "report/atomic_file.h"
#include "report/comparison.h"
#include "report/metrics.h"
#include "report/plot.h"
#include "scenario/scenario.h"
#ifdef SLIDERLAB_HAVE_RENDER
#include "render/render.h"
#endif

namespace sliderlab::cli {
namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

struct CommonOptions {
  std::string scenario;
  std::string out;
  bool render = false;
  bool plot = true;
  bool quiet = false;
  std::vector<std::string> cases;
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

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

po::options_description command_options(bool compare) {
  po::options_description d(compare ? "compare options" : "run options");
  d.add_options()("help,h", "this help")("out,o", po::value<std::string>(),
                                         compare
                                             ? "output folder (default out/<scenario.name>-compare)"
                                             : "output folder (default out/<scenario.name>)")(
      "render", po::bool_switch(), "render the run to PNG frames and an mp4 at the end")(
      "no-plot", po::bool_switch(), "skip the gnuplot figure")("quiet,q", po::bool_switch(),
                                                               "print nothing but errors");
  if (compare)
    d.add_options()("cases", po::value<std::string>(),
                    ("comma-separated cases (default no_friction,uncompensated,compensated); "
                     "known: " +
                     case_names())
                        .c_str());
  return d;
}

void print_usage(bool compare) {
  std::cout << "usage: sliderlab " << (compare ? "compare" : "run")
            << " SCENARIO.ini [options] [--section.key=value ...]\n\n"
            << (compare ? "Runs the scenario once per case into OUT/<case>/ and writes "
                          "OUT/comparison.csv and OUT/comparison.md.\n"
                        : "Runs the scenario headless; writes OUT/trace.csv, OUT/metrics.json, "
                          "OUT/scenario.ini (every key as used) and OUT/plot.png.\n")
            << "Any scenario key can be set as --section.key=value (see `sliderlab keys`).\n\n"
            << command_options(compare) << "\nexit codes: 0 ok, 2 bad input, 3 diverged\n";
}

CommonOptions parse_common(const std::vector<std::string>& args, bool compare) {
  const CommandLine line = parse_command_line(args, command_options(compare));
  const po::variables_map& vm = line.options;
  CommonOptions options;
  if (vm.count("help")) {
    print_usage(compare);
    options.scenario.clear();
    options.out = "\x01help";
    return options;
  }
  options.scenario_args = line.scenario_keys;
  if (!line.file) throw UsageError("missing SCENARIO.ini (see --help)");
  options.scenario = *line.file;
  if (vm.count("out")) options.out = vm["out"].as<std::string>();
  options.render = vm["render"].as<bool>();
  options.plot = !vm["no-plot"].as<bool>();
  options.quiet = vm["quiet"].as<bool>();
  if (compare) {
    std::string list =
        vm.count("cases") ? vm["cases"].as<std::string>() : "no_friction,uncompensated,compensated";
    size_t start = 0;
    while (start <= list.size()) {
      const size_t comma = list.find(',', start);
      const std::string name = list.substr(start, comma - start);
      bool known = false;
      for (const auto& c : known_cases()) known = known || c.name == name;
      if (!known)
        throw UsageError("command line: --cases: unknown case '" + name + "' (" + case_names() +
                         ")");
      options.cases.push_back(name);
      if (comma == std::string::npos) break;
      start = comma + 1;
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
  run.metrics =
      report::compute_metrics(run.result.trace, tracked_signal(run.scenario), run.scenario.delay);
  run.metrics.diverged = run.result.diverged;
  run.metrics.divergence = run.result.divergence;
  return run;
}

void write_case(const CaseRun& run, const fs::path& dir, bool plot) {
  fs::create_directories(dir);
  report::write_trace_csv(run.result.trace, dir / "trace.csv");
  report::write_file_atomically(dir / "metrics.json", report::metrics_json(run.metrics));
  report::write_file_atomically(dir / "scenario.ini", run.scenario.resolved_ini);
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
  std::printf("  %s control, %s friction (%s), observer %s, %.4g s at dt = %.4g s\n",
              position ? "position" : "velocity", run.scenario.friction_model.c_str(),
              run.scenario.zero_speed.c_str(), run.scenario.observer_enabled ? "on" : "off",
              run.scenario.duration, run.scenario.dt);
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
void render_cases(const std::vector<CaseRun>& runs, const fs::path& out, bool quiet) {
  std::vector<render::Lane> lanes;
  for (const CaseRun& run : runs)
    lanes.push_back({run.name.empty() ? run.scenario.name : run.name, run.result.trace});
  render::RenderOptions options;
  options.out_dir = out / "render";
  const render::RenderResult result = render::render_lanes(lanes, options);
  if (!quiet)
    std::printf("rendered %d frames%s%s\n", result.frames, result.video.empty() ? "" : " -> ",
                result.video.string().c_str());
}
#endif

int execute(const std::vector<std::string>& args, bool compare) {
  CommonOptions options;
  std::vector<std::pair<std::string, scenario::Scenario>> cases;
  try {
    options = parse_common(args, compare);
    if (options.out == "\x01help") return kExitOk;
#ifndef SLIDERLAB_HAVE_RENDER
    if (options.render) throw UsageError("command line: --render: built without rendering");
#endif
    scenario::LoadOptions load;
    load.command_line = options.scenario_args;
    if (!compare) {
      cases.emplace_back("", scenario::load(options.scenario, load));
    } else {
      for (const std::string& name : options.cases) {
        for (const auto& c : known_cases())
          if (c.name == name) load.overrides = c.keys;
        load.overrides_source = "case " + name;
        cases.emplace_back(name, scenario::load(options.scenario, load));
      }
    }
    // designs are checked while loading; building here catches the rest before any output
    for (const auto& [name, s] : cases) scenario::build_simulation(s);
  } catch (const scenario::ScenarioError& e) {
    std::cerr << "sliderlab: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "sliderlab: " << e.what() << "\n";
    return kExitBadInput;
  }

  const scenario::Scenario& first = cases.front().second;
  const fs::path out = !options.out.empty()
                           ? fs::path(options.out)
                           : fs::path("out") / (first.name + (compare ? "-compare" : ""));
  try {
    std::vector<CaseRun> runs;
    for (auto& [name, s] : cases) runs.push_back(simulate(name, s));
    bool diverged = false;
    for (const CaseRun& run : runs) {
      const fs::path dir = compare ? out / run.name : out;
      write_case(run, dir, options.plot);
      if (!options.quiet) print_summary(run, dir);
      diverged = diverged || run.result.diverged;
    }
    if (compare) {
      std::vector<report::CaseMetrics> table;
      for (const CaseRun& run : runs) table.push_back({run.name, run.metrics});
      report::write_file_atomically(out / "comparison.csv", report::comparison_csv(table));
      const std::string markdown = report::comparison_markdown(first.name, table);
      report::write_file_atomically(out / "comparison.md", markdown);
      if (options.plot && report::plotting_available()) {
        std::vector<report::PlotCase> plots;
        for (const CaseRun& run : runs) plots.push_back({run.name, out / run.name / "trace.csv"});
        report::plot_cases(plots, first.name, tracked_signal(first), out / "comparison.png");
      }
      if (!options.quiet) std::cout << "\n" << markdown;
    }
#ifdef SLIDERLAB_HAVE_RENDER
    if (options.render) render_cases(runs, out, options.quiet);
#endif
    return diverged ? kExitDiverged : kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "sliderlab: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace

int run_main(const std::vector<std::string>& args) {
  return execute(args, false);
}
int compare_main(const std::vector<std::string>& args) {
  return execute(args, true);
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
