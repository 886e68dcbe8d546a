// The one place where effects are registered by name. A scene names its kernel, viscosity,
// density diffusion, boundary treatment and integrator; build_* turns the names into the
// compiled passes. Adding an effect: write its small header, add one line to a table in
// registry.cpp.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "sph/boundary/adami_wall.hpp"
#include "sph/interaction.hpp"
#include "sph/kernels/any_kernel.hpp"
#include "sph/scene.hpp"

namespace keel {

struct EffectInfo {
  std::string slot;  // "kernel", "viscosity", "density_diffusion", "boundary", "integrator"
  std::string name;
  std::string summary;
};

const std::vector<EffectInfo>& registered_effects();
std::vector<std::string> known_names(const std::string& slot);

// The scene's kernel (throws SceneError for an unknown name).
AnyKernel make_kernel(const Scene& s);
// Kernel support radius for the scene's kernel and h.
double kernel_support(const Scene& s);

std::unique_ptr<InteractionPass> build_interaction(const Scene& s, const FluidParams& fp);
// nullptr for the dynamic boundary (its walls are handled inside the interaction pass)
std::unique_ptr<WallPressurePass> build_wall_pass(const Scene& s, const FluidParams& fp,
                                                  std::size_t volume_field);

// Effects active in this scene, as "slot:name" strings (for run.json and `keel check`).
std::vector<std::string> active_effects(const Scene& s);

}  // namespace keel
