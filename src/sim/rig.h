// The slider: one Bullet rigid box of mass M, free only along the rail (x).
//
//   (F_applied) -> [friction hook -> Bullet tick] -> (p, v)
//
// Bullet's own friction, damping, gravity and sleeping are off; the friction hook
// alone applies friction, once per tick, from Bullet's pre-tick callback, where it sees
// the velocity at the start of the tick and the applied force. One Bullet tick per
// step() (semi-implicit Euler: v, then x); a tick in which friction holds the body at rest
// ends with v = 0.0 exactly and x unchanged to the bit. This is the only file that
// includes Bullet.
//
// Compliance (off by default, sim/spring.h, sim/two_mass_rig.h): a spring-damper to a
// moving anchor, and a second body (the load) coupled to the driven one (the motor).
// Both act as forces added before the friction hook, which then sees each body's whole
// non-friction force. The spring pulls the outer body: the load on a two-mass rig.
#pragma once

#include <memory>

#include "friction/friction_model.h"
#include "sim/spring.h"
#include "sim/two_mass_rig.h"

class btDynamicsWorld;

namespace sliderlab::sim {

// No physical defaults here: the scenario (scenario/spec.h) states them once.
struct RigParameters {
  double mass = 0;                // kg, > 0
  double dt = 0;                  // tick, s, > 0
  double initial_position = 0.0;  // m
  double initial_velocity = 0.0;  // m/s
  double box_length = 0.2;        // along the rail, m (for inertia and rendering only)
  SpringSpec spring = {};         // to an anchor; inactive by default
  TwoMassSpec two_mass = {};      // a load body; inactive by default
};

class Rig {
 public:
  // friction acts on the (motor) body; load_friction on the load, required with one
  Rig(const RigParameters& parameters, std::unique_ptr<friction::FrictionModel> friction,
      std::unique_ptr<friction::FrictionModel> load_friction = nullptr);
  ~Rig();
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;

  // what the encoder reads: the body, or on a two-mass rig the side it is on
  double position() const;                                                      // m
  double velocity() const;                                                      // m/s
  double time() const { return static_cast<double>(ticks_) * parameters_.dt; }  // s
  // Advances one tick with F_applied (N) held; friction is added by the hook.
  void step(double applied_force);
  // friction force the hook applied during the last step on the encoder's body, N
  double last_friction() const;

  // each body of a two-mass rig (the load is the motor on a one-mass rig), m, m/s, N
  double motor_position() const;
  double motor_velocity() const;
  double load_position() const;
  double load_velocity() const;
  double last_motor_friction() const { return last_friction_; }
  double last_load_friction() const { return two_mass() ? last_load_friction_ : last_friction_; }
  // the anchor spring's force over the last step, N (0 without one)
  double last_spring_force() const { return last_spring_force_; }

 private:
  struct Bullet;
  static void pre_tick(btDynamicsWorld* world, double time_step);
  void apply_forces();
  void add_load_body();
  bool two_mass() const { return parameters_.two_mass.active(); }
  bool encoder_on_load() const;

  RigParameters parameters_;
  std::unique_ptr<friction::FrictionModel> friction_;
  std::unique_ptr<friction::FrictionModel> load_friction_;
  Spring spring_;
  std::unique_ptr<Bullet> bullet_;
  long ticks_ = 0;
  double pending_applied_ = 0;
  double last_friction_ = 0;
  double last_load_friction_ = 0;
  double last_spring_force_ = 0;
};

}  // namespace sliderlab::sim
