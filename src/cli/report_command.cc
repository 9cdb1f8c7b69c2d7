#include "cli/report_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "check/claim.h"
#include "cli/command_line.h"
#include "cli/exit_codes.h"
#include "cli/output_folder.h"
#include "cli/report_sections.h"
#include "cli/report_sweeps.h"
#include "report/plot.h"
#include "report/sweep_plot.h"
#include "scenario/load.h"
#include "sweep/manifest.h"
#include "sweep/point_measure.h"
#include "sweep/sweep_table.h"
#include "util/atomic_file.h"
#include "util/interrupt.h"
#include "util/natural_order.h"
#include "util/progress.h"

namespace sliderlab::cli {
namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

fs::path canonical_or_given(const fs::path& file) {
  std::error_code error;
  const fs::path canonical = fs::weakly_canonical(file, error);
  return error ? file : canonical;
}

}  // namespace

void ComparedMetrics::add(const fs::path& scenario_file, const std::vector<ComparedCase>& cases) {
  const fs::path key = canonical_or_given(scenario_file);
  for (const ComparedCase& c : cases) by_case_[{key, c.name}] = c.metrics;
}

report::Metrics ComparedMetrics::operator()(const check::PreparedCase& c) const {
  const auto found = by_case_.find({canonical_or_given(c.file), c.c.name});
  if (found != by_case_.end()) {
    ++reused_;
    return found->second;
  }
  ++measured_;
  return sweep::measure_point(c.scenario);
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

struct ReportOptions {
  fs::path dir;
  fs::path out = "out/report";
  bool quiet = false;
  ReportRunOptions run;
};

po::options_description report_options() {
  po::options_description d("report options");
  d.add_options()("help,h", "this help")("out,o", po::value<std::string>(),
                                         "output folder (default out/report)")(
      "render", po::bool_switch(), "also render each experiment's cases to OUT/<scenario>/render")(
      "quiet,q", po::bool_switch(), "print nothing but errors");
  return d;
}

void print_usage(const po::options_description& options) {
  std::cout << "usage: sliderlab report DIR [options]\n\n"
               "Runs every scenario DIR/*.ini as `compare` does (and the sweeps of\n"
               "DIR/report_sweeps.cfg, the analysis of p-p and pi-pi baselines, with --render\n"
               "a video) under OUT/<scenario>/, and writes OUT/index.html: one section per\n"
               "experiment and a summary. The page opens from disk and fetches nothing.\n\n"
            << options << "\nexit codes: 0 ok, 2 bad input, 1 failure\n";
}

std::optional<ReportOptions> parse(const std::vector<std::string>& args) {
  const po::options_description options = report_options();
  CommandLine line = parse_command_line(args, options, Positionals::files_only);
  if (line.options.count("help")) {
    print_usage(options);
    return std::nullopt;
  }
  if (line.files.empty()) throw UsageError("missing DIR, a folder of scenario files (see --help)");
  if (line.files.size() > 1)
    throw UsageError("command line: unexpected argument '" + line.files[1] + "' (one DIR)");
  ReportOptions o;
  o.dir = line.files.front();
  if (line.options.count("out")) o.out = line.options["out"].as<std::string>();
  o.quiet = line.options["quiet"].as<bool>();
  o.run.quiet = o.quiet;
  o.run.render = line.options["render"].as<bool>();
#ifndef SLIDERLAB_HAVE_RENDER
  if (o.run.render) throw UsageError("command line: --render: built without rendering");
#endif
  return o;
}

// the folder's scenario files, in natural order, each loaded (bad input stops here)
std::vector<ReportExperiment> load_experiments(const fs::path& dir) {
  std::error_code error;
  if (!fs::is_directory(dir, error))
    throw UsageError("command line: DIR: '" + dir.string() + "' is not a folder");
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, error))
    if (entry.path().extension() == ".ini" && entry.is_regular_file(error))
      names.push_back(entry.path().filename().string());
  if (error) throw UsageError(dir.string() + ": cannot be read: " + error.message());
  if (names.empty()) throw UsageError(dir.string() + ": holds no scenario file (*.ini)");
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
      throw UsageError(e.file.string() + ": the file name must be [A-Za-z0-9._+-] (its folder)");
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

int report_main(const std::vector<std::string>& args) {
  const std::optional<ReportOptions> options = parse(args);
  if (!options) return kExitOk;
  std::vector<ReportExperiment> experiments = load_experiments(options->dir);
  OutputFolder folder(options->out);
  const fs::path& out = folder.path();
  folder.open();
  report::Page page;
  fs::path named = options->dir.lexically_normal();
  if (named.filename().empty()) named = named.parent_path();
  page.title = "sliderlab report: " + named.filename().string();
  page.subtitle = "sliderlab " + sweep::build_version() + " report of " + options->dir.string() +
                  ", " + std::to_string(experiments.size()) + " experiments" +
                  (options->run.render ? ", with videos" : "");
  util::Progress progress("report", experiments.size(), "experiments", {.quiet = options->quiet});
  ComparedMetrics compared;
  for (const ReportExperiment& e : experiments) {
    util::throw_if_interrupted();
    std::vector<ComparedCase> measured;
    page.sections.push_back(report_experiment(e, out, options->run, measured));
    compared.add(e.file, measured);
    ExperimentClaims claims = experiment_claims(e, std::cref(compared));
    report::Section& section = page.sections.back();
    section.claims = std::move(claims.rows);
    section.claim_sweeps = claim_sweeps(claims.sweeps, e.stem, out, section.files);
    progress.advance();
  }
  progress.finish();
  const std::string html = report::page_html(page);
  check_links(html, out);
  util::write_file_atomically(out / "index.html", html);
  folder.commit();
  if (!options->quiet)
    std::cout << "report: " << experiments.size() << " experiments -> "
              << (out / "index.html").string() << "\n";
  return kExitOk;
}

}  // namespace sliderlab::cli
