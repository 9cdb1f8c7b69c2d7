// The compliance study (scenarios/studies/compliance_4_1.ini): 4.1 on a two-mass rig, the
// observer's benefit lost and regained with the coupling and the encoder's side.
//
// Expectations on paper: the rigid case is the thesis' 4.1 itself (its trace, byte for
// byte). With the stiff coupling and the load held by its friction, the frictionless motor
// is a mass on a spring to a fixed point: it rings at sqrt(k/M_m) = sqrt(2000/2) = 31.6
// rad/s (5.03 Hz), which the loop (crossover near 0.8 rad/s) does not damp; the load moves
// far less than the motor (it creeps on). Read on the load instead, sgn(v) sees no ringing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "cli/cli_support.h"
#include "scenario/cases.h"
#include "test_support.h"

namespace sliderlab {
namespace {

const std::string kStudy = testing::kSourceDir + "/scenarios/studies/compliance_4_1.ini";

sim::RunResult run_case(const std::string& name) {
  const scenario::CaseSet set = scenario::cases_of(kStudy);
  const scenario::Case* c = set.find(name);
  EXPECT_NE(c, nullptr) << name;
  scenario::LoadOptions options;
  return testing::run(scenario::load(kStudy, scenario::with_case(options, *c)));
}

TEST(ComplianceStudy, RigidCaseIsTheThesisRun) {
  const auto rigid = run_case("rigid");
  const auto thesis = testing::run_file("scenarios/thesis/4_1_step.ini");
  ASSERT_EQ(rigid.trace.rows.size(), thesis.trace.rows.size());
  for (size_t k = 0; k < rigid.trace.rows.size(); ++k)
    ASSERT_EQ(std::memcmp(&rigid.trace.rows[k], &thesis.trace.rows[k], sizeof(sim::TraceRow)), 0)
        << "row " << k;
}

TEST(ComplianceStudy, StiffRigRingsAtTheMotorOnAHeldLoad) {
  const auto stiff = run_case("stiff");
  const auto& rows = stiff.trace.rows;
  ASSERT_FALSE(stiff.diverged);
  // the last 5 s: sign changes of the motor's velocity give its frequency
  const size_t from = rows.size() - 5000;
  int crossings = 0;
  double motor_speed = 0, load_speed = 0;  // mean |dp/dt| of each body, m/s
  for (size_t k = from; k < rows.size(); ++k) {
    if (k > from && (rows[k].v > 0) != (rows[k - 1].v > 0)) ++crossings;
    if (k > from) {
      motor_speed += std::abs(rows[k].p_motor - rows[k - 1].p_motor) / 5.0;
      load_speed += std::abs(rows[k].p_load - rows[k - 1].p_load) / 5.0;
    }
  }
  const double measured_hz = crossings / 2.0 / 5.0;
  const double expected_hz = std::sqrt(2000.0 / 2.0) / (2 * std::numbers::pi);  // 5.03 Hz
  EXPECT_NEAR(measured_hz, expected_hz, 0.05 * expected_hz);
  // the load creeps on (its friction holds it against the fast swing), the motor swings
  EXPECT_LT(load_speed, 0.5 * motor_speed) << load_speed << " " << motor_speed;
  // F_hat switches sign with the motor's velocity
  double f_lo = 1e9, f_hi = -1e9;
  for (size_t k = from; k < rows.size(); ++k) {
    f_lo = std::min(f_lo, rows[k].F_hat);
    f_hi = std::max(f_hi, rows[k].F_hat);
  }
  EXPECT_LT(f_lo, 0.0);
  EXPECT_GT(f_hi, 0.0);
  // read on the load, the same rig settles within what the rigid body leaves
  const auto on_load = run_case("stiff_load");
  EXPECT_LT(std::abs(on_load.trace.rows.back().r_p - on_load.trace.rows.back().p), 1e-4);
}

class ComplianceStudyCheck : public testing::CommandTest {};

TEST_F(ComplianceStudyCheck, EveryClaimComesOutAsStated) {
  const auto r = sliderlab("check scenarios/studies/compliance_4_1.ini");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("7 of 7 claims as expected"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace sliderlab
