// The falsifier (src/tsm/study/falsifier.h) and its parts: the search box
// and the scenarios it stands for, the signed margin, the staircase
// disturbance, replay and determinism, a planted weakness that random
// sampling misses, and the certified bound of the sampled law, which no
// case it finds may beat.
#include "tsm/study/falsifier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "tsm/io/atomic_file.h"
#include "tsm/io/scenario_json.h"
#include "tsm/json/json_text.h"
#include "tsm/json/spec_error.h"
#include "tsm/spec/design_spec.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/study/spec_certificate.h"

namespace tsm {
namespace {

ProblemSpec Fig4(const nlohmann::json& robustness) {
  ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4_1khz.json");
  spec.robustness = robustness;
  return spec;
}

TEST(PiecewiseConstantDisturbanceTest, HoldsEachValueFromItsTimeOn) {
  const PiecewiseConstantDisturbance d({{1.0, 2.0}, {}}, {{-1.0, 3.0, 0.5}, {7.0}});
  EXPECT_EQ(d.Evaluate(0.0)(0), -1.0);
  EXPECT_EQ(d.Evaluate(1.0)(0), 3.0);  // from its time on
  EXPECT_EQ(d.Evaluate(1.999)(0), 3.0);
  EXPECT_EQ(d.Evaluate(5.0)(0), 0.5);
  EXPECT_EQ(d.Evaluate(5.0)(1), 7.0);
  EXPECT_EQ(d.Bound()(0), 3.0);
  EXPECT_THROW(PiecewiseConstantDisturbance({{2.0, 1.0}}, {{0, 0, 0}}), std::invalid_argument);
}

TEST(FalsifySpaceTest, EveryDeclaredUncertaintyIsACoordinateAndStaysInItsRange) {
  SamplingConfig c;
  c.link_scale = 0.1;
  c.q0_offset = Vec::Constant(2, 0.05);
  c.qdot0_offset = Vec::Zero(2);
  c.noise_q_min = Vec::Zero(2);
  c.noise_q_max = Vec::Constant(2, 1e-5);
  c.noise_qdot_min = c.noise_qdot_max = Vec::Zero(2);
  c.amplitude_max = 0.8;
  SimulationOptions sampled;
  sampled.implementation = Implementation::kSampled;
  sampled.horizon = 4.0;
  const Vec bound = Vec::Constant(2, 3.0);
  const FalsifySpace pwc(c, bound, sampled, FalsifyFamily::kPiecewiseConstant, 4, 9);
  // 2 link factors, 2 q0 offsets, 2 noise σ (q̇0 and σ_q̇ are fixed), 2 × 4 segments.
  ASSERT_EQ(pwc.dimension(), 14);
  EXPECT_EQ(pwc.names()[0], "link_factor[1]");
  EXPECT_EQ(pwc.names()[6], "d[1].segment[1]");
  const Realisation lo = pwc.Decode(std::vector<double>(14, 0.0));
  const Realisation hi = pwc.Decode(std::vector<double>(14, 2.0));  // clamped to 1
  EXPECT_DOUBLE_EQ(lo.link_factors(0), 0.9);
  EXPECT_DOUBLE_EQ(hi.link_factors(1), 1.1);
  EXPECT_DOUBLE_EQ(lo.q0_offset(1), -0.05);
  EXPECT_EQ(hi.noise_sigma_q(0), 1e-5);
  EXPECT_EQ(hi.noise_seed, 9u);
  EXPECT_EQ(lo.step_times[0], (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_DOUBLE_EQ(lo.step_values[1][2], -0.8 * 3.0);
  EXPECT_DOUBLE_EQ(hi.step_values[0][0], 0.8 * 3.0);

  const FalsifySpace bang(c, bound, sampled, FalsifyFamily::kBangBang, 4, 9);
  ASSERT_EQ(bang.dimension(), 6 + 2 * 4);  // a first sign and 3 switching times per joint
  std::vector<double> x(14, 0.7);
  x[6] = 0.2;                          // joint 1 starts negative
  x[7] = 0.9, x[8] = 0.1, x[9] = 0.5;  // switching times in any order
  const Realisation b = bang.Decode(x);
  EXPECT_EQ(b.step_times[0], (std::vector<double>{0.4, 2.0, 3.6}));
  ASSERT_EQ(b.step_values[0].size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(b.step_values[0][k], (k % 2 ? 2.4 : -2.4));
}

TEST(SpecMarginTest, IsTheLeastRelativeDistanceToASpec) {
  ProblemSpec spec = Fig4(nullptr);
  std::vector<JointMetrics> m(2);
  m[0].final_abs_q_error = 5e-4;       // (1e-3 − 5e-4) / 1e-3 = 0.5
  m[0].final_abs_qdot_error = 1.5e-2;  // −0.5: the least
  m[1].final_abs_q_error = 9e-4;
  const ErrorMaxima none(2, 0.0);
  RunMargin r = MarginOf(spec, SimulationStatus::kOk, m, none, 6.0);
  EXPECT_DOUBLE_EQ(r.value, -0.5);
  EXPECT_EQ(r.joint, 0);
  EXPECT_EQ(r.spec, "qdot_error");
  EXPECT_DOUBLE_EQ(r.JointMargins()[1], 0.1);
  spec.peak_torque_limit = Vec::Constant(2, 100.0);
  m[1].peak_torque = 250.0;
  r = MarginOf(spec, SimulationStatus::kOk, m, none, 6.0);
  EXPECT_DOUBLE_EQ(r.value, -1.5);
  EXPECT_EQ(r.spec, "peak_torque");
  EXPECT_EQ(MarginOf(spec, SimulationStatus::kDiverged, m, none, 6.0).value, kFailedRunMargin);
}

TEST(FalsifierTest, TheWorstCaseReplaysBitForBitOnOneAndTwoThreadsAndFromItsFile) {
  const ProblemSpec spec = Fig4(nullptr);
  const RobustnessSetup setup = MakeRobustnessSetup(spec);
  FalsifyOptions o;
  o.budget = 60;
  o.compare_random = false;
  const FalsifyResult one = Falsify(spec, setup, o);
  ThreadPool pool(2);
  o.pool = &pool;
  const FalsifyResult two = Falsify(spec, setup, o);
  ASSERT_EQ(one.margins, two.margins);
  EXPECT_EQ(one.worst.x, two.worst.x);
  // Its trajectory, run again from the scenario as written and read back.
  const std::string path = testing::TempDir() + "/falsifier_test_worst.json";
  WriteFileAtomically(path, JsonText(nlohmann::json{{"scenario", ToJson(one.worst.scenario)}}, 2));
  const Realisation back = ReadScenarioFile(path, spec.dof);
  const RunMargin again = MarginUnder(spec, ToSample(back), false);
  EXPECT_EQ(again.value, one.worst.margin.value);
  EXPECT_EQ(one.worst_run.joints[0].final_abs_q_error,
            SimulateSample(spec, ToSample(back), false).joints[0].final_abs_q_error);
  std::filesystem::remove(path);
}

TEST(FalsifierTest, AScenarioFileWithAWrongFieldIsRefusedByName) {
  const std::string path = testing::TempDir() + "/falsifier_test_bad.json";
  WriteFileAtomically(path, R"({"scenario": {"link_factors": [1, -1], "q0_offset": [0, 0],
                                  "qdot0_offset": [0, 0]}})");
  try {
    ReadScenarioFile(path, 2);
    ADD_FAILURE() << "accepted a negative link factor";
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("link_factors"), std::string::npos) << e.what();
  }
  WriteFileAtomically(path, R"({"scenario": {"link_factors": [1], "q0_offset": [0, 0],
                                  "qdot0_offset": [0, 0]}})");
  EXPECT_THROW(ReadScenarioFile(path, 2), SpecError);
  std::filesystem::remove(path);
}

// A weakness planted in a corner: the |q̃| spec of joint `j` is set just below
// the largest final error over the 16 corners of link factors ±10 % and a
// constant disturbance ±bound (no noise), so only runs near that corner
// violate it. Random sampling of the same budget misses it; the search finds it.
TEST(FalsifierTest, FindsAWeaknessPlantedInACornerThatRandomSamplingMisses) {
  ProblemSpec spec =
      Fig4({{"link_scale_percent", 10},
            {"disturbance", {{"families", {"constant"}}, {"amplitude_fraction", {0.0, 1.0}}}}});
  spec.simulation.noise_sigma_q = spec.simulation.noise_sigma_qdot = Vec();
  spec.qdot_error = Vec::Constant(2, 1.0);
  const RobustnessSetup setup = MakeRobustnessSetup(spec);
  double corner = 0.0;
  int worst_joint = 0;
  for (int k = 0; k < 16; ++k) {
    Realisation r;
    r.link_factors = Vec(2);
    r.link_factors << (k & 1 ? 1.1 : 0.9), (k & 2 ? 1.1 : 0.9);
    r.q0_offset = r.qdot0_offset = Vec::Zero(2);
    r.step_times = {{}, {}};
    r.step_values = {{k & 4 ? 3.0 : -3.0}, {k & 8 ? 3.0 : -3.0}};
    const SpecSimulation run = SimulateSample(spec, ToSample(r), false);
    for (int j = 0; j < 2; ++j) {
      if (run.joints[j].final_abs_q_error > corner) {
        corner = run.joints[j].final_abs_q_error;
        worst_joint = j;
      }
    }
  }
  spec.q_error(worst_joint) = 0.98 * corner;
  spec.q_error(1 - worst_joint) = 1.0;
  FalsifyOptions o;
  o.budget = 300;
  o.segments = 1;  // a constant per joint: the box of the corner
  const FalsifyResult r = Falsify(spec, setup, o);
  ASSERT_TRUE(r.random);
  RecordProperty("search_margin", std::to_string(r.worst.margin.value));
  RecordProperty("random_margin", std::to_string(r.random->worst_margin.value));
  EXPECT_GE(r.random->worst_margin.value, 0.0) << "random sampling found the corner too";
  EXPECT_LT(r.worst.margin.value, 0.0);
  EXPECT_EQ(r.worst.margin.joint, worst_joint);
}

// The worst |q̃| / certified bound over the worst case each search family
// finds on `spec`, from `from` on; every value must stay <= 1.
double WorstOverCertified(const ProblemSpec& spec, double from, int budget,
                          const std::vector<FalsifyFamily>& families) {
  const SpecCertificate c = CertifySampled(spec, Analyze(spec), spec.simulation);
  EXPECT_TRUE(c.certified()) << c.reason;
  if (!c.certified()) return HUGE_VAL;
  double worst = 0.0;
  for (FalsifyFamily family : families) {
    FalsifyOptions o;
    o.budget = budget;
    o.family = family;
    o.segments = 24;
    o.compare_random = false;
    const FalsifyResult r = Falsify(spec, MakeRobustnessSetup(spec), o);
    for (const StepRecord& s : r.worst_run.trajectory) {
      if (s.t < from) continue;
      for (int j = 0; j < spec.dof; ++j) {
        EXPECT_LE(std::abs(s.e(j)), c.joints[j].q_error) << ToString(family) << " t " << s.t;
        EXPECT_LE(std::abs(s.edot(j)), c.joints[j].qdot_error) << ToString(family) << " t " << s.t;
        worst = std::max(worst, std::abs(s.e(j)) / c.joints[j].q_error);
      }
    }
  }
  return worst;
}

// The certified bound of the sampled law holds for every disturbance within
// d̄: the worst cases the searches find (the plant as the model, or as the
// spec's model error, so that d̄ covers the whole lumped disturbance) stay
// inside it once entered.
TEST(FalsifierTest, TheWorstCaseFoundStaysInsideTheCertifiedBound) {
  const std::vector<FalsifyFamily> both = {FalsifyFamily::kPiecewiseConstant,
                                           FalsifyFamily::kBangBang};
  // Entered by 1.5 s in every run of the certificate's own test.
  const double fig4 = WorstOverCertified(Fig4({{"link_scale_percent", 0}}), 3.0, 48, both);
  RecordProperty("fig4_worst_over_certified", std::to_string(fig4));
  EXPECT_GT(fig4, 0.3);  // measured 0.63: the searches come close
  // The committed arms with a certificate (puma560_tune is the track's arm
  // and law; the other 1 kHz specs of the paper's task are this one's plant,
  // law and gains; the Panda track with the gains of its certified
  // deployment, at the track's own gains it has none), on shorter searches:
  // both tracks settle by 1 s (the Panda's by 0.3 s).
  ProblemSpec puma = LoadProblemSpec("problems/puma560_track.json");
  puma.robustness = {{"link_scale_percent", 0}, {"initial_state", {{"q", 0.0}}}};
  puma.simulation.horizon = 2.0;
  RecordProperty("puma560_track_worst_over_certified",
                 std::to_string(WorstOverCertified(puma, 1.0, 8, {FalsifyFamily::kBangBang})));
  ProblemSpec panda = WithGains(LoadProblemSpec("problems/panda_track.json"),
                                ReadGainsFile("reports/panda/panda_deploy.gains.json", 7).gains);
  panda.robustness = puma.robustness;
  panda.simulation.horizon = 1.5;
  RecordProperty("panda_track_worst_over_certified",
                 std::to_string(WorstOverCertified(panda, 1.0, 6, {FalsifyFamily::kBangBang})));
}

}  // namespace
}  // namespace tsm
