// Scene: the validated, plain-data description of one run (SI units, 2D x–z, z up).
// sph/ consumes it; scene/ fills it from a TOML file. No parsing lives here.
#pragma once
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/effects/effect.hpp"

namespace keel {

using Vec2 = std::array<double, 2>;

struct WallShape {
  std::string shape;            // "box", "polyline", "arc"
  // box: interior [min, max]; layers outside; open_top leaves the lid off
  Vec2 min{0, 0}, max{0, 0};
  bool open_top = true;
  // polyline: layers on `side` ("left"/"right") of the direction of travel
  std::vector<Vec2> points;
  std::string side = "left";    // arc: "inside"/"outside" of the circle
  // arc: centre, radius, angles in degrees (anticlockwise from +x)
  Vec2 center{0, 0};
  double radius = 0, start_deg = 0, end_deg = 360;
  // the velocity of the wall's surface (a belt, a lid): its particles stay where they are and
  // move the fluid by it (no-slip with laminar viscosity)
  Vec2 velocity{0, 0};
};

// A fluid's equation of state (seed Eq. 13, Tait) and its name.
struct MaterialSpec {
  std::string name = "fluid";
  double rho0 = 1000, c0 = 0, gamma = 7, background_pressure = 0;
};

struct FluidRegion {
  std::string shape;            // "rectangle", "polygon"
  int material = 0;             // index into Scene::materials
  Vec2 min{0, 0}, max{0, 0};
  std::vector<Vec2> points;
  std::optional<double> surface;  // free-surface height for hydrostatics; default: top of region
};

struct Probe {
  std::string name;
  std::string type;             // "pressure", "height", "front", "wall_pressure"
  Vec2 position{0, 0};          // pressure
  std::string method = "mls";   // pressure, wall_pressure: "mls" or "shepard"
  double x = 0;                 // height gauge abscissa
  double z = 0;                 // front: height of the scan line
  Vec2 from{0, 0}, to{0, 0};    // wall_pressure segment
  int body = -1;                // pressure: index of the body it rides on (position given at t = 0)
};

// A prescribed motion sample: velocity (vx, vz, omega) or pose (x, z, angle) at time t.
struct MotionSample {
  double t = 0, a = 0, b = 0, c = 0;
};

// A rigid body, per metre of depth (2D): mass in kg/m, forces in N/m, inertia in kg m^2/m.
struct BodySpec {
  std::string name;
  std::string shape;               // "circle" or "polygon"
  Vec2 center{0, 0};               // circle
  double radius = 0;               // circle
  std::vector<Vec2> points;        // polygon, anticlockwise, world coordinates at t = 0
  std::optional<double> density;   // kg/m^3, or
  std::optional<double> mass;      // kg per metre of depth
  double angle_deg = 0;            // initial rotation about the centre of mass (anticlockwise)
  Vec2 velocity{0, 0};             // initial (free) or constant (imposed) centre-of-mass velocity
  double omega = 0;                // rad/s, anticlockwise
  std::string motion = "free";     // "free" (Bullet), "imposed" (kinematic), "fixed"
  std::string series_kind;         // imposed from a file: "velocity" (t,vx,vz[,omega]) or "position" (t,x,z[,angle])
  std::vector<MotionSample> series;
  std::string surface_pressure;    // "" = none, "mls" or "shepard": distribution at each snapshot
};

// Bad input: the message names the file, the key and what was expected (exit status 2).
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Solid–solid contact between free bodies and the walls, fixed bodies and other bodies.
struct ContactSpec {
  std::string model;            // "" = no contact, "paper" (seed Eqs. 16-19), "bullet" (native)
  double restitution = 0;       // r
  double friction = 1;          // paper: f, tangential velocity ratio at an impact
  double coulomb = 0;           // bullet: Coulomb friction coefficient
  bool curvature = false;       // paper: keep contact while m κ v_t² − n·F ≥ 0 (not n·F ≤ 0)
  double zone = 0;              // contact zone thickness (m); 0 = particles.dx
};

struct Scene {
  std::string path;             // file it came from ("<built-in>" for the default)
  std::string title;
  std::string source_text;      // resolved scene, echoed in the log
  double t_end = 0;

  // [particles]
  double dx = 0;
  double h_over_dx = 1.5;
  EffectChoice kernel{"wendland_c2", {}};

  // [fluid] is materials[0], the reference material (walls and bodies take its equation of
  // state); [[materials]] add more, which fluid regions name
  std::vector<MaterialSpec> materials{MaterialSpec{}};
  MaterialSpec& material() { return materials.front(); }
  const MaterialSpec& material() const { return materials.front(); }

  // [physics]
  Vec2 gravity{0, -9.81};
  int sigma = 2;                        // Eq. 11-12: 2 Monaghan 1992, 1 Colagrossi & Landrini 2003
  // effects, each with its parameters (rows in sph/effects/registry.cpp); empty = none
  EffectChoice boundary{"dynamic", {}};
  EffectChoice viscosity;
  EffectChoice density_diffusion;
  EffectChoice shifting;                // particle shifting after each step

  // [time]
  EffectChoice integrator{"symplectic", {}};
  double cfl = 0.2;
  std::optional<double> dt_fixed;         // fixed step, for tests and studies

  // [domain]; a periodic axis wraps the fluid from max back to min
  Vec2 domain_min{0, 0}, domain_max{0, 0};
  bool periodic[2] = {false, false};  // x, z

  // [failure]: density band as a ratio of rho0
  double density_min_ratio = 0.5, density_max_ratio = 1.5;

  // [output]
  double snapshot_interval = 0;   // 0 = no snapshots besides the first and last
  double series_interval = 0;     // 0 = every step
  // particle fields in each snapshot besides x, z (names from the particles' field table)
  std::vector<std::string> output_fields = {"vx", "vz", "rho", "p", "kind", "id"};

  // [initial_flow]: a velocity and pressure field the fluid starts with (empty: at rest)
  EffectChoice initial_flow;

  std::vector<WallShape> walls;
  std::vector<FluidRegion> fluid;
  std::vector<Probe> probes;
  std::vector<BodySpec> bodies;
  ContactSpec contact;
};

}  // namespace keel
