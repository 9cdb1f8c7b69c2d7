#include "report/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "report/decimate.h"
#include "util/atomic_file.h"
#include "util/child_process.h"
#include "util/decimal.h"

namespace sliderlab::report {

bool plotting_available() {
  return util::find_program("gnuplot").has_value();
}

std::string gnuplot_quote(const std::string& text) {
  std::string out = "'";
  // a control character (a newline in a scenario name) would end the command
  for (char c : text)
    out += c == '\'' ? std::string("''")
                     : std::string(1, static_cast<unsigned char>(c) < 0x20 ? ' ' : c);
  return out + "'";
}

namespace {

// gnuplot's allocations from the heap, in huge pages, never handed back: a figure then
// takes some 1 400 page faults instead of 8 000 (each costly on a virtual machine), about
// a third of gnuplot's time
std::string gnuplot_tunables() {
  const char* kOurs =
      "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=4294967295:"
      "glibc.malloc.trim_threshold=4294967295";
  const char* theirs = std::getenv("GLIBC_TUNABLES");
  return std::string("GLIBC_TUNABLES=") + (theirs && *theirs ? std::string(theirs) + ":" : "") +
         kOurs;
}

// A first tiny figure to nowhere loads cairo, pango and the font while nothing waits for
// it; `reset` then leaves no trace of it in the figure that follows.
constexpr const char* kWarmUp =
    "set terminal pngcairo noenhanced size 64,64 font 'DejaVu Sans,10'\n"
    "set output '/dev/null'\nplot 0 title 't'\nset output\nreset\n";

// gnuplot reading commands from its stdin, warmed up
std::unique_ptr<util::ChildProcess> start_gnuplot() {
  auto gnuplot = std::make_unique<util::ChildProcess>(
      std::vector<std::string>{"gnuplot"}, util::ChildOptions{.stdout_path = "/dev/null",
                                                              .stderr_path = "/dev/null",
                                                              .environment = {gnuplot_tunables()}});
  gnuplot->write(kWarmUp, std::strlen(kWarmUp));
  return gnuplot;
}

// the gnuplot start_gnuplot_early started, until a figure takes it
std::mutex spare_mutex;
std::unique_ptr<util::ChildProcess> spare_gnuplot;

std::unique_ptr<util::ChildProcess> take_gnuplot() {
  {
    const std::lock_guard<std::mutex> lock(spare_mutex);
    if (spare_gnuplot) return std::move(spare_gnuplot);
  }
  return start_gnuplot();
}

}  // namespace

void start_gnuplot_early() {
  const std::lock_guard<std::mutex> lock(spare_mutex);
  if (spare_gnuplot || !plotting_available()) return;
  try {
    spare_gnuplot = start_gnuplot();
  } catch (const std::runtime_error&) {
    // the figure starts its own and reports what stops it
  }
}

void gnuplot_png(const std::filesystem::path& png, int width, int height,
                 const std::string& commands) {
  // gnuplot writes the temporary itself; it becomes png only once gnuplot has succeeded
  util::StagedPath staged(png);
  std::ostringstream g;
  g << "set terminal pngcairo noenhanced size " << width << "," << height
    << " font 'DejaVu Sans,10'\nset output " << gnuplot_quote(staged.temporary().string()) << "\n"
    << commands;
  // gnuplot reads a script from a pipe one byte per system call (0.55 s for the 290 kB of
  // a 4.1 figure) but a file buffered (0.05 s): hand it a file, removed afterwards, by a
  // one-line `load` on the pipe
  util::StagedPath script(png.string() + ".gp");
  {
    std::ofstream out(script.temporary());
    out << g.str();
    if (!out.flush()) throw std::runtime_error(png.string() + ": cannot write the gnuplot script");
  }
  const std::unique_ptr<util::ChildProcess> gnuplot = take_gnuplot();
  const std::string load = "load " + gnuplot_quote(script.temporary().string()) + "\n";
  gnuplot->write(load.data(), load.size());  // a gnuplot that died early fails its wait
  const int status = gnuplot->wait();
  if (status != 0)
    throw std::runtime_error(png.string() + ": gnuplot failed (exit " + std::to_string(status) +
                             ")");
  staged.commit();
}

int PlotLayout::height(size_t panels) const {
  const int n = static_cast<int>(panels);
  return top + n * panel_height + (n - 1) * panel_gap + bottom;
}

const std::vector<std::string>& case_colours() {
  // Okabe-Ito, told apart with colour-blind vision too
  static const std::vector<std::string> colours = {"#0072B2", "#D55E00", "#009E73",
                                                   "#CC79A7", "#E69F00", "#56B4E9"};
  return colours;
}

namespace {

using Value = std::function<double(const sim::TraceRow&)>;

struct SeriesSpec {
  std::string label;  // legend text after the case name
  Value value;
  int dash = 1;  // gnuplot dash type: 1 solid, 2 dashed
  bool needs_estimate = false;
};

struct PanelSpec {
  std::string ylabel;
  std::string reference_label;  // "" for none
  Value reference;              // drawn once, from the first trace
  std::vector<SeriesSpec> series;
};

std::vector<PanelSpec> panels_for(sim::TrackedSignal tracked) {
  const Value r_p = [](const sim::TraceRow& r) { return r.r_p; };
  const Value r_v = [](const sim::TraceRow& r) { return r.r_v; };
  const SeriesSpec v{"v", [](const sim::TraceRow& r) { return r.v; }};
  std::vector<PanelSpec> panels;
  if (tracked == sim::TrackedSignal::position) {
    panels.push_back(
        {"position (m)", "r_p", r_p, {{"p", [](const sim::TraceRow& r) { return r.p; }}}});
    panels.push_back({"velocity (m/s)", "", nullptr, {v}});
  } else {
    panels.push_back({"velocity (m/s)", "r_v", r_v, {v}});
  }
  panels.push_back(
      {"force (N)",
       "",
       nullptr,
       {{"u", [](const sim::TraceRow& r) { return r.u; }},
        {"u_delayed+F_comp", [](const sim::TraceRow& r) { return r.u_delayed + r.F_comp; }, 2}}});
  panels.push_back({"friction (N)",
                    "",
                    nullptr,
                    {{"F", [](const sim::TraceRow& r) { return r.F; }},
                     {"F_hat", [](const sim::TraceRow& r) { return r.F_hat; }, 2, true}}});
  return panels;
}

// One curve of a panel, decimated.
struct Curve {
  std::string title;
  std::string colour;
  int dash = 1;
  std::vector<Column> columns;
  bool reference = false;  // drawn thinner, over the cases, listed first
  Envelope envelope;
};

// [low, high] of every curve, widened by margin x span on each side (a flat panel by
// margin x its level, or by margin when that is 0).
std::pair<double, double> y_range(const std::vector<Curve>& curves, double margin) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const Curve& c : curves)
    for (const Column& column : c.columns) {
      low = std::min(low, column.min);
      high = std::max(high, column.max);
    }
  if (!(low <= high)) return {-1.0, 1.0};
  double span = high - low;
  if (span <= 0) span = std::max(std::abs(high), 1.0);
  return {low - margin * span, high + margin * span};
}

void append_number(std::string& out, double x) {
  util::append_shortest_decimal(out, x);
}

// $name datablocks of the curve's lines and bands ("" when it has none of that kind).
void write_data(std::string& out, const std::string& name, const Envelope& e) {
  if (!e.lines.empty()) {
    out += "$" + name + "_line << EOD\n";
    for (const auto& line : e.lines) {
      for (const LinePoint& p : line) {
        append_number(out, p.t);
        out += ' ';
        append_number(out, p.y);
        out += '\n';
      }
      out += '\n';  // a blank line breaks the polyline
    }
    out += "EOD\n";
  }
  if (!e.bands.empty()) {
    out += "$" + name + "_band << EOD\n";
    for (const auto& band : e.bands) {
      for (const BandRow& b : band) {
        append_number(out, b.t);
        out += ' ';
        append_number(out, b.low);
        out += ' ';
        append_number(out, b.high);
        out += '\n';
      }
      out += '\n';
    }
    out += "EOD\n";
  }
}

std::string screen(double px, double total) {
  std::string out;
  append_number(out, std::round(px) / total);
  return out;
}

}  // namespace

PlotAxis PlotAxis::spanning(double t0, double t1) {
  if (!(t1 > t0)) t1 = t0 + 1;  // a run stopped at its first tick still gets an axis
  return {t0, t1};
}

PlotAxis PlotAxis::of_run(long ticks, double dt) {
  return spanning(0.0, static_cast<double>(ticks - 1) * dt);
}

PlotRecorder::PlotRecorder(std::string name, bool estimate, sim::TrackedSignal tracked,
                           PlotAxis axis, const PlotLayout& layout)
    : name_(std::move(name)), estimate_(estimate), tracked_(tracked), axis_(axis) {
  const int width = layout.plot_width();
  for (const PanelSpec& panel : panels_for(tracked)) {
    series_.emplace_back();
    for (const SeriesSpec& s : panel.series)
      if (!s.needs_estimate || estimate) series_.back().emplace_back(axis.t0, axis.t1, width);
    references_.emplace_back(axis.t0, axis.t1, width);
  }
}

void PlotRecorder::add(const sim::TraceRow& row, double) {
  static const std::vector<PanelSpec> position = panels_for(sim::TrackedSignal::position);
  static const std::vector<PanelSpec> velocity = panels_for(sim::TrackedSignal::velocity);
  const std::vector<PanelSpec>& panels =
      tracked_ == sim::TrackedSignal::position ? position : velocity;
  for (size_t i = 0; i < panels.size(); ++i) {
    size_t k = 0;
    for (const SeriesSpec& s : panels[i].series)
      if (!s.needs_estimate || estimate_) series_[i][k++].add(row.t, s.value(row));
    if (panels[i].reference) references_[i].add(row.t, panels[i].reference(row));
  }
}

const std::vector<Column>& PlotRecorder::reference(size_t panel) const {
  return references_[panel].columns();
}

std::string recorded_plot_script(const std::vector<const PlotRecorder*>& cases,
                                 const std::string& title, const PlotLayout& layout) {
  const std::vector<PanelSpec> panels = panels_for(cases.front()->tracked());
  const double height = layout.height(panels.size());
  const double width = layout.width;
  const auto [t0, t1] = cases.front()->axis();
  const int plot_height = layout.panel_height;

  std::string data;
  std::ostringstream g;
  g << "set multiplot title " << gnuplot_quote(title) << "\nset grid\nset xrange ["
    << util::shortest_decimal(t0) << ":" << util::shortest_decimal(t1) << "]\n"
    << "set lmargin at screen " << screen(layout.left, width) << "\nset rmargin at screen "
    << screen(layout.left + layout.plot_width(), width) << "\n";
  for (size_t i = 0; i < panels.size(); ++i) {
    const PanelSpec& panel = panels[i];
    std::vector<Curve> curves;
    for (size_t c = 0; c < cases.size(); ++c) {
      size_t k = 0;
      const std::string& name = cases[c]->name();
      for (const SeriesSpec& s : panel.series) {
        if (s.needs_estimate && !cases[c]->estimate()) continue;
        curves.push_back({name.empty() ? s.label : name + " " + s.label,
                          case_colours()[c % case_colours().size()],
                          s.dash,
                          cases[c]->series(i)[k++].columns(),
                          false,
                          {}});
      }
    }
    if (panel.reference)  // last, drawn over the curves that reach it
      curves.push_back({panel.reference_label, "black", 2, cases.front()->reference(i), true, {}});
    const auto [low, high] = y_range(curves, layout.margin);
    const double pixel = (high - low) / plot_height;

    const double top_px = layout.top + static_cast<double>(i) * (plot_height + layout.panel_gap);
    g << "set tmargin at screen " << screen(height - top_px, height) << "\nset bmargin at screen "
      << screen(height - top_px - plot_height, height) << "\nset yrange ["
      << util::shortest_decimal(low) << ":" << util::shortest_decimal(high) << "]\nset ylabel "
      << gnuplot_quote(panel.ylabel) << "\n"
      << (i + 1 == panels.size() ? "set xlabel 't (s)'\n" : "unset xlabel\n")
      << "set key at screen " << screen(layout.left + layout.plot_width() + 12, width) << ", "
      << screen(height - top_px, height) << " left top Left reverse samplen 3\n";
    // bands first, under every line; then the lines; the legend from key entries
    std::string bands, lines, keys;
    for (size_t k = 0; k < curves.size(); ++k) {
      Curve& curve = curves[k];
      curve.envelope = envelope(curve.columns, pixel);
      const std::string name = "p" + std::to_string(i) + "c" + std::to_string(k);
      write_data(data, name, curve.envelope);
      const std::string colour = " lc rgb '" + curve.colour + "'";
      if (!curve.envelope.bands.empty())
        bands += "$" + name + "_band using 1:2:3 with filledcurves fc rgb '" + curve.colour +
                 "' fs transparent solid 0.3 noborder notitle, ";
      if (!curve.envelope.lines.empty())
        lines += "$" + name + "_line using 1:2 with lines lw " + (curve.reference ? "1.5" : "2") +
                 " dt " + std::to_string(curve.dash) + colour + " notitle, ";
      const std::string key = "keyentry with lines lw 2 dt " + std::to_string(curve.dash) + colour +
                              " title " + gnuplot_quote(curve.title) + ", ";
      keys = curve.reference ? key + keys : keys + key;
    }
    std::string clauses = bands + lines + keys;
    clauses.resize(clauses.size() - 2);
    g << "plot " << clauses << "\n";
  }
  g << "unset multiplot\n";
  return data + g.str();
}

void plot_recorded(const std::vector<const PlotRecorder*>& cases, const std::string& title,
                   const std::filesystem::path& png, const PlotLayout& layout) {
  gnuplot_png(png, layout.width, layout.height(panels_for(cases.front()->tracked()).size()),
              recorded_plot_script(cases, title, layout));
}

namespace {

// each trace recorded on the span of all of them
std::vector<PlotRecorder> record_traces(const std::vector<PlotCase>& cases,
                                        const std::vector<const sim::Trace*>& traces,
                                        sim::TrackedSignal tracked, const PlotLayout& layout) {
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  for (const sim::Trace* trace : traces) {
    t0 = std::min(t0, trace->rows.front().t);
    t1 = std::max(t1, trace->rows.back().t);
  }
  const PlotAxis axis = PlotAxis::spanning(t0, t1);
  std::vector<PlotRecorder> recorders;
  for (size_t c = 0; c < cases.size(); ++c) {
    recorders.emplace_back(cases[c].name, cases[c].estimate, tracked, axis, layout);
    for (const sim::TraceRow& row : traces[c]->rows) recorders.back().add(row, 0.0);
  }
  return recorders;
}

std::vector<const PlotRecorder*> pointers(const std::vector<PlotRecorder>& recorders) {
  std::vector<const PlotRecorder*> out;
  out.reserve(recorders.size());
  for (const PlotRecorder& r : recorders) out.push_back(&r);
  return out;
}

}  // namespace

std::string plot_script(const std::vector<PlotCase>& cases,
                        const std::vector<const sim::Trace*>& traces, const std::string& title,
                        sim::TrackedSignal tracked, const PlotLayout& layout) {
  return recorded_plot_script(pointers(record_traces(cases, traces, tracked, layout)), title,
                              layout);
}

void plot_cases(const std::vector<PlotCase>& cases, const std::string& title,
                sim::TrackedSignal tracked, const std::filesystem::path& png,
                const PlotLayout& layout) {
  std::vector<sim::Trace> read;  // traces read from their CSV, kept while the script is built
  read.reserve(cases.size());
  std::vector<const sim::Trace*> traces;
  for (const PlotCase& c : cases) {
    if (!c.trace) read.push_back(read_trace_csv(c.trace_csv));
    traces.push_back(c.trace ? c.trace : &read.back());
    if (traces.back()->rows.empty())
      throw std::runtime_error(png.string() + ": the trace of " +
                               (c.name.empty() ? "the run" : c.name) + " is empty");
  }
  plot_recorded(pointers(record_traces(cases, traces, tracked, layout)), title, png, layout);
}

}  // namespace sliderlab::report
