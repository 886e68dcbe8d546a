// Monaghan (1992) artificial viscosity Π_ab with linear (α) and quadratic (β) terms.
#pragma once
#include <algorithm>

namespace keel {

struct ArtificialViscosity {
  double alpha, beta, h, eta2;  // eta2 = 0.01 h², keeps μ finite as r → 0
  // vr = v_ab · r_ab; r2 = |r_ab|²
  double pi(double vr, double r2, double rho_a, double rho_b, double c_a, double c_b) const {
    // Π = μ (−α c̄ + β μ) / ρ̄ with μ = h min(vr, 0) / (r² + η²): zero unless the pair
    // approaches, without a branch (half the pairs approach, in no predictable order). One
    // division: inv = 1 / ((r² + η²)(ρ_a + ρ_b)) gives both μ and μ / ρ̄.
    const double vn = std::min(vr, 0.0);
    const double s = rho_a + rho_b, inv = 1.0 / ((r2 + eta2) * s);
    const double mu = h * vn * s * inv;
    return 2.0 * h * vn * inv * (-alpha * 0.5 * (c_a + c_b) + beta * mu);
  }
};

// Inviscid: compiled away from the interaction loop.
struct NoViscosity {
  double pi(double, double, double, double, double, double) const { return 0.0; }
};

}  // namespace keel
