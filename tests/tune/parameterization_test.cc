#include "tsm/tune/parameterization.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tsm/common/error.h"
#include "tsm/control/law_registry.h"
#include "tsm/control/reaching_laws/continuous.h"

namespace tsm {
namespace {

const SearchBox kBox{{"k1", {1.0, 100.0}},
                     {"k2", {2.0, 200.0}},
                     {"rho", {0.1, 0.9}},
                     {"beta", {0.2, 1.0}},
                     {"gamma", {1.1, 1.9}}};
const LawDescriptor& kContinuous = ContinuousReaching::Descriptor();

TEST(ParameterizationTest, SharedRoundTripAndLogScale) {
  const Parameterization p(kContinuous, kBox, 2, /*shared=*/true);
  EXPECT_EQ(p.size(), 5);
  const Gains g = p.ToGains({0.5, 0.0, 0.5, 1.0, 0.25});
  EXPECT_EQ(g.law, "continuous_tsm");
  EXPECT_NEAR(g.Get("k1")(0), 10.0, 1e-12);  // geometric midpoint of [1, 100]
  EXPECT_NEAR(g.Get("k1")(1), 10.0, 1e-12);  // shared: same on every joint
  EXPECT_NEAR(g.Get("k2")(0), 2.0, 1e-12);
  EXPECT_NEAR(g.Get("rho")(0), 0.5, 1e-12);  // linear scale
  EXPECT_NEAR(g.beta(0), 1.0, 1e-12);
  EXPECT_NEAR(g.gamma(0), 1.3, 1e-12);
  const std::vector<double> x = p.FromGains(g);
  EXPECT_NEAR(x[0], 0.5, 1e-12);
  EXPECT_NEAR(x[4], 0.25, 1e-12);
  EXPECT_EQ(p.Name(1), "k2");
}

TEST(ParameterizationTest, PerJointHasFiveParametersPerJoint) {
  const Parameterization p(kContinuous, kBox, 2, /*shared=*/false);
  EXPECT_EQ(p.size(), 10);
  const Gains g = p.ToGains({0, 0, 0, 0, 0, 1, 1, 1, 1, 1});
  EXPECT_DOUBLE_EQ(g.Get("k1")(0), 1.0);
  EXPECT_DOUBLE_EQ(g.Get("k1")(1), 100.0);
  EXPECT_DOUBLE_EQ(g.gamma(1), 1.9);
  EXPECT_EQ(p.Name(7), "rho[1]");
}

TEST(ParameterizationTest, ClampsOutsideTheBox) {
  const Parameterization p(kContinuous, kBox, 2, true);
  EXPECT_DOUBLE_EQ(p.ToGains({-1, 2, 0, 0, 0}).Get("k1")(0), 1.0);
  EXPECT_DOUBLE_EQ(p.ToGains({-1, 2, 0, 0, 0}).Get("k2")(0), 200.0);
}

TEST(ParameterizationTest, RejectsBoxesOutsideTheAllowedRanges) {
  SearchBox bad = kBox;
  bad["gamma"] = {0.9, 1.5};
  EXPECT_THROW(Parameterization(kContinuous, bad, 2, true), InvalidArgument);
  bad = kBox;
  bad["rho"] = {0.5, 0.4};
  EXPECT_THROW(Parameterization(kContinuous, bad, 2, true), InvalidArgument);
  bad = kBox;
  bad.erase("beta");
  EXPECT_THROW(Parameterization(kContinuous, bad, 2, true), InvalidArgument);
  bad = kBox;
  bad["k2"] = {2.0, std::numeric_limits<double>::infinity()};  // a log scale needs a finite end
  EXPECT_THROW(Parameterization(kContinuous, bad, 2, true), InvalidArgument);
}

TEST(ParameterizationTest, FollowsTheLawsDescriptor) {
  // Every registered law: its parameters in descriptor order, then beta, gamma;
  // x = 0.5 maps to the geometric (log scale) or arithmetic midpoint.
  for (const LawDescriptor& law : Laws()) {
    SCOPED_TRACE(law.name);
    SearchBox box = {{"beta", {0.2, 1.0}}, {"gamma", {1.1, 1.9}}};
    for (const LawParameter& q : law.parameters) box[q.name] = q.box;
    const Parameterization p(law, box, 2, /*shared=*/false);
    const int m = static_cast<int>(law.parameters.size()) + 2;
    ASSERT_EQ(p.per_joint(), m);
    ASSERT_EQ(p.size(), 2 * m);
    const Gains g = p.ToGains(std::vector<double>(p.size(), 0.5));
    for (int k = 0; k < static_cast<int>(law.parameters.size()); ++k) {
      const LawParameter& q = law.parameters[k];
      EXPECT_EQ(p.Name(k), q.name + "[0]");
      EXPECT_EQ(p.Name(m + k), q.name + "[1]");
      const double mid = q.log_scale ? std::sqrt(q.box.lo * q.box.hi) : 0.5 * (q.box.lo + q.box.hi);
      EXPECT_NEAR(p.Value(g, m + k), mid, 1e-12 * mid) << q.name;
    }
    EXPECT_EQ(p.Name(m - 2), "beta[0]");
    EXPECT_EQ(p.Name(2 * m - 1), "gamma[1]");
    EXPECT_NEAR(g.beta(1), 0.6, 1e-15);
    EXPECT_NO_THROW(law.factory(g.law_gains));
    const std::vector<double> x = p.FromGains(g);
    for (double u : x) EXPECT_NEAR(u, 0.5, 1e-12);
  }
}

}  // namespace
}  // namespace tsm
