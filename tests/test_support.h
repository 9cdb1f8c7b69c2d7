// Helpers shared by the scenario-level tests: run a scenario given inline as INI text.
#pragma once

#include <string>
#include <vector>

#include "report/metrics.h"
#include "scenario/measured_run.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace sliderlab::testing {

inline const std::string kSourceDir = SLIDERLAB_SOURCE_DIR;

inline scenario::Scenario load_scenario(const std::string& ini,
                                        std::vector<std::string> command_line = {}) {
  scenario::LoadOptions options;
  options.command_line = std::move(command_line);
  return scenario::load_text(ini, "inline.ini", options);
}

inline sim::RunResult run(const scenario::Scenario& s) {
  return sim::Simulation(scenario::build_simulation(s)).run();
}

inline sim::RunResult run_file(const std::string& relative_path,
                               std::vector<std::string> command_line = {}) {
  scenario::LoadOptions options;
  options.command_line = std::move(command_line);
  return run(scenario::load(kSourceDir + "/" + relative_path, options));
}

inline report::Metrics position_metrics(const sim::RunResult& r, double delay = 0.2) {
  return scenario::metrics_of(r, sim::TrackedSignal::position, delay);
}

inline report::Metrics velocity_metrics(const sim::RunResult& r, double delay = 0.2) {
  return scenario::metrics_of(r, sim::TrackedSignal::velocity, delay);
}

}  // namespace sliderlab::testing
