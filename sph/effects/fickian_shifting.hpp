// Fickian particle shifting of Lind, Xu, Stansby & Rogers (2012, J. Comput. Phys. 231): each
// fluid particle moves down the gradient of the particle concentration C = Σ_b V_b W_ab,
//   δr_a = −D ∇C_a,   ∇C_a = Σ_b V_b ∇_a W_ab   (over every neighbour: fluid, walls, images),
// with the diffusion coefficient scaled by the largest fluid speed, as Sun et al. (2017,
// Comput. Methods Appl. Mech. Engrg. 315) scale theirs, D = A h U_max dt: the particles are
// rearranged about as fast as the flow disorders them, and not at all in a fluid at rest.
// On an even lattice ∇C = 0 (every pair has its mirror), so nothing moves. Velocity, density
// and mass stay with each particle (as PySPH's FickianShift has it), so momentum and kinetic
// energy are kept exactly. Continuity then keeps the compression the flow's disorder brings
// while the shift undoes that disorder unseen: the mean density of a closed or periodic fluid
// creeps up (measured: +0.95% in 1 s in the Taylor-Green box at L/40, +1.3% in 10 s in the
// cavity at Re = 100, L/40), a uniform rise of the pressure that acts as a background pressure.
// Changing each density by the continuity of its displacement, δρ_a = Σ_b m_b (δr_a − δr_b) ·
// ∇_a W_ab, held the mean within 0.1% but set off acoustic bursts (kinetic energy 7% above the
// exact decay at t = 0.18 s, L/40), so it is not done. For confined and periodic flows only: at
// a free surface ∇C points into the fluid and the shift would push the surface particles out.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sph/cell_list.hpp"
#include "sph/particles.hpp"
#include "sph/shifting.hpp"

namespace keel {

template <class Kernel>
class FickianShifting final : public ShiftingPass {
 public:
  // `a`: the dimensionless coefficient A of D = A h U_max dt
  FickianShifting(Kernel k, double a, double h) : kernel_(k), a_(a), h_(h) {}

  void apply(Particles& p, const CellList& cells, double dt) override {
    const std::size_t n = p.size();
    sx_.resize(n), sz_.resize(n);
    const double d = a_ * h_ * max_fluid_speed(p) * dt;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      sx_[i] = sz_[i] = 0;
      if (p.kind[i] != static_cast<std::uint8_t>(Kind::fluid)) continue;
      const auto [gx, gz] = concentration_gradient(p, cells, i);
      sx_[i] = -d * gx, sz_[i] = -d * gz;
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) p.x[i] += sx_[i], p.z[i] += sz_[i];
  }

  // ∇C at particle i (public for tests)
  std::array<double, 2> concentration_gradient(const Particles& p, const CellList& cells, std::size_t i) const {
    const double r2max = kernel_.support() * kernel_.support();
    const double xi = p.x[i], zi = p.z[i];
    double gx = 0, gz = 0;
    const std::uint32_t c = cells.cell_of(i);
    for (int dz = -1; dz <= 1; ++dz)
      for (std::uint32_t j = cells.row_begin(c, dz), je = cells.row_end(c, dz); j < je; ++j) {
        const double rx = xi - p.x[j], rz = zi - p.z[j], r2 = rx * rx + rz * rz;
        if (r2 >= r2max || r2 < 1e-24) continue;  // outside the support, or i itself
        const double vf = p.m[j] / p.rho[j] * kernel_.f(std::sqrt(r2));  // V_b ∇_a W_ab = V_b F r_ab
        gx += vf * rx, gz += vf * rz;
      }
    return {gx, gz};
  }

 private:
  static double max_fluid_speed(const Particles& p) {
    double v2 = 0;
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static) reduction(max : v2)
    for (std::size_t i = 0; i < n; ++i)
      if (p.kind[i] == static_cast<std::uint8_t>(Kind::fluid)) v2 = std::max(v2, p.vx[i] * p.vx[i] + p.vz[i] * p.vz[i]);
    return std::sqrt(v2);
  }

  Kernel kernel_;
  double a_, h_;
  std::vector<double> sx_, sz_;  // the shifts, applied once every one is known
};

}  // namespace keel
