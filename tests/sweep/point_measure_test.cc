// A point's metrics, measured as it runs, are those of a plain run of its scenario held
// whole in memory.
#include "sweep/point_measure.h"

#include <gtest/gtest.h>

#include "report/metric_table.h"
#include "report/metrics.h"
#include "test_support.h"

namespace sliderlab::sweep {
namespace {

TEST(PointMeasure, MetricsAreThoseOfAPlainRunHeldInMemory) {
  scenario::LoadOptions load;
  load.command_line = {"--scenario.duration=2", "--observer.k=10"};
  const scenario::Scenario s =
      scenario::load(testing::kSourceDir + "/scenarios/thesis/4_1_step.ini", load);
  const sim::RunResult plain = testing::run(s);
  const report::Metrics expected = testing::position_metrics(plain, s.delay);
  EXPECT_EQ(report::metrics_json(measure_point(s)), report::metrics_json(expected));
}

}  // namespace
}  // namespace sliderlab::sweep
