// A point's metrics are those of a plain run of its scenario, and the kept run is that run.
#include "sweep/point_measure.h"

#include <gtest/gtest.h>

#include "report/metrics.h"
#include "test_support.h"

namespace sliderlab::sweep {
namespace {

TEST(PointMeasure, MetricsAreThoseOfAPlainRunAndKeepSeesItsTrace) {
  scenario::LoadOptions load;
  load.command_line = {"--scenario.duration=2", "--observer.k=10"};
  const scenario::Scenario s =
      scenario::load(testing::kSourceDir + "/scenarios/thesis/4_1_step.ini", load);
  const sim::RunResult plain = testing::run(s);
  const report::Metrics expected = testing::position_metrics(plain, s.delay);
  size_t kept_rows = 0;
  double kept_iae = 0;
  const report::Metrics metrics =
      measure_point(s, [&](const sim::RunResult& run, const report::Metrics& m) {
        kept_rows = run.trace.rows.size();
        kept_iae = m.iae;
      });
  EXPECT_EQ(report::metrics_json(metrics), report::metrics_json(expected));
  EXPECT_EQ(kept_rows, plain.trace.rows.size());
  EXPECT_EQ(kept_iae, expected.iae);
}

}  // namespace
}  // namespace sliderlab::sweep
