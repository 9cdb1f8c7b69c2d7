// Section 4.1 of the thesis: the observer must cancel friction well enough that the
// step is tracked, where without it the slider stalls short of the target.
#include <gtest/gtest.h>

#include "test_support.h"

namespace sliderlab {
namespace {

struct Cases {
  report::Metrics uncompensated;
  report::Metrics compensated;
};

Cases run_cases(const std::string& zero_speed) {
  const std::string mode = "--friction.zero_speed=" + zero_speed;
  Cases c;
  c.uncompensated = testing::position_metrics(
      testing::run_file("scenarios/thesis/4_1_step.ini", {mode, "--observer.enabled=false"}));
  c.compensated = testing::position_metrics(
      testing::run_file("scenarios/thesis/4_1_step.ini", {mode, "--observer.enabled=true"}));
  return c;
}

TEST(Thesis41, NaiveModeObserverCancelsFrictionAndTracksTheStep) {
  const Cases c = run_cases("naive");
  EXPECT_LE(c.compensated.iae, 0.5 * c.uncompensated.iae);
  EXPECT_LT(c.compensated.steady_state_error, 0.01);   // 1 % of the unit step
  EXPECT_GT(c.uncompensated.steady_state_error, 0.5);  // stalls: break-away 6 N > holding force
}

// In stick mode the slider rests exactly at v = 0 once it stalls. The power-law observer
// has g'(0) = 0 for mu > 1, so at rest it learns nothing (Lemma 2 needs excitation) and
// the compensated run stalls as well: the thesis' naive-mode chatter is what keeps its
// observer excited. This pins that finding rather than tuning it away.
TEST(Thesis41, StickModeStallsWithOrWithoutTheObserver) {
  const Cases c = run_cases("stick");
  EXPECT_GT(c.uncompensated.steady_state_error, 0.5);
  EXPECT_GT(c.compensated.steady_state_error, 0.5);
  EXPECT_NEAR(c.compensated.iae, c.uncompensated.iae, 0.05 * c.uncompensated.iae);
}

}  // namespace
}  // namespace sliderlab
