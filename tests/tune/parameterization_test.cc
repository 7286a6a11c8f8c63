#include "tsm/tune/parameterization.h"

#include <gtest/gtest.h>

#include "tsm/common/error.h"

namespace tsm {
namespace {

const SearchBox kBox{{1.0, 100.0}, {2.0, 200.0}, {0.1, 0.9}, {0.2, 1.0}, {1.1, 1.9}};

TEST(ParameterizationTest, SharedRoundTripAndLogScale) {
  const Parameterization p(kBox, 2, /*shared=*/true);
  EXPECT_EQ(p.size(), 5);
  const Gains g = p.ToGains({0.5, 0.0, 0.5, 1.0, 0.25});
  EXPECT_NEAR(g.k1(0), 10.0, 1e-12);  // geometric midpoint of [1, 100]
  EXPECT_NEAR(g.k1(1), 10.0, 1e-12);  // shared: same on every joint
  EXPECT_NEAR(g.k2(0), 2.0, 1e-12);
  EXPECT_NEAR(g.rho(0), 0.5, 1e-12);  // linear scale
  EXPECT_NEAR(g.beta(0), 1.0, 1e-12);
  EXPECT_NEAR(g.gamma(0), 1.3, 1e-12);
  const std::vector<double> x = p.FromGains(g);
  EXPECT_NEAR(x[0], 0.5, 1e-12);
  EXPECT_NEAR(x[4], 0.25, 1e-12);
  EXPECT_EQ(p.Name(1), "k2");
}

TEST(ParameterizationTest, PerJointHasFiveParametersPerJoint) {
  const Parameterization p(kBox, 2, /*shared=*/false);
  EXPECT_EQ(p.size(), 10);
  const Gains g = p.ToGains({0, 0, 0, 0, 0, 1, 1, 1, 1, 1});
  EXPECT_DOUBLE_EQ(g.k1(0), 1.0);
  EXPECT_DOUBLE_EQ(g.k1(1), 100.0);
  EXPECT_DOUBLE_EQ(g.gamma(1), 1.9);
  EXPECT_EQ(p.Name(7), "rho[1]");
}

TEST(ParameterizationTest, ClampsOutsideTheBox) {
  const Parameterization p(kBox, 2, true);
  EXPECT_DOUBLE_EQ(p.ToGains({-1, 2, 0, 0, 0}).k1(0), 1.0);
  EXPECT_DOUBLE_EQ(p.ToGains({-1, 2, 0, 0, 0}).k2(0), 200.0);
}

TEST(ParameterizationTest, RejectsBoxesOutsideTheAllowedRanges) {
  SearchBox bad = kBox;
  bad.gamma = {0.9, 1.5};
  EXPECT_THROW(Parameterization(bad, 2, true), InvalidArgument);
  bad = kBox;
  bad.rho = {0.5, 0.4};
  EXPECT_THROW(Parameterization(bad, 2, true), InvalidArgument);
}

}  // namespace
}  // namespace tsm
