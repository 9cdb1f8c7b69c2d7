// The sweep figure's script: a heat map's cells in grid order under the axes' values with
// NaN where there is no value, a line for one axis (log x over a wide positive span), and
// a png from gnuplot that is the same bytes for the same data.
#include "report/sweep_plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "report/plot.h"

namespace sliderlab::report {
namespace {

namespace fs = std::filesystem;

const double kNan = std::nan("");

TEST(SweepPlot, HeatMapCellsFollowTheGridFirstAxisSlowest) {
  const std::string script =
      sweep_plot_script({{"observer.k", {"1", "5"}}, {"observer.mu", {"1", "1.2", "1.5"}}},
                        {10, 11, kNan, 20, 21, 22}, "settling_time_2pct", "4_1_step");
  EXPECT_NE(script.find("with image"), std::string::npos);
  EXPECT_NE(script.find("0 0 10\n0 1 11\n0 2 NaN\n\n1 0 20\n1 1 21\n1 2 22\n"), std::string::npos)
      << script;
  EXPECT_NE(script.find("set xtics ('1' 0, '5' 1)"), std::string::npos) << script;
  EXPECT_NE(script.find("set ytics ('1' 0, '1.2' 1, '1.5' 2)"), std::string::npos) << script;
  EXPECT_NE(script.find("set cblabel 'settling_time_2pct'"), std::string::npos);
}

TEST(SweepPlot, OneAxisIsALineOverItsValues) {
  const std::string linear =
      sweep_plot_script({{"observer.k", {"1", "5", "20"}}}, {3, kNan, 2}, "iae", "t");
  EXPECT_NE(linear.find("1 3\n5 NaN\n20 2\n"), std::string::npos) << linear;
  EXPECT_EQ(linear.find("logscale"), std::string::npos);
  const std::string wide =
      sweep_plot_script({{"observer.k", {"0.1", "1", "100"}}}, {3, 1, 2}, "iae", "t");
  EXPECT_NE(wide.find("set logscale x"), std::string::npos);
  // names, not numbers: evenly spaced under their labels
  const std::string names =
      sweep_plot_script({{"friction.model", {"thesis", "coulomb"}}}, {3, 1}, "iae", "t");
  EXPECT_NE(names.find("set xtics ('thesis' 0, 'coulomb' 1)"), std::string::npos) << names;
}

TEST(SweepPlot, WrongShapesAreRefused) {
  EXPECT_THROW(sweep_plot_script({}, {}, "iae", "t"), std::invalid_argument);
  EXPECT_THROW(sweep_plot_script({{"a", {"1", "2"}}}, {1}, "iae", "t"), std::invalid_argument);
  EXPECT_THROW(sweep_plot_script({{"a", {"1"}}, {"b", {"1"}}, {"c", {"1"}}}, {1}, "iae", "t"),
               std::invalid_argument);
}

TEST(SweepPlot, GnuplotDrawsTheSameBytesForTheSameData) {
  if (!plotting_available()) GTEST_SKIP() << "gnuplot not on PATH";
  const fs::path dir =
      fs::temp_directory_path() / ("sliderlab_sweep_plot_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::vector<SweepPlotAxis> axes = {{"k", {"1", "2", "3"}}, {"mu", {"1", "2"}}};
  const std::vector<double> values = {1, 2, 3, kNan, 5, 6};
  plot_sweep(axes, values, "iae", "grid", dir / "a.png");
  plot_sweep(axes, values, "iae", "grid", dir / "b.png");
  const auto slurp = [](const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
  };
  const std::string a = slurp(dir / "a.png");
  EXPECT_EQ(a.substr(1, 3), "PNG");
  EXPECT_EQ(a, slurp(dir / "b.png"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sliderlab::report
