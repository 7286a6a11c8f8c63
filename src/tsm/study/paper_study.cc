#include "tsm/study/paper_study.h"

#include <cmath>
#include <stdexcept>

#include "tsm/sim/metrics.h"
#include "tsm/spec/design_spec.h"

namespace tsm {
namespace {

SimulationOptions Sampled1kHz(const ProblemSpec& spec) {
  SimulationOptions o = spec.simulation;
  o.implementation = Implementation::kSampled;
  o.sample_rate_hz = 1000.0;
  o.method = IntegratorMethod::kRk4;
  o.dt = 1e-3;
  return o;
}

SimulationOptions FixedStep(const ProblemSpec& spec, double dt) {
  SimulationOptions o = spec.simulation;
  o.method = IntegratorMethod::kRk4;
  o.dt = dt;
  return o;
}

SpecSimulation Run(const ProblemSpec& spec, const SimulationOptions& options, bool record) {
  return SimulateSpec(spec, "", record, &options);
}

// The paper's settle times (Fig. 4 text) against the run's, both joints.
std::optional<double> MeanSettleDeviation(const std::vector<JointMetrics>& joints) {
  double sum = 0.0;
  size_t count = 0;
  for (const JointMetrics& m : joints) {
    if (m.settle_time_q)
      sum += std::fabs(*m.settle_time_q - kPaperSettleQ) / kPaperSettleQ, ++count;
    if (m.settle_time_qdot) {
      sum += std::fabs(*m.settle_time_qdot - kPaperSettleQdot) / kPaperSettleQdot, ++count;
    }
  }
  if (count != 2 * joints.size()) return std::nullopt;
  return sum / static_cast<double>(count);
}

GammaRun RunWithGamma(const ProblemSpec& fig4, double gamma) {
  ProblemSpec s = fig4;
  s.controller.gamma = Vec::Constant(s.dof, gamma);
  GammaRun run;
  run.gamma = gamma;
  run.joints = SimulateSpec(s, "", false).joints;
  run.mean_deviation = MeanSettleDeviation(run.joints);
  return run;
}

// The first least deviation among the γ the paper allows (γ ≤ 1.48, eq. 41).
std::optional<size_t> BestGamma(const std::vector<GammaRun>& runs) {
  std::optional<size_t> best;
  for (size_t i = 0; i < runs.size(); ++i) {
    const std::optional<double>& d = runs[i].mean_deviation;
    if (runs[i].gamma > kPaperGammaMax || !d) continue;
    if (!best || *d < *runs[*best].mean_deviation) best = i;
  }
  return best;
}

// Joint 1's |s| against every band of kDecayBands at once: one run serves them all.
class DecayBands final : public Observer {
 public:
  DecayBands() {
    for (size_t b = 0; b < kDecayBands.size(); ++b) holds_[b] = BandHold(kDecayBands[b]);
  }
  void Observe(const StepRecord& r) override {
    for (BandHold& h : holds_) h.Observe(r.t, r.s(0));
  }
  const std::array<BandHold, kDecayBands.size()>& holds() const { return holds_; }

 private:
  std::array<BandHold, kDecayBands.size()> holds_;
};

// Joint 1's |s| reach time for each band, at a step fine enough to show the
// integrator's floor well below the bands (as the metrics' reach time: only
// of a run that completed).
std::array<std::optional<double>, kDecayBands.size()> DecayReach(const ProblemSpec& spec) {
  DecayBands bands;
  const SimulationResult r =
      Simulate(MakeClosedLoop(spec, spec.controller.law), FixedStep(spec, 1e-5), {&bands});
  std::array<std::optional<double>, kDecayBands.size()> reach;
  if (!r.ok()) return reach;
  for (size_t b = 0; b < reach.size(); ++b) reach[b] = bands.holds()[b].settle_time();
  return reach;
}

LawRuns RunLaw(int key, const ProblemSpec& spec) {
  LawRuns runs;
  runs.key = key;
  runs.law = spec.controller.law;
  runs.continuous = SimulateSpec(spec, "", true);
  runs.rk4_1e4 = Run(spec, FixedStep(spec, 1e-4), false);
  runs.rk4_5e5 = Run(spec, FixedStep(spec, 5e-5), false);
  runs.sampled_1khz = Run(spec, Sampled1kHz(spec), true);
  runs.decay_reach = DecayReach(spec);
  return runs;
}

}  // namespace

const LawRuns& PaperStudy::law(int key) const {
  for (const LawRuns& l : laws) {
    if (l.key == key) return l;
  }
  throw std::out_of_range("no runs of figure " + std::to_string(key));
}

std::map<int, ProblemSpec> LoadPaperProblems(const std::string& problems_dir) {
  std::map<int, ProblemSpec> figs;
  for (int n = 1; n <= 4; ++n) {
    figs.emplace(n, LoadProblemSpec(problems_dir + "/yu2005_fig" + std::to_string(n) + ".json"));
  }
  figs.emplace(kAddedLaw, LoadProblemSpec(problems_dir + "/yu2005_double_power.json"));
  return figs;
}

PaperStudy RunPaperStudy(const std::map<int, ProblemSpec>& figs) {
  const ProblemSpec& fig4 = figs.at(4);
  PaperStudy study;
  study.fig4_analysis = Analyze(fig4);
  study.fig4_dt = fig4.simulation.dt;
  study.fig4 = SimulateSpec(fig4, "", true);
  study.fig4_1khz = Run(fig4, Sampled1kHz(fig4), false);
  for (double gamma : kSweepGammas) study.gammas.push_back(RunWithGamma(fig4, gamma));
  study.best_gamma = BestGamma(study.gammas);
  for (const auto& [key, spec] : figs) {
    if (key != 4) study.laws.push_back(RunLaw(key, spec));
  }
  return study;
}

}  // namespace tsm
