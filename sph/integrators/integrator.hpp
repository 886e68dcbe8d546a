// Time integrators: both take two rate evaluations per step. predict() moves the saved state n
// to n+½ with the rates at n; correct() moves it to n+1 with the rates at n+½. Fluid particles
// move; dynamic wall particles only integrate density, floored at ρ0 so a wall never pulls
// fluid (Crespo et al. 2007, as DualSPHysics).
#pragma once
#include <memory>
#include <string>

#include "sph/particles.hpp"

namespace keel {

class Integrator {
 public:
  Integrator(double rho0, bool walls_evolve) : rho0_(rho0), walls_evolve_(walls_evolve) {}
  virtual ~Integrator() = default;
  void save(Particles& p) const;
  void predict(Particles& p, double dt) const;
  virtual void correct(Particles& p, double dt) const = 0;

 protected:
  // density update of dynamic wall particles (fluid density is the integrator's own)
  void correct_walls(Particles& p, double dt) const;
  double rho0_;
  bool walls_evolve_;
};

// Symplectic position–velocity Verlet (Leimkuhler et al.; as DualSPHysics), with the
// density corrector ρ^{n+1} = ρ^n (2 − ε)/(2 + ε), ε = −(dρ/dt)^{n+½} dt / ρ^{n+½}.
class SymplecticVerlet final : public Integrator {
 public:
  using Integrator::Integrator;
  void correct(Particles& p, double dt) const override;
};

// Predictor–corrector of SPHYSICS (Monaghan 1989): corrected half step, then extrapolated.
class PredictorCorrector final : public Integrator {
 public:
  using Integrator::Integrator;
  void correct(Particles& p, double dt) const override;
};

std::unique_ptr<Integrator> build_integrator(const std::string& name, double rho0, bool walls_evolve);

}  // namespace keel
