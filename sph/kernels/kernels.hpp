// SPH smoothing kernels in 2D: value W(r) and gradient factor F(r) with ∇_a W_ab = F(r) (r_a − r_b).
// Each kernel is a small value type so the interaction loop is compiled once per kernel,
// with no per-pair dispatch. support() is the radius beyond which W = 0.
#pragma once
#include <cmath>
#include <numbers>

namespace keel {

// Wendland (1995) C2, 2D normalisation 7/(4π h²), support 2h.
struct WendlandC2 {
  double h, a, inv_h, fa;  // fa = -5 a / h², the constant of F
  explicit WendlandC2(double h_)
      : h(h_), a(7.0 / (4.0 * std::numbers::pi * h_ * h_)), inv_h(1.0 / h_), fa(-5.0 * a * inv_h * inv_h) {}
  double support() const { return 2.0 * h; }
  double w(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return a * t * t * t * t * (2.0 * q + 1.0);
  }
  // dW/dr = -5 a q (1 - q/2)^3 / h, so F = dW/dr / r = -5 a (1 - q/2)^3 / h². Written as a
  // two-level product: it sits on the pair loop's critical path, after the square root.
  double f(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return (fa * t) * (t * t);
  }
};

// Cubic B-spline (Monaghan & Lattanzio 1985), 2D normalisation 10/(7π h²), support 2h.
struct CubicSpline {
  double h, a, inv_h;
  explicit CubicSpline(double h_) : h(h_), a(10.0 / (7.0 * std::numbers::pi * h_ * h_)), inv_h(1.0 / h_) {}
  double support() const { return 2.0 * h; }
  double w(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    if (q >= 1.0) { const double t = 2.0 - q; return a * 0.25 * t * t * t; }
    return a * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
  }
  double f(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    if (r <= 0.0) return -3.0 * a * inv_h * inv_h;  // limit of dW/dr / r at r = 0
    const double dwdq = q >= 1.0 ? -0.75 * (2.0 - q) * (2.0 - q) : (-3.0 * q + 2.25 * q * q);
    return a * dwdq * inv_h / r;
  }
};

// Quintic B-spline (Morris 1997), 2D normalisation 7/(478π h²), support 3h.
struct QuinticSpline {
  double h, a, inv_h;
  explicit QuinticSpline(double h_) : h(h_), a(7.0 / (478.0 * std::numbers::pi * h_ * h_)), inv_h(1.0 / h_) {}
  double support() const { return 3.0 * h; }
  static double p5(double t) { return t > 0.0 ? t * t * t * t * t : 0.0; }
  static double p4(double t) { return t > 0.0 ? t * t * t * t : 0.0; }
  double w(double r) const {
    const double q = r * inv_h;
    return a * (p5(3.0 - q) - 6.0 * p5(2.0 - q) + 15.0 * p5(1.0 - q));
  }
  double f(double r) const {
    const double q = r * inv_h;
    if (r <= 0.0) return -120.0 * a * inv_h * inv_h;  // limit of dW/dr / r at r = 0
    const double dwdq = -5.0 * p4(3.0 - q) + 30.0 * p4(2.0 - q) - 75.0 * p4(1.0 - q);
    return a * dwdq * inv_h / r;
  }
};

// Gaussian truncated at 3h (Monaghan 1992): W = a (exp(-q²) - exp(-9)) for q < 3, shifted so
// W is continuous at the cut-off and renormalised on the truncated support.
struct Gaussian {
  double h, a, inv_h;
  explicit Gaussian(double h_) : h(h_), inv_h(1.0 / h_) {
    // ∫_0^3 (e^{-q²} - e^{-9}) 2π q dq = π (1 - e^{-9}) - 9π e^{-9}
    const double e9 = std::exp(-9.0);
    a = 1.0 / (std::numbers::pi * h_ * h_ * (1.0 - 10.0 * e9));
  }
  double support() const { return 3.0 * h; }
  double w(double r) const {
    const double q = r * inv_h;
    return q >= 3.0 ? 0.0 : a * (std::exp(-q * q) - std::exp(-9.0));
  }
  double f(double r) const {
    const double q = r * inv_h;
    return q >= 3.0 ? 0.0 : -2.0 * a * std::exp(-q * q) * inv_h * inv_h;
  }
};

}  // namespace keel
