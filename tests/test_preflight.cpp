// Tests of scene/preflight: the estimate is close to the particles a scene builds, and scenes
// whose memory or step count would exceed the limits are refused with the numbers, before
// anything is allocated.
#include "scene/preflight.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "coupling/body_coupling.hpp"
#include "scene/scene_loader.hpp"
#include "sph/simulation.hpp"

namespace keel {
namespace {

Scene shipped(const std::string& name, const std::vector<std::string>& sets = {}) {
  return load_scene_file(std::string(KEEL_SOURCE_DIR) + "/cases/" + name, sets);
}

// The message check_limits throws for `scene` under `limits` ("" and a failure if it accepts it).
std::string refusal(const Scene& scene, const PreflightLimits& limits = {}) {
  try {
    check_limits(scene, estimate(scene), limits);
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << describe(estimate(scene));
  return "";
}

void expect_words(const std::string& message, std::initializer_list<std::string_view> parts) {
  for (std::string_view part : parts)
    EXPECT_NE(message.find(part), std::string::npos) << "\"" << part << "\" not in: " << message;
}

TEST(Preflight, EstimateIsCloseToTheParticlesBuilt) {
  for (const char* name : {"dam_break.toml", "cylinder_tank_wet.toml", "floating_box.toml"}) {
    SCOPED_TRACE(name);
    const Scene scene = shipped(name);
    const Preflight e = estimate(scene);
    const CoupledRun run = build_run(scene);
    // within 10%: the estimate counts the fluid a body displaces (floating_box: +7%)
    EXPECT_NEAR(e.particles(), static_cast<double>(run.sim->particles().size()), 0.1 * e.particles());
    EXPECT_NO_THROW(check_limits(scene, e, {}));
  }
}

TEST(Preflight, StepEstimateFollowsTheAcousticLimit) {
  const Scene scene = shipped("dam_break.toml");
  const Preflight e = estimate(scene);
  EXPECT_EQ(e.dt_limit, "acoustic");
  EXPECT_DOUBLE_EQ(e.dt, scene.cfl * scene.h_over_dx * scene.dx / scene.material().c0);
  EXPECT_DOUBLE_EQ(e.steps, scene.t_end / e.dt);
}

TEST(Preflight, FineSpacingIsRefusedForItsMemory) {
  expect_words(refusal(shipped("dam_break.toml", {"particles.dx=1e-6"})),
                  {"dam_break.toml", "refused before allocating", "particles at 300 bytes", "raise particles.dx", "--max-memory"});
  expect_words(refusal(shipped("hydrostatic.toml", {"particles.dx=1e-300"})), {"more than 1e308", "particles.dx"});
}

TEST(Preflight, HugeDomainIsRefusedForItsCells) {
  expect_words(refusal(shipped("hydrostatic.toml", {"domain.max=[1e4, 1e4]"})), {"cells", "shrink the domain"});
}

TEST(Preflight, RunawayStepCountIsRefused) {
  expect_words(refusal(shipped("hydrostatic.toml", {"time.cfl=1e-300"})), {"steps", "time.cfl", "--max-steps"});
  expect_words(refusal(shipped("dam_break.toml", {"case.t_end=1e9"})), {"steps", "case.t_end = 1e+09"});
}

TEST(Preflight, LimitsAreOverridable) {
  const Scene scene = shipped("dam_break.toml");
  expect_words(refusal(scene, {.max_memory_bytes = 1e5}), {"above the limit of 100 kB"});
  expect_words(refusal(scene, {.max_steps = 100}), {"above the limit of 100 steps"});
}

}  // namespace
}  // namespace keel
