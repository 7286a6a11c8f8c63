#pragma once
// Multi-objective tuning: the tuning
// problem's constraints as they are, 2 to 4 objectives each maximised over
// scenarios and joints, searched by NSGA-II (tune/pareto_search.h) after the
// analytic feasibility check; every point of the final front is verified as
// the single answer is (the spec's step and half of it), and the verified
// points that stay non-dominated are the front.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tsm/tune/feasibility.h"
#include "tsm/tune/pareto_search.h"
#include "tsm/tune/tuner.h"
#include "tsm/tune/tuning_status.h"

namespace tsm {

/// The min_sample_rate of a design that no rate meets the specs at [Hz].
inline constexpr double kNoSampleRateHz = 1e7;

/// The q_error_bound of a sampled design without a certificate [rad]: above
/// any certified bound (the certificate's domain ends at |q̃| = 1000 rad),
/// finite so that NSGA-II ranks such designs by their other objectives.
inline constexpr double kUncertifiedQErrorBound = 1e6;

/// Computes the min_sample_rate objective of `gains` on `problem` (whose
/// scenarios it runs on the caller's thread); supplied by the caller, since
/// the rate search is a study (study/rate_sweep.h).
using RateObjective = std::function<double(const TuningProblem&, const Gains&)>;

/// What a metric's value is at `implementation`, for reports: "the certified
/// |q~| bound of the sampled law at 1000 Hz ...".
std::string Definition(Metric m, const SimulationOptions& implementation);
/// Why q_error_bound has no value for any gains of `law` at `implementation`
/// (a continuous law the paper's bounds do not cover; a sampled one whose
/// measurement the certificate cannot bound); empty when it has.
std::string QErrorBoundUnavailable(const LawDescriptor& law,
                                   const SimulationOptions& implementation, int dof);

/// How the certificate behind q_error_bound is computed
/// (tune/candidate_certificate.h): the defaults are `analyze`'s.
struct QErrorCertificate {
  int cells = 0;                ///< per axis; 0: the certificate's default (256 at 1 kHz)
  bool refine_coupling = true;  ///< CertificateOptions::refine_coupling
};

struct ParetoTuningOptions {
  /// 2 to 4 metrics with an objective name (sim/metric_table.h)
  std::vector<Metric> objectives;
  int population = 64;
  int generations = 50;
  /// Required when `objectives` holds Metric::kMinSampleRate.
  RateObjective min_sample_rate;
  /// The certified q_error_bound during the search: a coarser grid and the
  /// first round of the coupling that holds are as sound, 8.6x cheaper and
  /// looser (1.9x on average over 60 random designs of the paper's task at
  /// 1 kHz, up to 8.8x where the coarse grid needs 4-sample steps); the
  /// verified front is measured with the defaults.
  QErrorCertificate search_certificate{96, false};
};

/// The objectives of one evaluation `e` of `gains` on `problem` at
/// `implementation` (the options `e` simulated), each the worst over
/// scenarios and joints; q_error_bound's certificate computed as `certificate` says.
std::vector<double> ObjectiveValuesOf(const TuningProblem& problem, const Gains& gains,
                                      const Evaluation& e, const ParetoTuningOptions& pareto,
                                      const SimulationOptions& implementation,
                                      const QErrorCertificate& certificate = {});

/// A verified point of the front.
struct FrontPoint {
  Gains gains;
  std::vector<double> objectives;          ///< at the spec's step
  std::vector<Verification> verification;  ///< at the spec's step and half of it
};

struct ParetoTuningResult {
  TuningStatus status = TuningStatus::kNoFeasibleCandidate;
  std::string message;
  FeasibilityReport feasibility;
  std::vector<FrontPoint> front;  ///< verified and non-dominated, sorted by the first objective
  int found = 0;                  ///< points of the search's front
  int failed_verification = 0;    ///< of those, failing a verification step
  int dominated_after_verification = 0;
  int evaluations = 0;  ///< simulated candidates of the search
  int generations = 0;
};

/// `o` gives the box, shared gains, seed, start point (the spec's gains, put
/// in the first population), verification steps, stop flag and progress.
ParetoTuningResult TunePareto(const TuningProblem& problem, const TuningOptions& o,
                              const ParetoTuningOptions& pareto);

}  // namespace tsm
