#include "cli/runs.h"

#include <cstdio>
#include <iostream>

#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "report/metric_table.h"
#include "scenario/describe.h"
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
  app::RunsRequest& r = parsed.options.request;
  r.keys = line.scenario_keys;
  if (!line.file) throw UsageError("missing SCENARIO.ini (see --help)");
  r.scenario = *line.file;
  if (vm.count("out")) r.out = vm["out"].as<std::string>();
  parsed.options.quiet = r.quiet_render = vm["quiet"].as<bool>();
  if (vm["force"].as<bool>()) util::lift_work_limits();
  if (command.shows_runs) {
    if (vm["render"].as<bool>()) {
#ifndef SLIDERLAB_HAVE_RENDER
      throw UsageError("command line: --render: built without rendering", "render");
#endif
      r.render.emplace();
      r.render->width = vm["render-width"].as<int>();
      r.render->height = vm["render-height"].as<int>();
      r.render->fps = vm["render-fps"].as<double>();
      r.render->speed = vm["render-speed"].as<double>();
    }
    r.plot = !vm["no-plot"].as<bool>();
    r.trace_every = vm["trace-every"].as<long>();
    if (r.trace_every < 1)
      throw UsageError("command line: --trace-every: must be a whole number >= 1, not " +
                           std::to_string(r.trace_every),
                       "trace-every");
  }
  parsed.values = std::move(line.options);
  return parsed;
}

void print_summary(const app::Run& run) {
  const report::Metrics& m = run.metrics;
  const scenario::Scenario& s = run.scenario;
  std::printf("%s%s%s\n", s.name.c_str(), run.name.empty() ? "" : " / ", run.name.c_str());
  if (!s.description.empty()) std::printf("  %s\n", s.description.c_str());
  std::printf("  %s, %.4g s at dt = %.4g s\n", scenario::describe_run(s).c_str(), s.duration, s.dt);
  std::fputs(report::run_summary(m).c_str(), stdout);
  if (run.benchmark) std::fputs(sim::benchmark_summary(*run.benchmark).c_str(), stdout);
  std::printf("  -> %s\n", run.dir.string().c_str());
}

void print_render(const app::RenderOutcome& render) {
  std::cout << render.printed;
  std::cerr << render.warnings;  // a warning of a render that went well
}

int exit_code(const app::RunsResult& result) {
  return result.diverged() ? kExitDiverged : kExitOk;
}

}  // namespace sliderlab::cli
