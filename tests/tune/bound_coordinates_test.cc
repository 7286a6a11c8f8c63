// Bound coordinates (src/tsm/tune/bound_coordinates.h) on the paper's design
// numbers: d̄ = 3, η = (1, 1, 0.1), |q̃| <= 0.001, |q̃̇| <= 0.01. Reference
// values are closed forms of eqs. (35), (41), (42) and the paper's own
// "Δ <= 0.00044", "γ <= 1.48" (Section 5).
#include "tsm/tune/bound_coordinates.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tsm/control/reaching_laws/continuous.h"
#include "tsm/design/robustness_bounds.h"
#include "tsm/tune/parameterization.h"

namespace tsm {
namespace {

const JointBoundData kPaper{3.0, 1.0, 1.0, 0.1, 1e-3, 1e-2};
const Interval kRhoBox{0.02, 0.9}, kGammaBox{1.05, 1.95};

RobustnessBounds Bounds(const JointBoundData& j, double k1, double k2, double rho, double beta,
                        double gamma) {
  return ComputeRobustnessBounds({j.d_bar, k1, k2, rho, beta, gamma, j.eta1, j.eta2, j.eta3});
}

// Δ_req = 0.001 / (0.5/0.4 + 1) = 4.444e-4 (the paper's "Δ <= 0.00044"); with
// k2 = 16, (3/15)^(1/ρ) <= Δ_req  ⟺  ρ <= ln 0.2 / ln Δ_req = 0.20851.
TEST(BoundCoordinatesTest, RhoRangeOfThePaperGainsEndsWhereEq42IsMet) {
  const auto r = RhoMeetingQBound(kPaper, 16.0, 16.0, 0.5, kRhoBox);
  ASSERT_TRUE(r.has_value());
  EXPECT_DOUBLE_EQ(r->lo, 0.02);
  EXPECT_NEAR(r->hi, std::log(0.2) / std::log(1e-3 / 2.25), 1e-12);
  EXPECT_NEAR(r->hi, 0.20851, 1e-5);
  EXPECT_NEAR(Bounds(kPaper, 16, 16, r->hi, 0.5, 1.48).q_error_bound, 1e-3, 1e-15);
  EXPECT_LT(Bounds(kPaper, 16, 16, 0.2, 0.5, 1.48).q_error_bound, 1e-3);  // the paper's ρ
}

// At ρ = ρ_max, Δ = Δ_req and the largest γ is ln(Δ_req/0.4)/ln 0.01 =
// 1.4771: the paper's "γ <= 1.48".
TEST(BoundCoordinatesTest, GammaRangeAtTheRequiredDeltaIsThePapersLimit) {
  const double delta = 1e-3 / 2.25;
  const auto g = GammaMeetingQdotBound(kPaper, delta, 0.5, kGammaBox);
  ASSERT_TRUE(g.has_value());
  EXPECT_DOUBLE_EQ(g->lo, 1.05);
  EXPECT_NEAR(g->hi, std::log(delta / 0.4) / std::log(0.01), 1e-12);
  EXPECT_NEAR(g->hi, 1.4771, 1e-4);
  EXPECT_NEAR(QdotErrorBound(delta, 0.5, g->hi, 0.1), 1e-2, 1e-15);
}

TEST(BoundCoordinatesTest, EmptyWhenNoExponentCanMeetTheBound) {
  // k2 − η2 < d̄: Δ2 = (3/1.5)^(1/ρ) > 1 for every ρ, and Δ1 = 3/15 is too large.
  EXPECT_FALSE(RhoMeetingQBound(kPaper, 16.0, 2.5, 0.5, kRhoBox).has_value());
  // Δ/(β − η3) = 2 > 1 with e_v < 1: no γ.
  EXPECT_FALSE(GammaMeetingQdotBound(kPaper, 0.8, 0.5, kGammaBox).has_value());
  // A large k1 makes Δ1 = 3/(k1 − 1) meet eq. (42) on its own: every ρ.
  const auto all = RhoMeetingQBound(kPaper, 1e5, 2.5, 0.5, kRhoBox);
  ASSERT_TRUE(all.has_value());
  EXPECT_DOUBLE_EQ(all->hi, 0.9);
  // No disturbance: Δ = 0, every γ.
  JointBoundData calm = kPaper;
  calm.d_bar = 0.0;
  EXPECT_TRUE(GammaMeetingQdotBound(calm, 0.0, 0.5, kGammaBox).has_value());
}

const SearchBox kBox{{"k1", {1.05, 60.0}},
                     {"k2", {4.5, 200.0}},
                     {"rho", {0.02, 0.9}},
                     {"beta", {0.12, 2.0}},
                     {"gamma", {1.05, 1.95}}};

TEST(BoundCoordinatesTest, UnitCoordinatesPutTheBoundsOnTheSpecs) {
  JointBoundData second = kPaper;
  second.d_bar = 2.0;  // per joint: each joint's own range
  const Parameterization p(ContinuousReaching::Descriptor(), kBox, 2, /*shared=*/false,
                           {kPaper, second});
  ASSERT_TRUE(p.bound_coordinates());
  const std::vector<double> x = {0.6, 0.5, 1.0, 0.3, 1.0, 0.6, 0.5, 1.0, 0.3, 1.0};
  const Gains g = p.ToGains(x);
  for (int j = 0; j < 2; ++j) {
    const JointBoundData& d = j == 0 ? kPaper : second;
    const RobustnessBounds b =
        Bounds(d, g.Get("k1")(j), g.Get("k2")(j), g.Get("rho")(j), g.beta(j), g.gamma(j));
    EXPECT_NEAR(b.q_error_bound, 1e-3, 1e-12) << j;
    EXPECT_NEAR(b.qdot_error_bound, 1e-2, 1e-12) << j;
  }
  EXPECT_GT(g.Get("rho")(0), 0.0);
  EXPECT_NE(g.Get("rho")(0), g.Get("rho")(1));
  const std::vector<double> back = p.FromGains(g);
  for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(back[i], x[i], 1e-9) << p.Name(i);
}

TEST(BoundCoordinatesTest, SharedGainsMeetTheTighterJoint) {
  JointBoundData second = kPaper;
  second.d_bar = 4.0;
  const Parameterization p(ContinuousReaching::Descriptor(), kBox, 2, /*shared=*/true,
                           {kPaper, second});
  const Gains g = p.ToGains({0.6, 0.5, 1.0, 0.3, 1.0});
  const double q0 =
      Bounds(kPaper, g.Get("k1")(0), g.Get("k2")(0), g.Get("rho")(0), g.beta(0), g.gamma(0))
          .q_error_bound;
  const double q1 =
      Bounds(second, g.Get("k1")(1), g.Get("k2")(1), g.Get("rho")(1), g.beta(1), g.gamma(1))
          .q_error_bound;
  EXPECT_NEAR(q1, 1e-3, 1e-12);  // the larger d̄ binds
  EXPECT_LT(q0, 1e-3);
  EXPECT_EQ(g.Get("rho")(0), g.Get("rho")(1));
}

TEST(BoundCoordinatesTest, PlainCoordinatesWhereNoRangeExists) {
  SearchBox box = kBox;
  box["k2"] = {2.5, 200.0};  // x = 0: k2 − η2 = 1.5 < d̄, so Δ2 > 1 for every ρ
  const Parameterization bounded(ContinuousReaching::Descriptor(), box, 1, true, {kPaper});
  const Parameterization plain(ContinuousReaching::Descriptor(), box, 1, true);
  const std::vector<double> x = {0.5, 0.0, 0.4, 0.3, 0.4};
  EXPECT_EQ(bounded.ToGains(x).Get("rho")(0), plain.ToGains(x).Get("rho")(0));
  EXPECT_EQ(bounded.ToGains(x).gamma(0), plain.ToGains(x).gamma(0));  // Δ too large for any γ
}

}  // namespace
}  // namespace tsm
