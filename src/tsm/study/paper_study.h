#pragma once
// Every run behind the reproduction report of the paper's Section 5
// (report/paper_report.h formats it into reports/yu2005/): the analytic
// design of the Fig. 4 task, Fig. 4 and a γ sweep, and the chattering and
// finite-time runs of Figs. 1–3 plus the law added through the registry.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tsm/design/analysis.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/study/spec_simulation.h"

namespace tsm {

// The numbers the paper reports (Section 5 text and eq. 47).
inline constexpr double kPaperDelta1 = 0.2, kPaperDelta2 = 0.00032;
inline constexpr double kPaperDeltaRequired = 0.00044, kPaperGammaMax = 1.48;
inline constexpr double kPaperSettleQ = 2.56, kPaperSettleQdot = 2.6, kPaperReachDelta = 0.385;

/// Key of the law added through the registry (problems/yu2005_double_power.json)
/// beside the paper's figures 1–4.
inline constexpr int kAddedLaw = 5;

/// The γ of the sweep over Fig. 4 (around γ_max = 1.4771 of eq. 41).
inline constexpr std::array<double, 8> kSweepGammas = {1.30, 1.40,   1.45, 1.46,
                                                       1.47, 1.4771, 1.48, 1.49};
/// The |s| bands of the finite-time vs asymptotic comparison.
inline constexpr std::array<double, 3> kDecayBands = {1e-2, 1e-4, 1e-6};

/// Fig. 4 rerun with γ on both joints.
struct GammaRun {
  double gamma = 0.0;
  std::vector<JointMetrics> joints;
  /// Mean relative |deviation| of the four settle times from 2.56 s / 2.6 s;
  /// empty unless all four are held.
  std::optional<double> mean_deviation;
};

/// One law of Figs. 1–3 (or the added law), no disturbance.
struct LawRuns {
  int key = 0;  ///< figure number 1..3, or kAddedLaw
  std::string law;
  SpecSimulation continuous;    ///< the spec's own options, recorded
  SpecSimulation rk4_1e4;       ///< continuous, RK4 dt = 1e-4
  SpecSimulation rk4_5e5;       ///< continuous, RK4 dt = 5e-5 (does chattering converge?)
  SpecSimulation sampled_1khz;  ///< sampled at 1 kHz, RK4 dt = 1e-3, recorded
  /// Joint 1: the instant after which |s| stays below each of kDecayBands
  /// (RK4, dt = 1e-5).
  std::array<std::optional<double>, kDecayBands.size()> decay_reach;
};

struct PaperStudy {
  Analysis fig4_analysis;            ///< the analytic design of Fig. 4 (eqs. 33–42, 10)
  double fig4_dt = 0.0;              ///< Fig. 4's integration step [s]
  SpecSimulation fig4;               ///< continuous, recorded
  SpecSimulation fig4_1khz;          ///< sampled at 1 kHz
  std::vector<GammaRun> gammas;      ///< one per kSweepGammas
  std::optional<size_t> best_gamma;  ///< index in gammas: least deviation with γ ≤ 1.48
  std::vector<LawRuns> laws;         ///< by key: Figs. 1, 2, 3, then kAddedLaw

  /// The runs of figure `key` (1..3 or kAddedLaw); throws std::out_of_range.
  const LawRuns& law(int key) const;
};

/// problems_dir/yu2005_fig{1,2,3,4}.json by figure number and
/// problems_dir/yu2005_double_power.json under kAddedLaw. Throws SpecError.
std::map<int, ProblemSpec> LoadPaperProblems(const std::string& problems_dir);

/// Runs everything the report shows on the specs of LoadPaperProblems.
PaperStudy RunPaperStudy(const std::map<int, ProblemSpec>& figs);

}  // namespace tsm
