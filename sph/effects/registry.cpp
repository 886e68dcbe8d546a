// Effect registry: name → compiled alternative. The interaction loop is instantiated for each
// (kernel, viscosity, diffusion) triple by std::visit, so the scene's choice costs no branch.
#include "sph/effects/registry.hpp"

#include <functional>
#include <map>
#include <variant>

#include "sph/effects/artificial_viscosity.hpp"
#include "sph/effects/density_diffusion_fourtakas.hpp"
#include "sph/effects/density_diffusion_molteni.hpp"
#include "sph/kernels/any_kernel.hpp"

namespace keel {
namespace {

using AnyViscosity = std::variant<NoViscosity, ArtificialViscosity>;
using AnyDiffusion = std::variant<NoDensityDiffusion, MolteniColagrossi, FourtakasDiffusion>;

template <class T>
using Table = std::map<std::string, std::function<T(const Scene&, const FluidParams&)>>;

const Table<AnyKernel> kernels = {
    {"wendland_c2", [](const Scene&, const FluidParams& f) { return WendlandC2(f.h); }},
    {"cubic_spline", [](const Scene&, const FluidParams& f) { return CubicSpline(f.h); }},
    {"quintic_spline", [](const Scene&, const FluidParams& f) { return QuinticSpline(f.h); }},
    {"gaussian", [](const Scene&, const FluidParams& f) { return Gaussian(f.h); }},
};

const Table<AnyViscosity> viscosities = {
    {"", [](const Scene&, const FluidParams&) { return NoViscosity{}; }},
    {"artificial", [](const Scene& s, const FluidParams& f) {
       return ArtificialViscosity{s.alpha, s.beta, f.h, 0.01 * f.h * f.h};
     }},
};

const Table<AnyDiffusion> diffusions = {
    {"", [](const Scene&, const FluidParams&) { return NoDensityDiffusion{}; }},
    {"molteni_colagrossi", [](const Scene& s, const FluidParams& f) {
       return MolteniColagrossi{2.0 * s.delta * f.h * s.c0};
     }},
    {"fourtakas", [](const Scene& s, const FluidParams& f) {
       return FourtakasDiffusion{2.0 * s.delta * f.h * s.c0, s.rho0, s.gamma, 1.0 / (s.c0 * s.c0)};
     }},
};

template <class T>
T pick(const Table<T>& table, const std::string& slot, const std::string& name, const Scene& s,
       const FluidParams& f) {
  auto it = table.find(name);
  if (it == table.end()) {
    std::string known;
    for (const auto& n : known_names(slot)) known += (known.empty() ? "" : ", ") + n;
    throw SceneError(s.path + ": unknown " + slot + " \"" + name + "\"; known: " + known);
  }
  return it->second(s, f);
}

}  // namespace

const std::vector<EffectInfo>& registered_effects() {
  static const std::vector<EffectInfo> effects = {
      {"kernel", "wendland_c2", "Wendland C2, support 2h (default)"},
      {"kernel", "cubic_spline", "cubic B-spline, support 2h"},
      {"kernel", "quintic_spline", "quintic B-spline, support 3h"},
      {"kernel", "gaussian", "Gaussian truncated at 3h"},
      {"viscosity", "artificial", "Monaghan 1992 artificial viscosity (alpha, beta)"},
      {"density_diffusion", "molteni_colagrossi", "delta-SPH, Molteni & Colagrossi 2009"},
      {"density_diffusion", "fourtakas", "delta-SPH without hydrostatic part, Fourtakas et al. 2019"},
      {"boundary", "dynamic", "dynamic boundary particles, Crespo et al. 2007"},
      {"boundary", "adami", "generalised wall boundary, Adami, Hu & Adams 2012"},
      {"integrator", "symplectic", "symplectic position-velocity Verlet (DualSPHysics)"},
      {"integrator", "predictor_corrector", "predictor-corrector (SPHYSICS)"},
      {"integrator", "verlet", "leapfrog Verlet, one rate evaluation per step (Monaghan 1989, DualSPHysics)"},
  };
  return effects;
}

std::vector<std::string> known_names(const std::string& slot) {
  std::vector<std::string> names;
  for (const auto& e : registered_effects())
    if (e.slot == slot) names.push_back(e.name);
  return names;
}

AnyKernel make_kernel(const Scene& s) {
  FluidParams f{};
  f.h = s.h_over_dx * s.dx;
  return pick(kernels, "kernel", s.kernel, s, f);
}

double kernel_support(const Scene& s) {
  return std::visit([](const auto& k) { return k.support(); }, make_kernel(s));
}

std::unique_ptr<InteractionPass> build_interaction(const Scene& s, const FluidParams& fp) {
  return std::visit(
      [&](auto k, auto v, auto d) -> std::unique_ptr<InteractionPass> {
        return std::make_unique<FusedInteraction<decltype(k), decltype(v), decltype(d)>>(fp, k, v, d);
      },
      pick(kernels, "kernel", s.kernel, s, fp), pick(viscosities, "viscosity", s.viscosity, s, fp),
      pick(diffusions, "density_diffusion", s.density_diffusion, s, fp));
}

std::unique_ptr<WallPressurePass> build_wall_pass(const Scene& s, const FluidParams& fp,
                                                  std::size_t volume_field) {
  if (s.boundary == "dynamic") return nullptr;
  if (s.boundary != "adami") throw SceneError(s.path + ": unknown boundary \"" + s.boundary + "\"; known: dynamic, adami");
  return std::visit(
      [&](auto k) -> std::unique_ptr<WallPressurePass> {
        return std::make_unique<AdamiWall<decltype(k)>>(k, fp.eos, fp.gx, fp.gz, volume_field);
      },
      pick(kernels, "kernel", s.kernel, s, fp));
}

std::vector<std::string> active_effects(const Scene& s) {
  std::vector<std::string> e = {"kernel:" + s.kernel, "boundary:" + s.boundary, "integrator:" + s.integrator,
                                "formulation:sigma=" + std::to_string(s.sigma), "eos:tait"};
  if (!s.viscosity.empty()) e.push_back("viscosity:" + s.viscosity);
  if (!s.density_diffusion.empty()) e.push_back("density_diffusion:" + s.density_diffusion);
  if (!s.bodies.empty()) e.push_back("bodies:bullet");
  for (const auto& b : s.bodies) e.push_back("body:" + b.name + ":" + b.shape + ":" + b.motion);
  if (!s.contact.model.empty())
    e.push_back("contact:" + s.contact.model + (s.contact.curvature ? ":curvature" : ""));
  return e;
}

}  // namespace keel
