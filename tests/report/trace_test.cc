// The trace CSV round trip: every double comes back with the same bits, and writing what
// was read gives the same bytes.
#include "report/trace.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sliderlab::report {
namespace {

namespace fs = std::filesystem;

// doubles whose decimal forms are awkward: inexact, repeating, near the bottom of the
// range, signed zero, the smallest subnormal, the largest finite
const double kAwkward[] = {0.1,
                           1.0 / 3.0,
                           1e-300,
                           -0.0,
                           5e-324,
                           std::numeric_limits<double>::max(),
                           -2.2250738585072014e-308,
                           123456789.01234567,
                           0.30000000000000004};

class TraceFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sliderlab_trace_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path path(const std::string& name) const { return dir_ / name; }

 private:
  fs::path dir_;
};

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

double sim::TraceRow::*const kFields[] = {
    &sim::TraceRow::r_p,       &sim::TraceRow::r_v, &sim::TraceRow::v_ref,
    &sim::TraceRow::p,         &sim::TraceRow::v,   &sim::TraceRow::u,
    &sim::TraceRow::u_delayed, &sim::TraceRow::F,   &sim::TraceRow::F_hat,
    &sim::TraceRow::a_hat,     &sim::TraceRow::d,   &sim::TraceRow::F_comp};

// one row per awkward value, that value in every column but t (rotated so each column
// sees each value), t increasing through awkward steps
sim::Trace awkward_trace() {
  sim::Trace trace;
  const size_t n = std::size(kAwkward);
  for (size_t i = 0; i < n; ++i) {
    sim::TraceRow row;
    row.t = static_cast<double>(i) / 3.0 + 1e-300;
    for (size_t f = 0; f < std::size(kFields); ++f) row.*kFields[f] = kAwkward[(i + f) % n];
    trace.rows.push_back(row);
  }
  return trace;
}

TEST_F(TraceFile, RoundTripKeepsEveryBit) {
  const sim::Trace written = awkward_trace();
  write_trace_csv(written, path("trace.csv"));
  const sim::Trace read = read_trace_csv(path("trace.csv"));
  ASSERT_EQ(read.rows.size(), written.rows.size());
  for (size_t i = 0; i < written.rows.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(read.rows[i].t),
              std::bit_cast<std::uint64_t>(written.rows[i].t))
        << "row " << i << " t";
    for (size_t f = 0; f < std::size(kFields); ++f)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(read.rows[i].*kFields[f]),
                std::bit_cast<std::uint64_t>(written.rows[i].*kFields[f]))
          << "row " << i << " column " << sim::kTraceColumns[f + 1] << ": wrote "
          << written.rows[i].*kFields[f] << ", read " << read.rows[i].*kFields[f];
  }
}

TEST_F(TraceFile, RewritingWhatWasReadGivesTheSameBytes) {
  write_trace_csv(awkward_trace(), path("first.csv"));
  write_trace_csv(read_trace_csv(path("first.csv")), path("second.csv"));
  EXPECT_EQ(bytes_of(path("first.csv")), bytes_of(path("second.csv")));
}

TEST_F(TraceFile, WritesTheHeaderAndTheShortestDecimalForms) {
  sim::Trace trace;
  sim::TraceRow row;
  row.t = 0.1;
  row.r_p = 1.0 / 3.0;
  row.p = -0.0;
  row.v = 5e-324;
  trace.rows.push_back(row);
  write_trace_csv(trace, path("trace.csv"));
  EXPECT_EQ(bytes_of(path("trace.csv")),
            "t,r_p,r_v,v_ref,p,v,u,u_delayed,F,F_hat,a_hat,d,F_comp\n"
            "0.1,0.3333333333333333,0,0,-0,5e-324,0,0,0,0,0,0,0\n");
}

TEST_F(TraceFile, ReadingRejectsTimesThatDoNotIncrease) {
  std::ofstream(path("trace.csv")) << "t,p\n0,1\n0,2\n";
  EXPECT_THROW(read_trace_csv(path("trace.csv")), std::runtime_error);
}

// the optional groups: written only when asked for, read back with their bits, and a
// trace without them is still read (its extras empty)
TEST_F(TraceFile, OptionalColumnGroupsRoundTripAndStayOutWhenOff) {
  sim::Trace trace;
  trace.extras = sim::kTraceLimiter | sim::kTraceSensor;
  for (int i = 0; i < 4; ++i) {
    sim::TraceRow row;
    row.t = 0.001 * i;
    row.limiter_in = kAwkward[i];
    row.limiter_out = kAwkward[i + 1];
    row.p_meas = kAwkward[i + 2];
    row.v_meas = kAwkward[i + 3];
    trace.rows.push_back(row);
  }
  write_trace_csv(trace, path("extra.csv"));
  const std::string bytes = bytes_of(path("extra.csv"));
  EXPECT_EQ(bytes.substr(0, bytes.find('\n') + 1), trace_header(trace.extras));
  EXPECT_NE(bytes.find(",limiter_in,limiter_out,p_meas,v_meas\n"), std::string::npos);
  const sim::Trace read = read_trace_csv(path("extra.csv"));
  EXPECT_EQ(read.extras, trace.extras);
  for (size_t i = 0; i < read.rows.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(read.rows[i].limiter_in),
              std::bit_cast<std::uint64_t>(trace.rows[i].limiter_in));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(read.rows[i].v_meas),
              std::bit_cast<std::uint64_t>(trace.rows[i].v_meas));
  }
  write_trace_csv(read, path("again.csv"));
  EXPECT_EQ(bytes_of(path("again.csv")), bytes);
  // one group only, and none: the base header alone
  trace.extras = sim::kTraceSensor;
  write_trace_csv(trace, path("sensor.csv"));
  EXPECT_EQ(read_trace_csv(path("sensor.csv")).extras, sim::kTraceSensor);
  EXPECT_EQ(bytes_of(path("sensor.csv")).find("limiter"), std::string::npos);
  trace.extras = 0;
  write_trace_csv(trace, path("base.csv"));
  EXPECT_EQ(read_trace_csv(path("base.csv")).extras, 0u);
  EXPECT_EQ(bytes_of(path("base.csv")).substr(0, trace_header().size()), trace_header());
  EXPECT_EQ(trace_header().find("p_meas"), std::string::npos);
}

}  // namespace
}  // namespace sliderlab::report
