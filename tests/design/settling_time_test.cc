// Tests for the settling-time formulas (tsm/design/settling_time.h):
// Theorem 1, eq. (8): T = |x0|^(1−γ) / (β(1 − γ)) for ẋ = −β sig(x)^γ and
// T = ln((α|x0|^(1−γ) + β)/β) / (α(1 − γ)) for ẋ = −αx − β sig(x)^γ (also eq. 10).
// Each closed form is checked against an RK4 integration done here.
#include "tsm/design/settling_time.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace {

double SignedPow(double x, double a) {
  const double m = std::pow(std::fabs(x), a);
  return x < 0 ? -m : m;
}

// Integrates ẋ = f(x) with fixed-step RK4 from x0 until x crosses 0 (returns the
// linearly interpolated crossing time) or stops decreasing in magnitude, i.e. by
// less than 1e-9 |x| in a step (returns that time); -1 if neither happens before t_max. Near 0 the
// right-hand side is not Lipschitz and the RK4 map x → x g(dt β |x|^(γ−1)) has a spurious fixed
// point at |x*| ∝ (dt β)^(1/(1−γ)) (a 2-cycle at rounding level in practice); the time left from
// there is O(dt), far below 1 % here. Away from x* every case below shrinks by more than 1e-6 |x|
// per step, so the stop cannot trigger early.
double TimeToZero(const std::function<double(double)>& f, double x0, double dt, double t_max) {
  double x = x0, t = 0.0;
  while (t < t_max) {
    const double k1 = f(x);
    const double k2 = f(x + 0.5 * dt * k1);
    const double k3 = f(x + 0.5 * dt * k2);
    const double k4 = f(x + dt * k3);
    const double next = x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    if (next == 0.0 || std::signbit(next) != std::signbit(x)) return t + dt * x / (x - next);
    if (std::fabs(x) - std::fabs(next) <= 1e-9 * std::fabs(x)) return t + dt;
    x = next;
    t += dt;
  }
  return -1.0;
}

struct TsmCase {
  double x0, beta, gamma;
};

TEST(SettlingTimeTest, TsmClosedForm) {
  // x0 = 4, β = 2, γ = ½: T = 4^½ / (2 · ½) = 2.
  EXPECT_NEAR(tsm::TsmSettlingTime(4.0, 2.0, 0.5), 2.0, 1e-15);
  EXPECT_NEAR(tsm::TsmSettlingTime(-4.0, 2.0, 0.5), 2.0, 1e-15);  // depends on |x0|
  // x0 = 1: T = 1/(β(1 − γ)) for every γ.
  EXPECT_NEAR(tsm::TsmSettlingTime(1.0, 30.0, 0.2), 1.0 / 24.0, 1e-15);
  EXPECT_EQ(tsm::TsmSettlingTime(0.0, 2.0, 0.5), 0.0);
}

TEST(SettlingTimeTest, TsmMatchesIntegration) {
  for (const TsmCase c : {TsmCase{4.0, 2.0, 0.5}, TsmCase{1.0, 1.0, 0.2}, TsmCase{-3.0, 0.7, 0.8},
                          TsmCase{2.57, 30.0, 0.2}}) {
    const double expected = tsm::TsmSettlingTime(c.x0, c.beta, c.gamma);
    const double numeric =
        TimeToZero([&](double x) { return -c.beta * SignedPow(x, c.gamma); }, c.x0, 1e-5, 100.0);
    ASSERT_GT(numeric, 0.0);
    EXPECT_NEAR(numeric, expected, 0.01 * expected)
        << "x0=" << c.x0 << " beta=" << c.beta << " gamma=" << c.gamma;
  }
}

TEST(SettlingTimeTest, FastTsmClosedForm) {
  // x0 = 4, α = 1, β = 2, γ = ½: T = ln((1·2 + 2)/2) / ½ = 2 ln 2.
  EXPECT_NEAR(tsm::FastTsmSettlingTime(4.0, 1.0, 2.0, 0.5), 2.0 * std::log(2.0), 1e-15);
  EXPECT_NEAR(tsm::FastTsmSettlingTime(-4.0, 1.0, 2.0, 0.5), 2.0 * std::log(2.0), 1e-15);
  // α → 0 recovers the TSM time: ln(1 + αy/β)/(α(1−γ)) → y/(β(1−γ)).
  EXPECT_NEAR(tsm::FastTsmSettlingTime(4.0, 1e-8, 2.0, 0.5), tsm::TsmSettlingTime(4.0, 2.0, 0.5),
              1e-7);
  // The linear term only helps: fast TSM settles sooner than TSM with the same β, γ.
  EXPECT_LT(tsm::FastTsmSettlingTime(4.0, 1.0, 2.0, 0.5), tsm::TsmSettlingTime(4.0, 2.0, 0.5));
}

struct FastCase {
  double x0, alpha, beta, gamma;
};

TEST(SettlingTimeTest, FastTsmMatchesIntegration) {
  for (const FastCase c : {FastCase{4.0, 1.0, 2.0, 0.5}, FastCase{2.57, 10.0, 30.0, 0.2},
                           FastCase{-1.0, 16.0, 16.0, 0.2}, FastCase{0.5, 3.0, 0.5, 0.7}}) {
    const double expected = tsm::FastTsmSettlingTime(c.x0, c.alpha, c.beta, c.gamma);
    const double numeric = TimeToZero(
        [&](double x) { return -c.alpha * x - c.beta * SignedPow(x, c.gamma); }, c.x0, 1e-6, 100.0);
    ASSERT_GT(numeric, 0.0);
    EXPECT_NEAR(numeric, expected, 0.01 * expected)
        << "x0=" << c.x0 << " alpha=" << c.alpha << " beta=" << c.beta << " gamma=" << c.gamma;
  }
}

TEST(SettlingTimeTest, ReachingTimeIsEq10WithReachingLawGains) {
  // ṡ = −k1 s − k2 sig(s)^ρ (eq. 17) is the fast TSM with α = k1, β = k2, γ = ρ.
  // Fig. 3 gains k1 = 10, k2 = 30, ρ = 0.2 from s0 = 2.5:
  const double s0 = 2.5;
  const double expected = std::log((10.0 * std::pow(s0, 0.8) + 30.0) / 30.0) / (10.0 * 0.8);
  EXPECT_NEAR(tsm::ReachingTime(s0, 10.0, 30.0, 0.2), expected, 1e-15);
  const double numeric =
      TimeToZero([](double s) { return -10.0 * s - 30.0 * SignedPow(s, 0.2); }, s0, 1e-6, 10.0);
  EXPECT_NEAR(numeric, expected, 0.01 * expected);
}

TEST(SettlingTimeTest, SlidingTimeClosedFormAndIntegration) {
  // On s = 0: q̃̇ = −sig(q̃/β)^(1/γ), so T = γ/(γ − 1) β^(1/γ) |e0|^(1 − 1/γ).
  // β = 0.5, γ = 1.5, e0 = 3: T = 3 · 0.5^(2/3) · 3^(1/3).
  const double expected = 3.0 * std::pow(0.5, 2.0 / 3.0) * std::cbrt(3.0);
  EXPECT_NEAR(tsm::SlidingTime(3.0, 0.5, 1.5), expected, 1e-14);
  EXPECT_NEAR(tsm::SlidingTime(-3.0, 0.5, 1.5), expected, 1e-14);
  for (double gamma : {1.2, 1.5, 1.9}) {
    const double beta = 0.5, e0 = 3.0;
    const double t = tsm::SlidingTime(e0, beta, gamma);
    EXPECT_NEAR(
        t, gamma / (gamma - 1.0) * std::pow(beta, 1.0 / gamma) * std::pow(e0, 1.0 - 1.0 / gamma),
        1e-13);
    const double numeric =
        TimeToZero([&](double e) { return -SignedPow(e / beta, 1.0 / gamma); }, e0, 1e-5, 100.0);
    ASSERT_GT(numeric, 0.0);
    EXPECT_NEAR(numeric, t, 0.01 * t) << "gamma=" << gamma;
  }
}

}  // namespace
