// The Bullet side of the bodies: one dynamics world (double-precision Bullet) whose bodies move
// in the x–z plane only. 2D ↔ Bullet: (x, z) ↔ (x, 0, z); a 2D anticlockwise angle θ (x towards
// +z) is a rotation of −θ about Bullet's +y, so a 2D torque τ is applied as (0, −τ, 0).
// Bullet headers stay in the .cpp: nothing outside bodies/ and coupling/ sees them.
#pragma once
#include <memory>
#include <vector>

#include "bodies/body_shape.hpp"

namespace keel {

struct BodyState {
  double x, z, angle;    // centre of mass (m), angle (rad, anticlockwise, continuous)
  double vx, vz, omega;  // m/s, rad/s
};

class BulletWorld {
 public:
  explicit BulletWorld(Vec2 gravity);
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  // motion "free": Bullet integrates it with `mass`, `inertia` (about the centre of mass, per
  // metre); "imposed": kinematic; "fixed": static. Returns the body's index.
  int add(const BodyShape& shape, const std::string& motion, double mass, double inertia,
          const BodyState& start);
  // Fluid force and 2D torque about the centre of mass, held for the next step.
  void set_load(int body, double fx, double fz, double torque);
  // Pose of a kinematic body at the end of the next step.
  void set_pose(int body, double x, double z, double angle);
  // A step of exactly dt (it keeps the SPH clock): one Bullet step, or as many equal ones as
  // the contact model asks for (Impl::substeps), under the same load, the imposed bodies moved
  // along a straight line to their pose.
  void step(double dt);
  BodyState state(int body) const;

  // The scene's walls as static solids, `thickness` deep behind their surface and 2 m along y
  // (deeper than the 1 m bodies); arcs become chords no farther than `tolerance` from the
  // circle and turning by at most `max_turn` (rad) from one to the next.
  void add_walls(const std::vector<WallShape>& walls, double thickness, double tolerance, double max_turn);

  struct Impl;  // Bullet objects (bullet_detail.hpp), for the contact models in coupling/
  Impl& native() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace keel
