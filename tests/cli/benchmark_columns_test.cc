// A benchmark's quantities (sim/benchmark_quantities.h) by every route a user has: `run`
// prints them and writes them to metrics.json; `compare` writes each case's metrics.json
// and benchmark_* columns in comparison.csv; `sweep` writes them as benchmark_* columns
// after the metrics, so a grid over the anchor's speed shows the stick-slip period. Each
// route must give the very number `run` gives for the same scenario.
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "cli/cli_support.h"
#include "sweep/sweep_table.h"

namespace sliderlab {
namespace {

using testing::slurp;

constexpr const char* kStickSlip = "scenarios/benchmarks/lugre_stick_slip.ini";

// the named column's cell of a CSV's data row (1 = the first after the header)
std::string cell(const std::filesystem::path& csv, size_t row, const std::string& column) {
  sweep::CsvReader reader(csv);
  std::vector<std::string> cells;
  for (size_t r = 0; r < row; ++r)
    if (!reader.next(cells)) return "<no row>";
  return cells.at(reader.column(column));
}

class BenchmarkColumns : public testing::CommandTest {
 protected:
  // `run` at the anchor speed: its metrics.json's benchmark object
  nlohmann::json run_benchmark(const std::string& slope, const std::string& name) {
    const auto r = sliderlab(std::string("run ") + kStickSlip + " --anchor.slope=" + slope +
                             " --no-plot -q --out '" + (dir_ / name).string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(slurp(dir_ / name / "metrics.json"))["benchmark"];
  }
};

TEST_F(BenchmarkColumns, CompareWritesEachCaseAsRunDoes) {
  const auto r =
      sliderlab(std::string("compare ") + kStickSlip +
                " --cases=slow_pull,paper --no-plot -q --out '" + (dir_ / "cmp").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  run_benchmark("0.05", "slow");
  run_benchmark("0.1", "paper");
  // the case's metrics (benchmark included) byte for byte those of the run
  EXPECT_EQ(slurp(dir_ / "cmp/slow_pull/metrics.json"), slurp(dir_ / "slow/metrics.json"));
  EXPECT_EQ(slurp(dir_ / "cmp/paper/metrics.json"), slurp(dir_ / "paper/metrics.json"));
  // and the table's columns the same numbers, in case order
  const nlohmann::json slow = nlohmann::json::parse(slurp(dir_ / "slow/metrics.json"));
  const auto table = dir_ / "cmp/comparison.csv";
  for (const char* quantity : {"period", "peak_friction", "min_friction", "peak_slip_speed"}) {
    const std::string column = std::string("benchmark_") + quantity;
    EXPECT_EQ(std::strtod(cell(table, 1, column).c_str(), nullptr),
              slow["benchmark"][quantity].get<double>())
        << quantity;
  }
  EXPECT_EQ(cell(table, 1, "benchmark_slips"),
            std::to_string(slow["benchmark"]["slips"].get<int>()));
  EXPECT_NE(slurp(dir_ / "cmp/comparison.md").find("benchmark_period"), std::string::npos);
}

TEST_F(BenchmarkColumns, SweepColumnEqualsRunAtThatPoint) {
  const std::string grid = std::string("sweep ") + kStickSlip +
                           " --grid anchor.slope=0.05,0.1,0.2 -j2 --no-plot -q --out '";
  ASSERT_EQ(sliderlab(grid + (dir_ / "sweep").string() + "'").exit_code, 0);
  const auto csv = dir_ / "sweep/sweep.csv";
  const nlohmann::json slow = run_benchmark("0.05", "slow");
  const nlohmann::json paper = run_benchmark("0.1", "paper");
  EXPECT_EQ(std::strtod(cell(csv, 1, "benchmark_period").c_str(), nullptr),
            slow["period"].get<double>());
  EXPECT_EQ(std::strtod(cell(csv, 2, "benchmark_period").c_str(), nullptr),
            paper["period"].get<double>());
  EXPECT_EQ(std::strtod(cell(csv, 2, "benchmark_peak_slip_speed").c_str(), nullptr),
            paper["peak_slip_speed"].get<double>());
  // the slower pull sticks longer: the period grows (Coulomb estimate: stick (F_s - F_min) /
  // (k v) doubles)
  EXPECT_GT(slow["period"].get<double>(), 1.4 * paper["period"].get<double>());
  // above the critical speed the body slides steadily: one slip, no period (empty cell)
  EXPECT_EQ(cell(csv, 3, "benchmark_slips"), "1");
  EXPECT_EQ(cell(csv, 3, "benchmark_period"), "");
  // the metrics keep their place: the labels end before iae, diverged ends the metrics
  EXPECT_EQ(sweep::label_columns(sweep::CsvReader(csv).header()), 2u);
  // a traced sweep and two merged shards give the same file
  ASSERT_EQ(sliderlab(grid + (dir_ / "traced").string() + "' --traces").exit_code, 0);
  EXPECT_EQ(slurp(dir_ / "traced/sweep.csv"), slurp(csv));
  for (const char* shard : {"0", "1"})
    ASSERT_EQ(sliderlab(grid + (dir_ / ("shard" + std::string(shard))).string() + "' --shard " +
                        shard + "/2")
                  .exit_code,
              0);
  const auto merged =
      sliderlab("merge '" + (dir_ / "shard0").string() + "' '" + (dir_ / "shard1").string() +
                "' --no-plot --out '" + (dir_ / "merged").string() + "'");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(slurp(dir_ / "merged/sweep.csv"), slurp(csv));
  // ranked by a benchmark column; one the scenario lacks is refused before any point runs
  const auto ranked = sliderlab(grid + (dir_ / "ranked").string() + "' --rank benchmark_period");
  EXPECT_NE(ranked.out.find("1. point 1: anchor.slope=0.1  benchmark_period = "), std::string::npos)
      << ranked.out;
  const auto bad = sliderlab(grid + (dir_ / "bad").string() + "' --rank benchmark_breakaway_time");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("benchmark.kind = stick_slip"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "bad"));
}

TEST_F(BenchmarkColumns, WithoutABenchmarkTheTablesKeepTheirColumns) {
  const auto r = sliderlab(
      "sweep scenarios/thesis/4_1_step.ini --grid observer.k=5 "
      "--scenario.duration=1 --no-plot -q --out '" +
      (dir_ / "plain").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(sweep::CsvReader(dir_ / "plain/sweep.csv").header().size(),
            2 + sweep::metric_columns().size());
  const auto swept =
      sliderlab(std::string("sweep ") + kStickSlip + " --grid benchmark.kind=breakaway -q --out '" +
                (dir_ / "kind").string() + "'");
  EXPECT_EQ(swept.exit_code, 2);
  EXPECT_NE(swept.err.find("benchmark.kind"), std::string::npos) << swept.err;
}

}  // namespace
}  // namespace sliderlab
