// Ticks per second of the rig alone: one body, one body on a spring to a ramp anchor, and
// the two-mass rig, each with Coulomb friction in stick mode (the rule that solves the
// tick's force balance), so the cost of compliance per physics tick is their ratio.
#include <benchmark/benchmark.h>

#include "friction/registry.h"
#include "sim/rig.h"

namespace {

constexpr int kTicks = 20000;  // 20 s at 1 kHz

std::unique_ptr<sliderlab::friction::FrictionModel> coulomb() {
  sliderlab::friction::ParameterValues values;
  values.set("a_c", sliderlab::friction::Coefficient(1.0));
  return sliderlab::friction::make_model(*sliderlab::friction::find_model("coulomb"), values,
                                         sliderlab::friction::ZeroSpeedMode::stick);
}

void run(benchmark::State& state, const sliderlab::sim::RigParameters& parameters) {
  for (auto _ : state) {
    sliderlab::sim::Rig rig(parameters, coulomb(),
                            parameters.two_mass.active() ? coulomb() : nullptr);
    for (int k = 0; k < kTicks; ++k) rig.step(k % 2000 < 1000 ? 3.0 : -3.0);
    benchmark::DoNotOptimize(rig.position());
  }
  state.SetItemsProcessed(state.iterations() * kTicks);
}

sliderlab::sim::RigParameters one_body() {
  return {.mass = 5.0, .dt = 1e-3};
}

void OneBody(benchmark::State& state) {
  run(state, one_body());
}
BENCHMARK(OneBody)->Unit(benchmark::kMillisecond);

void OneBodyOnASpring(benchmark::State& state) {
  sliderlab::sim::RigParameters p = one_body();
  p.spring = {.stiffness = 2.0,
              .damping = 0.5,
              .anchor = {.shape = sliderlab::sim::SignalShape::ramp, .slope = 0.1}};
  run(state, p);
}
BENCHMARK(OneBodyOnASpring)->Unit(benchmark::kMillisecond);

void TwoMass(benchmark::State& state) {
  sliderlab::sim::RigParameters p = one_body();
  p.mass = 2.0;
  p.two_mass = {.load_mass = 3.0, .stiffness = 2000.0, .damping = 2.0};
  run(state, p);
}
BENCHMARK(TwoMass)->Unit(benchmark::kMillisecond);

}  // namespace
