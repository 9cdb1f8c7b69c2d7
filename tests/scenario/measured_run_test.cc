// The streamed route (rows → trace writer, metrics accumulator, plot columns as the run
// ticks) against the in-memory route (the whole trace, then write_trace_csv,
// compute_metrics and plot_script): the same bytes and bits on every thesis scenario, on
// a run that diverges (measured again, metrics only) and with a decimated trace.
#include "scenario/measured_run.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "report/metric_table.h"
#include "report/plot.h"
#include "scenario/cases.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace sliderlab {
namespace {

namespace fs = std::filesystem;

// the in-memory route: every row with its break-away
struct Recorded : sim::TraceSink {
  sim::Trace trace;
  std::vector<double> breakaway;
  void add(const sim::TraceRow& row, double b) override {
    trace.rows.push_back(row);
    breakaway.push_back(b);
  }
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// every number of the metrics, bit for bit (the JSON's shortest decimals say the same)
void expect_identical(const report::Metrics& a, const report::Metrics& b, const std::string& what) {
  const double pairs[][2] = {{a.iae, b.iae},
                             {a.ise, b.ise},
                             {a.steady_state_error, b.steady_state_error},
                             {a.max_tail_error, b.max_tail_error},
                             {a.steady_state_error_delayed, b.steady_state_error_delayed},
                             {a.final_error, b.final_error},
                             {a.tail_error_pp, b.tail_error_pp},
                             {a.u_rms, b.u_rms},
                             {a.u_total_variation, b.u_total_variation},
                             {a.peak_applied_force, b.peak_applied_force}};
  for (const auto& pair : pairs) EXPECT_TRUE(same_bits(pair[0], pair[1])) << what;
  EXPECT_EQ(a.settling_time_2pct.has_value(), b.settling_time_2pct.has_value()) << what;
  if (a.settling_time_2pct && b.settling_time_2pct) {
    EXPECT_TRUE(same_bits(*a.settling_time_2pct, *b.settling_time_2pct)) << what;
  }
  EXPECT_EQ(report::metrics_json(a), report::metrics_json(b)) << what;
}

class Routes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sliderlab_routes_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // streams the scenario's run to trace.csv, metrics and plot columns, and checks each
  // against the in-memory route; returns the streamed metrics
  report::Metrics check(const scenario::Scenario& s, const std::string& what) {
    const sim::TrackedSignal tracked =
        s.position_mode() ? sim::TrackedSignal::position : sim::TrackedSignal::velocity;
    const scenario::SetupBuilder build = [&s] { return scenario::build_simulation(s); };

    Recorded memory;
    const sim::RunEnd end = sim::Simulation(build()).run(memory);
    report::Metrics expected =
        report::compute_metrics(memory.trace, tracked, s.delay, memory.breakaway);
    expected.diverged = end.diverged;
    expected.divergence = end.divergence;
    report::write_trace_csv(memory.trace, dir_ / "memory.csv");
    const report::PlotCase plot_case{"", "", s.observer_enabled, &memory.trace};
    const std::string expected_script =
        report::plot_script({plot_case}, {&memory.trace}, "title", tracked);

    report::TraceWriter writer(dir_ / "stream.csv");
    const long ticks = sim::Simulation::planned_ticks(s.duration, s.dt);
    report::PlotRecorder plot("", s.observer_enabled, tracked,
                              report::PlotAxis::of_run(ticks, s.dt));
    sim::TraceSinks sinks({&writer, &plot});
    const report::Metrics streamed = scenario::simulate_measured(build, tracked, s.delay, &sinks);
    writer.commit();

    expect_identical(streamed, expected, what);
    EXPECT_TRUE(slurp(dir_ / "stream.csv") == slurp(dir_ / "memory.csv")) << what;
    if (!end.diverged) {  // a diverged run's figure keeps its planned span
      EXPECT_TRUE(report::recorded_plot_script({&plot}, "title") == expected_script) << what;
    }
    return streamed;
  }

  fs::path dir_;
};

TEST_F(Routes, EveryThesisScenarioGivesTheSameBytesStreamed) {
  int scenarios = 0;
  for (const auto& entry :
       fs::directory_iterator(fs::path(SLIDERLAB_SOURCE_DIR) / "scenarios/thesis"))
    if (entry.path().extension() == ".ini") {
      check(scenario::load(entry.path()), entry.path().filename().string());
      ++scenarios;
    }
  EXPECT_GE(scenarios, 5);
}

TEST_F(Routes, ADivergedRunIsMeasuredOverTheRowsItGave) {
  // K Td = 2 > pi/2 without the predictor's delay: unstable, stops at |v| > 1e3 m/s
  scenario::LoadOptions options;
  options.command_line = {"--controller.model_delay=0", "--velocity_loop.K=10"};
  const scenario::Scenario s =
      scenario::load(fs::path(SLIDERLAB_SOURCE_DIR) / "scenarios/thesis/4_1_step.ini", options);
  const report::Metrics m = check(s, "diverged");
  ASSERT_TRUE(m.diverged);
  // its tail is the last 10 % of the rows it gave, not of the planned run
  EXPECT_LT(m.duration, s.duration);
}

TEST_F(Routes, ADecimatedTraceKeepsEveryNthRowAndTheLast) {
  const scenario::Scenario s =
      scenario::load(fs::path(SLIDERLAB_SOURCE_DIR) / "scenarios/thesis/4_1_step.ini");
  const sim::RunResult full = testing::run(s);
  constexpr long kEvery = 7;
  {
    report::TraceWriter writer(dir_ / "every.csv", kEvery);
    for (const sim::TraceRow& row : full.trace.rows) writer.add(row, 0.0);
    writer.commit();
  }
  sim::Trace expected;
  for (size_t k = 0; k < full.trace.rows.size(); k += kEvery)
    expected.rows.push_back(full.trace.rows[k]);
  if ((full.trace.rows.size() - 1) % kEvery != 0) expected.rows.push_back(full.trace.rows.back());
  report::write_trace_csv(expected, dir_ / "expected.csv");
  EXPECT_TRUE(slurp(dir_ / "every.csv") == slurp(dir_ / "expected.csv"));
  EXPECT_EQ(report::read_trace_csv(dir_ / "every.csv").rows.back().t, full.trace.rows.back().t);
}

TEST_F(Routes, AnUncommittedTraceLeavesNoFile) {
  {
    report::TraceWriter writer(dir_ / "trace.csv");
    writer.add({}, 0.0);
  }  // an error or an interrupt unwinds past the writer
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST(Overlay, RecordedCasesGiveTheFigureOfTheirTraces) {
  // compare's figure: each case keeps only its columns, on the span of them all
  std::vector<sim::Trace> traces;
  std::vector<report::PlotCase> cases;
  std::vector<report::PlotRecorder> recorders;
  const fs::path file = fs::path(SLIDERLAB_SOURCE_DIR) / "scenarios/thesis/4_1_step.ini";
  traces.reserve(scenario::default_case_names().size());
  for (const std::string& name : scenario::default_case_names()) {
    const scenario::Scenario s =
        scenario::load(file, scenario::with_case({}, *scenario::find_case(name)));
    traces.push_back(testing::run(s).trace);
    cases.push_back({name, "", s.observer_enabled, &traces.back()});
    recorders.emplace_back(
        name, s.observer_enabled, sim::TrackedSignal::position,
        report::PlotAxis::of_run(sim::Simulation::planned_ticks(s.duration, s.dt), s.dt));
    const scenario::SetupBuilder build = [&s] { return scenario::build_simulation(s); };
    scenario::simulate_measured(build, sim::TrackedSignal::position, s.delay, &recorders.back());
  }
  std::vector<const sim::Trace*> trace_pointers;
  for (const sim::Trace& t : traces) trace_pointers.push_back(&t);
  std::vector<const report::PlotRecorder*> recorded;
  for (const report::PlotRecorder& r : recorders) recorded.push_back(&r);
  ASSERT_EQ(recorded.size(), 3u);
  EXPECT_TRUE(report::recorded_plot_script(recorded, "4_1_step") ==
              report::plot_script(cases, trace_pointers, "4_1_step", sim::TrackedSignal::position));
}

TEST(MetricsAccumulator, RowsThatMissThePlanGiveNoMetrics) {
  report::MetricsAccumulator short_run({.rows = 10});
  for (int k = 0; k < 9; ++k) short_run.add({.t = 0.1 * k}, 0.0);
  EXPECT_FALSE(short_run.finish().has_value());
  EXPECT_EQ(short_run.actual_plan().rows, 9);
  // the planned final reference must be the last row's
  report::MetricsAccumulator other_end({.rows = 2, .final_reference = 1.0});
  other_end.add({.t = 0.0, .r_p = 1.0}, 0.0);
  other_end.add({.t = 0.1, .r_p = 2.0}, 0.0);
  EXPECT_FALSE(other_end.finish().has_value());
  EXPECT_EQ(other_end.actual_plan().final_reference, 2.0);
}

}  // namespace
}  // namespace sliderlab
