#include "sim/rig.h"

#include <btBulletDynamicsCommon.h>

#include <stdexcept>

namespace sliderlab::sim {

namespace {

// One body and nothing to collide with: Bullet's default pools (4096 contact manifolds and
// as many collision algorithms, some 20 MB written at construction) cost more than a whole
// run. A pool that runs out falls back to the heap, so this changes no result.
btDefaultCollisionConstructionInfo small_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 4;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 4;
  return info;
}

// a box free only along x, without Bullet's friction, damping or sleeping
std::unique_ptr<btRigidBody> make_body(double mass, btBoxShape& shape, btMotionState& motion,
                                       double velocity) {
  btVector3 inertia(0, 0, 0);
  shape.calculateLocalInertia(mass, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(mass, &motion, &shape, inertia);
  info.m_friction = 0;
  info.m_rollingFriction = 0;
  info.m_spinningFriction = 0;
  info.m_linearDamping = 0;
  info.m_angularDamping = 0;
  info.m_restitution = 0;
  auto body = std::make_unique<btRigidBody>(info);
  body->setLinearFactor(btVector3(1, 0, 0));
  body->setAngularFactor(btVector3(0, 0, 0));
  // a slow body would fall asleep after 2 s and ignore forces
  body->setActivationState(DISABLE_DEACTIVATION);
  body->setLinearVelocity(btVector3(velocity, 0, 0));
  return body;
}

}  // namespace

struct Rig::Bullet {
  btDefaultCollisionConfiguration configuration{small_pools()};
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  std::unique_ptr<btBoxShape> shape;
  std::unique_ptr<btDefaultMotionState> motion;
  std::unique_ptr<btRigidBody> body;
  std::unique_ptr<btDefaultMotionState> load_motion;  // two-mass rig only
  std::unique_ptr<btRigidBody> load;
};

Rig::Rig(const RigParameters& parameters, std::unique_ptr<friction::FrictionModel> friction,
         std::unique_ptr<friction::FrictionModel> load_friction)
    : parameters_(parameters),
      friction_(std::move(friction)),
      load_friction_(std::move(load_friction)),
      spring_(parameters.spring),
      bullet_(std::make_unique<Bullet>()) {
  if (!(parameters.mass > 0)) throw std::invalid_argument("rig: mass must be > 0");
  if (!(parameters.dt > 0)) throw std::invalid_argument("rig: dt must be > 0");
  if (!friction_) throw std::invalid_argument("rig: a friction model is required");
  check_two_mass(parameters.two_mass, parameters.mass, parameters.dt);
  if (two_mass() && !load_friction_)
    throw std::invalid_argument("rig: a two-mass rig needs the load's friction model");
  Bullet& b = *bullet_;
  b.world.setGravity(btVector3(0, 0, 0));
  const double half = parameters.box_length / 2;
  b.shape = std::make_unique<btBoxShape>(btVector3(half, half / 2, half / 2));
  btTransform start;
  start.setIdentity();
  start.setOrigin(btVector3(parameters.initial_position, 0, 0));
  b.motion = std::make_unique<btDefaultMotionState>(start);
  b.body = make_body(parameters.mass, *b.shape, *b.motion, parameters.initial_velocity);
  b.world.addRigidBody(b.body.get());
  if (two_mass()) add_load_body();
  b.world.setInternalTickCallback(&Rig::pre_tick, this, /*isPreTick=*/true);
}

void Rig::add_load_body() {
  Bullet& b = *bullet_;
  btTransform start;
  start.setIdentity();
  start.setOrigin(btVector3(parameters_.initial_position, 0, 0));
  b.load_motion = std::make_unique<btDefaultMotionState>(start);
  b.load = make_body(parameters_.two_mass.load_mass, *b.shape, *b.load_motion,
                     parameters_.initial_velocity);
  // the bodies overlap: a collision mask of 0 keeps Bullet from pairing them
  b.world.addRigidBody(b.load.get(), btBroadphaseProxy::DefaultFilter, 0);
}

Rig::~Rig() {
  if (!bullet_) return;
  if (bullet_->load) bullet_->world.removeRigidBody(bullet_->load.get());
  bullet_->world.removeRigidBody(bullet_->body.get());
}

namespace {

double x_of(const btRigidBody& body) {
  return body.getCenterOfMassPosition().x();
}
double v_of(const btRigidBody& body) {
  return body.getLinearVelocity().x();
}

// semi-implicit Euler with v' = 0 would move a held body by dt * 0: it ends exactly at
// rest, where it started
void hold(btRigidBody& body, const btTransform& before) {
  body.setLinearVelocity(btVector3(0, 0, 0));
  body.setWorldTransform(before);
  body.getMotionState()->setWorldTransform(before);
}

}  // namespace

double Rig::motor_position() const {
  return x_of(*bullet_->body);
}
double Rig::motor_velocity() const {
  return v_of(*bullet_->body);
}
double Rig::load_position() const {
  return x_of(two_mass() ? *bullet_->load : *bullet_->body);
}
double Rig::load_velocity() const {
  return v_of(two_mass() ? *bullet_->load : *bullet_->body);
}

bool Rig::encoder_on_load() const {
  return two_mass() && parameters_.two_mass.encoder == EncoderSide::load;
}

double Rig::position() const {
  return encoder_on_load() ? load_position() : motor_position();
}

double Rig::velocity() const {
  return encoder_on_load() ? load_velocity() : motor_velocity();
}

double Rig::last_friction() const {
  return encoder_on_load() ? last_load_friction_ : last_friction_;
}

void Rig::pre_tick(btDynamicsWorld* world, double /*time_step*/) {
  static_cast<Rig*>(world->getWorldUserInfo())->apply_forces();
}

void Rig::apply_forces() {
  btRigidBody& body = *bullet_->body;
  // forces accumulate across substeps until stepSimulation ends: start clean each tick
  body.clearForces();
  friction::FrictionInput input;
  input.t = time();
  input.v = motor_velocity();
  input.applied_force = pending_applied_;
  input.mass = parameters_.mass;
  input.dt = parameters_.dt;
  double load_applied = 0;
  if (two_mass()) {
    const double coupling = coupling_force(parameters_.two_mass, motor_position(), input.v,
                                           load_position(), load_velocity());
    input.applied_force += coupling;
    load_applied = -coupling;
  }
  if (spring_.active()) {
    last_spring_force_ = spring_.force(load_position(), load_velocity(), input.t, parameters_.dt);
    (two_mass() ? load_applied : input.applied_force) += last_spring_force_;
  }
  last_friction_ = friction_->force(input);
  body.applyCentralForce(btVector3(input.applied_force - last_friction_, 0, 0));
  if (!two_mass()) return;
  btRigidBody& load = *bullet_->load;
  load.clearForces();
  input.v = load_velocity();
  input.applied_force = load_applied;
  input.mass = parameters_.two_mass.load_mass;
  last_load_friction_ = load_friction_->force(input);
  load.applyCentralForce(btVector3(load_applied - last_load_friction_, 0, 0));
}

void Rig::step(double applied_force) {
  pending_applied_ = applied_force;
  btRigidBody& body = *bullet_->body;
  const btTransform before = body.getWorldTransform();
  const btTransform load_before = two_mass() ? bullet_->load->getWorldTransform() : before;
  const int ticks = bullet_->world.stepSimulation(parameters_.dt, 1, parameters_.dt);
  if (ticks != 1) throw std::logic_error("rig: Bullet did not take exactly one tick");
  if (friction_->holds_at_rest()) hold(body, before);
  if (two_mass() && load_friction_->holds_at_rest()) hold(*bullet_->load, load_before);
  ++ticks_;
}

}  // namespace sliderlab::sim
