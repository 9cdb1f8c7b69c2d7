// The position sensor and the velocity the loop derives from it.
//
//   true (p, v) each tick -> [delay N ticks] -> p + noise -> [encoder grid] -> p_meas
//                                             p_meas at each sample -> [velocity] -> v_meas
//
// A real axis measures position only: an encoder of a given resolution (p_meas on the grid
// n * resolution), optionally with Gaussian noise before the grid, read N physics ticks
// late. The velocity is the true one (delayed, an ideal tachometer), the backward
// difference of p_meas over the controller's sample, or that difference through a
// first-order low-pass of cut-off f_c (pole exp(-2 pi f_c Ts), unit DC gain). The first
// sample has no earlier one: its difference is 0.
//
// Noise: std::mt19937_64 (its sequence is fixed by the C++ standard) drives a Box-Muller
// transform written here with 53-bit uniforms, so a seed gives the same bytes with any
// standard library (std::normal_distribution's algorithm is the library's own).
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "control/delay_line.h"
#include "util/enum_codec.h"

namespace sliderlab::sim {

enum class VelocitySource {
  truth,       // the true velocity, delayed with the position
  difference,  // (p_meas[k] - p_meas[k-1]) / Ts
  filtered,    // the difference through a first-order low-pass
};
constexpr std::array<util::EnumName<VelocitySource>, 3> enum_names(VelocitySource) {
  return {{{VelocitySource::truth, "true"},
           {VelocitySource::difference, "difference"},
           {VelocitySource::filtered, "filtered"}}};
}

struct SensorSpec {
  double resolution = 0;   // encoder step, m (0: none)
  double noise = 0;        // Gaussian standard deviation on position, m (0: none)
  std::uint64_t seed = 1;  // the noise's seed
  double delay = 0;        // s, a whole number of physics ticks
  VelocitySource velocity = VelocitySource::truth;
  double velocity_cutoff = 0;  // Hz, for filtered
  bool enabled() const;
};

struct Reading {
  double p = 0;  // m
  double v = 0;  // m/s
};

// Gaussian numbers from a seed, the same on every platform.
class GaussianSource {
 public:
  explicit GaussianSource(std::uint64_t seed) : engine_(seed) {}
  double next();  // N(0, 1)

 private:
  double uniform_open();  // in (0, 1]
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

class Sensor {
 public:
  // dt: the physics tick, sample_time: the controller's, s
  Sensor(const SensorSpec& spec, double dt, double sample_time);
  // Every physics tick, in order, with the true state now. At a sample (sample = true)
  // returns the new reading; between samples the reading of the last sample.
  Reading tick(double p, double v, bool sample);

 private:
  double grid(double p) const;
  SensorSpec spec_;
  double sample_time_;      // s
  double filter_pole_ = 0;  // exp(-2 pi f_c Ts)
  int delay_ticks_;
  control::DelayLine p_line_;
  control::DelayLine v_line_;
  GaussianSource noise_;
  bool primed_ = false;
  Reading last_;
};

}  // namespace sliderlab::sim
