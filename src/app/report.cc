#include "app/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "app/input_error.h"
#include "app/output_folder.h"
#include "app/report_sweeps.h"
#include "check/claim.h"
#include "report/plot.h"
#include "report/sweep_plot.h"
#include "scenario/load.h"
#include "scenario/measure.h"
#include "sweep/manifest.h"
#include "sweep/sweep_table.h"
#include "util/atomic_file.h"
#include "util/interrupt.h"
#include "util/natural_order.h"

namespace sliderlab::app {
namespace fs = std::filesystem;

namespace {

fs::path canonical_or_given(const fs::path& file) {
  std::error_code error;
  const fs::path canonical = fs::weakly_canonical(file, error);
  return error ? file : canonical;
}

}  // namespace

void ComparedMetrics::add(const fs::path& scenario_file, const std::vector<Run>& runs) {
  const fs::path key = canonical_or_given(scenario_file);
  for (const Run& run : runs) by_case_[{key, run.name}] = run.metrics;
}

report::Metrics ComparedMetrics::operator()(const check::PreparedCase& c) const {
  const auto found = by_case_.find({canonical_or_given(c.file), c.c.name});
  if (found != by_case_.end()) {
    ++reused_;
    return found->second;
  }
  ++measured_;
  return scenario::measure(c.scenario).metrics;
}

ExperimentClaims experiment_claims(const ReportExperiment& experiment,
                                   const check::CaseRunner& run_case) {
  check::CheckOptions options;
  options.run_case = run_case;
  check::ScenarioCheck checked = check::run_check(experiment.claims, options);
  ExperimentClaims claims;
  claims.rows.reserve(checked.claims.size());
  for (const check::ClaimResult& c : checked.claims)
    claims.rows.push_back(
        {c.name, c.reference, c.text, c.expression, c.expected_holds, c.observed_holds, c.margin});
  claims.sweeps = std::move(checked.sweeps);
  return claims;
}

namespace {

// a metric's value as the table shows it; none (a run that never settles) as "-"
std::string cell_text(double value) {
  if (!std::isfinite(value)) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

std::string sweep_caption(const check::SweepResult& result) {
  std::string axes;
  for (const std::string& key : result.keys) axes += (axes.empty() ? "" : " x ") + key;
  return "sweep " + result.name + (result.figure.empty() ? "" : " (" + result.figure + ")") + ": " +
         (result.meaning.empty() ? "" : result.meaning + "; ") + axes + ", " +
         std::to_string(result.values.size()) + " points";
}

}  // namespace

std::vector<report::ClaimSweep> claim_sweeps(const std::vector<check::SweepResult>& sweeps,
                                             const std::string& stem, const fs::path& out,
                                             std::vector<report::Link>& files) {
  std::vector<report::ClaimSweep> shown;
  const std::string folder = stem + "/claim_sweeps";
  for (const check::SweepResult& result : sweeps) {
    report::ClaimSweep s{sweep_caption(result), {result.keys, {}}, {}};
    for (const std::string& metric : result.metrics_read) s.points.columns.push_back(metric);
    // each metric read, at every point in grid order
    std::vector<std::vector<double>> read(result.metrics_read.size());
    std::string csv = sweep::header_line(result.keys);  // as `sweep` writes its points
    for (size_t p = 0; p < result.values.size(); ++p) {
      const std::map<std::string, double> values = check::metric_values(result.metrics.at(p));
      std::vector<std::string> row = result.values[p];
      for (size_t m = 0; m < result.metrics_read.size(); ++m) {
        const double value = values.at(result.metrics_read[m]);
        read[m].push_back(value);
        row.push_back(cell_text(value));
      }
      s.points.rows.push_back(std::move(row));
      csv += sweep::row_line(p, result.values[p], result.metrics[p]);
    }
    fs::create_directories(out / folder);
    const std::string csv_path = folder + "/" + result.name + ".csv";
    util::write_file_atomically(out / csv_path, csv);
    files.push_back({csv_path, "sweep " + result.name + " points (csv)"});
    if (report::plotting_available()) {
      std::vector<report::SweepPlotAxis> axes;
      size_t stride = result.values.size();
      for (size_t a = 0; a < result.keys.size(); ++a) {
        stride /= result.axis_lengths[a];
        std::vector<std::string> values;
        for (size_t i = 0; i < result.axis_lengths[a]; ++i)
          values.push_back(result.values[i * stride][a]);
        axes.push_back({result.keys[a], std::move(values)});
      }
      for (size_t m = 0; m < result.metrics_read.size(); ++m) {
        const std::string png = folder + "/" + result.name + "_" + result.metrics_read[m] + ".png";
        report::plot_sweep(axes, read[m], result.metrics_read[m],
                           "sweep " + result.name + ": " + result.metrics_read[m], out / png);
        const bool gaps =
            std::any_of(read[m].begin(), read[m].end(), [](double v) { return !std::isfinite(v); });
        s.figures.push_back({png, result.metrics_read[m] + " over the sweep " + result.name +
                                      (gaps ? "; grey, and - in the table: no value there (a "
                                              "settling time: the run does not settle)"
                                            : "")});
      }
    }
    shown.push_back(std::move(s));
  }
  return shown;
}

namespace {

// the folder's scenario files, in natural order, each loaded (bad input stops here)
std::vector<ReportExperiment> load_experiments(const fs::path& dir) {
  std::error_code error;
  if (!fs::is_directory(dir, error))
    throw InputError("command line: DIR: '" + dir.string() + "' is not a folder");
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, error))
    if (entry.path().extension() == ".ini" && entry.is_regular_file(error))
      names.push_back(entry.path().filename().string());
  if (error) throw InputError(dir.string() + ": cannot be read: " + error.message());
  if (names.empty()) throw InputError(dir.string() + ": holds no scenario file (*.ini)");
  std::sort(names.begin(), names.end(), util::natural_less);
  const std::vector<ReportSweep> sweeps = load_report_sweeps(dir, names);
  std::vector<ReportExperiment> experiments;
  for (const std::string& name : names) {
    ReportExperiment e{dir / name,
                       fs::path(name).stem().string(),
                       scenario::load(dir / name),
                       {},
                       check::prepare_check(dir / name)};
    if (safe_folder_name(e.stem) != e.stem)
      throw InputError(e.file.string() + ": the file name must be [A-Za-z0-9._+-] (its folder)");
    for (const ReportSweep& sweep : sweeps)
      if (sweep.scenario == name) e.sweeps.push_back(sweep);
    experiments.push_back(std::move(e));
  }
  return experiments;
}

// every file the page links to is there: a missing one is a bug, not a page to keep
void check_links(const std::string& html, const fs::path& out) {
  for (const std::string& link : report::page_links(html))
    if (link.front() != '#' && !fs::exists(out / link))
      throw std::runtime_error("report: the page links to " + link + ", which was not written");
}

}  // namespace

ReportResult report(const ReportRequest& request, Listener& listener) {
  std::vector<ReportExperiment> experiments = load_experiments(request.dir);
  OutputFolder folder(request.out);
  const fs::path& out = folder.path();
  folder.open();
  report::Page page;
  fs::path named = request.dir.lexically_normal();
  if (named.filename().empty()) named = named.parent_path();
  page.title = "sliderlab report: " + named.filename().string();
  page.subtitle = "sliderlab " + sweep::build_version() + " report of " + request.dir.string() +
                  ", " + std::to_string(experiments.size()) + " experiments" +
                  (request.run.render ? ", with videos" : "");
  listener.started("report", experiments.size(), "experiments");
  ComparedMetrics compared;
  for (const ReportExperiment& e : experiments) {
    util::throw_if_interrupted();
    std::vector<Run> runs;
    page.sections.push_back(report_experiment(e, out, request.run, runs, listener));
    compared.add(e.file, runs);
    ExperimentClaims claims = experiment_claims(e, std::cref(compared));
    report::Section& section = page.sections.back();
    section.claims = std::move(claims.rows);
    section.claim_sweeps = claim_sweeps(claims.sweeps, e.stem, out, section.files);
    listener.advanced(1, 0);
  }
  listener.finished();
  const std::string html = report::page_html(page);
  check_links(html, out);
  util::write_file_atomically(out / "index.html", html);
  folder.commit();
  return {out / "index.html", experiments.size()};
}

}  // namespace sliderlab::app
