#include "report/sweep_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "report/plot.h"
#include "util/decimal.h"

namespace sliderlab::report {
namespace {

constexpr int kWidth = 900;   // px
constexpr int kHeight = 640;  // px
constexpr size_t kTics = 10;  // at most this many labelled tics per axis

bool as_number(const std::string& text, double& x) {
  char* end = nullptr;
  x = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && std::isfinite(x);
}

// every value a number: the numbers
bool numbers(const std::vector<std::string>& values, std::vector<double>& xs) {
  xs.assign(values.size(), 0);
  for (size_t i = 0; i < values.size(); ++i)
    if (!as_number(values[i], xs[i])) return false;
  return true;
}

void append_value(std::string& out, double x) {
  if (std::isnan(x))
    out += "NaN";
  else
    util::append_shortest_decimal(out, x);
}

// tics at the positions 0..n-1 labelled with the values, at most kTics of them
std::string index_tics(const std::string& axis, const std::vector<std::string>& values) {
  const size_t step = std::max<size_t>(1, (values.size() + kTics - 1) / kTics);
  std::string tics = "set " + axis + "tics (";
  for (size_t i = 0; i < values.size(); i += step)
    tics += (i ? ", " : "") + gnuplot_quote(values[i]) + " " + std::to_string(i);
  return tics + ")\n";
}

std::string line_script(const SweepPlotAxis& axis, const std::vector<double>& values) {
  std::vector<double> xs;
  const bool numeric = numbers(axis.values, xs);
  std::string out;
  if (numeric) {
    const auto [low, high] = std::minmax_element(xs.begin(), xs.end());
    if (*low > 0 && *high / *low > 100) out += "set logscale x\n";
  } else {
    for (size_t i = 0; i < xs.size(); ++i) xs[i] = double(i);
    out += index_tics("x", axis.values) + "set xrange [-0.5:" + std::to_string(axis.values.size()) +
           "-0.5]\n";
  }
  out += "$sweep << EOD\n";
  for (size_t i = 0; i < xs.size(); ++i) {
    append_value(out, xs[i]);
    out += " ";
    append_value(out, values[i]);
    out += "\n";
  }
  return out + "EOD\nplot $sweep using 1:2 with linespoints lw 2 pt 7 lc rgb '#0072B2' notitle\n";
}

std::string heat_map_script(const SweepPlotAxis& x, const SweepPlotAxis& y,
                            const std::vector<double>& values) {
  std::string out = index_tics("x", x.values) + index_tics("y", y.values);
  out += "set xrange [-0.5:" + std::to_string(x.values.size()) + "-0.5]\n";
  out += "set yrange [-0.5:" + std::to_string(y.values.size()) + "-0.5]\n";
  // viridis-like, never white, so an empty cell (grey, behind) is told from a value
  out +=
      "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\n"
      "set object 1 rectangle from graph 0,0 to graph 1,1 behind fillcolor rgb '#d0d0d0' "
      "fillstyle solid noborder\nset tics out\n$sweep << EOD\n";
  for (size_t i = 0; i < x.values.size(); ++i) {
    for (size_t j = 0; j < y.values.size(); ++j) {
      out += std::to_string(i) + " " + std::to_string(j) + " ";
      append_value(out, values[i * y.values.size() + j]);
      out += "\n";
    }
    out += "\n";
  }
  return out + "EOD\nplot $sweep using 1:2:3 with image notitle\n";
}

}  // namespace

std::string sweep_plot_script(const std::vector<SweepPlotAxis>& axes,
                              const std::vector<double>& values, const std::string& metric,
                              const std::string& title) {
  if (axes.empty() || axes.size() > 2)
    throw std::invalid_argument("sweep plot: one or two axes, not " + std::to_string(axes.size()));
  size_t points = 1;
  for (const SweepPlotAxis& axis : axes) points *= axis.values.size();
  if (values.size() != points)
    throw std::invalid_argument("sweep plot: " + std::to_string(values.size()) + " values for " +
                                std::to_string(points) + " points");
  std::string out = "set title " + gnuplot_quote(title) + "\nset xlabel " +
                    gnuplot_quote(axes[0].key) + "\nset grid front\n";
  if (axes.size() == 1)
    return out + "set ylabel " + gnuplot_quote(metric) + "\n" + line_script(axes[0], values);
  return out + "set ylabel " + gnuplot_quote(axes[1].key) + "\nset cblabel " +
         gnuplot_quote(metric) + "\n" + heat_map_script(axes[0], axes[1], values);
}

void plot_sweep(const std::vector<SweepPlotAxis>& axes, const std::vector<double>& values,
                const std::string& metric, const std::string& title,
                const std::filesystem::path& png) {
  gnuplot_png(png, kWidth, kHeight, sweep_plot_script(axes, values, metric, title));
}

}  // namespace sliderlab::report
