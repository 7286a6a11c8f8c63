#include "tsm/tune/tuner.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "support/temp_dir.h"
#include "tsm/report/tuning_report.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/spec/tuning_spec.h"

namespace tsm {
namespace {

// The paper's design task over 3.5 s instead of 6 s: the spec asks both bands
// held from 3 s on, which a shorter horizon still checks (over its last
// 0.5 s), and no property of the search below depends on the horizon.
// The paper's design task over 3.5 s (continuous law), or its 1 kHz variant
// (the sampled law: a run costs a tenth as much).
ProblemSpec ShortTuneSpec(const char* file = "yu2005_fig4_tune.json") {
  nlohmann::json j = ReadJsonFile(std::string("problems/") + file);
  j["simulation"]["horizon"] = 3.5;
  return ParseProblemSpec(j, file);
}

// A small budget keeps this fast (and affordable under the sanitizers); the
// three-stage ISRES, COBYLA, Ceres pipeline (the spec itself uses CMA-ES).
TuningSetup SmallSetup(int threads, const ProblemSpec& spec = ShortTuneSpec()) {
  TuningSetup s = MakeTuningSetup(spec, threads);
  s.options.global_method = GlobalMethod::kIsres;
  s.options.early_stop = false;
  s.options.bound_coordinates = false;
  s.options.global_evaluations = 20;
  s.options.starts = 1;
  s.options.local_evaluations = 8;
  s.options.ceres_iterations = 1;
  s.options.polish_evaluations = 2;
  return s;
}

// SmallSetup(threads) of the 1 kHz task tuned, once per thread count for the
// whole suite (a search is deterministic:
// SameSeedGivesByteIdenticalGainsFileWithOneOrTwoThreads).
const ProblemSpec& SampledSpec() {
  static const ProblemSpec spec = ShortTuneSpec("yu2005_fig4_tune_1khz.json");
  return spec;
}
const TuningResult& SmallTuning(int threads) {
  static std::map<int, TuningResult> results;
  auto found = results.find(threads);
  if (found == results.end()) {
    const TuningSetup s = SmallSetup(threads, SampledSpec());
    found = results.emplace(threads, Tune(s.problem, s.options)).first;
  }
  return found->second;
}

TEST(TunerTest, PaperGainsEvaluateAsThePaperReports) {
  const TuningSetup s = SmallSetup(1);
  const Evaluation e = s.problem.Evaluate(*s.options.start, &s.options.verify);
  // The paper's gains meet eqs. (41)/(42) (Δ2 = 0.00032 <= 0.000444) and settle
  // by 2.61 s < 3 s; their peak torque is the first step's mean torque on
  // joint 1, within 0.1 % of τ(0) = 1894.5 N·m by hand from eq. (24)
  // (tests/sim/paper_fig4_test.cc).
  EXPECT_TRUE(e.analytic_ok);
  EXPECT_TRUE(e.feasible);
  EXPECT_LE(e.objective, 1894.5);
  EXPECT_NEAR(e.objective, 1894.5, 1.9);
}

TEST(TunerTest, SameSeedGivesByteIdenticalGainsFileWithOneOrTwoThreads) {
  const ProblemSpec& spec = SampledSpec();
  std::string files[2];
  for (int threads : {1, 2}) {
    const TuningSetup s = SmallSetup(threads, spec);
    const TuningResult& r = SmallTuning(threads);
    ASSERT_EQ(r.status, TuningStatus::kOk) << r.message;
    files[threads - 1] = GainsFileJson(spec, s, r, std::nullopt).dump(2);
  }
  EXPECT_EQ(files[0], files[1]);
}

// The new search options keep the thread-count independence: early stop
// (each scenario's cut depends only on its own run and the best before the
// candidate), CMA-ES, the bound coordinates and several starts. (The
// selection at the spec's step adds evaluations at the verification step,
// whose independence SameSeedGivesByteIdenticalGainsFileWithOneOrTwoThreads
// checks; here it would cost more than the search.)
TEST(TunerTest, EarlyStopCmaesAndBoundCoordinatesAreThreadCountIndependent) {
  const ProblemSpec spec = ShortTuneSpec("yu2005_fig4_tune_1khz.json");
  std::string files[2];
  for (int threads : {1, 2}) {
    TuningSetup s = SmallSetup(threads, spec);
    s.options.global_method = GlobalMethod::kCmaes;
    s.options.early_stop = true;
    s.options.bound_coordinates = true;
    s.options.global_evaluations = 40;
    s.options.starts = 2;
    const TuningResult r = Tune(s.problem, s.options);
    ASSERT_EQ(r.status, TuningStatus::kOk) << r.message;
    EXPECT_EQ(r.stages.front().algorithm, "CMA-ES");
    // Two starts of 20 global and 2 local candidates, then the local rest.
    ASSERT_GE(r.stages.size(), 5u);
    EXPECT_EQ(r.stages[0].evaluations, 20);
    EXPECT_EQ(r.stages[1].name, "nlopt-local");
    EXPECT_EQ(r.stages[2].name, "evolution");
    EXPECT_EQ(r.stages[2].evaluations, 20);
    files[threads - 1] = GainsFileJson(spec, s, r, std::nullopt).dump(2);
  }
  EXPECT_EQ(files[0], files[1]);
}

// tuning.spec_step_selection ranks the local search's end and the global
// stage's best at the spec's step: the search is the same, so the answer is
// never worse there than without it, and it is the best the selection saw.
TEST(TunerTest, SelectionAtTheSpecStepNeverAnswersWorseThere) {
  TuningSetup s = SmallSetup(2);
  s.options.ceres_iterations = 0;
  s.options.polish_evaluations = 0;  // its candidates would go first
  const TuningResult plain = Tune(s.problem, s.options);
  s.options.spec_step_selection = true;
  const TuningResult selected = Tune(s.problem, s.options);
  ASSERT_EQ(plain.status, TuningStatus::kOk) << plain.message;
  ASSERT_EQ(selected.status, TuningStatus::kOk) << selected.message;
  ASSERT_EQ(selected.stages.size(), plain.stages.size() + 1);
  for (size_t i = 0; i < plain.stages.size(); ++i) {
    EXPECT_EQ(selected.stages[i].name, plain.stages[i].name);
    EXPECT_EQ(selected.stages[i].objective, plain.stages[i].objective);  // the same search
  }
  const StageReport& selection = selected.stages.back();
  EXPECT_EQ(selection.name, "selection");
  // The local search's end and the global stage's best (at most 5).
  EXPECT_GE(selection.evaluations, 2);
  EXPECT_LE(selection.evaluations, 6);
  const double answer = selected.verification.front().evaluation.objective;
  EXPECT_EQ(answer, selection.objective);
  EXPECT_LE(answer, plain.verification.front().evaluation.objective);
  // Its spec-step runs are counted with the search's candidates.
  int counted = 0;
  for (const StageReport& st : selected.stages) counted += st.evaluations;
  EXPECT_EQ(selected.evaluations, counted);
  EXPECT_EQ(selected.evaluations, plain.evaluations + selection.evaluations);
}

TEST(TunerTest, AStopRequestEndsTheSearchAsInterrupted) {
  TuningSetup s = SmallSetup(1);
  std::atomic<bool> stop{false};
  std::vector<int> seen;
  s.options.stop = &stop;
  s.options.progress = [&](int done, int total) {
    seen.push_back(done);
    EXPECT_LE(done, total);
    if (done == 5) stop.store(true);  // as Ctrl-C would, mid-search
  };
  const TuningResult r = Tune(s.problem, s.options);
  EXPECT_EQ(r.status, TuningStatus::kInterrupted);
  EXPECT_EQ(ToString(r.status), "interrupted");
  EXPECT_EQ(r.evaluations, 5);
  EXPECT_FALSE(r.gains.has_value());
  ASSERT_EQ(seen.size(), 5u);
  EXPECT_EQ(seen.back(), 5);
}

TEST(TunerTest, TunedGainsMeetEverySpecAtAFinerStep) {
  const TuningSetup s = SmallSetup(2, SampledSpec());
  const TuningResult& r = SmallTuning(2);
  ASSERT_EQ(r.status, TuningStatus::kOk) << r.message;
  SimulationOptions finer = s.options.verify;
  finer.dt /= 4.0;
  const Evaluation e = s.problem.Evaluate(*r.gains, &finer);
  EXPECT_TRUE(e.feasible);
  for (const ScenarioOutcome& sc : e.scenarios) EXPECT_TRUE(sc.meets_specs) << sc.scenario;
  const Evaluation paper = s.problem.Evaluate(*s.options.start, &finer);
  EXPECT_LT(e.objective, paper.objective);  // the full budget's margin: gains_file_test.cc
  ASSERT_EQ(r.stages.size(), 4u);
  EXPECT_EQ(r.stages[0].name, "nlopt-global");
  EXPECT_EQ(r.stages[1].name, "nlopt-local");
  EXPECT_EQ(r.stages[2].name, "ceres");
  EXPECT_EQ(r.stages[3].name, "polish");
  EXPECT_EQ(r.stages[3].evaluations, 2);
  // Every candidate is counted once: the search's cap and the polish's.
  int counted = 0;
  for (const StageReport& st : r.stages) counted += st.evaluations;
  EXPECT_EQ(r.evaluations, counted);
}

// Where the actuator saturates at the peak-torque limit, a run that
// saturates meets the limit exactly: the search must not hold it tighter
// (SearchProblem), or no saturating candidate is ever feasible. The paper's
// gains start at 1894.5 N·m (PaperGainsEvaluateAsThePaperReports).
TEST(TunerTest, APeakLimitAtTheActuatorLimitAcceptsSaturatedRuns) {
  TuningSetup s = SmallSetup(2);
  const Vec limit = Vec::Constant(2, 1500.0);
  s.problem.torque_limit = TorqueLimit(limit);
  s.problem.specs.peak_torque_limit = limit;
  s.options.global_evaluations = 1;  // the spec's own gains only
  s.options.local_evaluations = 0;
  s.options.ceres_iterations = 0;
  s.options.polish_evaluations = 0;
  const TuningResult r = Tune(s.problem, s.options);
  ASSERT_EQ(r.status, TuningStatus::kOk) << r.message;
  EXPECT_DOUBLE_EQ(r.best->objective, 1500.0);
}

TEST(TunerTest, InfeasibleTaskStopsBeforeAnySimulation) {
  const ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4_infeasible.json");
  const TuningSetup s = MakeTuningSetup(spec, 1);
  const TuningResult r = Tune(s.problem, s.options);
  EXPECT_EQ(r.status, TuningStatus::kAnalyticallyInfeasible);
  EXPECT_TRUE(r.stages.empty());
  EXPECT_EQ(r.evaluations, 0);
}

TEST(TunerTest, UnreachableDeadlineEndsWithNoFeasibleCandidate) {
  TuningSetup s = SmallSetup(2);
  s.problem.specs.settle_deadline = 0.05;  // q̃(0) = 3 rad cannot settle in 50 ms in this box
  s.options.global_evaluations = 15;
  const TuningResult r = Tune(s.problem, s.options);
  EXPECT_EQ(r.status, TuningStatus::kNoFeasibleCandidate);
  EXPECT_NE(r.message.find("no gains"), std::string::npos);
  EXPECT_FALSE(r.gains);
}

TEST(TunerTest, LawWithoutThePapersBoundsIsTunedBySimulationOnly) {
  // The paper's task under the double-power law: its descriptor's parameters
  // and boxes, no analytic feasibility step or constraints (eqs. 33-42 are
  // for (45)), and a gains file that reads back as the same law and gains.
  nlohmann::json j = ReadJsonFile("problems/yu2005_fig4_tune.json");
  j["simulation"]["horizon"] = 3.5;  // as ShortTuneSpec
  j["controller"]["law"] = "double_power_tsm";
  j["controller"]["alpha"] = 1.5;
  const ProblemSpec spec = ParseProblemSpec(j, "double_power_tune.json");
  TuningSetup s = MakeTuningSetup(spec, 2);
  s.options.global_evaluations = 20;
  s.options.starts = 1;
  s.options.local_evaluations = 8;
  s.options.ceres_iterations = 1;
  EXPECT_EQ(s.problem.law->name, "double_power_tsm");
  EXPECT_EQ(s.problem.NumConstraints(), 2 * 2);  // settle q, settle q̇ per joint
  for (const char* key : {"k1", "alpha", "k2", "rho", "beta", "gamma"}) {
    EXPECT_TRUE(s.resolved["box"].contains(key)) << key;
  }
  EXPECT_EQ(s.resolved["box"]["alpha"], nlohmann::json({1.1, 3.0}));  // the descriptor's box
  const TuningResult r = Tune(s.problem, s.options);
  ASSERT_EQ(r.status, TuningStatus::kOk) << r.message;
  EXPECT_TRUE(r.feasibility.shrunk.empty());
  EXPECT_EQ(r.gains->law, "double_power_tsm");
  EXPECT_EQ(r.verification.front().evaluation.constraint_names.front(), "settle_time_q[0]");

  const nlohmann::json file = GainsFileJson(spec, s, r, std::nullopt);
  EXPECT_EQ(file["law"], "double_power_tsm");
  EXPECT_FALSE(file.contains("bounds"));
  EXPECT_EQ(file["gains"].size(), 6u);
  test::TempDir dir;
  const std::string path = dir.Write("g.json", file.dump(2));
  ProblemSpec applied = LoadProblemSpec("problems/yu2005_fig4_tune.json");  // a continuous spec
  ApplyGainsFile(path, applied);
  EXPECT_EQ(applied.controller.law, "double_power_tsm");
  const Gains back = *SpecGains(applied);
  for (const char* key : {"k1", "alpha", "k2", "rho", "beta", "gamma"}) {
    EXPECT_EQ(back.Get(key), r.gains->Get(key)) << key;
  }
  EXPECT_EQ(applied.resolved["controller"]["law"], "double_power_tsm");
}

}  // namespace
}  // namespace tsm
