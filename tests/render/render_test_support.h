// Synthetic traces and scratch directories for the render tests.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "render/render.h"
#include "report/trace.h"

namespace sliderlab::render::testing {

namespace fs = std::filesystem;

inline constexpr double kTraceStep = 0.01;   // s between rows
inline constexpr double kTraceLength = 2.0;  // s

// Rows every kTraceStep over [0, kTraceLength]: the slider ramps at `speed` m/s from p0
// towards a reference that moves at `reference_speed` from r0; friction F and estimate
// F_hat are constant, the command is a constant 10 N.
inline sim::Trace ramp_trace(double p0, double speed, double r0, double reference_speed,
                             double friction, double estimate) {
  sim::Trace trace;
  const int rows = static_cast<int>(std::lround(kTraceLength / kTraceStep));
  for (int k = 0; k <= rows; ++k) {
    sim::TraceRow row;
    row.t = k * kTraceStep;
    row.p = p0 + speed * row.t;
    row.v = speed;
    row.r_p = r0 + reference_speed * row.t;
    row.u = 10;
    row.u_delayed = row.t < 0.2 ? 0 : 10;
    row.F = friction;
    row.F_hat = estimate;
    trace.rows.push_back(row);
  }
  return trace;
}

// The three cases of a compare run: they differ in p, r_p, F and F_hat.
inline std::vector<Lane> three_lanes() {
  return {{"no_friction", ramp_trace(0.0, 0.40, 0.8, 0.0, 0, 0)},
          {"uncompensated", ramp_trace(0.1, 0.20, 0.2, 0.3, 6, 2)},
          {"compensated", ramp_trace(0.0, 0.25, 0.8, 0.0, 6, 5.5)}};
}

// A fresh directory named after the running test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ =
        fs::temp_directory_path() / ("sliderlab_render_" + std::string(info->test_suite_name()) +
                                     "_" + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() { fs::remove_all(path_); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// 640x360 at 10 fps, nothing written: small frames for tests that look at pixels or scenes
inline RenderOptions small_frames() {
  RenderOptions options;
  options.width = 640;
  options.height = 360;
  options.fps = 10;
  options.png = false;
  options.video = false;
  return options;
}

// One T (a renderer or a scene builder) over three_lanes() at small_frames(), built once
// and shared by every test of a suite (building one costs more than the tests).
template <typename T>
class ThreeLaneSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    lanes_ = new std::vector<Lane>(three_lanes());
    shared_ = new T(*lanes_, small_frames());
  }
  static void TearDownTestSuite() {
    delete shared_;
    delete lanes_;
  }
  static inline std::vector<Lane>* lanes_ = nullptr;
  static inline T* shared_ = nullptr;
};

}  // namespace sliderlab::render::testing
