#include "app/analyze.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "app/input_error.h"
#include "control/frequency_response.h"
#include "control/stability_verdict.h"
#include "report/folder_layout.h"
#include "report/plot.h"
#include "scenario/loop_models.h"
#include "scenario/scenario.h"
#include "util/atomic_file.h"

namespace sliderlab::app {

namespace fs = std::filesystem;
namespace layout = report::layout;
using control::LoopAnalysis;
using control::LoopModel;

namespace {

std::string number(double x, int precision = 6) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::ostringstream out;
  out.precision(precision);
  out << x;
  return out.str();
}

std::string root_text(std::complex<double> r) {
  std::string text = number(r.real(), 6);
  if (r.imag() != 0.0) text += " ± " + number(std::abs(r.imag()), 6) + "j";
  return text;
}

// plant: "" for the model the designs assume, else what the loop is closed around
void print_text(std::ostream& out, const LoopReport& r, const std::string& plant = "") {
  const LoopAnalysis& a = r.analysis;
  const control::Margins& m = a.margins;
  const control::Verdict& v = a.verdict;
  constexpr double kDeg = 180.0 / std::numbers::pi;
  out << a.model.name << " loop" << (plant.empty() ? "" : " on the " + plant) << ": "
      << a.model.description << "\n";
  out << "  gain margin      ";
  if (std::isfinite(m.gain_margin))
    out << number(m.gain_margin) << " (" << number(20 * std::log10(m.gain_margin), 4)
        << " dB) at w = " << number(m.phase_crossover_omega) << " rad/s\n";
  else
    out << "inf (no phase crossover with |L| < 1)\n";
  if (m.lower_gain_margin > 0)
    out << "  lower gain margin " << number(m.lower_gain_margin)
        << " at w = " << number(m.lower_phase_crossover_omega)
        << " rad/s (the loop needs at least this gain)\n";
  out << "  phase margin     ";
  if (std::isfinite(m.phase_margin))
    out << number(m.phase_margin * kDeg, 5) << " deg (" << number(m.phase_margin)
        << " rad) at w = " << number(m.gain_crossover_omega) << " rad/s\n";
  else
    out << "inf (no gain crossover)\n";
  out << "  delay margin     " << number(m.delay_margin)
      << " s of extra loop delay (phase margin / crossover frequency)\n";
  out << "  closed loop      " << v.unstable_roots << " root(s) in the right half plane";
  if (!v.axis_roots.empty()) {
    out << ", on the imaginary axis at w =";
    for (double w : v.axis_roots) out << " " << number(w);
  }
  out << "\n  rightmost roots ";
  for (size_t i = 0; i < v.rightmost.roots.size(); ++i) {
    out << " " << root_text(v.rightmost.roots[i]);
    if (v.rightmost.multiplicity[i] > 1) out << " (x" << v.rightmost.multiplicity[i] << ")";
    out << ";";
  }
  out << (v.rightmost.verified ? " (confirmed by the root count)" : " (unconfirmed)") << "\n";
  out << "  Nyquist check    P = " << v.open_loop_unstable << " open-loop RHP pole(s), "
      << v.origin_poles << " at s = 0";
  if (!v.open_loop_axis_poles.empty()) {
    out << ", on the imaginary axis at w =";
    for (const double w : v.open_loop_axis_poles) out << " " << number(w);
  }
  out << ", N = " << v.encirclements
      << " clockwise encirclement(s) of -1: Z = " << v.nyquist_unstable
      << (v.nyquist_agrees ? " (agrees)" : " (DISAGREES with the root count)") << "\n";
  if (r.gain_loop) {
    out << "  critical gain    ";
    if (!r.critical) {
      out << "none: the loop stays stable for every larger gain\n";
    } else {
      const double k = r.critical->factor;
      for (size_t i = 0; i < r.gains.size(); ++i)
        out << (i ? ", " : "") << r.gain_names[i] << " = " << number(r.gains[i] * k, 7);
      out << " (x" << number(k, 7) << ", other loop fixed"
          << (r.gain_loop->name == "actuator" ? ", from L_u = C_v P (1 + C_p/s)" : "")
          << "): x0.99 " << (r.critical->below_stable ? "stable" : "unstable") << ", x1.01 "
          << (r.critical->above_stable ? "stable" : "unstable") << "\n";
    }
  }
  if (r.compliance) out << loop_compliance_text(*r.compliance);
  out << "  verdict          " << (v.stable ? "stable" : "unstable") << "\n";
}

nlohmann::json finite_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

nlohmann::json to_json(const LoopReport& r) {
  const LoopAnalysis& a = r.analysis;
  const control::Margins& m = a.margins;
  const control::Verdict& v = a.verdict;
  nlohmann::json roots = nlohmann::json::array();
  for (const auto& root : v.rightmost.roots) roots.push_back({root.real(), root.imag()});
  nlohmann::json j = {{"loop", a.model.name},
                      {"gain_margin", finite_or_null(m.gain_margin)},
                      {"phase_crossover_omega", finite_or_null(m.phase_crossover_omega)},
                      {"lower_gain_margin", m.lower_gain_margin},
                      {"phase_margin", finite_or_null(m.phase_margin)},
                      {"gain_crossover_omega", finite_or_null(m.gain_crossover_omega)},
                      {"delay_margin", finite_or_null(m.delay_margin)},
                      {"unstable_roots", v.unstable_roots},
                      {"axis_roots", v.axis_roots},
                      {"rightmost_roots", roots},
                      {"rightmost_verified", v.rightmost.verified},
                      {"open_loop_unstable", v.open_loop_unstable},
                      {"origin_poles", v.origin_poles},
                      {"encirclements", v.encirclements},
                      {"nyquist_agrees", v.nyquist_agrees},
                      {"open_loop_axis_poles", v.open_loop_axis_poles},
                      {"stable", v.stable},
                      {"characteristic", a.model.characteristic().to_string(12)}};
  if (r.compliance) j["compliance"] = loop_compliance_json(*r.compliance);
  if (r.critical) {
    nlohmann::json gains = nlohmann::json::object();
    for (size_t i = 0; i < r.gains.size() && i < r.gain_names.size(); ++i)
      gains[r.gain_names[i]] = r.gains[i] * r.critical->factor;
    j["critical"] = {{"factor", r.critical->factor},
                     {"gains", gains},
                     {"stable_at_0.99", r.critical->below_stable},
                     {"stable_at_1.01", r.critical->above_stable}};
  }
  return j;
}

// "two-mass plant (encoder on the load)"
std::string two_mass_plant_name(const scenario::Scenario& s) {
  return "two-mass plant (encoder on the " + std::string(util::enum_name(s.two_mass.encoder)) + ")";
}

std::vector<LoopReport> analyze_loops(const scenario::Scenario& s,
                                      const scenario::ScenarioLoops& loops) {
  std::vector<LoopReport> reports;
  if (s.controller_type == scenario::ControllerType::smith) {
    reports.push_back({control::analyze(loops.velocity), {}, {}, {}, {}});
    if (loops.position) reports.push_back({control::analyze(*loops.position), {}, {}, {}, {}});
    return reports;
  }
  const bool integral = s.controller_type == scenario::ControllerType::pi_pi;
  const auto gains = [&](const scenario::LoopSpec& loop) {
    return integral ? std::vector<double>{loop.P, loop.I} : std::vector<double>{loop.P};
  };
  const auto names = [&](const std::string& p, const std::string& i) {
    return integral ? std::vector<std::string>{p, i} : std::vector<std::string>{p};
  };
  // the velocity loop's critical gain is taken with the position loop closed around it
  reports.push_back({control::analyze(loops.velocity),
                     loops.actuator ? *loops.actuator : loops.velocity,
                     names("Pv", "Iv"),
                     gains(s.velocity_loop),
                     {}});
  if (loops.position)
    reports.push_back({control::analyze(*loops.position),
                       *loops.position,
                       names("Pp", "Ip"),
                       gains(s.position_loop),
                       {}});
  for (LoopReport& r : reports) r.critical = control::critical_gain(*r.gain_loop);
  return reports;
}

std::string nyquist_csv(const LoopAnalysis& a) {
  std::ostringstream out;
  out.precision(17);
  out << "omega,re,im\n";
  for (const auto& p : a.nyquist)
    out << p.omega << "," << p.value.real() << "," << p.value.imag() << "\n";
  return out.str();
}

void plot_nyquist(const std::vector<std::pair<std::string, fs::path>>& curves,
                  const std::string& title, const fs::path& png) {
  const auto quoted = report::gnuplot_quote;
  std::ostringstream g;
  g << "set datafile separator ','\nset grid\nset size ratio -1\n"
    << "set xrange [-3:1.5]\nset yrange [-2.5:2.5]\n"
    << "set xlabel 'Re L(jw)'\nset ylabel 'Im L(jw)'\n"
    << "set title " << quoted(title) << "\nplot ";
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
  for (size_t i = 0; i < curves.size(); ++i) {
    const std::string file = quoted(curves[i].second.string());
    const std::string colour = colours[i % 4];
    g << file << " using 2:3 every ::1 with lines lw 2 lc rgb '" << colour << "' title "
      << quoted(curves[i].first + " (w > 0)") << ", " << file
      << " using 2:(-$3) every ::1 with lines lw 1 dt 2 lc rgb '" << colour << "' notitle, ";
  }
  g << "'-' using 1:2 with points pt 7 ps 1.5 lc rgb 'black' title '-1'\n-1,0\ne\n";
  report::gnuplot_png(png, 900, 800, g.str());
}

}  // namespace

Analysis analyze(const scenario::Scenario& s) {
  Analysis analysis{s, {}, {}, {}};
  try {
    analysis.loops = analyze_loops(s, scenario::loop_models(s));
    if (const std::optional<scenario::ScenarioLoops> loops = scenario::two_mass_loop_models(s))
      analysis.two_mass_loops = analyze_loops(s, *loops);
    if (const std::optional<TwoMassNote> note = two_mass_note(s))
      for (LoopReport& r : analysis.loops)
        r.compliance = loop_at_compliance(*note, r.analysis.model.loop(),
                                          r.analysis.margins.gain_crossover_omega);
    for (const LoopReport& r : analysis.loops) analysis.bode.push_back(bode_loop(r.analysis));
  } catch (const scenario::ScenarioError&) {
    throw;
  } catch (const control::FrequencyPointLimit& e) {
    throw InputError(s.file.string() + ": " + e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error(s.file.string() + ": analysis failed: " + e.what());
  }
  return analysis;
}

namespace {

nlohmann::json analysis_json(const Analysis& a) {
  nlohmann::json all = nlohmann::json::array();
  for (size_t i = 0; i < a.loops.size(); ++i) {
    all.push_back(to_json(a.loops[i]));
    if (i < a.two_mass_loops.size()) all.back()["two_mass_plant"] = to_json(a.two_mass_loops[i]);
  }
  return all;
}

}  // namespace

std::string analysis_json_lines(const Analysis& a) {
  std::string lines;
  for (const auto& j : analysis_json(a)) lines += j.dump() + "\n";
  return lines;
}

std::string analysis_text(const Analysis& a) {
  const scenario::Scenario& s = a.scenario;
  std::ostringstream text;
  text << "scenario " << s.name << ": " << util::enum_name(s.controller_type) << ", "
       << util::enum_name(s.control_mode) << " control, M = " << s.rigid_mass()
       << " kg, Td = " << s.delay << " s (model M = " << s.controller_mass()
       << " kg, Td = " << s.model_delay.value_or(s.delay)
       << " s); linear model, no friction, no observer\n";
  if (const std::optional<TwoMassNote> note = two_mass_note(s)) text << two_mass_text(*note);
  for (const LoopReport& r : a.loops) print_text(text, r);
  const std::string compliant = a.two_mass_loops.empty() ? "" : two_mass_plant_name(s);
  if (!a.two_mass_loops.empty())
    text << "the same controllers around the " << compliant
         << ", the coupling's H(s) of src/control/loop_model.h in the plant:\n";
  for (const LoopReport& r : a.two_mass_loops) print_text(text, r, compliant);
  // the outermost loop's characteristic is the whole cascade's
  text << "cascade: " << (a.loops.back().analysis.verdict.stable ? "stable" : "unstable")
       << " (linear model: no friction, no observer; closed-loop modes of the "
       << a.loops.back().analysis.model.name << " loop)\n";
  if (!a.two_mass_loops.empty())
    text << "cascade on the " << compliant << ": "
         << (a.two_mass_loops.back().analysis.verdict.stable ? "stable" : "unstable") << "\n";
  return text.str();
}

void write_analysis(const Analysis& a, const fs::path& dir, bool plot) {
  const std::string& name = a.scenario.name;
  try {
    std::vector<std::pair<std::string, fs::path>> curves;
    for (const LoopReport& r : a.loops) {
      const fs::path csv = dir / layout::nyquist_file(r.analysis.model.name);
      util::write_file_atomically(csv, nyquist_csv(r.analysis));
      curves.emplace_back(r.analysis.model.name, csv);
      // the actuator loop of a cascade sets the velocity gain's critical value: keep its curve
      if (r.gain_loop && r.gain_loop->name == "actuator") {
        LoopAnalysis actuator;
        actuator.model = *r.gain_loop;
        const control::QuasiRational L = r.gain_loop->loop();
        actuator.nyquist = control::nyquist_curve(L, 1e-3, control::frequency_range(L).omega_max);
        const fs::path actuator_csv = dir / layout::nyquist_file("actuator");
        util::write_file_atomically(actuator_csv, nyquist_csv(actuator));
        curves.emplace_back("actuator (position loop closed)", actuator_csv);
      }
    }
    std::vector<fs::path> bode_files;
    for (const BodeLoop& loop : a.bode) {
      bode_files.push_back(dir / layout::bode_file(loop.name));
      util::write_file_atomically(bode_files.back(), bode_csv(loop));
    }
    util::write_file_atomically(dir / layout::kMargins, margins_csv(a.bode));
    util::write_file_atomically(dir / layout::kAnalysis, analysis_json(a).dump(2) + "\n");
    if (plot && report::plotting_available()) {
      plot_nyquist(curves, "Nyquist: " + name, dir / layout::kNyquistPlot);
      plot_bode(a.bode, bode_files, "Bode: " + name + " (linear model: no friction, no observer)",
                dir / layout::kBodePlot);
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(dir.string() + ": " + e.what());
  }
}

}  // namespace sliderlab::app
