// The certified bound of the sampled law (src/tsm/design/sampled_certificate.h):
// the one-sample map against hand-computed cases, the paving on linear maps
// whose minimal invariant set has a closed form, soundness against
// adversarial disturbance and measurement sequences simulated exactly
// between samples (on the paper's Fig. 4 joint and on randomised joints),
// and the order of the bound in the sample period.
#include "tsm/design/sampled_certificate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tsm/common/signed_power.h"
#include "tsm/control/reaching_laws/continuous.h"
#include "tsm/control/reaching_laws/discontinuous.h"

namespace tsm {
namespace {

// The paper's Fig. 4 joint (k1 = k2 = 16, ρ = 0.2, β = 0.5, γ = 1.48) at 1 kHz.
constexpr double kT = 1e-3, kBeta = 0.5, kGamma = 1.48;

std::shared_ptr<const ReachingLaw> Continuous(double k1, double k2, double rho) {
  Vec a(1), b(1), c(1);
  a << k1;
  b << k2;
  c << rho;
  return std::make_shared<ContinuousReaching>(ContinuousGains{a, b, c});
}

// r ≡ 0: only the velocity term of eq. (24) acts.
class ZeroLaw final : public ReachingLaw {
 public:
  std::string name() const override { return "zero"; }
  int dof() const override { return 1; }
  double r(int, double) const override { return 0.0; }
};

Box2 Point(double e, double edot) { return {Enclosure(e), Enclosure(edot)}; }

// max_extra: the map's rounding slack (32 ulp of its largest term, and more).
void ExpectEncloses(const Enclosure& x, double lo, double hi, double max_extra) {
  EXPECT_LE(x.lower(), lo);
  EXPECT_GE(x.upper(), hi);
  EXPECT_LE(width(x), hi - lo + max_extra);
}

// One sample from a point state: u of eq. (24) by hand, then
// q̃' = q̃ + T q̃̇ + T²/2 (u ± w̄), q̃̇' = q̃̇ + T (u ± w̄).
TEST(SampledErrorMapTest, APointStateMapsToTheClosedFormWithTheDisturbanceBand) {
  const double e = 2e-4, edot = -3e-3, w = 3.0;
  const SampledErrorMap map(kT, kBeta, kGamma, Continuous(16, 16, 0.2), 0, w);
  const double s = e + kBeta * sig(edot, kGamma);
  const double u = -(16 * s + 16 * sig(s, 0.2)) - sig(edot, 2 - kGamma) / (kBeta * kGamma);
  const Box2 next = map.Image(Point(e, edot), {});
  ExpectEncloses(next.e, e + kT * edot + 0.5 * kT * kT * (u - w),
                 e + kT * edot + 0.5 * kT * kT * (u + w), 1e-16);
  ExpectEncloses(next.edot, edot + kT * (u - w), edot + kT * (u + w), 1e-15);
}

TEST(SampledErrorMapTest, AZeroLawLeavesARestingErrorWhereItIs) {
  const SampledErrorMap map(kT, kBeta, kGamma, std::make_shared<ZeroLaw>(), 0, 0.0);
  const Box2 rest = map.Image(Point(1e-3, 0.0), {});
  ExpectEncloses(rest.e, 1e-3, 1e-3, 1e-16);
  ExpectEncloses(rest.edot, 0.0, 0.0, 1e-150);
  const double v = 0.01, u = -std::pow(v, 2 - kGamma) / (kBeta * kGamma);
  const Box2 moving = map.Image(Point(0.0, v), {});
  ExpectEncloses(moving.e, kT * v + 0.5 * kT * kT * u, kT * v + 0.5 * kT * kT * u, 1e-17);
  ExpectEncloses(moving.edot, v + kT * u, v + kT * u, 1e-15);
}

// An input `age` old: the law sees the error as it was, up to age × (rate).
TEST(SampledErrorMapTest, ADelayedInputWidensTheLawsInputByItsAge) {
  const SampledErrorMap map(kT, kBeta, kGamma, Continuous(16, 16, 0.2), 0, 3.0);
  SampledMeasurement meas;
  meas.e_error = 1e-5;
  meas.age = 2 * kT;
  MeasurementError error;
  double command = 0.0;
  ASSERT_TRUE(DomainBounds(map, meas, 1e-3, 0.02, error, command));
  const double accel = command + 3.0;
  EXPECT_NEAR(error.e, 1e-5 + 2 * kT * (0.02 + kT * accel), 1e-15);
  EXPECT_NEAR(error.edot, 2 * kT * accel, 1e-15);
  // The command bound covers the law on every input the errors allow.
  const Box2 inputs = SampledErrorMap::Measured({Symmetric(1e-3), Symmetric(0.02)}, error);
  EXPECT_GE(command, norm(map.Command(inputs)));
}

// x' = A x + w, |w_i| <= W_i: the minimal invariant set is the limit of
// Σ_k A^k W, whose extent along axis i is Σ_k Σ_j |A^k|_ij W_j.
void ExpectLinearSet(const Eigen::Matrix2d& a, const Eigen::Vector2d& w, double max_ratio) {
  Eigen::Vector2d extent = Eigen::Vector2d::Zero();
  Eigen::Matrix2d power = Eigen::Matrix2d::Identity();
  for (int k = 0; k < 2000; ++k, power = a * power) extent += power.cwiseAbs() * w;
  Paving p({Symmetric(3 * extent(0)), Symmetric(3 * extent(1))}, 256, 256);
  p.Close(0.0, 0.0, [&](const Box2& x) {
    return Box2{a(0, 0) * x.e + a(0, 1) * x.edot + Symmetric(w(0)),
                a(1, 0) * x.e + a(1, 1) * x.edot + Symmetric(w(1))};
  });
  ASSERT_FALSE(p.escaped());
  const Box2 h = p.Hull();
  for (int i = 0; i < 2; ++i) {
    const double found = norm(i == 0 ? h.e : h.edot);
    EXPECT_GE(found, extent(i)) << "axis " << i;
    EXPECT_LE(found, max_ratio * extent(i)) << "axis " << i;
  }
}

TEST(InvariantPavingTest, ADiagonalContractionGivesItsBox) {
  Eigen::Matrix2d a;
  a << 0.5, 0.0, 0.0, 0.8;
  ExpectLinearSet(a, {0.1, 0.2}, 1.05);  // extents 0.2 and 1.0
}

TEST(InvariantPavingTest, ARotatingContractionGivesItsSeriesExtent) {
  const double c = 0.9 * std::cos(0.5), s = 0.9 * std::sin(0.5);
  Eigen::Matrix2d a;
  a << c, -s, s, c;
  ExpectLinearSet(a, {0.1, 0.05}, 1.3);
}

// Exact motion over one sample with the command held and w piecewise
// constant (w1 until f T, then w2).
struct JointState {
  double e = 0.0, edot = 0.0;
};

JointState Step(const JointState& x, double t, double u, double w1, double w2, double f) {
  const double t1 = f * t, t2 = t - t1, a1 = u + w1, a2 = u + w2;
  const double e1 = x.e + t1 * x.edot + 0.5 * t1 * t1 * a1, v1 = x.edot + t1 * a1;
  return {e1 + t2 * v1 + 0.5 * t2 * t2 * a2, v1 + t2 * a2};
}

struct Worst {
  double e = 0.0, edot = 0.0;
  long outside = 0, beyond_bound = 0;
};

// Adversaries: the disturbance pushes s or q̃̇ outward, switches inside the
// sample or at random, and the measurement errors hide the error from the law.
Worst Attack(const SampledErrorMap& map, const ReachingLaw& law, const SampledMeasurement& m,
             const JointCertificate& c, long steps, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const double t = map.period(), w = map.w_bar(), b = map.beta(), g = map.gamma();
  Worst worst;
  for (int strategy = 0; strategy < 6; ++strategy) {
    JointState x;
    for (long k = 0; k < steps; ++k) {
      const double s = x.e + b * sig(x.edot, g);
      const double ss = s > 0 ? 1 : -1, sv = x.edot > 0 ? 1 : -1;
      double ne = -m.e_error * ss, nv = -m.edot_error * sv, w1 = w * ss, w2 = w1, f = 0.5;
      if (strategy == 1) w1 = w2 = w * sv;
      if (strategy == 2) {
        ne = m.e_error * uniform(rng);
        nv = m.edot_error * uniform(rng);
        w1 = w2 = uniform(rng) > 0 ? w : -w;
      }
      if (strategy == 3) w2 = -w1, f = 0.5 + 0.5 * uniform(rng);
      if (strategy == 4) w1 = w2 = (k / 37) % 2 ? w : -w, ne = -ne;
      if (strategy == 5) w2 = w * sv, f = 0.3, nv = -m.edot_error * ss;
      const double em = x.e + ne, vm = x.edot + nv;
      const double u = -law.r(0, em + b * sig(vm, g)) - sig(vm, 2 - g) / (b * g);
      const JointState mid = Step(x, t, u, w1, w1, 0.5 * f);  // a state between samples
      x = Step(x, t, u, w1, w2, f);
      if (c.steps == 1 && !c.set->Contains(x.e, x.edot)) ++worst.outside;
      for (const JointState& y : {x, mid}) {
        if (std::fabs(y.e) > c.q_error || std::fabs(y.edot) > c.qdot_error) ++worst.beyond_bound;
      }
      worst.e = std::max(worst.e, std::fabs(x.e));
      worst.edot = std::max(worst.edot, std::fabs(x.edot));
    }
  }
  return worst;
}

TEST(SampledCertificateTest, NoAdversaryLeavesTheFig4JointsSetAndTheBoundIsTight) {
  const auto law = Continuous(16, 16, 0.2);
  const SampledErrorMap map(kT, kBeta, kGamma, law, 0, 3.05);
  SampledMeasurement m;
  m.e_error = 5e-5;  // 5 σ of the spec's noise (problems/yu2005_fig4_1khz.json)
  m.edot_error = 5e-4;
  const JointCertificate c = CertifyJoint(map, m, 1e-3, 1e-2);
  ASSERT_TRUE(c.certified) << c.reason;
  const Worst worst = Attack(map, *law, m, c, 100000, 1);
  EXPECT_EQ(worst.outside, 0);
  EXPECT_EQ(worst.beyond_bound, 0);
  // The worst found (a constant push, s at r⁻¹(w̄) plus the hidden error)
  // is within 1.5× of the bound: measured 3.19e-4 against 3.93e-4 rad.
  EXPECT_GT(worst.e, c.q_error / 1.5);
  EXPECT_GT(worst.edot, c.qdot_error / 1.5);
}

TEST(SampledCertificateTest, NoAdversaryLeavesTheSetOfRandomisedJoints) {
  const std::uint64_t seed = 20261224;
  std::mt19937_64 rng(seed);
  auto in = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  int certified = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const double k1 = in(1, 40), k2 = in(5, 100), rho = in(0.1, 0.9), beta = in(0.1, 2);
    const double gamma = in(1.1, 1.9), t = in(2e-4, 2e-3), w = in(0, 0.5) * k2;
    SampledMeasurement m;
    m.e_error = in(0, 1e-4);
    m.edot_error = in(0, 1e-3);
    const auto law = Continuous(k1, k2, rho);
    const SampledErrorMap map(t, beta, gamma, law, 0, w);
    const JointCertificate c = CertifyJoint(map, m, 1e-3, 1e-2);
    SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial));
    if (!c.certified) continue;  // a joint too slow for its rate has no set to test
    ++certified;
    const Worst worst = Attack(map, *law, m, c, 20000, seed + trial);
    EXPECT_EQ(worst.outside, 0);
    EXPECT_EQ(worst.beyond_bound, 0);
  }
  EXPECT_EQ(certified, 10);
}

// Halving T: the sign law's band in q̃̇ is O(T) (Su, Drakunov & Özgüner 2000),
// and without a disturbance the continuous law's q̃ band shrinks at least as T².
TEST(SampledCertificateTest, TheBoundScalesWithThePeriodAsTheLiteratureSays) {
  Vec k(1);
  k << 5.0;
  const auto sign = std::make_shared<DiscontinuousReaching>(k);
  const auto cont = Continuous(16, 16, 0.2);
  auto bound = [](std::shared_ptr<const ReachingLaw> law, double w, double t) {
    const JointCertificate c =
        CertifyJoint(SampledErrorMap(t, kBeta, kGamma, law, 0, w), {}, 1e-3, 1e-2);
    EXPECT_TRUE(c.certified) << c.reason;
    return c;
  };
  for (double t : {2e-3, 1e-3}) {
    const JointCertificate a = bound(sign, 2.0, t), b = bound(sign, 2.0, t / 2);
    EXPECT_NEAR(a.qdot_error / b.qdot_error, 2.0, 0.3) << "T = " << t;
    const JointCertificate c = bound(cont, 0.0, t), d = bound(cont, 0.0, t / 2);
    EXPECT_GT(c.q_error / d.q_error, 3.5) << "T = " << t;
  }
}

}  // namespace
}  // namespace tsm
