// Bullet internals of BulletWorld, shared by bodies/ and coupling/ only (the contact models
// need the native objects). Everything else sees bullet_world.hpp, which has no Bullet type.
#pragma once
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "bodies/bullet_world.hpp"

namespace keel {

// A dynamics world with a named point between "forces added to velocities" and "positions
// integrated": the paper's contact law acts there (a pre-tick callback would be too early).
// before_step, before_solve and after_velocities run at each Bullet step (dt: its length);
// after_steps once per BulletWorld::step, after all its Bullet steps.
class ContactWorld final : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;
  std::function<void(double dt)> before_step, before_solve, after_velocities;
  std::function<void()> after_steps;
  double step_dt = 0;

 protected:
  void solveConstraints(btContactSolverInfo& info) override {
    if (before_solve) before_solve(step_dt);
    btDiscreteDynamicsWorld::solveConstraints(info);
    if (after_velocities) after_velocities(step_dt);
  }
};

// The exact surface behind one part of a wall (Bullet sees chords of arcs): its normal out of
// the wall at a point, and its curvature κ > 0 where it curves around the body (inside a
// circular tank), κ < 0 on the outside of a curved wall, 0 where flat.
struct WallPart {
  double nx = 0, nz = 0;          // flat part: the normal
  double cx = 0, cz = 0, kappa = 0;  // arc part: the centre and ±1/R
  Vec2 normal_at(double x, double z) const {
    if (kappa == 0) return {nx, nz};
    const double rx = cx - x, rz = cz - z, r = std::hypot(rx, rz), s = kappa > 0 ? 1.0 : -1.0;
    return {s * rx / r, s * rz / r};
  }
};

// A tank wall as Bullet sees it: a compound of thin boxes, one per part.
struct StaticSolid {
  std::unique_ptr<btCollisionShape> shape;
  std::vector<std::unique_ptr<btCollisionShape>> boxes;
  std::unique_ptr<btCollisionObject> object;
  std::vector<WallPart> parts;  // per compound child
};

struct BulletWorld::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  ContactWorld world{&dispatcher, &broadphase, &solver, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<StaticSolid> walls;
  std::vector<double> angle;  // last angle read, to unwrap atan2 into a continuous angle
  // Bullet steps per BulletWorld::step (a contact model may ask for more than one)
  int substeps = 1;
  struct Load {
    double fx = 0, fz = 0, torque = 0;
  };
  struct Pose {
    double x = 0, z = 0, angle = 0;
  };
  std::vector<Load> load;  // per body: held over the whole step, every Bullet step
  std::vector<std::optional<Pose>> goal;  // per body: an imposed pose for the end of the step
  std::vector<Pose> start;                // per body: the pose at the start of the step

  ~Impl() {
    for (auto& b : bodies) world.removeRigidBody(b.get());
    for (auto& w : walls) world.removeCollisionObject(w.object.get());
  }
};

}  // namespace keel
