#include "sim/rig.h"

#include <btBulletDynamicsCommon.h>

#include <stdexcept>

namespace sliderlab::sim {

namespace {

// One body and no contacts: Bullet's default pools (4096 manifolds and as many collision
// algorithms, megabytes zeroed at every construction) cost a short run more than its
// physics and a sweep point a tenth of its time. Pools only place memory; results are
// the same.
btDefaultCollisionConstructionInfo small_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 4;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 4;
  return info;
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
};

Rig::Rig(const RigParameters& parameters, std::unique_ptr<friction::FrictionModel> friction)
    : parameters_(parameters), friction_(std::move(friction)), bullet_(std::make_unique<Bullet>()) {
  if (!(parameters.mass > 0)) throw std::invalid_argument("rig: mass must be > 0");
  if (!(parameters.dt > 0)) throw std::invalid_argument("rig: dt must be > 0");
  if (!friction_) throw std::invalid_argument("rig: a friction model is required");
  Bullet& b = *bullet_;
  b.world.setGravity(btVector3(0, 0, 0));
  const double half = parameters.box_length / 2;
  b.shape = std::make_unique<btBoxShape>(btVector3(half, half / 2, half / 2));
  btVector3 inertia(0, 0, 0);
  b.shape->calculateLocalInertia(parameters.mass, inertia);
  btTransform start;
  start.setIdentity();
  start.setOrigin(btVector3(parameters.initial_position, 0, 0));
  b.motion = std::make_unique<btDefaultMotionState>(start);
  btRigidBody::btRigidBodyConstructionInfo info(parameters.mass, b.motion.get(), b.shape.get(),
                                                inertia);
  info.m_friction = 0;
  info.m_rollingFriction = 0;
  info.m_spinningFriction = 0;
  info.m_linearDamping = 0;
  info.m_angularDamping = 0;
  info.m_restitution = 0;
  b.body = std::make_unique<btRigidBody>(info);
  b.body->setLinearFactor(btVector3(1, 0, 0));
  b.body->setAngularFactor(btVector3(0, 0, 0));
  // a slow body would fall asleep after 2 s and ignore forces
  b.body->setActivationState(DISABLE_DEACTIVATION);
  b.body->setLinearVelocity(btVector3(parameters.initial_velocity, 0, 0));
  b.world.addRigidBody(b.body.get());
  b.world.setInternalTickCallback(&Rig::pre_tick, this, /*isPreTick=*/true);
}

Rig::~Rig() {
  if (bullet_) bullet_->world.removeRigidBody(bullet_->body.get());
}

double Rig::position() const {
  return bullet_->body->getCenterOfMassPosition().x();
}

double Rig::velocity() const {
  return bullet_->body->getLinearVelocity().x();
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
  input.v = velocity();
  input.applied_force = pending_applied_;
  input.mass = parameters_.mass;
  input.dt = parameters_.dt;
  last_friction_ = friction_->force(input);
  body.applyCentralForce(btVector3(pending_applied_ - last_friction_, 0, 0));
}

void Rig::step(double applied_force) {
  pending_applied_ = applied_force;
  btRigidBody& body = *bullet_->body;
  const btTransform before = body.getWorldTransform();
  const int ticks = bullet_->world.stepSimulation(parameters_.dt, 1, parameters_.dt);
  if (ticks != 1) throw std::logic_error("rig: Bullet did not take exactly one tick");
  if (friction_->holds_at_rest()) {
    // the stick force stops the body within the tick: it ends exactly at rest, where it
    // started (semi-implicit Euler with v' = 0 moves it by dt * 0)
    body.setLinearVelocity(btVector3(0, 0, 0));
    body.setWorldTransform(before);
    body.getMotionState()->setWorldTransform(before);
  }
  ++ticks_;
}

}  // namespace sliderlab::sim
