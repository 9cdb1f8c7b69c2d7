// Plots of runs with gnuplot (pngcairo), one figure for one or several cases:
//
//   rows (as a run ticks, or a trace) → PlotRecorder: per panel the case's series (p, v,
//   forces, friction) decimated to the panel's pixel columns as they arrive
//   (report/decimate.h) → a gnuplot script with the data inline → png
//
// A recorder costs a few kB per case whatever the run's length, so a figure of several
// long runs overlaid keeps only their columns. Its time axis is fixed before the first
// row: a run's planned span (PlotAxis::of_run, so a diverged run shows how far it got),
// or the span of the traces given.
//
// Panels, on a shared time axis: position and r_p (position mode), velocity (and r_v in
// velocity mode), force (u solid, u_delayed + F_comp dashed: what the actuator applies),
// friction (F solid, F_hat dashed, only for a case whose observer ran). Every case keeps
// one colour in every panel; references are black and dashed; the y range leaves a margin
// around every curve; legends sit right of the panels; a chattering series is drawn as a
// translucent min/max band under the lines.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/decimate.h"
#include "report/metrics.h"
#include "report/trace.h"

namespace sliderlab::report {

struct PlotCase {
  std::string name;                   // legend prefix ("" for a single run)
  std::filesystem::path trace_csv;    // read when trace is null
  bool estimate = false;              // an observer or fixed compensation ran: draw F_hat
  const sim::Trace* trace = nullptr;  // the run's trace in memory (not owned)
};

bool plotting_available();  // gnuplot on PATH

// A string as a gnuplot single-quoted literal ('' stands for ').
std::string gnuplot_quote(const std::string& text);
// Starts gnuplot now, so that its start-up (some 80 shared libraries, then cairo and the
// font: about 70 ms) overlaps the simulation; the next gnuplot_png hands its figure to it.
// Does nothing without gnuplot on PATH or with one already waiting; one never used is
// stopped at exit.
void start_gnuplot_early();
// Runs gnuplot on `commands` after a pngcairo terminal of width x height px that writes
// png under a temporary name; renames it into place, or removes it and throws
// std::runtime_error when gnuplot fails.
void gnuplot_png(const std::filesystem::path& png, int width, int height,
                 const std::string& commands);

// The figure's size and the colours cases take, in order (cycling).
struct PlotLayout {
  int width = 1200;        // px
  int panel_height = 230;  // px per panel
  int left = 80;           // px left of the plot areas
  int legend_width = 320;  // px right of the plot areas, for the legends
  int top = 34;            // px above the first panel (title)
  int bottom = 52;         // px below the last panel (t axis)
  int panel_gap = 28;      // px between panels (tic labels)
  double margin = 0.06;    // y range margin, a fraction of the data's span on each side
  int height(size_t panels) const;
  int plot_width() const { return width - left - legend_width; }
};
const std::vector<std::string>& case_colours();

// The time span a figure shows, s; an empty span is widened to one second.
struct PlotAxis {
  double t0 = 0, t1 = 1;
  static PlotAxis spanning(double t0, double t1);
  static PlotAxis of_run(long ticks, double dt);  // rows 0 .. ticks - 1 at dt s
};

// One case's curves, per panel, decimated as its rows arrive.
class PlotRecorder : public sim::TraceSink {
 public:
  // name: legend prefix ("" for a single run); estimate: an observer or fixed
  // compensation ran, so F_hat is drawn
  PlotRecorder(std::string name, bool estimate, sim::TrackedSignal tracked, PlotAxis axis,
               const PlotLayout& layout = {});
  void add(const sim::TraceRow& row, double breakaway) override;

  const std::string& name() const { return name_; }
  bool estimate() const { return estimate_; }
  sim::TrackedSignal tracked() const { return tracked_; }
  const PlotAxis& axis() const { return axis_; }
  // panel's drawn series, in order, and its reference (empty when it has none)
  const std::vector<ColumnBuilder>& series(size_t panel) const { return series_[panel]; }
  const std::vector<Column>& reference(size_t panel) const;

 private:
  std::string name_;
  bool estimate_;
  sim::TrackedSignal tracked_;
  PlotAxis axis_;
  std::vector<std::vector<ColumnBuilder>> series_;  // per panel
  std::vector<ColumnBuilder> references_;           // per panel (unused without a reference)
};

// The gnuplot commands (after the terminal) drawing the recorded cases, all of one
// tracked signal and axis, in a figure of layout's size (the recorders' layout).
std::string recorded_plot_script(const std::vector<const PlotRecorder*>& cases,
                                 const std::string& title, const PlotLayout& layout = {});
// Writes png atomically; throws std::runtime_error when gnuplot fails.
void plot_recorded(const std::vector<const PlotRecorder*>& cases, const std::string& title,
                   const std::filesystem::path& png, const PlotLayout& layout = {});

// The same for traces, one per case, on the span of all of them (recorded and drawn as
// above). Every trace holds at least one row.
std::string plot_script(const std::vector<PlotCase>& cases,
                        const std::vector<const sim::Trace*>& traces, const std::string& title,
                        sim::TrackedSignal tracked, const PlotLayout& layout = {});

// Writes png atomically; reads a case's trace_csv when it has no trace in memory.
// Throws std::runtime_error when a trace cannot be read or gnuplot fails.
void plot_cases(const std::vector<PlotCase>& cases, const std::string& title,
                sim::TrackedSignal tracked, const std::filesystem::path& png,
                const PlotLayout& layout = {});

}  // namespace sliderlab::report
