// Friction curves as CSV: the headers, shortest round-trip numbers that read back to the
// computed doubles, and an atomic write that leaves nothing behind on failure.
#include "report/curve_csv.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "friction/registry.h"

namespace sliderlab::report {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(CurveCsv, WritesHeadersAndRoundTripNumbers) {
  EXPECT_EQ(curve_csv({{-0.1, -5.5}, {0.1, 1.0 / 3.0}}),
            "v,F\n-0.1,-5.5\n0.1,0.3333333333333333\n");
  EXPECT_EQ(hysteresis_csv({{1e-6, 2.5}}), "x,F\n1e-06,2.5\n");
  EXPECT_EQ(curve_csv({}), "v,F\n");
}

TEST(CurveCsv, ACurveReadsBackBitForBit) {
  const auto model =
      friction::make_model(*friction::find_model("stribeck"), {}, friction::ZeroSpeedMode::naive);
  friction::CurveOptions options;
  options.points = 41;
  const auto curve = friction::steady_state_curve(*model, options);
  std::istringstream rows(curve_csv(curve));
  std::string row;
  std::getline(rows, row);
  EXPECT_EQ(row, "v,F");
  std::size_t i = 0;
  for (; std::getline(rows, row); ++i) {
    ASSERT_LT(i, curve.size());
    const auto comma = row.find(',');
    double v = 0, force = 0;
    std::from_chars(row.data(), row.data() + comma, v);
    std::from_chars(row.data() + comma + 1, row.data() + row.size(), force);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(v), std::bit_cast<std::uint64_t>(curve[i].v));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(force), std::bit_cast<std::uint64_t>(curve[i].force));
  }
  EXPECT_EQ(i, curve.size());
}

TEST(CurveCsv, WritesFilesAtomically) {
  const fs::path dir =
      fs::temp_directory_path() / ("sliderlab_curve_csv_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_curve_csv(dir / "curve.csv", {{-0.1, -5.5}, {0.1, 1.0 / 3.0}});
  EXPECT_EQ(read(dir / "curve.csv"), "v,F\n-0.1,-5.5\n0.1,0.3333333333333333\n");
  write_hysteresis_csv(dir / "hysteresis.csv", {{1e-6, 2.5}});
  EXPECT_EQ(read(dir / "hysteresis.csv"), "x,F\n1e-06,2.5\n");
  // nothing left behind but the two files
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 2);
  EXPECT_THROW(write_curve_csv(dir / "missing" / "curve.csv", {}), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "missing"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sliderlab::report
