#include "app/report_sections.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/analyze.h"
#include "app/output_folder.h"
#include "app/render_request.h"
#include "app/runs.h"
#include "app/sweep.h"
#include "report/folder_layout.h"
#include "report/metric_table.h"
#include "report/plot.h"
#include "scenario/measure.h"
#include "util/interrupt.h"

namespace sliderlab::app {
namespace fs = std::filesystem;
namespace layout = report::layout;

namespace {

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// the length of a section or figure number, digits '.' digits, at text[at] (0: none)
size_t section_number_length(const std::string& text, size_t at) {
  size_t end = at;
  while (end < text.size() && is_digit(text[end])) ++end;
  if (end == at || end >= text.size() || text[end] != '.') return 0;
  const size_t fraction = ++end;
  while (end < text.size() && is_digit(text[end])) ++end;
  return end == fraction ? 0 : end - at;
}

// the length of "Fig. N.N" or "Figs. N.N-N.N" (a hyphen or an en dash, spaces around it
// allowed; the space after the dot optional) at text[at] (0: none)
size_t figure_reference_length(const std::string& text, size_t at) {
  if (text.compare(at, 3, "Fig") != 0) return 0;
  size_t end = at + 3;
  if (end < text.size() && text[end] == 's') ++end;
  if (end >= text.size() || text[end] != '.') return 0;
  ++end;
  if (end < text.size() && text[end] == ' ') ++end;
  const size_t first = section_number_length(text, end);
  if (!first) return 0;
  end += first;
  size_t range = end;
  const auto skip_spaces = [&] {
    while (range < text.size() && std::isspace(static_cast<unsigned char>(text[range]))) ++range;
  };
  skip_spaces();
  if (text.compare(range, 1, "-") == 0)
    range += 1;
  else if (text.compare(range, 3, "\u2013") == 0)
    range += 3;
  else
    return end - at;
  skip_spaces();
  const size_t last = section_number_length(text, range);
  return last ? range + last - at : end - at;
}

}  // namespace

ScenarioHead scenario_head(const std::string& file_text) {
  ScenarioHead head;
  std::istringstream lines(file_text);
  std::string line;
  while (std::getline(lines, line)) {
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    if (line[first] != '#' && line[first] != ';') break;
    const size_t words = line.find_first_not_of("#; \t", first);
    if (words == std::string::npos) continue;
    head.comment += (head.comment.empty() ? "" : " ") + line.substr(words);
  }
  while (!head.comment.empty() && (head.comment.back() == '\r' || head.comment.back() == ' '))
    head.comment.pop_back();
  const std::string& text = head.comment;
  for (size_t at = 0; at < text.size() && head.section.empty(); ++at)
    if ((text[at] == 'S' || text[at] == 's') && text.compare(at + 1, 7, "ection ") == 0)
      if (const size_t length = section_number_length(text, at + 8))
        head.section = text.substr(at + 8, length);
  for (size_t at = 0; at < text.size(); ++at) {
    const size_t length = figure_reference_length(text, at);
    if (!length) continue;
    const std::string found = text.substr(at, length);
    if (head.figures.find(found) == std::string::npos)
      head.figures += (head.figures.empty() ? "" : ", ") + found;
    at += length - 1;
  }
  return head;
}

namespace {

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// a CSV cell as the page shows it: a number at four significant digits, "-" for none
std::string readable(const std::string& cell) {
  if (cell.empty()) return "-";
  char* end = nullptr;
  const double x = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size()) return cell;  // a flag
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

// Each warning line once (compare, sweep and the renderer warn of the same unused key),
// passed on only when the experiment was not interrupted.
class DistinctWarnings : public Listener {
 public:
  void warning(const std::string& line) override {
    if (std::find(lines_.begin(), lines_.end(), line) == lines_.end()) lines_.push_back(line);
  }
  void add_lines(const std::string& text) {
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) warning(line);
  }
  void pass_on(Listener& to) const {
    for (const std::string& line : lines_) to.warning(line);
  }

 private:
  std::vector<std::string> lines_;
};

// a link to out/relative when the file is there (a figure needs gnuplot on PATH)
void add_if_written(std::vector<report::Link>& links, const fs::path& out,
                    const std::string& relative, const std::string& caption) {
  if (fs::exists(out / relative)) links.push_back({relative, caption});
}

// the points' time responses of a one-axis sweep, one case per value
void plot_overlay(const ReportExperiment& e, const ReportSweep& sweep, const SweepResult& swept) {
  if (swept.manifest.axes.size() != 1) return;
  const sweep::Axis& axis = swept.manifest.axes.front();
  const std::string name = axis.key.substr(axis.key.find('.') + 1);
  std::vector<report::PlotCase> cases;
  for (size_t i = 0; i < axis.values.size(); ++i)
    cases.push_back({name + " = " + axis.values[i],
                     swept.out / layout::point_folder(i) / layout::kTrace,
                     e.scenario.observer_enabled, nullptr});
  report::plot_cases(cases, e.scenario.name + ": " + sweep.title,
                     scenario::tracked_signal(e.scenario), swept.out / "overlay.png");
}

void run_sweeps(const ReportExperiment& e, const fs::path& out, report::Section& section,
                Listener& listener) {
  for (const ReportSweep& sweep : e.sweeps) {
    util::throw_if_interrupted();
    const std::string folder = e.stem + "/sweep_" + sweep.name;
    SweepRequest request{.scenario = e.file, .out = out / folder, .grid = sweep.grid};
    for (const std::string& key : sweep.set) request.keys.push_back("--" + key);
    request.traces = sweep.overlay;
    const SweepResult swept = app::sweep(request, listener);
    const std::string caption = sweep.title + " (" + std::to_string(sweep.points) + " points)";
    if (sweep.overlay && report::plotting_available()) {
      plot_overlay(e, sweep, swept);
      add_if_written(section.sweeps, out, folder + "/overlay.png", sweep.title);
    }
    add_if_written(section.sweeps, out, folder + "/" + layout::kSweepPlot, caption);
    section.files.push_back({folder + "/" + layout::kSweepTable, "sweep " + sweep.name + " (csv)"});
  }
}

void run_analysis(const ReportExperiment& e, const fs::path& out, report::Section& section) {
  const scenario::ControllerType type = e.scenario.controller_type;
  if (type != scenario::ControllerType::p_p && type != scenario::ControllerType::pi_pi) return;
  const std::string folder = e.stem + "/analysis";
  OutputFolder written(out / folder);
  const Analysis analysis = analyze(e.scenario);
  written.open();
  write_analysis(analysis, written.path(), true);
  written.commit();
  section.stability_text = analysis_text(analysis);
  add_if_written(section.stability, out, folder + "/" + layout::kNyquistPlot,
                 "Nyquist curves of the loops (analyze)");
  add_if_written(section.stability, out, folder + "/" + layout::kBodePlot,
                 "Bode |L|, |S|, |T| and arg L per loop, margins marked (analyze)");
  section.files.push_back({folder + "/" + layout::kMargins, "margins (csv)"});
}

void render_video(const ReportExperiment& e, const fs::path& out, const ReportRunOptions& options,
                  const std::vector<Run>& runs, report::Section& section,
                  DistinctWarnings& warnings) {
  if (!options.render) return;
  const std::string folder = e.stem + "/" + layout::kRender;
  RenderRequest request;
  request.options.out_dir = out / folder;
  request.options.width = options.video_width;
  request.options.height = options.video_height;
  request.options.png = false;
  for (const Run& run : runs) request.lanes.push_back({run.name, run.dir});
  warnings.add_lines(render_lanes(request, true).warnings);
  if (fs::exists(out / folder / "video.mp4"))
    section.video = report::Link{folder + "/video.mp4",
                                 "the cases as lanes, " + std::to_string(options.video_width) +
                                     " x " + std::to_string(options.video_height) + " px"};
  else
    section.video_note = "no video: ffmpeg is not on PATH";
}

report::Section run_experiment(const ReportExperiment& e, const fs::path& out,
                               const ReportRunOptions& options, std::vector<Run>& compared,
                               DistinctWarnings& warnings) {
  const ScenarioHead head = scenario_head(read_text(e.file));
  report::Section section;
  section.id = e.stem;
  section.title = (head.section.empty() ? "" : "section " + head.section + ": ") + e.scenario.name;
  section.description = e.scenario.description;
  section.comment = head.comment;
  section.figures = head.figures;
  const std::string compare = e.stem + "/compare";
  CompareRequest request;
  request.scenario = e.file;
  request.out = out / compare;
  // the traces kept at about 100 rows a second: enough for a 30 fps video, a tenth of the
  // disk at dt = 1 ms; metrics and figures still use every tick
  request.trace_every = std::max(1L, std::lround(0.01 / e.scenario.dt));
  compared = app::compare(request, warnings).runs;
  section.metrics = metrics_table(compared);
  add_if_written(section.panels, out, compare + "/" + layout::kComparisonPlot,
                 "position against its reference, velocity, force, and actual (solid) against "
                 "estimated (dashed) friction; the cases overlaid");
  section.files.push_back(
      {compare + "/" + layout::kComparisonTable, "metrics of every case (csv)"});
  section.files.push_back({compare + "/" + layout::kComparisonMarkdown, "(markdown)"});
  run_sweeps(e, out, section, warnings);
  util::throw_if_interrupted();
  run_analysis(e, out, section);
  util::throw_if_interrupted();
  render_video(e, out, options, compared, section, warnings);
  return section;
}

}  // namespace

report::Table metrics_table(const std::vector<Run>& runs) {
  std::vector<const report::MetricSpec*> shown;
  for (const report::MetricSpec& spec : report::metric_table())
    if ((spec.outputs & report::kReport) && (spec.outputs & report::kColumns))
      shown.push_back(&spec);
  report::Table table;
  table.columns.push_back("case");
  for (const report::MetricSpec* spec : shown) table.columns.push_back(spec->name);
  for (const Run& run : runs) {
    std::vector<std::string> row{run.name};
    for (const report::MetricSpec* spec : shown)
      row.push_back(readable(report::csv_cell(spec->value(run.metrics))));
    table.rows.push_back(std::move(row));
  }
  return table;
}

report::Section report_experiment(const ReportExperiment& e, const fs::path& out,
                                  const ReportRunOptions& options, std::vector<Run>& compared,
                                  Listener& listener) {
  DistinctWarnings warnings;
  try {
    report::Section section = run_experiment(e, out, options, compared, warnings);
    warnings.pass_on(listener);
    return section;
  } catch (const util::Interrupted&) {
    throw;  // what a sweep says when stopped (how to resume it) is dropped: a report starts afresh
  } catch (...) {
    warnings.pass_on(listener);
    throw;
  }
}

}  // namespace sliderlab::app
