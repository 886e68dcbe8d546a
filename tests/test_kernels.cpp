// Smoothing kernels (sph/kernels/kernels.hpp), all four types: 2D normalisation and gradient
// first moment by polar Gauss-Legendre quadrature, compact support, positivity, monotonicity,
// and f(r) = (dW/dr)/r against a central finite difference of w(r), including the r = 0 limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "sph/kernels/kernels.hpp"

namespace {

using namespace keel;

// Smoothing lengths: a unit one and two awkward ones, so the h² scaling is exercised too.
constexpr std::array<double, 3> kH{1.0, 0.0137, 2.9};

// ∫_0^R g(r) dr by composite 5-point Gauss-Legendre on panels of width h/200. Panel edges
// fall on multiples of h/200, i.e. on every piecewise-polynomial breakpoint (q = 1, 2, 3), so
// the splines are integrated to round-off and the Gaussian to far better than 1e-6.
template <class G>
double radial_integral(double R, double h, G&& g) {
  static constexpr std::array<double, 5> xg{-0.9061798459386640, -0.5384693101056831, 0.0,
                                            0.5384693101056831, 0.9061798459386640};
  static constexpr std::array<double, 5> wg{0.2369268850561891, 0.4786286704993665,
                                            0.5688888888888889, 0.4786286704993665,
                                            0.2369268850561891};
  const int panels = static_cast<int>(std::lround(R / h * 200.0));
  const double dr = R / panels;
  double s = 0.0;
  for (int k = 0; k < panels; ++k) {
    const double mid = (k + 0.5) * dr;
    for (std::size_t j = 0; j < xg.size(); ++j) s += wg[j] * g(mid + 0.5 * dr * xg[j]);
  }
  return 0.5 * dr * s;
}

// ∫∫ F(x, z) dA over the disc of radius R in polar coordinates: radial Gauss-Legendre times a
// midpoint rule in θ (exact for the trigonometric polynomials of degree < nθ that appear here).
template <class F>
double disc_integral(double R, double h, F&& fxz) {
  constexpr int ntheta = 16;
  return radial_integral(R, h, [&](double r) {
    double s = 0.0;
    for (int k = 0; k < ntheta; ++k) {
      const double th = 2.0 * std::numbers::pi * (k + 0.5) / ntheta;
      s += fxz(r * std::cos(th), r * std::sin(th));
    }
    return s * (2.0 * std::numbers::pi / ntheta) * r;
  });
}

// the integration reaches a little past the support, where W must already be zero
double integration_radius(double support) { return support * 1.1; }

template <class K>
class Kernels : public ::testing::Test {};
using KernelTypes = ::testing::Types<WendlandC2, CubicSpline, QuinticSpline, Gaussian>;
TYPED_TEST_SUITE(Kernels, KernelTypes);

TYPED_TEST(Kernels, NormalisedIn2D) {
  for (double h : kH) {
    const TypeParam k(h);
    const double integral = disc_integral(integration_radius(k.support()), h, [&](double x, double z) {
      return k.w(std::hypot(x, z));
    });
    EXPECT_NEAR(integral, 1.0, 1e-6) << "h = " << h;
  }
}

// ∫ x ∂W/∂x dA = −∫ W dA = −1 (integration by parts), with ∂W/∂x = f(r) x.
TYPED_TEST(Kernels, GradientFirstMomentIsMinusOne) {
  for (double h : kH) {
    const TypeParam k(h);
    const double mx = disc_integral(integration_radius(k.support()), h, [&](double x, double z) {
      return x * (k.f(std::hypot(x, z)) * x);
    });
    const double mz = disc_integral(integration_radius(k.support()), h, [&](double x, double z) {
      return z * (k.f(std::hypot(x, z)) * z);
    });
    EXPECT_NEAR(mx, -1.0, 1e-6) << "h = " << h;
    EXPECT_NEAR(mz, -1.0, 1e-6) << "h = " << h;
  }
}

TYPED_TEST(Kernels, CompactSupportAndNonNegative) {
  for (double h : kH) {
    const TypeParam k(h);
    const double s = k.support();
    EXPECT_EQ(k.w(s), 0.0) << "h = " << h;
    EXPECT_EQ(k.f(s), 0.0) << "h = " << h;
    for (double m : {1.0 + 1e-12, 1.001, 1.5, 3.0, 100.0}) {
      EXPECT_EQ(k.w(m * s), 0.0) << "h = " << h << " r/support = " << m;
      EXPECT_EQ(k.f(m * s), 0.0) << "h = " << h << " r/support = " << m;
    }
    // continuous at the cut-off: W → 0 at least linearly (the truncated Gaussian has a kink
    // there, slope −6 a e⁻⁹ / h; the splines vanish smoothly)
    EXPECT_LT(k.w(s * (1.0 - 1e-6)), 1e-5 * k.w(0.0)) << "h = " << h;
    EXPECT_GT(k.w(0.0), 0.0);
    for (int i = 0; i <= 4000; ++i) EXPECT_GE(k.w(s * i / 4000.0), 0.0);
  }
}

TYPED_TEST(Kernels, MonotoneNonIncreasingWithNonPositiveF) {
  const TypeParam k(1.0);
  const double s = k.support();
  constexpr int n = 20000;
  double prev = k.w(0.0);
  for (int i = 0; i <= n + 100; ++i) {
    const double r = s * i / n;
    const double w = k.w(r);
    EXPECT_LE(w, prev) << "r = " << r;
    EXPECT_LE(k.f(r), 0.0) << "r = " << r;
    prev = w;
  }
}

// dW/dr = f(r) r against a central difference with step 1e-6 h: truncation ~1e-12 and
// round-off ~1e-10 relative, so 1e-6 is honest. Points within 1e-3 h of a polynomial
// breakpoint (where W''' jumps) and points where |dW/dr| < 1e-3 of its maximum are skipped.
TYPED_TEST(Kernels, FMatchesFiniteDifferenceOfW) {
  for (double h : kH) {
    const TypeParam k(h);
    const double s = k.support(), dr = 1e-6 * h;
    constexpr int n = 3000;
    double max_slope = 0.0;
    for (int i = 1; i < n; ++i) max_slope = std::max(max_slope, std::abs(k.f(s * i / n) * s * i / n));
    int checked = 0;
    for (int i = 1; i < n; ++i) {
      const double r = s * (i + 0.37) / n, q = r / h;
      if (std::abs(q - std::round(q)) < 1e-3 || r + dr >= s) continue;
      const double analytic = k.f(r) * r;
      if (std::abs(analytic) < 1e-3 * max_slope) continue;
      const double fd = (k.w(r + dr) - k.w(r - dr)) / (2.0 * dr);
      EXPECT_NEAR(fd, analytic, 1e-6 * std::abs(analytic)) << "h = " << h << " q = " << q;
      ++checked;
    }
    EXPECT_GT(checked, n / 2) << "h = " << h;
  }
}

// f(0) is a removable singularity: the value returned at r = 0 must be the limit of f(r).
TYPED_TEST(Kernels, FAtOriginIsTheLimit) {
  for (double h : kH) {
    const TypeParam k(h);
    const double f0 = k.f(0.0);
    EXPECT_TRUE(std::isfinite(f0)) << "h = " << h;
    EXPECT_LT(f0, 0.0) << "h = " << h;
    EXPECT_NEAR(k.f(1e-5 * h), f0, 1e-4 * std::abs(f0)) << "h = " << h;
    // dW/dr ≈ f(0) r near the origin (W ≈ W(0) + f(0) r²/2)
    const double r = 1e-3 * h;
    EXPECT_NEAR(k.w(0.0) - k.w(r), -0.5 * f0 * r * r, 1e-2 * std::abs(0.5 * f0 * r * r)) << "h = " << h;
  }
}

}  // namespace
