#include "app/runs.h"

#include <algorithm>

#include "app/input_error.h"
#include "app/output_folder.h"
#include "render/render_check.h"
#include "report/folder_layout.h"
#include "report/plot.h"
#include "scenario/cases.h"
#include "scenario/load.h"
#include "scenario/measure.h"

namespace sliderlab::app {
namespace fs = std::filesystem;
namespace layout = report::layout;

namespace {

scenario::LoadOptions load_options(const RunsRequest& request) {
  scenario::LoadOptions load;
  load.command_line = request.keys;
  return load;
}

// Everything checked before any output: the folder may be written, every run's loops
// build, the render options fit the first run's length. Returns the output folder.
fs::path prepare(const RunsRequest& request, const std::string& suffix,
                 std::optional<render::RenderOptions>& render, const std::vector<Run>& runs,
                 Listener& listener) {
  const scenario::Scenario& first = runs.front().scenario;
  fs::path out = request.out ? *request.out : default_output_folder(first.name, suffix);
  check_output_folder(out);
  for (const std::string& line : check_runs(runs)) listener.warning(line);
  if (request.render) {
    render = request.render;
    render->out_dir = out / layout::kRender;
    // checked against a stand-in trace of the run's length
    sim::Trace span;
    span.rows.resize(2);
    span.rows[1].t = first.duration - first.dt;
    try {
      render::validate_render({{first.name, span}}, *render);
    } catch (const std::runtime_error& e) {
      throw InputError(std::string("command line: --render-*: ") + e.what(), "render");
    }
  }
  // gnuplot starts while the runs simulate (its start-up is longer than a 4.1 run)
  if (request.plot) report::start_gnuplot_early();
  return out;
}

RenderOutcome render_runs(const std::vector<Run>& runs,
                          const std::optional<render::RenderOptions>& render, bool quiet) {
  if (!render) return {};
  RenderRequest request{{}, *render};
  for (const Run& run : runs)
    request.lanes.push_back({run.name.empty() ? run.scenario.name : run.name, run.dir});
  return render_lanes(request, quiet);
}

std::string shortened(const std::string& name) {
  return name.size() > 40
             ? name.substr(0, 40) + "...(" + std::to_string(name.size()) + " characters)"
             : name;
}

// the cases named among the file's, each checked before any is loaded
std::vector<const scenario::Case*> chosen_cases(const CompareRequest& request,
                                                const scenario::CaseSet& set) {
  const std::vector<std::string>& names = request.cases ? *request.cases : set.defaults;
  std::vector<const scenario::Case*> cases;
  for (const std::string& name : names) {
    cases.push_back(set.find(name));
    if (!cases.back())
      throw InputError(
          "command line: --cases: unknown case '" + shortened(name) + "' (" + set.names() + ")",
          "cases");
    if (std::find(cases.begin(), cases.end() - 1, cases.back()) != cases.end() - 1)
      throw InputError("command line: --cases: '" + name + "' is given twice", "cases");
  }
  return cases;
}

// the overlaid figure, from each run's columns recorded as it ran
void plot_comparison(const std::vector<Run>& runs,
                     const std::vector<report::PlotRecorder>& overlays, const fs::path& out) {
  if (overlays.empty()) return;
  std::vector<const report::PlotRecorder*> cases;
  cases.reserve(overlays.size());
  for (const report::PlotRecorder& overlay : overlays) cases.push_back(&overlay);
  report::plot_recorded(cases, runs.front().scenario.name, out / layout::kComparisonPlot);
}

}  // namespace

RunsResult run(const RunsRequest& request, Listener& listener) {
  RunsResult result;
  result.runs.push_back({"", scenario::load(request.scenario, load_options(request))});
  std::optional<render::RenderOptions> render;
  OutputFolder folder(prepare(request, "", render, result.runs, listener));
  result.out = folder.path();
  folder.open();
  write_run(result.runs.front(), result.out,
            {.plot = request.plot, .trace_every = request.trace_every});
  result.render = render_runs(result.runs, render, request.quiet_render);
  folder.commit();
  return result;
}

RunsResult compare(const CompareRequest& request, Listener& listener) {
  RunsResult result;
  std::vector<Run>& runs = result.runs;
  const scenario::CaseSet set = scenario::cases_of(request.scenario);
  for (const scenario::Case* c : chosen_cases(request, set))
    runs.push_back({c->name, scenario::load(request.scenario,
                                            scenario::with_case(load_options(request), *c))});
  std::optional<render::RenderOptions> render;
  OutputFolder folder(prepare(request, "-compare", render, runs, listener));
  const fs::path& out = result.out = folder.path();
  // each run keeps only its columns for the overlaid figure, on the span of them all
  std::vector<report::PlotRecorder> overlays;
  if (request.plot && report::plotting_available()) {
    const report::PlotAxis span = plot_axis(runs);
    for (const Run& run : runs)
      overlays.emplace_back(run.name, run.scenario.observer_enabled,
                            scenario::tracked_signal(run.scenario), span);
  }
  folder.open();
  listener.started("compare", runs.size(), "cases");
  std::vector<std::vector<std::string>> labels;
  for (size_t i = 0; i < runs.size(); ++i) {
    Run& run = runs[i];
    write_run(run, out / run.name,
              {.plot = request.plot,
               .trace_every = request.trace_every,
               .overlay = overlays.empty() ? nullptr : &overlays[i]});
    listener.run_written(run);
    labels.push_back({run.name});
    listener.advanced(1, run.metrics.diverged ? 1 : 0);
  }
  listener.finished();
  result.markdown = write_table(out, layout::kComparison, {"case"}, labels, runs);
  plot_comparison(runs, overlays, out);
  result.render = render_runs(runs, render, request.quiet_render);
  folder.commit();
  return result;
}

}  // namespace sliderlab::app
