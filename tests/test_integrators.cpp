// Time integrators (sph/integrators/): the one-evaluation leapfrog Verlet carries a free particle
// exactly on its parabola (leapfrog and Euler steps alike), converges at second order on an
// oscillator, and moves its n−1 state with the cell sort; the two-evaluation schemes are
// covered by the physics tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sph/cell_list.hpp"
#include "sph/integrators/integrator.hpp"

namespace keel {
namespace {

// One fluid particle under a constant acceleration: x = x0 + v0 t + ½ a t² at every step.
TEST(LeapfrogVerlet, FreeParticleFollowsItsParabolaExactly) {
  Particles p;
  p.add(0.3, 2.0, 1000.0, 1.0, Kind::fluid);
  p.vx[0] = 0.7;
  p.allocate_work();
  LeapfrogVerlet verlet(1000.0, false, /*euler_every=*/7);
  verlet.attach(p);
  const double dt = 1e-3, g = -9.81;
  for (int k = 1; k <= 100; ++k) {
    p.ax[0] = 0, p.az[0] = g, p.drho[0] = 2.0;
    verlet.correct(p, dt);
    const double t = k * dt;
    ASSERT_NEAR(p.x[0], 0.3 + 0.7 * t, 1e-13) << "step " << k;
    ASSERT_NEAR(p.z[0], 2.0 + 0.5 * g * t * t, 1e-13) << "step " << k;
    ASSERT_NEAR(p.vz[0], g * t, 1e-12) << "step " << k;
    ASSERT_NEAR(p.rho[0], 1000.0 + 2.0 * t, 1e-10) << "step " << k;
  }
}

// Harmonic oscillator a = −ω² x over 10 periods: the amplitude error is under 1.5% at ω dt = 0.05
// and falls at least 4× when dt halves (second order; measured 1.45% and 0.26%, ×5.7). Dropping
// the ½ dt² a term, or stepping v from n over 2 dt, fails this.
double oscillator_amplitude_error(double w_dt) {
  Particles p;
  p.add(1.0, 0.0, 1000.0, 1.0, Kind::fluid);
  p.allocate_work();
  LeapfrogVerlet verlet(1000.0, false);
  verlet.attach(p);
  const double w = 2.0, dt = w_dt / w;
  const int steps = static_cast<int>(10 * 2 * M_PI / w_dt);
  double worst = 0;
  for (int k = 0; k < steps; ++k) {
    p.ax[0] = -w * w * p.x[0], p.az[0] = 0;
    verlet.correct(p, dt);
    worst = std::max(worst, std::abs(std::hypot(p.x[0], p.vx[0] / w) - 1.0));
  }
  return worst;
}

TEST(LeapfrogVerlet, OscillatorAmplitudeErrorIsSecondOrder) {
  const double coarse = oscillator_amplitude_error(0.05), fine = oscillator_amplitude_error(0.025);
  EXPECT_LT(coarse, 0.015);
  EXPECT_GT(coarse / fine, 4.0) << coarse << " then " << fine;
}

// The n−1 velocities live in particle fields, so the cell sort carries them with their particle.
TEST(LeapfrogVerlet, PreviousStateFollowsTheCellSort) {
  Particles p;
  for (int k = 0; k < 50; ++k) p.add(1.0 - 0.02 * k, 0.5, 1000.0, 1.0, Kind::fluid);
  for (std::size_t i = 0; i < p.size(); ++i) p.vx[i] = static_cast<double>(p.id[i]);
  p.allocate_work();
  LeapfrogVerlet verlet(1000.0, false);
  verlet.attach(p);
  CellList cells(0.0, 0.0, 1.0, 1.0, 0.1);
  cells.sort(p);  // reverses the order
  ASSERT_NE(p.id[0], 0);
  for (int k = 0; k < 2; ++k) {  // an Euler step, then a leapfrog step from the n−1 velocity
    for (std::size_t i = 0; i < p.size(); ++i) p.ax[i] = 1.0, p.az[i] = 0;
    verlet.correct(p, 0.01);
  }
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(p.vx[i], static_cast<double>(p.id[i]) + 0.02, 1e-12);
}

// A field added as integrated is advanced by every integrator from its rate, with no edit to the
// integrator: dq/dt = 3 − q (decay towards 3) from q = 0, on a fluid particle; a wall particle's
// q stays. All three schemes are second order here: within 2e-6 of 3 (1 − e^{−t}) at t = 1.
class DecayRates final : public RateSource {
 public:
  explicit DecayRates(Particles& p) : p_(p), q_(static_cast<std::size_t>(p.find("q")->extra)), rate_(q_ + 1) {}
  void evaluate() override {
    for (std::size_t i = 0; i < p_.size(); ++i) p_.fields[rate_][i] = 3.0 - p_.fields[q_][i];
  }
  double choose_dt() override { return 1e-3; }

 private:
  Particles& p_;
  std::size_t q_, rate_;
};

template <class Scheme>
void expect_integrates_named_field() {
  Particles p;
  p.add(0.0, 0.0, 1000.0, 1.0, Kind::fluid);
  p.add(1.0, 0.0, 1000.0, 1.0, Kind::wall);
  const std::size_t q = p.add_integrated_field("q", "1");
  ASSERT_EQ(p.table().back().name, "dq/dt");
  p.allocate_work();
  Scheme scheme(1000.0, false);
  scheme.attach(p);
  DecayRates rates(p);
  for (int k = 0; k < 1000; ++k) scheme.advance(p, rates);
  EXPECT_NEAR(p.fields[q][0], 3.0 * (1.0 - std::exp(-1.0)), 2e-6);
  EXPECT_EQ(p.fields[q][1], 0.0);
}

TEST(IntegratedFields, SymplecticAdvancesANamedField) { expect_integrates_named_field<SymplecticVerlet>(); }
TEST(IntegratedFields, PredictorCorrectorAdvancesANamedField) { expect_integrates_named_field<PredictorCorrector>(); }
TEST(IntegratedFields, LeapfrogAdvancesANamedField) { expect_integrates_named_field<LeapfrogVerlet>(); }

}  // namespace
}  // namespace keel
