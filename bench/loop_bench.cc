// Ticks per second of the whole loop (rig + friction + cascade + observer + trace)
// against a bare one-body Bullet step. Compare items_per_second of the two; the servo
// variant adds an encoder with noise, a filtered difference velocity, a sensor delay and
// force and slew limits (one controller sample per physics tick, the dearest case).
#include <benchmark/benchmark.h>
#include <btBulletDynamicsCommon.h>

#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace {

constexpr int kTicks = 20000;  // scenario 4.1: 20 s at 1 kHz

void BareBulletStep(benchmark::State& state) {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher(&configuration);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &configuration);
  world.setGravity(btVector3(0, 0, 0));
  btBoxShape shape(btVector3(0.1, 0.05, 0.05));
  btVector3 inertia(0, 0, 0);
  shape.calculateLocalInertia(5.0, inertia);
  btDefaultMotionState motion;
  btRigidBody body(btRigidBody::btRigidBodyConstructionInfo(5.0, &motion, &shape, inertia));
  body.setActivationState(DISABLE_DEACTIVATION);
  body.setLinearFactor(btVector3(1, 0, 0));
  body.setAngularFactor(btVector3(0, 0, 0));
  world.addRigidBody(&body);
  for (auto _ : state) {
    for (int k = 0; k < kTicks; ++k) {
      body.applyCentralForce(btVector3(1.0, 0, 0));
      world.stepSimulation(1e-3, 1, 1e-3);
    }
    benchmark::DoNotOptimize(body.getLinearVelocity().x());
  }
  world.removeRigidBody(&body);
  state.SetItemsProcessed(state.iterations() * kTicks);
}
BENCHMARK(BareBulletStep)->Unit(benchmark::kMillisecond);

void WholeLoopScenario41(benchmark::State& state) {
  const auto scenario =
      sliderlab::scenario::load(SLIDERLAB_SOURCE_DIR "/scenarios/thesis/4_1_step.ini");
  for (auto _ : state) {
    const auto result =
        sliderlab::sim::Simulation(sliderlab::scenario::build_simulation(scenario)).run();
    benchmark::DoNotOptimize(result.trace.rows.back().p);
  }
  state.SetItemsProcessed(state.iterations() * kTicks);
}
BENCHMARK(WholeLoopScenario41)->Unit(benchmark::kMillisecond);

void WholeLoopScenario41WithSensorsAndLimits(benchmark::State& state) {
  sliderlab::scenario::LoadOptions options;
  options.command_line = {"--sensor.resolution=1e-6",    "--sensor.noise=2e-7",
                          "--sensor.delay=0.002",        "--sensor.velocity=filtered",
                          "--sensor.velocity_cutoff=50", "--actuator.u_max=20",
                          "--actuator.slew_rate=2000"};
  const auto scenario =
      sliderlab::scenario::load(SLIDERLAB_SOURCE_DIR "/scenarios/thesis/4_1_step.ini", options);
  for (auto _ : state) {
    const auto result =
        sliderlab::sim::Simulation(sliderlab::scenario::build_simulation(scenario)).run();
    benchmark::DoNotOptimize(result.trace.rows.back().p_meas);
  }
  state.SetItemsProcessed(state.iterations() * kTicks);
}
BENCHMARK(WholeLoopScenario41WithSensorsAndLimits)->Unit(benchmark::kMillisecond);

}  // namespace
