#include "tsm/study/paper_study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "support/paper_study_once.h"

namespace tsm {
namespace {

// The study of reports/yu2005, run once for every test here and the report's
// (tests/report/paper_report_test.cc, built into the same executable).
class PaperStudyTest : public ::testing::Test {
 protected:
  static const PaperStudy& Study() { return test::PaperStudyOnce(); }
};

TEST_F(PaperStudyTest, AnalyticDesignMatchesThePaper) {
  const JointAnalysis& j = Study().fig4_analysis.joints[0];
  EXPECT_NEAR(j.bounds.delta1, kPaperDelta1, 1e-12);  // eq. (34)
  EXPECT_NEAR(j.bounds.delta2, kPaperDelta2, 1e-12);  // eq. (35)
  EXPECT_NEAR(j.bounds.delta, kPaperDelta2, 1e-12);   // eq. (33)
  ASSERT_TRUE(j.inverse.gamma_max);
  EXPECT_NEAR(*j.inverse.gamma_max, 1.47712, 5e-6);  // eq. (41); the paper rounds to 1.48
}

TEST_F(PaperStudyTest, Fig4SettleTimesWithinOnePercentOfThePaper) {
  for (const JointMetrics& m : Study().fig4.joints) {
    ASSERT_TRUE(m.settle_time_q && m.settle_time_qdot);
    EXPECT_NEAR(*m.settle_time_q, kPaperSettleQ, 0.01 * kPaperSettleQ);
    EXPECT_NEAR(*m.settle_time_qdot, kPaperSettleQdot, 0.01 * kPaperSettleQdot);
  }
}

TEST_F(PaperStudyTest, DeltaReachTimeIsNotThePapers) {
  for (const SpecSimulation* sim : {&Study().fig4, &Study().fig4_1khz}) {
    for (const JointMetrics& m : sim->joints) {
      ASSERT_TRUE(m.reach_time_s);
      EXPECT_GT(std::abs(*m.reach_time_s - kPaperReachDelta), 0.1);
    }
  }
}

TEST_F(PaperStudyTest, GammaSweepBestAllowedGammaIsThePapers) {
  const PaperStudy& s = Study();
  ASSERT_EQ(s.gammas.size(), kSweepGammas.size());
  for (const GammaRun& g : s.gammas) EXPECT_TRUE(g.mean_deviation) << g.gamma;
  ASSERT_TRUE(s.best_gamma);
  EXPECT_DOUBLE_EQ(s.gammas[*s.best_gamma].gamma, 1.48);
  // Settling gets later as γ decreases (joint 1's |q̃| band).
  for (size_t i = 1; i < s.gammas.size(); ++i) {
    EXPECT_LE(*s.gammas[i].joints[0].settle_time_q, *s.gammas[i - 1].joints[0].settle_time_q);
  }
}

TEST_F(PaperStudyTest, RunsFigs1To3AndTheAddedLaw) {
  const PaperStudy& s = Study();
  ASSERT_EQ(s.laws.size(), 4u);
  EXPECT_EQ(s.law(1).law, "discontinuous_tsm");
  EXPECT_EQ(s.law(3).law, "continuous_tsm");
  EXPECT_EQ(s.law(kAddedLaw).law, "double_power_tsm");
  EXPECT_THROW(s.law(4), std::out_of_range);
  for (const LawRuns& l : s.laws) {
    EXPECT_FALSE(l.continuous.trajectory.empty()) << l.law;
    EXPECT_FALSE(l.sampled_1khz.trajectory.empty()) << l.law;
  }
}

// Joint 1's chattering index (Section 5's claims for Figs. 1–3).
double Chatter(const SpecSimulation& sim) { return sim.joints[0].chattering_index; }

TEST_F(PaperStudyTest, ChatteringOfDiscontinuousLawGrowsAsTheStepShrinks) {
  const LawRuns& l = Study().law(1);
  EXPECT_GT(Chatter(l.rk4_5e5), Chatter(l.rk4_1e4));
  EXPECT_GT(Chatter(l.rk4_1e4), 10.0 * Chatter(Study().law(3).rk4_1e4));
}

TEST_F(PaperStudyTest, ContinuousLawChattersOnlyWhenSampled) {
  const LawRuns& fig3 = Study().law(3);
  EXPECT_GT(Chatter(fig3.sampled_1khz), 10.0 * Chatter(fig3.rk4_1e4));
  EXPECT_LT(Chatter(fig3.sampled_1khz), Chatter(Study().law(1).sampled_1khz));
  EXPECT_LT(Chatter(Study().law(2).sampled_1khz), Chatter(fig3.sampled_1khz));
}

TEST_F(PaperStudyTest, FiniteTimeLawsPassTheBandsWithinMilliseconds) {
  for (int fig : {1, 3}) {
    const auto& t = Study().law(fig).decay_reach;
    ASSERT_TRUE(t[0] && t[1]) << fig;
    EXPECT_LT(*t[1] - *t[0], 0.01) << fig;
  }
  const auto& asymptotic = Study().law(2).decay_reach;  // (44): exponential approach
  ASSERT_TRUE(asymptotic[0] && asymptotic[1]);
  EXPECT_GT(*asymptotic[1] - *asymptotic[0], 0.1);
}

}  // namespace
}  // namespace tsm
