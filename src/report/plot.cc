#include "report/plot.h"

#include <sstream>
#include <stdexcept>

#include "util/atomic_file.h"
#include "util/child_process.h"

namespace sliderlab::report {

bool plotting_available() {
  return util::find_program("gnuplot").has_value();
}

std::string gnuplot_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

void gnuplot_png(const std::filesystem::path& png, int width, int height,
                 const std::string& commands) {
  // gnuplot writes the temporary itself; it becomes png only once gnuplot has succeeded
  util::StagedPath staged(png);
  std::ostringstream g;
  g << "set terminal pngcairo noenhanced size " << width << "," << height
    << " font 'DejaVu Sans,10'\nset output " << gnuplot_quote(staged.temporary().string()) << "\n"
    << commands;
  const std::string script = g.str();
  util::ChildProcess gnuplot({"gnuplot"}, {.stdout_path = "/dev/null", .stderr_path = "/dev/null"});
  // a gnuplot that stops reading early fails with its own exit status, reported below
  (void)gnuplot.write(script.data(), script.size());
  const int status = gnuplot.wait();
  if (status != 0)
    throw std::runtime_error(png.string() + ": gnuplot failed (exit " + std::to_string(status) +
                             ")");
  staged.commit();
}

void plot_cases(const std::vector<PlotCase>& cases, const std::string& title, TrackedSignal tracked,
                const std::filesystem::path& png) {
  const bool position = tracked == TrackedSignal::position;
  std::ostringstream g;
  g << "set datafile separator ','\nset key autotitle columnhead\nset grid\n"
    << "set multiplot layout 3,1 title " << gnuplot_quote(title) << "\n";
  struct Panel {
    std::string ylabel;
    std::string reference;  // drawn once, dashed ("" for none)
    std::vector<std::string> columns;
  };
  std::vector<Panel> panels;
  if (position) {
    panels.push_back({"position (m)", "r_p", {"p"}});
    panels.push_back({"velocity (m/s)", "", {"v"}});
  } else {
    panels.push_back({"velocity (m/s)", "r_v", {"v"}});
    panels.push_back({"force command (N)", "", {"u"}});
  }
  panels.push_back({"friction (N)", "", {"F", "F_hat"}});
  for (size_t i = 0; i < panels.size(); ++i) {
    const Panel& panel = panels[i];
    g << "set ylabel " << gnuplot_quote(panel.ylabel) << "\n"
      << (i + 1 == panels.size() ? "set xlabel 't (s)'\n" : "unset xlabel\n") << "plot ";
    std::string separator;
    if (!panel.reference.empty()) {
      g << gnuplot_quote(cases.front().trace_csv.string()) << " using 't':'" << panel.reference
        << "' with lines lw 1 dt 2 lc rgb 'black' title " << gnuplot_quote(panel.reference);
      separator = ", ";
    }
    for (const PlotCase& c : cases)
      for (const std::string& column : panel.columns) {
        g << separator << gnuplot_quote(c.trace_csv.string()) << " using 't':'" << column
          << "' with lines lw 2 title "
          << gnuplot_quote(c.name.empty() ? column : c.name + " " + column);
        separator = ", ";
      }
    g << "\n";
  }
  g << "unset multiplot\n";
  gnuplot_png(png, 1200, 1000, g.str());
}

}  // namespace sliderlab::report
