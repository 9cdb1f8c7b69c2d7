#include "cli/report_sections.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>
#include <iostream>
#include <optional>
#include <regex>
#include <sstream>

#include "cli/analyze_command.h"
#include "cli/command_line.h"
#include "cli/compare_command.h"
#include "cli/sweep_command.h"
#include "report/metric_table.h"
#include "report/plot.h"
#include "util/interrupt.h"
#ifdef SLIDERLAB_HAVE_RENDER
#include "cli/render_command.h"
#endif

namespace sliderlab::cli {
namespace fs = std::filesystem;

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
  std::smatch match;
  if (std::regex_search(head.comment, match, std::regex(R"([Ss]ection ([0-9]+\.[0-9]+))")))
    head.section = match[1];
  const std::regex figure(R"(Figs?\. ?[0-9]+\.[0-9]+(\s*[-–]\s*[0-9]+\.[0-9]+)?)");
  for (auto it = std::sregex_iterator(head.comment.begin(), head.comment.end(), figure);
       it != std::sregex_iterator(); ++it) {
    const std::string found = it->str();
    if (head.figures.find(found) == std::string::npos)
      head.figures += (head.figures.empty() ? "" : ", ") + found;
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

std::vector<std::vector<std::string>> csv_rows(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(csv);
  std::string line;
  while (std::getline(lines, line))
    if (!line.empty()) rows.push_back(split_list(line));
  return rows;
}

std::string readable(const std::string& cell) {
  if (cell.empty()) return "-";
  char* end = nullptr;
  const double x = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size()) return cell;  // a label or a flag
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

// what a command prints, kept for the page (stdout) or for the report to pass on (stderr)
class CapturedStream {
 public:
  explicit CapturedStream(std::ostream& stream)
      : stream_(stream), old_(stream.rdbuf(buffer_.rdbuf())) {}
  ~CapturedStream() { stream_.rdbuf(old_); }
  CapturedStream(const CapturedStream&) = delete;
  CapturedStream& operator=(const CapturedStream&) = delete;
  std::string text() const { return buffer_.str(); }

 private:
  std::ostringstream buffer_;
  std::ostream& stream_;
  std::streambuf* old_;
};

// each line once: compare, sweep and analyze warn of the same unused key
std::string distinct_lines(const std::string& text) {
  std::istringstream lines(text);
  std::vector<std::string> seen;
  std::string line, out;
  while (std::getline(lines, line))
    if (std::find(seen.begin(), seen.end(), line) == seen.end()) {
      seen.push_back(line);
      out += line + "\n";
    }
  return out;
}

// a link to out/relative when the file is there (a figure needs gnuplot on PATH)
void add_if_written(std::vector<report::Link>& links, const fs::path& out,
                    const std::string& relative, const std::string& caption) {
  if (fs::exists(out / relative)) links.push_back({relative, caption});
}

// the points' time responses of a one-axis sweep, one case per value
void plot_overlay(const ReportExperiment& e, const ReportSweep& sweep, const fs::path& dir) {
  const std::vector<std::vector<std::string>> rows = csv_rows(read_text(dir / "sweep.csv"));
  if (rows.size() < 2 || rows.front().size() < 2) return;
  const std::string key = rows.front()[1];
  std::vector<report::PlotCase> cases;
  for (size_t i = 1; i < rows.size(); ++i) {
    char folder[32];
    std::snprintf(folder, sizeof folder, "point_%03zu", i - 1);
    cases.push_back({key.substr(key.find('.') + 1) + " = " + rows[i][1], dir / folder / "trace.csv",
                     e.scenario.observer_enabled, nullptr});
  }
  const report::TrackedSignal tracked = e.scenario.position_mode()
                                            ? report::TrackedSignal::position
                                            : report::TrackedSignal::velocity;
  report::plot_cases(cases, e.scenario.name + ": " + sweep.title, tracked, dir / "overlay.png");
}

void run_sweeps(const ReportExperiment& e, const fs::path& out, report::Section& section) {
  for (const ReportSweep& sweep : e.sweeps) {
    util::throw_if_interrupted();
    const std::string folder = e.stem + "/sweep_" + sweep.name;
    std::vector<std::string> args{e.file.string(), "--out", (out / folder).string(), "-q"};
    for (const std::string& axis : sweep.grid) args.insert(args.end(), {"--grid", axis});
    for (const std::string& key : sweep.set) args.push_back("--" + key);
    if (sweep.overlay) args.push_back("--traces");
    sweep_main(args);
    const std::string caption = sweep.title + " (" + std::to_string(sweep.points) + " points)";
    if (sweep.overlay && report::plotting_available()) {
      plot_overlay(e, sweep, out / folder);
      add_if_written(section.sweeps, out, folder + "/overlay.png", sweep.title);
    }
    add_if_written(section.sweeps, out, folder + "/sweep.png", caption);
    section.files.push_back({folder + "/sweep.csv", "sweep " + sweep.name + " (csv)"});
  }
}

void run_analysis(const ReportExperiment& e, const fs::path& out, report::Section& section) {
  const scenario::ControllerType type = e.scenario.controller_type;
  if (type != scenario::ControllerType::p_p && type != scenario::ControllerType::pi_pi) return;
  const std::string folder = e.stem + "/analysis";
  std::string printed;
  {
    CapturedStream captured(std::cout);
    analyze_main({e.file.string(), "--out", (out / folder).string()});
    printed = captured.text();
  }
  // the last line names the folder it wrote: the links say that already
  const size_t wrote = printed.rfind("wrote ");
  if (wrote != std::string::npos) printed.erase(wrote);
  section.stability_text = printed;
  add_if_written(section.stability, out, folder + "/nyquist.png",
                 "Nyquist curves of the loops (analyze)");
  add_if_written(section.stability, out, folder + "/bode.png",
                 "Bode |L|, |S|, |T| and arg L per loop, margins marked (analyze)");
  section.files.push_back({folder + "/margins.csv", "margins (csv)"});
}

void render_video(const ReportExperiment& e, const fs::path& out, const ReportRunOptions& options,
                  report::Section& section) {
  if (!options.render) return;
#ifdef SLIDERLAB_HAVE_RENDER
  const std::string folder = e.stem + "/render";
  render::RenderOptions render_options;
  render_options.out_dir = out / folder;
  render_options.width = options.video_width;
  render_options.height = options.video_height;
  render_options.png = false;
  std::vector<RenderLaneFolder> lanes;  // one per case compare ran, in its table's order
  for (const std::vector<std::string>& row : section.metrics.rows)
    lanes.push_back({row.front(), out / e.stem / "compare" / row.front()});
  render_lane_folders(lanes, render_options, true);
  if (fs::exists(out / folder / "video.mp4"))
    section.video = report::Link{folder + "/video.mp4",
                                 "the cases as lanes, " + std::to_string(options.video_width) +
                                     " x " + std::to_string(options.video_height) + " px"};
  else
    section.video_note = "no video: ffmpeg is not on PATH";
#else
  (void)e;
  (void)out;
  section.video_note = "no video: built without rendering";
#endif
}

}  // namespace

report::Table metrics_table(const std::string& comparison_csv) {
  static const std::vector<std::string> kShown = report::metric_names(report::kReport);
  const std::vector<std::vector<std::string>> rows = csv_rows(comparison_csv);
  report::Table table;
  if (rows.empty()) return table;
  std::vector<size_t> picked{0};  // the case
  for (const std::string& name : kShown)
    for (size_t i = 1; i < rows.front().size(); ++i)
      if (rows.front()[i] == name) picked.push_back(i);
  for (const size_t i : picked) table.columns.push_back(rows.front()[i]);
  for (size_t r = 1; r < rows.size(); ++r) {
    std::vector<std::string> row;
    row.reserve(picked.size());
    for (const size_t i : picked) row.push_back(i < rows[r].size() ? readable(rows[r][i]) : "-");
    row.front() = rows[r].front();
    table.rows.push_back(row);
  }
  return table;
}

namespace {

report::Section run_experiment(const ReportExperiment& e, const fs::path& out,
                               const ReportRunOptions& options,
                               std::vector<ComparedCase>& measured) {
  const ScenarioHead head = scenario_head(read_text(e.file));
  report::Section section;
  section.id = e.stem;
  section.title = (head.section.empty() ? "" : "section " + head.section + ": ") + e.scenario.name;
  section.description = e.scenario.description;
  section.comment = head.comment;
  section.figures = head.figures;
  const std::string compare = e.stem + "/compare";
  // the traces kept at about 100 rows a second: enough for a 30 fps video, a tenth of the
  // disk at dt = 1 ms; metrics and figures still use every tick
  const long every = std::max(1L, std::lround(0.01 / e.scenario.dt));
  compare_cases({e.file.string(), "--out", (out / compare).string(), "-q", "--trace-every",
                 std::to_string(every)},
                measured);
  section.metrics = metrics_table(read_text(out / compare / "comparison.csv"));
  add_if_written(section.panels, out, compare + "/comparison.png",
                 "position against its reference, velocity, force, and actual (solid) against "
                 "estimated (dashed) friction; the cases overlaid");
  section.files.push_back({compare + "/comparison.csv", "metrics of every case (csv)"});
  section.files.push_back({compare + "/comparison.md", "(markdown)"});
  run_sweeps(e, out, section);
  util::throw_if_interrupted();
  run_analysis(e, out, section);
  util::throw_if_interrupted();
  render_video(e, out, options, section);
  return section;
}

}  // namespace

report::Section report_experiment(const ReportExperiment& e, const fs::path& out,
                                  const ReportRunOptions& options,
                                  std::vector<ComparedCase>& measured) {
  // the commands' warnings are the report's to print (none with -q), each once; what a
  // sweep says when stopped (how to resume it) is dropped: a report starts afresh
  std::string said;
  std::exception_ptr failure;
  std::optional<report::Section> section;
  {
    const CapturedStream captured(std::cerr);
    try {
      section = run_experiment(e, out, options, measured);
    } catch (const util::Interrupted&) {
      throw;
    } catch (...) {
      failure = std::current_exception();
    }
    said = captured.text();
  }
  if (!options.quiet) std::cerr << distinct_lines(said);
  if (failure) std::rethrow_exception(failure);
  return std::move(*section);
}

}  // namespace sliderlab::cli
