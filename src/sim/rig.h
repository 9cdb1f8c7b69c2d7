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
#pragma once

#include <memory>

#include "friction/friction_model.h"

class btDynamicsWorld;

namespace sliderlab::sim {

// No physical defaults here: the scenario (scenario/spec.h) states them once.
struct RigParameters {
  double mass = 0;                // kg, > 0
  double dt = 0;                  // tick, s, > 0
  double initial_position = 0.0;  // m
  double initial_velocity = 0.0;  // m/s
  double box_length = 0.2;        // along the rail, m (for inertia and rendering only)
};

class Rig {
 public:
  Rig(const RigParameters& parameters, std::unique_ptr<friction::FrictionModel> friction);
  ~Rig();
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;

  double position() const;                                                      // m
  double velocity() const;                                                      // m/s
  double time() const { return static_cast<double>(ticks_) * parameters_.dt; }  // s
  // Advances one tick with F_applied (N) held; friction is added by the hook.
  void step(double applied_force);
  // friction force the hook applied during the last step, N
  double last_friction() const { return last_friction_; }

 private:
  struct Bullet;
  static void pre_tick(btDynamicsWorld* world, double time_step);
  void apply_forces();

  RigParameters parameters_;
  std::unique_ptr<friction::FrictionModel> friction_;
  std::unique_ptr<Bullet> bullet_;
  long ticks_ = 0;
  double pending_applied_ = 0;
  double last_friction_ = 0;
};

}  // namespace sliderlab::sim
