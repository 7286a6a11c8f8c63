// The committed results follow from the code: each is derived again, as
// cheaply as the property checked allows, from the inputs and the command
// its folder's README gives. CommittedResultsTest runs in every build;
// CommittedResultsReleaseTest, which tunes and searches again, in Release
// builds only (tests/repro/CMakeLists.txt).
// - Seed sweeps (reports/tuner/sweeps/*.tsv): one row of each tuned again,
//   its objective equal at the 6 digits the file holds, the whole answer
//   equal to every committed gains file of the same command (the paper
//   task's seed 1 is reports/yu2005_tune/yu2005_fig4_tune.gains.json).
// - Gains files (every *.gains.json under reports/ and problems/, each
//   listed with its command): the tuning section they record is the spec's
//   with the command's overrides, and their gains simulated again on every
//   scenario give the recorded objective and verification, at the spec's
//   step (at half of it too in Release builds). A best known value is a
//   record of a search: its objective and that it meets every spec must
//   hold, not the search that found it.
// - Reports: the falsifiers' worst cases replayed, and the paper task's
//   search run again in full (1,000 runs) with the first 100 of its random
//   samples; the knee of the paper's Pareto front and the two rates each
//   rate sweep of reports/yu2005_tune ends between simulated again; the
//   Panda's and the PUMA 560's robustness studies configured as their
//   summaries record, each variant's worst sample replayed. reports/yu2005
//   and reports/yu2005_robust have their own tests (report_paper_report_test,
//   report_committed_robust_report_test).
// Numbers are compared to 1e-9 relative: the runs are deterministic whatever
// the thread count, so only a change of the code moves them. A failure names
// the file and the field: regenerate the file with its README's command.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/temp_dir.h"
#include "tsm/common/format.h"
#include "tsm/common/thread_pool.h"
#include "tsm/io/joint_metrics_json.h"
#include "tsm/io/scenario_json.h"
#include "tsm/report/falsify_report.h"
#include "tsm/report/simulation_report.h"
#include "tsm/report/tuning_report.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/spec/robustness_spec.h"
#include "tsm/spec/tuning_spec.h"
#include "tsm/study/falsifier.h"
#include "tsm/study/rate_sweep.h"
#include "tsm/study/robust_replay.h"
#include "tsm/study/robust_study.h"
#include "tsm/study/study_config.h"
#include "tsm/tune/tuner.h"

namespace tsm {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Threads for the scenarios of a candidate: any count gives the same
// numbers (README, "Tuning").
constexpr int kThreads = 2;
// Numbers simulated again against recorded ones: room for another compiler's
// rounding, not for a changed result.
constexpr double kRelTol = 1e-9;

json ReadJson(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path << " (run from the project root)";
  return json::parse(in);
}

// Up to 8 places where `now` and `committed` differ: numbers by more than
// kRelTol (relative), anything else at all.
void Differences(const json& now, const json& committed, const std::string& where,
                 std::vector<std::string>& out) {
  if (out.size() >= 8) return;
  if (now.is_number() && committed.is_number()) {
    const double a = now.get<double>(), b = committed.get<double>();
    if (!(std::fabs(a - b) <= kRelTol * std::max(std::fabs(a), std::fabs(b)))) {
      out.push_back(where + ": " + now.dump() + " now, " + committed.dump() + " committed");
    }
  } else if (now.is_object() && committed.is_object()) {
    for (const auto& [key, value] : committed.items()) {
      if (!now.contains(key)) {
        out.push_back(where + "/" + key + ": committed, not there now");
      } else {
        Differences(now[key], value, where + "/" + key, out);
      }
    }
    for (const auto& [key, value] : now.items()) {
      if (!committed.contains(key)) out.push_back(where + "/" + key + ": now, not committed");
    }
  } else if (now.is_array() && committed.is_array() && now.size() == committed.size()) {
    for (size_t i = 0; i < now.size(); ++i)
      Differences(now[i], committed[i], where + "[" + std::to_string(i) + "]", out);
  } else if (now != committed) {
    out.push_back(where + ": " + now.dump().substr(0, 160) + " now, " +
                  committed.dump().substr(0, 160) + " committed");
  }
}

// Every difference between `now` and `committed`, one per line.
std::string DiffText(const json& now, const json& committed, const std::string& where) {
  std::vector<std::string> d;
  Differences(now, committed, where, d);
  std::string out;
  for (const std::string& line : d) out += "\n  " + line;
  return out;
}

#define EXPECT_JSON_NEAR(now, committed, where)                \
  do {                                                         \
    const std::string diff = DiffText(now, committed, where);  \
    EXPECT_TRUE(diff.empty()) << "no longer follows:" << diff; \
  } while (false)

// ---------------------------------------------------------------------------
// Gains files

// A committed gains file and its command: `tsm-tune SPEC [--seed S]
// [--tuning KEY=VALUE]...` (the README of its folder).
struct CommittedGains {
  std::string path;
  std::string spec;
  std::map<std::string, json> overrides;  ///< --tuning KEY=VALUE
  std::optional<std::uint64_t> seed;      ///< --seed
  /// The record of a search (a best known value) rather than the answer of
  /// the spec's current configuration: its gains and verification must
  /// still re-simulate, its tuning section need not be the spec's now.
  bool record_only = false;
};

const std::vector<CommittedGains>& CommittedGainsFiles() {
  static const std::vector<CommittedGains> kFiles = {
      {"reports/panda/panda_deploy.gains.json", "problems/panda_deploy.json", {}, {}},
      {"reports/panda/panda_tune.gains.json", "problems/panda_tune.json", {}, {}},
      {"reports/puma560/puma560_tune.gains.json", "problems/puma560_tune.json", {}, {}},
      {"reports/puma560/puma560_tune_falsified.gains.json",
       "problems/puma560_tune.json",
       {{"falsify", {{"rounds", 5}, {"budget", 1000}}}},
       {}},
      {"reports/tuner/planar_2r_tune.best_known.gains.json",
       "problems/planar_2r_tune.json",
       {{"global_evaluations", 1200},
        {"local_evaluations", 400},
        {"polish_evaluations", 60},
        {"time_budget_s", 3000}},
       3,
       true},
      {"reports/tuner/planar_2r_tune.worst_seed.gains.json", "problems/planar_2r_tune.json", {}, 8},
      {"reports/tuner/yu2005_fig4_tune.best_known.gains.json",
       "problems/yu2005_fig4_tune.json",
       {},
       0,
       true},
      {"reports/tuner/yu2005_fig4_tune.worst_seed.gains.json",
       "problems/yu2005_fig4_tune.json",
       {},
       9},
      {"reports/yu2005_tune/yu2005_fig4_tune.gains.json", "problems/yu2005_fig4_tune.json", {}, {}},
      {"reports/yu2005_tune/yu2005_fig4_tune_1khz.gains.json",
       "problems/yu2005_fig4_tune_1khz.json",
       {},
       {}},
      {"reports/yu2005_tune/yu2005_fig4_tune_deploy.gains.json",
       "problems/yu2005_fig4_tune_deploy.json",
       {},
       {}},
  };
  return kFiles;
}

// The spec of `f` with its command's overrides and seed applied.
ProblemSpec CommandSpec(const CommittedGains& f) {
  ProblemSpec spec = LoadProblemSpec(f.spec);
  if (!spec.tuning) spec.tuning = json::object();
  for (const auto& [key, value] : f.overrides) (*spec.tuning)[key] = value;
  if (f.seed) (*spec.tuning)["seed"] = *f.seed;
  return spec;
}

// A scenario falsification added to a tuning (study/spec_tuning.cc,
// AsTuningScenario): the plant's links scaled, the case's disturbance at the
// spec's level, its initial state.
Scenario FalsifiedScenario(const ProblemSpec& spec, const json& round, const std::string& path) {
  const Realisation r = ScenarioFromJson({{"scenario", round.at("scenario")}}, path, spec.dof);
  const Sample sample = ToSample(r);
  return {round.at("scenario_added").get<std::string>(),
          spec.plant->WithScaledLinks(r.link_factors),
          Disturbance{spec.disturbance.disturbance.level, sample.signals}, spec.q0 + r.q0_offset,
          spec.qdot0 + r.qdot0_offset};
}

// The verification entries of `gains` on `setup`'s scenarios at `opt`, as
// the gains file writes them; `objective` gets the objective there.
json Verification(const TuningSetup& setup, const Gains& gains, const SimulationOptions& opt,
                  double* objective = nullptr) {
  const Evaluation e = setup.problem.Evaluate(gains, &opt);
  if (objective) *objective = e.objective;
  json out = json::array();
  for (const ScenarioOutcome& s : e.scenarios) out.push_back(ScenarioJson(s, opt.dt));
  return out;
}

// The entries of `verification` at `step`.
json AtStep(const json& verification, double step) {
  json out = json::array();
  for (const json& v : verification) {
    if (v.at("step").get<double>() == step) out.push_back(v);
  }
  return out;
}

// A committed gains file's gains, and its command's setup with the
// scenarios falsification added to it.
struct CommittedSetup {
  json committed;
  ProblemSpec spec;  ///< with the file's gains
  TuningSetup setup;
};

CommittedSetup SetupOf(const CommittedGains& f) {
  CommittedSetup c{ReadJson(f.path), CommandSpec(f), {}};
  c.setup = MakeTuningSetup(c.spec, kThreads);
  if (c.committed.contains("falsify")) {
    for (const json& round : c.committed.at("falsify")) {
      if (!round.at("scenario_added").is_null())
        c.setup.problem.scenarios.push_back(FalsifiedScenario(c.spec, round, f.path));
    }
  }
  ApplyGainsFile(f.path, c.spec);
  return c;
}

TEST(CommittedResultsTest, EveryCommittedGainsFileIsChecked) {
  std::set<std::string> found, listed;
  for (const char* root : {"reports", "problems"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      const std::string p = entry.path().generic_string();
      if (p.size() > 11 && p.compare(p.size() - 11, 11, ".gains.json") == 0) found.insert(p);
    }
  }
  for (const CommittedGains& f : CommittedGainsFiles()) listed.insert(f.path);
  EXPECT_EQ(found, listed) << "a committed gains file this test does not know (or lost): list "
                              "it in CommittedGainsFiles() with its command";
}

// The tuning section, and the objective and verification at the spec's step
// (the answer's; half of it in Release builds: GainsFilesAtHalfTheStep).
TEST(CommittedResultsTest, GainsFilesFollowFromTheirSpecAndCommand) {
  for (const CommittedGains& f : CommittedGainsFiles()) {
    SCOPED_TRACE(f.path);
    const CommittedSetup c = SetupOf(f);
    const json& tuning = c.committed.at("tuning");
    if (!f.record_only) {
      EXPECT_JSON_NEAR(c.setup.resolved, tuning, "/tuning");
      EXPECT_EQ(c.committed.at("spec"), c.spec.name);
    }
    for (const char* key : {"scenarios", "objective", "search_dt"})  // the problem it was on
      EXPECT_JSON_NEAR(c.setup.resolved.at(key), tuning.at(key), std::string("/tuning/") + key);
    const SimulationOptions& at = c.setup.options.verify;
    double objective = 0.0;
    const json verification = Verification(c.setup, *SpecGains(c.spec), at, &objective);
    EXPECT_NEAR(objective, c.committed.at("objective").at("value").get<double>(),
                kRelTol * objective);
    if (f.record_only) {
      // A best known value: it and its feasibility must hold; the search
      // that found it need not be the current code's.
      for (const json& v : verification) EXPECT_TRUE(v.at("meets_specs").get<bool>()) << v.dump();
    } else {
      EXPECT_JSON_NEAR(verification, AtStep(c.committed.at("verification"), at.dt),
                       "/verification (step " + FormatShort(at.dt) + " s)");
    }
  }
}

TEST(CommittedResultsReleaseTest, GainsFilesAtHalfTheStep) {
  for (const CommittedGains& f : CommittedGainsFiles()) {
    if (f.record_only) continue;
    SCOPED_TRACE(f.path);
    const CommittedSetup c = SetupOf(f);
    const SimulationOptions& at = c.setup.options.verify_fine;
    EXPECT_JSON_NEAR(Verification(c.setup, *SpecGains(c.spec), at),
                     AtStep(c.committed.at("verification"), at.dt),
                     "/verification (step " + FormatShort(at.dt) + " s)");
  }
}

// ---------------------------------------------------------------------------
// Seed sweeps

// seed → objective column of a sweep file (seed, objective, wall time).
std::map<std::uint64_t, std::string> SweepObjectives(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  std::map<std::uint64_t, std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::uint64_t seed;
    std::string objective;
    if (row >> seed >> objective) out[seed] = objective;
  }
  return out;
}

// Tunes `spec_path` at `seed` as `tsm-tune SPEC --seed S` does; checks the
// objective against the sweep's row and the whole answer against every
// committed gains file of that command.
void ExpectSweepRowRetunes(const std::string& sweep, const std::string& spec_path,
                           std::uint64_t seed) {
  SCOPED_TRACE(sweep + ", seed " + std::to_string(seed));
  const std::map<std::uint64_t, std::string> rows = SweepObjectives(sweep);
  ASSERT_TRUE(rows.count(seed)) << "no row for this seed";
  const ProblemSpec spec = LoadProblemSpec(spec_path);
  TuningSetup setup = MakeTuningSetup(spec, kThreads);
  SetSeed(seed, setup);
  const TuningResult r = Tune(setup.problem, setup.options);
  ASSERT_EQ(r.status, TuningStatus::kOk) << r.message;
  // tools/seed_sweep.sh records the summary's objective: 6 digits.
  EXPECT_EQ(FormatShort(r.verification.front().evaluation.objective), rows.at(seed));
  const Evaluation baseline = setup.problem.Evaluate(*setup.options.start, &setup.options.verify);
  const json now = GainsFileJson(spec, setup, r, baseline, {}, {});
  for (const CommittedGains& f : CommittedGainsFiles()) {
    if (f.spec != spec_path || f.record_only || !f.overrides.empty()) continue;
    const json committed = ReadJson(f.path);
    if (committed.at("seed") != seed) continue;
    SCOPED_TRACE(f.path);
    for (const char* key : {"gains", "objective", "optimiser", "verification", "margins_left",
                            "tuning", "bounds", "seed", "law"}) {
      EXPECT_JSON_NEAR(now.at(key), committed.at(key), std::string("/") + key);
    }
    json base = committed.at("baseline");
    base.erase("min_sample_rate_hz");  // the rate sweep's answer, not run here
    json base_now = now.at("baseline");
    base_now.erase("min_sample_rate_hz");
    EXPECT_JSON_NEAR(base_now, base, "/baseline");
  }
}

// Paper task, seed 1: the spec's own seed, so also the answer in
// reports/yu2005_tune/.
TEST(CommittedResultsReleaseTest, PaperSweepRowRetunes) {
  ExpectSweepRowRetunes("reports/tuner/sweeps/paper.default.tsv", "problems/yu2005_fig4_tune.json",
                        1);
}

// Planar task, seed 3: the seed whose answer the search step misjudged by 4 %
// before the selection at the spec's step (tuning.spec_step_selection).
// About 23 s: CTest runs it on its own (tests/repro/CMakeLists.txt).
TEST(CommittedResultsReleaseTest, PlanarSweepRowRetunes) {
  ExpectSweepRowRetunes("reports/tuner/sweeps/planar.default.tsv", "problems/planar_2r_tune.json",
                        3);
}

// ---------------------------------------------------------------------------
// Reports

// `tsm-tune falsify SPEC [--gains G] -o DIR`: the worst case replays.
TEST(CommittedResultsTest, FalsifiedWorstCasesReplay) {
  struct Falsified {
    std::string dir, spec, gains;
  };
  for (const Falsified& f :
       std::vector<Falsified>{{"reports/yu2005_falsify", "problems/yu2005_fig4_1khz.json", ""},
                              {"reports/puma560/falsify", "problems/puma560_tune.json",
                               "reports/puma560/puma560_tune.gains.json"},
                              {"reports/puma560/falsify_tuned", "problems/puma560_tune.json",
                               "reports/puma560/puma560_tune_falsified.gains.json"}}) {
    SCOPED_TRACE(f.dir);
    ProblemSpec spec = LoadProblemSpec(f.spec);
    if (!f.gains.empty()) ApplyGainsFile(f.gains, spec);
    const json falsify = ReadJson(f.dir + "/falsify.json");
    const json worst = ReadJson(f.dir + "/worst.json");
    EXPECT_EQ(falsify.at("spec"), spec.name);
    EXPECT_EQ(falsify.at("worst"), worst.at("margin"));
    SpecSimulation run;
    const RunMargin margin =
        MarginUnder(spec, ToSample(ScenarioFromJson(worst, f.dir, spec.dof)), false, &run);
    EXPECT_JSON_NEAR(ToJson(spec, run).at("joints"), falsify.at("worst_metrics"), "/worst_metrics");
    EXPECT_NEAR(margin.value, worst.at("margin").at("value").get<double>(),
                kRelTol * std::fabs(margin.value));
  }
}

// `tsm-tune falsify problems/yu2005_fig4_1khz.json --budget 1000
// --random-samples 10000 -o reports/yu2005_falsify`: the search again in full
// (its path depends on its budget; 1,000 runs of the 2-joint arm), and the
// random study's first 100 samples (each a function of the seed and its
// index alone).
TEST(CommittedResultsReleaseTest, PaperFalsificationReruns) {
  const ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4_1khz.json");
  const json committed = ReadJson("reports/yu2005_falsify/falsify.json");
  FalsifyOptions o;
  o.budget = committed.at("budget");
  o.seed = committed.at("seed");
  o.family = *ParseFalsifyFamily(committed.at("family"));
  o.segments = committed.at("segments");
  o.random_samples = 100;
  ThreadPool pool(kThreads);
  o.pool = &pool;
  const json now = FalsifyJson(spec, Falsify(spec, MakeRobustnessSetup(spec), o), o);
  for (const char* key :
       {"algorithm", "evaluations", "first_population", "restarts", "margins", "history",
        "violations", "worst", "worst_joint_margins", "worst_metrics"}) {
    EXPECT_JSON_NEAR(now.at(key), committed.at(key), std::string("/") + key);
  }
  const json& history = committed.at("random").at("history");
  EXPECT_JSON_NEAR(now.at("random").at("history"),
                   json(std::vector<json>(history.begin(), history.begin() + 100)),
                   "/random/history[0..99]");
}

// Max over joints of final |q̃|/spec and |q̃̇|/spec (study/robust_summary.h).
double SpecRatio(const json& variant, const json& specs) {
  double worst = 0.0;
  for (size_t j = 0; j < variant.at("joints").size(); ++j) {
    const json& m = variant["joints"][j];
    worst = std::max(
        {worst, m.at("final_abs_q_error").get<double>() / specs["q_error"][j].get<double>(),
         m.at("final_abs_qdot_error").get<double>() / specs["qdot_error"][j].get<double>()});
  }
  return worst;
}

// `tsm-tune robust problems/ARM_track.json --compare GAINS -o reports/ARM/robust`
// builds the study its summary records.
RobustStudy ArmStudy(const std::string& arm, const json& summary) {
  const std::string dir = "reports/" + arm;
  const ProblemSpec spec = LoadProblemSpec("problems/" + arm + "_track.json");
  RobustStudy study =
      MakeRobustStudy(ControllerChoices(spec, std::nullopt,
                                        {LoadGainsDocument(dir + "/" + arm + "_tune.gains.json")}),
                      MakeRobustnessSetup(spec));
  EXPECT_EQ(summary.at("config"), ToJson(study.config));
  return study;
}

// The study is the one the summary records, and each variant's worst sample
// replays (building the two studies certifies their sampled laws: 16 s under
// the sanitizers, hence Release builds only).
TEST(CommittedResultsReleaseTest, ArmRobustnessStudiesReplayTheirWorstSamples) {
  for (const char* arm : {"panda", "puma560"}) {
    SCOPED_TRACE(arm);
    const json summary = ReadJson(std::string("reports/") + arm + "/robust/summary.json");
    const RobustStudy study = ArmStudy(arm, summary);
    const test::TempDir tmp;
    const json& specs = summary["config"]["specs"];
    for (size_t v = 0; v < summary.at("variants").size(); ++v) {
      const json& worst = summary["variants"][v]["worst"][0];
      const ReplayOutput replay =
          ReplaySample(study, worst.at("index").get<std::uint64_t>(), tmp.path().string(), 0.01);
      const json record = json::parse(replay.record);
      EXPECT_EQ(record["variants"][v]["status"], worst["status"]);
      EXPECT_NEAR(SpecRatio(record["variants"][v], specs), worst["spec_ratio"].get<double>(),
                  kRelTol * worst["spec_ratio"].get<double>());
    }
  }
}

// `tsm-tune problems/yu2005_fig4_pareto.json -o reports/yu2005_pareto`: the
// knee's verification re-simulates, and its peak torque and chattering
// objectives are the worst of it at the spec's step.
TEST(CommittedResultsTest, ParetoKneeReevaluates) {
  const json front = ReadJson("reports/yu2005_pareto/front.json");
  ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4_pareto.json");
  const TuningSetup setup = MakeTuningSetup(spec, kThreads);
  EXPECT_JSON_NEAR(setup.resolved, front.at("tuning"), "/tuning");
  const json& knee = front.at("points").at(front.at("knee").get<size_t>());
  EXPECT_TRUE(knee.at("knee").get<bool>());
  GainsDocument doc{{{"law", front.at("law")}, {"gains", knee.at("gains")}}, "front.json knee"};
  ApplyGains(doc, spec);
  json verification = Verification(setup, *SpecGains(spec), setup.options.verify);
  for (const json& v : Verification(setup, *SpecGains(spec), setup.options.verify_fine))
    verification.push_back(v);
  EXPECT_JSON_NEAR(verification, knee.at("verification"), "/points/knee/verification");
  double peak = 0.0, chattering = 0.0;
  for (const json& v : knee.at("verification")) {
    if (v.at("step") != setup.options.verify.dt) continue;
    for (const json& x : v.at("peak_torque")) peak = std::max(peak, x.get<double>());
    for (const json& x : v.at("chattering_index"))
      chattering = std::max(chattering, x.get<double>());
  }
  EXPECT_NEAR(peak, knee["objectives"]["peak_torque"].get<double>(), kRelTol * peak);
  EXPECT_NEAR(chattering, knee["objectives"]["chattering"].get<double>(), kRelTol * chattering);
}

// `tsm-tune rates SPEC [--gains G] -o DIR`: the two rates the bisection ends
// between (the lowest passing, the highest failing below it) re-simulate to
// their recorded metrics and verdicts.
TEST(CommittedResultsTest, RateSweepAnswersReevaluate) {
  for (const char* dir :
       {"rates_paper", "rates_tuned", "rates_deploy_paper", "rates_deploy_tuned"}) {
    SCOPED_TRACE(dir);
    const json rates = ReadJson(std::string("reports/yu2005_tune/") + dir + "/rates.json");
    ProblemSpec spec = LoadProblemSpec("problems/" + rates.at("spec").get<std::string>() + ".json");
    const std::string gains_file = rates.at("gains");  // "spec": the spec's own controller
    if (gains_file != "spec") ApplyGainsFile(gains_file, spec);
    const Gains gains = *SpecGains(spec);
    EXPECT_JSON_NEAR(GainsJson(gains), rates.at("controller"), "/controller");
    const TuningSetup setup = MakeTuningSetup(spec, kThreads);
    const RateSweepBase base = MakeRateSweepBase(spec, setup.deployment);
    const double answer = rates.at("min_sample_rate_hz");
    const json* pass = nullptr;
    const json* fail = nullptr;
    for (const json& p : rates.at("rates")) {
      if (p.at("rate_hz").is_null()) continue;
      const double hz = p["rate_hz"];
      if (hz == answer) pass = &p;
      if (hz < answer && !p.at("meets_specs").get<bool>() &&
          (!fail || hz > (*fail)["rate_hz"].get<double>()))
        fail = &p;
    }
    ASSERT_TRUE(pass && fail) << "the answer and the rate below it are recorded";
    for (const json* p : {pass, fail}) {
      const SimulationOptions at = AtRate(base.sampled, (*p)["rate_hz"].get<double>());
      const Evaluation e = setup.problem.Evaluate(gains, &at);
      EXPECT_EQ(e.feasible, (*p)["meets_specs"].get<bool>());
      ASSERT_EQ(e.scenarios.size(), (*p)["scenarios"].size());
      for (size_t i = 0; i < e.scenarios.size(); ++i) {
        json joints = json::array();
        for (const JointMetrics& m : e.scenarios[i].joints) joints.push_back(ToJson(m));
        EXPECT_JSON_NEAR(joints, (*p)["scenarios"][i]["joints"],
                         "/rates/" + FormatShort((*p)["rate_hz"].get<double>()) + " Hz/" +
                             e.scenarios[i].scenario);
      }
    }
  }
}

}  // namespace
}  // namespace tsm
