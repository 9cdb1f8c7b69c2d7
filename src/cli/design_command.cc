#include "cli/design_command.h"

#include <boost/program_options.hpp>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "cli/command_line.h"
#include "scenario/scenario.h"

namespace sliderlab::cli {

namespace po = boost::program_options;
using control::LoopDesign;
using control::LoopDesignSpec;

namespace {

nlohmann::json tf_json(const control::TransferFunction& tf) {
  return {{"num", tf.num.descending()}, {"den", tf.den.descending()}};
}

std::string format_root(std::complex<double> r) {
  std::ostringstream out;
  out.precision(6);
  out << r.real();
  if (r.imag() != 0.0) out << (r.imag() < 0 ? " - " : " + ") << std::abs(r.imag()) << "j";
  return out.str();
}

// T0's denominator is (s+K)^2 denQ by construction (s+K for Q = 0): report its roots from
// the factors, since a numerical root finder splits the double pole by ~sqrt(eps)
std::vector<std::complex<double>> t0_poles(const LoopDesignSpec& spec, const LoopDesign& d) {
  std::vector<std::complex<double>> poles{-spec.K};
  if (d.Q.num.is_zero()) return poles;
  poles.push_back(-spec.K);
  for (const auto& r : d.Q.den.roots()) poles.push_back(r);
  return poles;
}

void print_text(std::ostream& out, const std::string& loop, const LoopDesignSpec& spec,
                const LoopDesign& d) {
  std::ostringstream delay;
  delay << spec.delay;
  const std::string e = "e^{-" + delay.str() + " s}";
  out << loop << " loop: objective " << spec.objective.to_string();
  if (spec.objective.reject_sine_frequency)
    out << " (wd = " << *spec.objective.reject_sine_frequency << " rad/s)";
  out << ", K = " << spec.K << " 1/s, Td = " << spec.delay << " s";
  for (size_t i = 0; i < spec.q_denominator.size(); ++i)
    out << ", alpha" << i + 4 << " = " << spec.q_denominator[i];
  out << "\n";
  out << "  Q(s)  = " << d.Q.to_string() << "\n";
  out << "  C0(s) = " << d.C0.to_string() << "\n";
  if (loop == "position") {
    out << "  C_p(s) = C0(s) / (1 + C0(s) (1 - T0v(s) " << e << ") / s)\n";
    out << "  T(s)  = " << d.T0.to_string() << " * T_v(s)\n";
  } else {
    out << "  C_v(s) = M C0(s) / (1 + C0(s) (1 - " << e << ") / s)\n";
    out << "  T(s)  = " << d.T0.to_string() << " " << e << "\n";
  }
  out << "  poles of T0:";
  for (const auto& p : t0_poles(spec, d)) out << "  " << format_root(p);
  out << "\n  residuals:\n";
  for (const auto& r : d.residuals) out << "    " << r.condition << "  " << r.residual << "\n";
}

nlohmann::json to_json(const std::string& loop, const LoopDesignSpec& spec, const LoopDesign& d) {
  nlohmann::json poles = nlohmann::json::array();
  for (const auto& p : t0_poles(spec, d)) poles.push_back({p.real(), p.imag()});
  nlohmann::json residuals = nlohmann::json::array();
  nlohmann::json conditions = nlohmann::json::array();
  for (const auto& r : d.residuals) {
    residuals.push_back(r.residual);
    conditions.push_back(r.condition);
  }
  nlohmann::json j = {{"loop", loop},
                      {"objective", spec.objective.to_string()},
                      {"K", spec.K},
                      {"delay", spec.delay},
                      {"q_denominator", spec.q_denominator},
                      {"Q", tf_json(d.Q)},
                      {"C0", tf_json(d.C0)},
                      {"T0", tf_json(d.T0)},
                      {"poles", poles},
                      {"residuals", residuals},
                      {"conditions", conditions}};
  if (spec.objective.reject_sine_frequency) j["wd"] = *spec.objective.reject_sine_frequency;
  return j;
}

double finite_option(const po::variables_map& vm, const std::string& name) {
  const double x = vm[name].as<double>();
  if (!std::isfinite(x)) throw UsageError("--" + name + " must be finite");
  return x;
}

}  // namespace

void print_designs(std::ostream& out,
                   const std::vector<std::pair<std::string, LoopDesignSpec>>& loops, bool json) {
  for (const auto& [loop, spec] : loops) {
    const LoopDesign d = control::design_loop(spec);
    if (json)
      out << to_json(loop, spec, d).dump() << "\n";
    else
      print_text(out, loop, spec, d);
  }
}

namespace {

// `sliderlab design SCENARIO [--json] [--section.key=value ...]`: the scenario's loops
int design_scenario_main(const std::vector<std::string>& args) {
  bool json = false;
  scenario::LoadOptions load;
  for (size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--json")
      json = true;
    else
      load.command_line.push_back(args[i]);
  }
  try {
    const scenario::Scenario s = scenario::load(args.front(), load);
    std::vector<std::pair<std::string, LoopDesignSpec>> loops;
    for (const auto& designed : scenario::design_loops(s))
      loops.emplace_back(designed.loop, designed.spec);
    print_designs(std::cout, loops, json);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "sliderlab design: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

int design_main(const std::vector<std::string>& args) {
  if (!args.empty() && !args.front().starts_with("-")) return design_scenario_main(args);
  po::options_description desc("sliderlab design options");
  // clang-format off
  desc.add_options()
      ("help", "print this help")
      ("objective", po::value<std::string>(),
       "'+'-joined: step | ramp | constant_disturbance | ramp_disturbance | sine_disturbance")
      ("K", po::value<double>(), "double pole of T0 at -K, 1/s")
      ("delay", po::value<double>(), "transport delay Td, s")
      ("alpha4", po::value<double>(), "first free coefficient of Q's denominator")
      ("alpha5", po::value<double>(), "second free coefficient of Q's denominator")
      ("wd", po::value<double>(), "sinusoidal disturbance frequency, rad/s")
      ("loop", po::value<std::string>()->default_value("velocity"), "velocity | position")
      ("json", "one JSON object per loop");
  // clang-format on
  try {
    po::variables_map vm;
    const auto style =
        po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
    const po::parsed_options parsed =
        po::command_line_parser(args).options(desc).style(style).run();
    const auto extra = po::collect_unrecognized(parsed.options, po::include_positional);
    if (!extra.empty()) throw UsageError("unexpected argument '" + extra.front() + "'");
    po::store(parsed, vm);
    po::notify(vm);
    if (vm.count("help")) {
      std::cout << "usage: sliderlab design SCENARIO.ini [--json] [--section.key=value ...]\n"
                   "       sliderlab design --objective TEXT --K X --delay X [--alpha4 X] "
                   "[--alpha5 X] [--wd X] [--loop velocity|position] [--json]\n"
                << desc;
      return 0;
    }
    for (const char* required : {"objective", "K", "delay"})
      if (!vm.count(required)) throw UsageError(std::string("--") + required + " is required");

    LoopDesignSpec spec;
    spec.K = finite_option(vm, "K");
    if (spec.K <= 0) throw UsageError("--K must be > 0");
    spec.delay = finite_option(vm, "delay");
    if (spec.delay < 0) throw UsageError("--delay must be >= 0");
    std::optional<double> wd;
    if (vm.count("wd")) wd = finite_option(vm, "wd");
    try {
      spec.objective = control::DesignObjective::parse(vm["objective"].as<std::string>(), wd);
    } catch (const std::invalid_argument& e) {
      const bool about_wd = std::string(e.what()).find("wd") != std::string::npos;
      throw UsageError(std::string(about_wd ? "--wd: " : "--objective: ") + e.what());
    }
    if (wd && !spec.objective.reject_sine_frequency)
      throw UsageError("--wd is only used with the sine_disturbance objective");

    const size_t needed = static_cast<size_t>(std::max(spec.objective.condition_count() - 1, 0));
    if (vm.count("alpha5") && !vm.count("alpha4")) throw UsageError("--alpha5 needs --alpha4");
    if (vm.count("alpha4")) spec.q_denominator.push_back(finite_option(vm, "alpha4"));
    if (vm.count("alpha5")) spec.q_denominator.push_back(finite_option(vm, "alpha5"));
    if (spec.q_denominator.size() != needed) {
      std::ostringstream msg;
      const size_t got = spec.q_denominator.size();
      // name the missing or the superfluous option
      msg << (needed > got ? (got == 0 ? "--alpha4" : "--alpha5")
                           : (got == 2 ? "--alpha5" : "--alpha4"))
          << ": objective '" << spec.objective.to_string() << "' takes " << needed
          << " free pole parameter(s) of Q, got " << spec.q_denominator.size();
      throw UsageError(msg.str());
    }

    const std::string loop = vm["loop"].as<std::string>();
    if (loop != "velocity" && loop != "position")
      throw UsageError("--loop must be velocity or position, not '" + loop + "'");

    std::ostringstream out;
    try {
      print_designs(out, {{loop, spec}}, vm.count("json") > 0);
    } catch (const std::invalid_argument& e) {
      // the engine's remaining errors concern Q's poles or the conditions themselves
      const bool about_poles = std::string(e.what()).find("Hurwitz") != std::string::npos;
      throw UsageError(std::string(about_poles ? "--alpha4/--alpha5: " : "--objective: ") +
                       e.what());
    }
    std::cout << out.str();
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "sliderlab design: " << e.what() << "\n";
    return 2;
  } catch (const po::error& e) {
    std::cerr << "sliderlab design: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace sliderlab::cli
