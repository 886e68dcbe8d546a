// Monaghan (1992) artificial viscosity Π_ab with linear (α) and quadratic (β) terms.
#pragma once

namespace keel {

struct ArtificialViscosity {
  double alpha, beta, h, eta2;  // eta2 = 0.01 h², keeps μ finite as r → 0
  // vr = v_ab · r_ab; r2 = |r_ab|²
  double pi(double vr, double r2, double rho_a, double rho_b, double c_a, double c_b) const {
    if (vr >= 0.0) return 0.0;  // only approaching pairs
    const double mu = h * vr / (r2 + eta2);
    return (-alpha * 0.5 * (c_a + c_b) * mu + beta * mu * mu) / (0.5 * (rho_a + rho_b));
  }
};

// Inviscid: compiled away from the interaction loop.
struct NoViscosity {
  double pi(double, double, double, double, double, double) const { return 0.0; }
};

}  // namespace keel
