// Leapfrog Verlet, one rate evaluation per step (Monaghan 1989, J. Comput. Phys. 82; the
// "Verlet" scheme of DualSPHysics); see integrator.hpp.
#include <algorithm>

#include "sph/integrators/integrator.hpp"

namespace keel {

void LeapfrogVerlet::attach(Particles& p) {
  prev_ = p.add_field("vx_prev", "m/s");
  p.add_field("vz_prev", "m/s");
  p.add_field("rho_prev", "kg/m^3");
  std::copy(p.vx.begin(), p.vx.end(), p.fields[prev_].begin());
  std::copy(p.vz.begin(), p.vz.end(), p.fields[prev_ + 1].begin());
  std::copy(p.rho.begin(), p.rho.end(), p.fields[prev_ + 2].begin());
  extra_ = extra_fields(p, "_prev", kSorted);
  for (const Extra& e : extra_) std::copy(p.fields[e.field].begin(), p.fields[e.field].end(), p.fields[e.other].begin());
}

double LeapfrogVerlet::advance(Particles& p, RateSource& rates) {
  rates.evaluate();
  const double dt = rates.choose_dt();
  correct(p, dt);
  return dt;
}

void LeapfrogVerlet::correct(Particles& p, double dt) {
  // the Euler step: from n over dt instead of from n−1 over 2 dt
  const bool euler = steps_++ % euler_every_ == 0;
  const double span = euler ? dt : 2.0 * dt, half_dt2 = 0.5 * dt * dt;
  double *vxm = p.fields[prev_].data(), *vzm = p.fields[prev_ + 1].data(), *rhom = p.fields[prev_ + 2].data();
  const std::size_t n = p.size();
  const auto fluid = static_cast<std::uint8_t>(Kind::fluid);
  const double* mat = materials(p);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double vx = p.vx[i], vz = p.vz[i], rho = p.rho[i];
    const double rho_from = euler ? rho : rhom[i];
    if (p.kind[i] == fluid) {
      p.x[i] += dt * vx + half_dt2 * p.ax[i];
      p.z[i] += dt * vz + half_dt2 * p.az[i];
      p.vx[i] = (euler ? vx : vxm[i]) + span * p.ax[i];
      p.vz[i] = (euler ? vz : vzm[i]) + span * p.az[i];
      p.rho[i] = rho_from + span * p.drho[i];
    } else if (walls_evolve_) {
      p.rho[i] = std::max(floor(mat, i), rho_from + span * p.drho[i]);
    }
    vxm[i] = vx, vzm[i] = vz, rhom[i] = rho;
  }
  for (const Extra& e : extra_) {  // every integrated field: from n−1 over 2 dt, or from n (Euler)
    double *y = p.fields[e.field].data(), *ym = p.fields[e.other].data();
    const double* rate = p.fields[e.rate].data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const double now = y[i];
      if (p.kind[i] == fluid) y[i] = (euler ? now : ym[i]) + span * rate[i];
      ym[i] = now;
    }
  }
}

}  // namespace keel
