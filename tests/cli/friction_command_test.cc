// `sliderlab friction` as a user meets it: the default sweep shows the Stribeck peak of the
// rig's own parameters, and --log-v draws the curve on a log speed axis.
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_support.h"

namespace sliderlab {
namespace {

namespace fs = std::filesystem;

using testing::slurp;
using FrictionCommand = testing::CommandTest;

std::vector<std::pair<double, double>> read_curve(const std::string& csv) {
  std::vector<std::pair<double, double>> rows;
  std::istringstream in(csv);
  std::string row;
  std::getline(in, row);  // header
  while (std::getline(in, row)) {
    const auto comma = row.find(',');
    double v = 0, force = 0;
    std::from_chars(row.data(), row.data() + comma, v);
    std::from_chars(row.data() + comma + 1, row.data() + row.size(), force);
    rows.emplace_back(v, force);
  }
  return rows;
}

// a_c = 10 N, F_s = 15 N, v_s = 0.01 m/s: the formula (2.5) at v -> 0+ is F_s. Before the
// log grid the smallest speed was 0.01 m/s = v_s, and the curve's largest |F| was
// 10 + 5/e + F_v 0.01 = 11.8 N.
TEST_F(FrictionCommand, DefaultGridShowsTheStribeckPeakOfTheRig) {
  constexpr double kFs = 15, kPeakTolerance = 0.01, kVMax = 2;
  const fs::path out = dir_ / "peak";
  const auto r = sliderlab(
      "friction models/thesis_rig.ini --no-plot --friction.model=stribeck --friction.a_c=10 "
      "--friction.F_s=15 "
      "--friction.v_s=0.01 --out '" +
      out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto curve = read_curve(slurp(out / "curve.csv"));
  ASSERT_EQ(curve.size(), 400u);
  double peak = 0;
  for (const auto& [v, force] : curve) peak = std::max(peak, std::abs(force));
  EXPECT_NEAR(peak, kFs, kPeakTolerance * kFs);
  EXPECT_EQ(curve.front().first, -kVMax);
  EXPECT_EQ(curve.back().first, kVMax);
  for (std::size_t k = 1; k < curve.size(); ++k) EXPECT_LT(curve[k - 1].first, curve[k].first);
  // derived from v_s: v_min = 1e-3 v_s
  EXPECT_EQ(curve[200].first, 1e-5);
  EXPECT_NE(r.out.find("|v| from 1e-05 to 2 m/s"), std::string::npos) << r.out;
}

TEST_F(FrictionCommand, VMinAndLogAxisOptions) {
  const fs::path out = dir_ / "log";
  const auto r =
      sliderlab("friction models/thesis_rig.ini --v-min 1e-3 --points 20 --log-v --out '" +
                out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto curve = read_curve(slurp(out / "curve.csv"));
  ASSERT_EQ(curve.size(), 20u);
  EXPECT_EQ(curve[10].first, 1e-3);
  // ten speeds a sign from 1e-3 to 2 m/s: a constant ratio 2000^(1/9)
  for (std::size_t k = 11; k < 20; ++k)
    EXPECT_NEAR(curve[k].first / curve[k - 1].first, std::pow(2000.0, 1.0 / 9), 1e-12);
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(out / "friction.png"));
  }
  const auto bad =
      sliderlab("friction models/thesis_rig.ini --v-min 3 --out '" + (dir_ / "bad").string() + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--v-min"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

}  // namespace
}  // namespace sliderlab
