// Symplectic and predictor–corrector integrators; see integrator.hpp.
#include "sph/integrators/integrator.hpp"

#include <algorithm>


namespace keel {
namespace {
bool is_fluid(const Particles& p, std::size_t i) { return p.kind[i] == static_cast<std::uint8_t>(Kind::fluid); }
constexpr const char* kStartFields[] = {"x_start", "z_start", "vx_start", "vz_start", "rho_start"};
constexpr const char* kStartUnits[] = {"m", "m", "m/s", "m/s", "kg/m^3"};
}  // namespace

std::vector<Integrator::Extra> Integrator::extra_fields(Particles& p, const char* suffix, unsigned flags) {
  std::vector<Extra> extra;
  std::vector<std::pair<std::string, FieldInfo>> integrated;
  for (const FieldInfo& f : p.table())
    if (f.flags & kIntegrated) integrated.emplace_back(f.name, f);
  for (const auto& [name, f] : integrated)
    extra.push_back({static_cast<std::size_t>(f.extra), static_cast<std::size_t>(f.rate), p.add_field(name + suffix, f.unit, flags)});
  return extra;
}

void Integrator::attach(Particles& p) {
  start_ = p.add_field(kStartFields[0], kStartUnits[0], kWork);
  for (int k = 1; k < 5; ++k) p.add_field(kStartFields[k], kStartUnits[k], kWork);
  extra_ = extra_fields(p, "_start", kWork);
}

// Every integrated field of the fluid: y = y_start + span · dy/dt (the two-stage schemes' step
// for a quantity without a corrector of its own).
void Integrator::step_fields(Particles& p, double span) const {
  const std::size_t n = p.size();
  for (const Extra& e : extra_) {
    double* y = p.fields[e.field].data();
    const double *rate = p.fields[e.rate].data(), *y0 = p.fields[e.other].data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (is_fluid(p, i)) y[i] = y0[i] + span * rate[i];
  }
}

Integrator::Start Integrator::start(const Particles& p) const {
  const auto* f = p.fields.data() + start_;
  return {f[0].data(), f[1].data(), f[2].data(), f[3].data(), f[4].data()};
}

double Integrator::advance(Particles& p, RateSource& rates) {
  save(p);
  rates.evaluate();
  const double dt = rates.choose_dt();
  predict(p, dt);
  rates.evaluate();
  correct(p, dt);
  return dt;
}

void Integrator::save(Particles& p) const {
  const std::vector<double>* state[] = {&p.x, &p.z, &p.vx, &p.vz, &p.rho};
  for (int k = 0; k < 5; ++k) std::copy(state[k]->begin(), state[k]->end(), p.fields[start_ + k].begin());
  for (const Extra& e : extra_) std::copy(p.fields[e.field].begin(), p.fields[e.field].end(), p.fields[e.other].begin());
}

void Integrator::predict(Particles& p, double dt) const {
  const double h = 0.5 * dt;
  const std::size_t n = p.size();
  const Start s = start(p);
  const double* mat = materials(p);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (is_fluid(p, i)) {
      p.x[i] = s.x[i] + h * s.vx[i];
      p.z[i] = s.z[i] + h * s.vz[i];
      p.vx[i] = s.vx[i] + h * p.ax[i];
      p.vz[i] = s.vz[i] + h * p.az[i];
      p.rho[i] = s.rho[i] + h * p.drho[i];
    } else if (walls_evolve_) {
      p.rho[i] = std::max(floor(mat, i), s.rho[i] + h * p.drho[i]);
    }
  }
  step_fields(p, h);
}

void Integrator::correct_walls(Particles& p, double dt) const {
  step_fields(p, dt);
  if (!walls_evolve_) return;
  const std::size_t n = p.size();
  const double* rho0 = start(p).rho;
  const double* mat = materials(p);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (!is_fluid(p, i)) p.rho[i] = std::max(floor(mat, i), rho0[i] + dt * p.drho[i]);
}

void SymplecticVerlet::correct(Particles& p, double dt) {
  const std::size_t n = p.size();
  const Start s = start(p);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_fluid(p, i)) continue;
    const double eps = -p.drho[i] / p.rho[i] * dt;
    p.rho[i] = s.rho[i] * (2.0 - eps) / (2.0 + eps);
    p.vx[i] = s.vx[i] + dt * p.ax[i];
    p.vz[i] = s.vz[i] + dt * p.az[i];
    p.x[i] = s.x[i] + 0.5 * dt * (p.vx[i] + s.vx[i]);
    p.z[i] = s.z[i] + 0.5 * dt * (p.vz[i] + s.vz[i]);
  }
  correct_walls(p, dt);
}

void PredictorCorrector::correct(Particles& p, double dt) {
  const double h = 0.5 * dt;
  const std::size_t n = p.size();
  const Start s = start(p);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_fluid(p, i)) continue;
    const double vxc = s.vx[i] + h * p.ax[i], vzc = s.vz[i] + h * p.az[i];
    p.x[i] = 2.0 * (s.x[i] + h * vxc) - s.x[i];
    p.z[i] = 2.0 * (s.z[i] + h * vzc) - s.z[i];
    p.vx[i] = 2.0 * vxc - s.vx[i];
    p.vz[i] = 2.0 * vzc - s.vz[i];
    p.rho[i] = 2.0 * (s.rho[i] + h * p.drho[i]) - s.rho[i];
  }
  correct_walls(p, dt);
}

}  // namespace keel
