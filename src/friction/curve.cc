#include "friction/curve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "util/decimal.h"

namespace sliderlab::friction {
namespace {

constexpr double kInfiniteMass = std::numeric_limits<double>::infinity();
constexpr double kSettleTolerance = 1e-14;  // relative change of F per tick
constexpr int kSettleTicks = 3;
constexpr int kMaxSettleTicks = 400;
constexpr double kFirstTick = 1e-3;    // s
constexpr double kLongestTick = 1e15;  // s; covers v down to ~1e-20 m/s at sigma0 ~ 1e6

}  // namespace

double steady_state_force(FrictionModel& model, double v, double t) {
  if (const auto* statics = dynamic_cast<const StaticFriction*>(&model))
    return statics->law().kinetic(v, t);
  model.reset();
  FrictionInput in;
  in.t = t;
  in.v = v;
  in.mass = kInfiniteMass;
  in.dt = kFirstTick;
  double previous = model.force(in);
  int calm = 0;
  for (int k = 0; k < kMaxSettleTicks; ++k) {
    in.dt = std::min(2 * in.dt, kLongestTick);
    const double f = model.force(in);
    calm = std::abs(f - previous) <= kSettleTolerance * std::abs(f) ? calm + 1 : 0;
    if (calm == kSettleTicks) return f;
    previous = f;
  }
  throw std::runtime_error("friction at v = " + util::shortest_decimal(v) + " m/s did not settle");
}

double curve_v_min(const CurveOptions& options) {
  const double scale = options.velocity_scale > 0 && std::isfinite(options.velocity_scale)
                           ? kCurveVMinPerVelocityScale * options.velocity_scale
                           : kDefaultCurveVMin;
  return std::min(options.v_min > 0 ? options.v_min : scale, 0.1 * options.v_max);
}

std::vector<double> curve_speeds(const CurveOptions& options) {
  if (!(options.v_max > 0) || !std::isfinite(options.v_max) || options.points < 2 ||
      !(options.v_min >= 0))
    throw std::invalid_argument("friction curve: needs v_max > 0, v_min >= 0, at least 2 points");
  const int per_side = options.points / 2;
  const double v_min = curve_v_min(options);
  std::vector<double> magnitudes(static_cast<std::size_t>(per_side));
  for (int k = 0; k < per_side; ++k)
    magnitudes[static_cast<std::size_t>(k)] =
        per_side == 1 ? options.v_max
                      : v_min * std::pow(options.v_max / v_min, k / (per_side - 1.0));
  magnitudes.back() = options.v_max;  // exactly, whatever pow rounds to
  std::vector<double> speeds;
  speeds.reserve(2 * magnitudes.size());
  for (auto m = magnitudes.rbegin(); m != magnitudes.rend(); ++m) speeds.push_back(-*m);
  speeds.insert(speeds.end(), magnitudes.begin(), magnitudes.end());
  return speeds;
}

std::vector<CurvePoint> steady_state_curve(FrictionModel& model, const CurveOptions& options) {
  std::vector<CurvePoint> curve;
  for (const double v : curve_speeds(options))
    curve.push_back({v, steady_state_force(model, v, options.time)});
  return curve;
}

std::vector<HysteresisPoint> presliding_hysteresis(FrictionModel& model,
                                                   const HysteresisOptions& options) {
  const double amplitude =
      options.amplitude > 0 ? options.amplitude : 0.5 * model.presliding_length(options.time);
  if (!(amplitude > 0) || !std::isfinite(amplitude))
    throw std::invalid_argument(
        "pre-sliding loop: the model has no pre-sliding regime; give an amplitude");
  if (!(options.frequency > 0) || !(options.dt > 0) || options.cycles < 1)
    throw std::invalid_argument("pre-sliding loop: needs frequency > 0, dt > 0, cycles >= 1");
  const double duration = options.cycles * 2 * std::numbers::pi / options.frequency;
  const auto ticks = static_cast<long>(std::ceil(duration / options.dt));
  if (ticks > 100'000'000) throw std::invalid_argument("pre-sliding loop: too many ticks");

  model.reset();
  std::vector<HysteresisPoint> loop;
  loop.reserve(static_cast<std::size_t>(ticks));
  FrictionInput in;
  in.mass = kInfiniteMass;
  in.dt = options.dt;
  double x = 0;
  for (long k = 0; k < ticks; ++k) {
    const double tick = static_cast<double>(k);
    const double x_next = amplitude * std::sin(options.frequency * (tick + 1) * options.dt);
    in.t = options.time + tick * options.dt;
    in.v = (x_next - x) / options.dt;
    loop.push_back({x_next, model.force(in)});
    x = x_next;
  }
  return loop;
}

}  // namespace sliderlab::friction
