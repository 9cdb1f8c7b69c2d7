#include "app/analyze_bode.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "report/plot.h"
#include "util/decimal.h"

namespace sliderlab::app {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

void append_row(std::string& text, std::initializer_list<double> values) {
  bool first = true;
  for (double x : values) {
    if (!first) text += ',';
    util::append_shortest_decimal(text, x);
    first = false;
  }
  text += '\n';
}

// the row of the Bode data at exactly omega (the crossovers are rows), or nullptr
const control::BodePoint* row_at(const BodeLoop& loop, double omega) {
  for (const control::BodePoint& p : loop.points)
    if (p.omega == omega) return &p;
  return nullptr;
}

std::string number(double x, int precision) {
  std::ostringstream out;
  out.precision(precision);
  out << x;
  return out.str();
}

// gnuplot commands marking one loop's margins on the magnitude (magnitude = true) or the
// phase panel: the gain margin as an arrow from |L| up to 0 dB at the phase crossover, the
// phase margin as an arrow from the -180 deg line (the branch the curve crosses) to arg L at
// the gain crossover, and a dashed line at each crossover frequency on both panels.
std::string margin_marks(const BodeLoop& loop, bool magnitude) {
  const control::Margins& m = loop.margins;
  std::ostringstream g;
  g.precision(17);
  const control::BodePoint* pc =
      std::isfinite(m.gain_margin) ? row_at(loop, m.phase_crossover_omega) : nullptr;
  const control::BodePoint* gc =
      std::isfinite(m.phase_margin) ? row_at(loop, m.gain_crossover_omega) : nullptr;
  const char* line = " nohead dt 3 lc rgb 'gray40' lw 1 back\n";
  for (const control::BodePoint* p : {pc, gc})
    if (p) g << "set arrow from " << p->omega << ", graph 0 to " << p->omega << ", graph 1" << line;
  if (magnitude && pc)
    g << "set arrow from " << pc->omega << "," << pc->magnitude_db << " to " << pc->omega
      << ",0 heads lw 2 lc rgb 'black' front\nset label "
      << report::gnuplot_quote("GM " + number(20 * std::log10(m.gain_margin), 4) + " dB") << " at "
      << pc->omega << "," << 0.5 * pc->magnitude_db << " offset 1,0 front\n";
  if (!magnitude && gc) {
    const double reference = gc->phase_deg - m.phase_margin * kDeg;  // an odd multiple of -180
    g << "set arrow from " << gc->omega << "," << reference << " to " << gc->omega << ","
      << gc->phase_deg << " heads lw 2 lc rgb 'black' front\nset label "
      << report::gnuplot_quote("PM " + number(m.phase_margin * kDeg, 4) + " deg") << " at "
      << gc->omega << "," << 0.5 * (reference + gc->phase_deg) << " offset 1,0 front\n"
      << "set arrow from graph 0, first " << reference << " to graph 1, first " << reference
      << " nohead dt 2 lc rgb 'gray40' back\n";
  }
  return g.str();
}

}  // namespace

BodeLoop bode_loop(const control::LoopAnalysis& a) {
  const control::QuasiRational L = a.model.loop();
  const control::FrequencyRange band = control::bode_band(a.margins, control::frequency_range(L));
  std::vector<double> include;
  for (const auto* crossings : {&a.margins.gain_crossovers, &a.margins.phase_crossovers})
    for (const control::Crossing& c : *crossings) include.push_back(c.omega);
  return {
      a.model.name, a.margins,
      control::bode_response(L, band.omega_min, band.omega_max, a.verdict.origin_poles, include)};
}

std::string bode_csv(const BodeLoop& loop) {
  std::string text = "omega,L_dB,phase_deg,S_dB,T_dB\n";
  for (const control::BodePoint& p : loop.points)
    append_row(text, {p.omega, p.magnitude_db, p.phase_deg, p.sensitivity_db, p.complementary_db});
  return text;
}

std::string margins_csv(const std::vector<BodeLoop>& loops) {
  std::string text =
      "loop,gain_margin,gain_margin_dB,phase_crossover_omega,phase_margin_deg,"
      "gain_crossover_omega,delay_margin\n";
  for (const BodeLoop& loop : loops) {
    const control::Margins& m = loop.margins;
    text += loop.name + ",";
    append_row(text, {m.gain_margin, 20 * std::log10(m.gain_margin), m.phase_crossover_omega,
                      m.phase_margin * kDeg, m.gain_crossover_omega, m.delay_margin});
  }
  return text;
}

std::string bode_script(const std::vector<BodeLoop>& loops,
                        const std::vector<std::filesystem::path>& csvs, const std::string& title) {
  const auto quoted = report::gnuplot_quote;
  std::ostringstream g;
  g << "set datafile separator ','\nset grid\nset logscale x\nset format x '%g'\n"
    << "set multiplot layout 2," << loops.size() << " columnsfirst title " << quoted(title) << "\n";
  for (size_t i = 0; i < loops.size(); ++i) {
    const std::string file = quoted(csvs[i].string());
    g.precision(17);
    if (!loops[i].points.empty())
      g << "set xrange [" << loops[i].points.front().omega << ":" << loops[i].points.back().omega
        << "]\n";
    g << "unset arrow\nunset label\nset key outside top center horizontal\n"
      << "set title " << quoted(loops[i].name + " loop: L, S = 1/(1+L), T = L/(1+L)") << "\n"
      << "set xlabel ''\nset ylabel 'magnitude (dB)'\n"
      << margin_marks(loops[i], true) << "plot " << file
      << " using 1:2 skip 1 with lines lw 2 lc rgb '#1f77b4' title '|L|', " << file
      << " using 1:4 skip 1 with lines lw 1.5 lc rgb '#d62728' title '|S|', " << file
      << " using 1:5 skip 1 with lines lw 1.5 lc rgb '#2ca02c' title '|T|', "
      << "0 with lines dt 2 lc rgb 'black' notitle\n"
      << "unset arrow\nunset label\nset key off\nset title "
      << quoted(loops[i].name + " loop: arg L")
      << "\nset xlabel 'omega (rad/s)'\nset ylabel 'phase (deg)'\n"
      << margin_marks(loops[i], false) << "plot " << file
      << " using 1:3 skip 1 with lines lw 2 lc rgb '#1f77b4' notitle\n";
  }
  g << "unset multiplot\n";
  return g.str();
}

void plot_bode(const std::vector<BodeLoop>& loops, const std::vector<std::filesystem::path>& csvs,
               const std::string& title, const std::filesystem::path& png) {
  report::gnuplot_png(png, 700 * static_cast<int>(loops.size()), 900,
                      bode_script(loops, csvs, title));
}

}  // namespace sliderlab::app
