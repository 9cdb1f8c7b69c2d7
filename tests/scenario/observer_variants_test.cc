// Where the compensation acts and which force the observer integrates, on section 4.1.
#include <gtest/gtest.h>

#include "test_support.h"

namespace sliderlab {
namespace {

report::Metrics run_41(std::vector<std::string> keys) {
  return testing::position_metrics(testing::run_file("scenarios/thesis/4_1_step.ini", keys));
}

// The thesis (Fig. 4.5) reports the observer without the delay (Fig. 3.5) driving the
// loop unstable. At its own k = 5, mu = 1.2 it does not here: it stays bounded but its
// estimate is biased, so it tracks worse than the modified observer. Both observers lose
// stability between k = 50 and k = 100, the unmodified one no earlier. Pinned with margins.
TEST(ObserverVariants, UnmodifiedObserverIsWorseButNotUnstableAtTheThesisGains) {
  const auto modified = run_41({});
  const auto unmodified = run_41({"--observer.input=undelayed"});
  EXPECT_FALSE(unmodified.diverged);
  EXPECT_GT(unmodified.iae, 1.3 * modified.iae);
  EXPECT_GT(unmodified.steady_state_error, 50 * modified.steady_state_error);
  for (const char* input : {"delayed", "undelayed"}) {
    const std::string key = std::string("--observer.input=") + input;
    EXPECT_FALSE(run_41({key, "--observer.k=50"}).diverged) << input;
    EXPECT_TRUE(run_41({key, "--observer.k=100"}).diverged) << input;
  }
}

TEST(ObserverVariants, CompensatingAfterTheDelayAlsoTracks) {
  const auto with_command = run_41({});
  const auto at_actuator = run_41({"--observer.compensation=actuator"});
  EXPECT_LT(at_actuator.steady_state_error, 0.01);
  EXPECT_NEAR(at_actuator.iae, with_command.iae, 0.2 * with_command.iae);
}

// Section 4.6 (Figs. 4.26, 4.29): with k = 1, g = |v|^1.8 tracks better than log cosh v;
// with k = 5 the ranking turns, log cosh v tracks better.
TEST(ObserverVariants, ChangingTheEstimationFunctionReordersAsTheThesisReports) {
  const auto iae = [](const std::string& function, const std::string& k) {
    std::vector<std::string> keys = {"--observer.function=" + function, "--observer.k=" + k,
                                     "--observer.mu=1.8"};
    return testing::position_metrics(testing::run_file("scenarios/thesis/4_6_logcosh_k1.ini", keys))
        .iae;
  };
  EXPECT_LT(iae("power", "1"), 0.9 * iae("logcosh", "1"));
  EXPECT_LT(iae("logcosh", "5"), 0.95 * iae("power", "5"));
}

}  // namespace
}  // namespace sliderlab
