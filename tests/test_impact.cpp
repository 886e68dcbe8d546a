// Impacts of a square block on a dry floor, for the paper's law and Bullet's contact: at every
// orientation, spin and approach, with and without friction, no impact with r ≤ 1 raises the
// block's kinetic energy, each impact is logged once, and Bullet's impacts are flagged.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <sstream>
#include <tuple>

#include "coupling/body_coupling.hpp"
#include "physics_helpers.hpp"

namespace keel::test {
namespace {

struct Throw {
  double angle_deg, omega, vx, vz;
};

// A 20 mm square block of density 2120 (the sinking block of cases/sinking_block.toml), thrown
// from 0.06 m above the floor of a dry box.
std::string block_scene(const std::string& contact, const Throw& t) {
  const double c = 0.2, z = 0.07, a = 0.01;
  std::ostringstream s;
  s << "[case]\nt_end = 0.15\n[particles]\ndx = 0.003\n[fluid]\nc0 = 20.0\n[time]\ndt = 1e-4\n"
    << "[domain]\nmin = [-0.05, -0.05]\nmax = [0.45, 0.35]\n"
    << "[[walls]]\nshape = \"box\"\nmin = [0.0, 0.0]\nmax = [0.4, 0.3]\n"
    << "[[bodies]]\nname = \"block\"\nshape = \"polygon\"\npoints = [[" << c - a << ", " << z - a << "], [" << c + a
    << ", " << z - a << "], [" << c + a << ", " << z + a << "], [" << c - a << ", " << z + a << "]]\n"
    << "density = 2120.0\nangle = " << t.angle_deg << "\nomega = " << t.omega << "\nvelocity = [" << t.vx << ", "
    << t.vz << "]\n[contact]\n"
    << contact << "\n";
  return s.str();
}

struct ImpactLog {
  int impacts = 0, duplicates = 0;
  double worst_gain = 0;         // the largest rise of kinetic energy at one logged event, J/m
  double worst_energy_rise = 0;  // the largest rise of KE + PE above its start, J/m
};

ImpactLog throw_block(const std::string& contact, const Throw& t) {
  const Scene s = load_scene_text(block_scene(contact, t), "block.toml");
  const CoupledRun run = build_run(s);
  const double e0 = run.bodies->energy(0).kinetic + run.bodies->energy(0).potential;
  ImpactLog log;
  std::set<std::tuple<double, int, int>> seen;
  run_to(*run.sim, s.t_end, [&](const Simulation&) {
    for (const ContactEvent& e : run.bodies->contact()->take_events()) {
      log.worst_gain = std::max(log.worst_gain, -e.kinetic_lost);
      if (!e.impact) continue;
      ++log.impacts;
      if (!seen.insert({e.t, e.body, e.solid}).second) ++log.duplicates;
    }
    const BodyEnergy e = run.bodies->energy(0);
    log.worst_energy_rise = std::max(log.worst_energy_rise, e.kinetic + e.potential - e0);
  });
  return log;
}

const std::vector<Throw>& throws() {
  static const std::vector<Throw> all = [] {
    std::vector<Throw> r;
    for (double angle : {0.0, 8.0, 22.5, 45.0})
      for (auto [omega, vx] : {std::pair{0.0, 0.0}, std::pair{-25.0, 0.9}, std::pair{15.0, -0.6}})
        r.push_back({angle, omega, vx, -0.5});
    return r;
  }();
  return all;
}

// The mechanical energy of the free flights drifts by O(g |v| dt) with Bullet's semi-implicit
// Euler and the paper's zone moves the block by up to a zone: a tolerance of 1% of m g z0.
void expect_no_energy_gain(const std::string& contact) {
  const double m = 2120 * 0.02 * 0.02, tolerance = 0.01 * m * 9.81 * 0.07;
  for (const Throw& t : throws()) {
    const ImpactLog log = throw_block(contact, t);
    const std::string what = "angle " + std::to_string(t.angle_deg) + " deg, omega " + std::to_string(t.omega) +
                             " rad/s, vx " + std::to_string(t.vx) + " m/s";
    EXPECT_LE(log.worst_gain, 1e-9) << what;
    EXPECT_LE(log.worst_energy_rise, tolerance) << what;
    EXPECT_EQ(log.duplicates, 0) << what;
    EXPECT_GE(log.impacts, 1) << what;
  }
}

TEST(Impact, PaperLawInelasticWithFrictionNeverGainsEnergy) {
  expect_no_energy_gain("model = \"paper\"\nrestitution = 0.0\nfriction = 0.5\nzone = 0.002");
}
TEST(Impact, PaperLawInelasticNeverGainsEnergy) {
  expect_no_energy_gain("model = \"paper\"\nrestitution = 0.0\nzone = 0.002");
}
TEST(Impact, PaperLawElasticNeverGainsEnergy) {
  expect_no_energy_gain("model = \"paper\"\nrestitution = 1.0\nzone = 0.002");
}
TEST(Impact, BulletWithFrictionNeverGainsEnergy) {
  expect_no_energy_gain("model = \"bullet\"\nrestitution = 0.5\ncoulomb = 0.4");
}

// A cylinder dropped from 0.2 m with r = 0.5 bounces at 0.20 s and 0.40 s, then at 0.50 s:
// Bullet's contact flags one impact row per bounce, the first row of each contact.
TEST(Impact, BulletFlagsOneImpactPerBounce) {
  std::string text = block_scene("model = \"bullet\"\nrestitution = 0.5", {0, 0, 0, 0});
  const std::size_t from = text.find("shape = \"polygon\""), to = text.find("density");
  text.replace(from, to - from, "shape = \"circle\"\ncenter = [0.2, 0.22]\nradius = 0.02\n");
  const Scene s = load_scene_text(text, "drop.toml", {"case.t_end=0.45"});
  const CoupledRun run = build_run(s);
  int bounces = 0, impacts = 0;
  double vz = 0;
  run_to(*run.sim, s.t_end, [&](const Simulation&) {
    for (const ContactEvent& e : run.bodies->contact()->take_events()) impacts += e.impact;
    const double now = run.bodies->state(0).vz;
    bounces += vz < 0 && now > 0;
    vz = now;
  });
  EXPECT_EQ(bounces, 2);
  EXPECT_EQ(impacts, bounces);
}

}  // namespace
}  // namespace keel::test
