// The effect registry is the one description of every effect: docs/scene.md's effect tables are
// its Markdown, every row's defaults lie in its own ranges, and the loader takes its allowed
// keys and ranges from the rows.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "coupling/body_coupling.hpp"
#include "physics_helpers.hpp"
#include "scene/effects.hpp"
#include "scene/scene_loader.hpp"
#include "sph/effects/registry.hpp"
#include "sph/simulation.hpp"

namespace keel {
namespace {

std::string between(const std::string& text, const std::string& begin, const std::string& end) {
  const std::size_t a = text.find(begin), b = text.find(end);
  if (a == std::string::npos || b == std::string::npos || b < a) return "(markers missing)";
  return text.substr(a + begin.size(), b - a - begin.size());
}

TEST(EffectRegistry, SceneDocumentationIsTheRegistry) {
  std::ifstream in(std::string(KEEL_SOURCE_DIR) + "/docs/scene.md");
  std::stringstream doc;
  doc << in.rdbuf();
  EXPECT_EQ(between(doc.str(), "<!-- effects:begin -->\n", "<!-- effects:end -->"), effects_markdown())
      << "regenerate it: /usr/bin/python3 scripts/effects_doc.py";
}

TEST(EffectRegistry, EveryRowBelongsToAFamilyAndItsDefaultsAreInRange) {
  for (const EffectInfo& e : all_effects()) {
    bool known = false;
    for (const FamilyInfo& f : effect_families()) known = known || f.family == e.family;
    EXPECT_TRUE(known) << e.family << ":" << e.name;
    EXPECT_FALSE(e.summary.empty()) << e.name;
    for (const ParamSpec& p : e.params)
      EXPECT_TRUE(!p.fallback || p.admits(*p.fallback)) << e.name << "." << p.name;
  }
}

TEST(EffectRegistry, NamesAreUniqueWithinAFamily) {
  for (const EffectInfo& a : all_effects())
    for (const EffectInfo& b : all_effects())
      EXPECT_FALSE(&a != &b && a.family == b.family && a.name == b.name) << a.family << ":" << a.name;
}

const std::string kScene = R"(
[case]
t_end = 0.1
[particles]
dx = 0.01
[fluid]
c0 = 10
[domain]
min = [0, 0]
max = [1, 1]
[[fluid_regions]]
shape = "rectangle"
min = [0.1, 0.1]
max = [0.3, 0.3]
)";

std::string error_of(const std::vector<std::string>& sets) { return test::scene_error(kScene, "t.toml", sets); }

TEST(EffectRegistry, LoaderTakesParametersAndDefaultsFromTheRow) {
  const Scene s = load_scene_text(kScene, "t.toml", {"physics.viscosity={model=\"artificial\", beta=0.5}"});
  EXPECT_EQ(s.viscosity.name, "artificial");
  EXPECT_DOUBLE_EQ(s.viscosity["alpha"], 0.01);  // the row's default
  EXPECT_DOUBLE_EQ(s.viscosity["beta"], 0.5);
}

TEST(EffectRegistry, LoaderRefusesAParameterOfAnotherModel) {
  const std::string e = error_of({"physics.viscosity={model=\"artificial\", delta=0.1}"});
  EXPECT_NE(e.find("physics.viscosity.delta"), std::string::npos) << e;
  EXPECT_NE(e.find("allowed keys in physics.viscosity: model, alpha, beta"), std::string::npos) << e;
}

TEST(EffectRegistry, LoaderChecksTheRowsRange) {
  const std::string e = error_of({"physics.density_diffusion={model=\"fourtakas\", delta=-1}"});
  EXPECT_NE(e.find("physics.density_diffusion.delta"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number >= 0"), std::string::npos) << e;
}

TEST(EffectRegistry, DefaultChoiceCarriesEveryDefault) {
  const EffectChoice c = default_choice("density_diffusion", "molteni_colagrossi");
  EXPECT_DOUBLE_EQ(c["delta"], 0.1);
  EXPECT_THROW(default_choice("viscosity", "no_such_model"), std::logic_error);
}

// Effects that need no pass before the pair pass add none: the list costs such a scene nothing.
TEST(EffectRegistry, EffectsWithoutAPrePassAddNone) {
  for (const char* viscosity : {"{model=\"artificial\"}", "{model=\"laminar\", nu=1e-6}"}) {
    const Simulation sim(load_scene_text(kScene, "t.toml", {std::string("physics.viscosity=") + viscosity}));
    EXPECT_TRUE(sim.pre_passes().empty()) << viscosity;
  }
}

// Snapshots and their units come from the field table: every field a scene's effects, walls,
// bodies, materials and integrators add carries its unit.
TEST(EffectRegistry, EveryParticleFieldHasAUnit) {
  const std::vector<std::vector<std::string>> scenes = {
      {"physics.viscosity={model=\"laminar_sps\", nu=1e-6}", "physics.boundary=\"adami\"", "time.integrator=\"verlet\""},
      {"physics.density_diffusion={model=\"fourtakas\", delta=0.1}", "time.integrator=\"predictor_corrector\""}};
  for (const auto& sets : scenes) {
    const Simulation sim(test::load_case("dam_break.toml", sets));
    for (const FieldInfo& f : sim.particles().table()) EXPECT_FALSE(f.unit.empty()) << f.name;
  }
  const CoupledRun bodies = build_run(test::load_case("floating_box.toml"));
  for (const FieldInfo& f : bodies.sim->particles().table()) EXPECT_FALSE(f.unit.empty()) << f.name;
}

}  // namespace
}  // namespace keel
