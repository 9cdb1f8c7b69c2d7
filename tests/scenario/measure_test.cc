// A scenario's metrics, measured as it runs, are those of a plain run of it held whole in
// memory.
#include "scenario/measure.h"

#include <gtest/gtest.h>

#include "report/metric_table.h"
#include "report/metrics.h"
#include "test_support.h"

namespace sliderlab::scenario {
namespace {

TEST(Measure, MetricsAreThoseOfAPlainRunHeldInMemory) {
  scenario::LoadOptions load;
  load.command_line = {"--scenario.duration=2", "--observer.k=10"};
  const scenario::Scenario s =
      scenario::load(testing::kSourceDir + "/scenarios/thesis/4_1_step.ini", load);
  const sim::RunResult plain = testing::run(s);
  const report::Metrics expected = testing::position_metrics(plain, s.delay);
  EXPECT_EQ(report::metrics_json(measure(s).metrics), report::metrics_json(expected));
  EXPECT_FALSE(measure(s).benchmark);  // no benchmark.kind, no quantities
}

}  // namespace
}  // namespace sliderlab::scenario
