// Analyze (design/analysis.h) on plain inputs: the paper's Fig. 4 numbers,
// and design errors that name the field and joint, not a file's path.
#include "tsm/design/analysis.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tsm/design/design_error.h"

namespace tsm {
namespace {

// Section 5 of the paper: d̄ = 3, k1 = k2 = 16, ρ = 0.2, β = 0.5, γ = 1.5,
// margins η1 = η2 = 1, η3 = 0.1; specs 0.001 rad and 0.01 rad/s.
DesignInput Fig4Input() {
  DesignInput in;
  in.d_bar = Vec::Constant(2, 3.0);
  in.k1 = in.k2 = Vec::Constant(2, 16.0);
  in.rho = Vec::Constant(2, 0.2);
  in.beta = Vec::Constant(2, 0.5);
  in.gamma = Vec::Constant(2, 1.5);
  in.eta1 = in.eta2 = Vec::Constant(2, 1.0);
  in.eta3 = Vec::Constant(2, 0.1);
  in.q_error = Vec::Constant(2, 0.001);
  in.qdot_error = Vec::Constant(2, 0.01);
  in.e0 = Vec::Constant(2, 0.5);
  in.edot0 = Vec::Zero(2);
  in.signal_bound = Vec::Constant(2, 3.0);
  in.declared_acceleration_bound = in.d_bar;
  return in;
}

TEST(DesignAnalysisTest, PaperFig4Bounds) {
  const Analysis a = Analyze(Fig4Input());
  ASSERT_EQ(a.joints.size(), 2u);
  for (const JointAnalysis& j : a.joints) {
    EXPECT_NEAR(j.bounds.delta1, 0.2, 1e-12);                    // eq. (34): 3/15
    EXPECT_NEAR(j.bounds.delta2, 0.00032, 1e-15);                // eq. (35): 0.2^5
    EXPECT_NEAR(j.inverse.delta_required, 0.001 / 2.25, 1e-15);  // eq. (42)
    EXPECT_TRUE(j.meets_q_error);
    // eq. (8) along s = 0 from q̃(0) = 0.5: γ/(γ − 1) β^(1/γ) |e0|^(1 − 1/γ).
    EXPECT_NEAR(j.sliding_time_bound, 3.0 * std::pow(0.5, 1.0 / 1.5) * std::pow(0.5, 1.0 / 3.0),
                1e-12);
  }
  EXPECT_TRUE(a.warnings.empty());
}

TEST(DesignAnalysisTest, WarnsWhenSignalsExceedTheDeclaredBound) {
  DesignInput in = Fig4Input();
  in.signal_bound(1) = 4.0;
  in.unmodelled_model_error = true;
  const Analysis a = Analyze(in);
  ASSERT_EQ(a.warnings.size(), 2u);
  EXPECT_NE(a.warnings[0].find("joint 2"), std::string::npos) << a.warnings[0];
  EXPECT_NE(a.warnings[1].find("model error"), std::string::npos) << a.warnings[1];
  // At the torque level the signals are not compared with d̄.
  in.declared_acceleration_bound.reset();
  in.unmodelled_model_error = false;
  EXPECT_TRUE(Analyze(in).warnings.empty());
}

TEST(DesignAnalysisTest, ErrorsCarryTheFieldIdAndJoint) {
  DesignInput in = Fig4Input();
  in.eta1(1) = 16.0;  // η1 = k1, eq. (29)
  try {
    Analyze(in);
    FAIL() << "expected DesignError";
  } catch (const DesignError& e) {
    EXPECT_EQ(e.id(), DesignField::kEta1);
    EXPECT_EQ(e.joint(), 1);
    EXPECT_EQ(e.field(), "eta1[1]");
    EXPECT_EQ(std::string(e.what()), "eta1[1]: 16 is outside the allowed range (0, 16)");
  }
  in = Fig4Input();
  in.qdot_error(0) = -1.0;
  try {
    Analyze(in);
    FAIL() << "expected DesignError";
  } catch (const DesignError& e) {
    EXPECT_EQ(e.id(), DesignField::kQdotError);
    EXPECT_EQ(e.joint(), 0);
  }
}

}  // namespace
}  // namespace tsm
