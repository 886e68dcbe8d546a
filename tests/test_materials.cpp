// Materials: a scene may hold several fluids, each with its own equation of state; fluid regions
// name theirs and walls take the one of the fluid they hold. Two tanks side by side, water and a
// light oil (ρ0 = 400, half the band of water's ρ0), each stay at rest with their own ρ g H.
#include <gtest/gtest.h>

#include "physics_helpers.hpp"
#include "scene/scene_loader.hpp"

namespace keel {
namespace {

const std::string kTwoTanks = R"([case]
t_end = 0.5
[particles]
dx = 0.02
[fluid]
name = "water"
c0 = 25.0
[[materials]]
name = "light oil"
rho0 = 400.0
c0 = 30.0
[physics.viscosity]
model = "artificial"
alpha = 0.02
[physics.density_diffusion]
model = "fourtakas"
[domain]
min = [-0.1, -0.1]
max = [1.3, 0.6]
[[walls]]
shape = "box"
min = [0.0, 0.0]
max = [0.5, 0.5]
[[walls]]
shape = "box"
min = [0.7, 0.0]
max = [1.2, 0.5]
[[fluid_regions]]
shape = "rectangle"
min = [0.0, 0.0]
max = [0.5, 0.3]
[[fluid_regions]]
shape = "rectangle"
min = [0.7, 0.0]
max = [1.2, 0.3]
material = "light oil"
[[probes]]
name = "p_water"
type = "pressure"
position = [0.25, 0.0]
[[probes]]
name = "p_oil"
type = "pressure"
position = [0.95, 0.0]
)";

// Bottom pressure of each tank against ρ_m g H after 0.5 s (measured: +0.6% water, +0.5% oil,
// both wall treatments; with water's Fourtakas correction applied to the oil it was +22%, and
// with water's density floor on the oil's walls the run failed at step 9).
void expect_both_hydrostatic(const std::string& boundary) {
  const Scene s = load_scene_text(kTwoTanks, "two_tanks.toml", {"physics.boundary=\"" + boundary + "\""});
  Simulation sim(s);
  const auto probes = build_probes(s, sim.discretisation());
  sim.run_to(s.t_end);
  std::vector<double> p;
  probes->sample(sim.particles(), sim.cells(), {}, p);
  EXPECT_NEAR(p[0] / (1000 * 9.81 * 0.3), 1.0, 0.02) << "water";
  EXPECT_NEAR(p[1] / (400 * 9.81 * 0.3), 1.0, 0.02) << "oil";
  EXPECT_LT(sim.energy().kinetic, 1e-3);
}

TEST(Materials, TwoFluidsEachStayHydrostaticWithDynamicWalls) { expect_both_hydrostatic("dynamic"); }
TEST(Materials, TwoFluidsEachStayHydrostaticWithAdamiWalls) { expect_both_hydrostatic("adami"); }

TEST(Materials, ParticlesCarryTheirMaterialOnlyWhenThereAreSeveral) {
  const Simulation two(load_scene_text(kTwoTanks, "two_tanks.toml"));
  ASSERT_NE(two.particles().find("material"), nullptr);
  const Simulation one(test::load_case("hydrostatic.toml"));
  EXPECT_EQ(one.particles().find("material"), nullptr);
}

std::string error_of(const std::vector<std::string>& sets) {
  return test::scene_error(kTwoTanks, "two_tanks.toml", sets);
}

TEST(Materials, UnknownOrRepeatedNamesAreRefused) {
  const std::string unknown = error_of({"fluid_regions.1.material=\"tar\""});
  EXPECT_NE(unknown.find("fluid_regions[1].material"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("\"water\", \"light oil\""), std::string::npos) << unknown;
  const std::string repeated = error_of({"materials.0.name=\"water\""});
  EXPECT_NE(repeated.find("materials[0].name"), std::string::npos) << repeated;
}

// A material's own nu replaces the viscosity model's, so a model without a nu cannot take one.
TEST(Materials, ViscosityOfAMaterialNeedsALaminarModel) {
  const std::string none = error_of({"materials.0.nu=1e-6"});
  EXPECT_NE(none.find("materials[0].nu"), std::string::npos) << none;
  EXPECT_NE(none.find("laminar"), std::string::npos) << none;
  const Scene laminar =
      load_scene_text(kTwoTanks, "two_tanks.toml", {"materials.0.nu=4e-6", "physics.viscosity={model=\"laminar\", nu=1e-6}"});
  const Simulation sim(laminar);
  ASSERT_NE(sim.particles().find("nu"), nullptr) << "materials of different nu carry each particle's";
  const Simulation same(load_scene_text(kTwoTanks, "two_tanks.toml", {"physics.viscosity={model=\"laminar\", nu=1e-6}"}));
  EXPECT_EQ(same.particles().find("nu"), nullptr) << "one nu needs no field";
}

}  // namespace
}  // namespace keel
