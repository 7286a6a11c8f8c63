#pragma once
// How fast the controller must run (`tsm-tune rates`): the law sampled at a
// list of rates, and continuously, on the tuning scenarios, each checked as
// the tuner's verification checks a candidate (every constraint of
// TuningProblem::Evaluate), and the lowest rate at which every spec holds on
// every scenario found by bisection between the lowest passing rate of the
// list and the one below it. A spec may fail again at higher rates (a
// chattering budget, under encoder quantisation): that is noted, not hidden.
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tsm/common/run_control.h"
#include "tsm/design/analysis.h"
#include "tsm/design/arm_certificate.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/tune/pareto_tuner.h"
#include "tsm/tune/tuning_problem.h"

namespace tsm {

/// One implementation of the law: continuous, or sampled at rate_hz.
struct RatePoint {
  std::optional<double> rate_hz;  ///< empty: the continuous law
  Evaluation evaluation;
  std::vector<std::string> violated;  ///< the constraints not met (their names)
  /// The certified bound of the sampled law at this rate
  /// (design/arm_certificate.h); none for the continuous law.
  std::optional<ArmCertificate> certificate;
  bool meets_specs() const { return evaluation.feasible; }
};

struct RateSweepOptions : RunControl {  ///< stop: at the next rate; progress: (rates, planned)
  std::vector<double> rates_hz;         ///< empty: DefaultRates()
  /// The bisection ends when the passing rate is within this fraction above
  /// the failing one.
  double tolerance = 0.02;
  /// When the lowest rate of the list passes, the search halves it until it
  /// fails or falls below this [Hz].
  double lowest_hz = 1.0;
  /// Certify the sampled law at each rate (RatePoint::certificate) and find
  /// the lowest certified rate.
  bool certify = true;
};

/// An empirical fit, per joint, of how far the final |s| of the sampled law
/// lies above the continuous law's: |s|_T − |s|_c ≈ c·T^p over the rates
/// where the excess is at least 10 % of |s|_c. An estimate from the runs,
/// not a bound.
struct SFit {
  double c = 0.0, p = 0.0;
  int rates_used = 0;  ///< 0: too few rates with an excess to fit
};

struct RateSweep {
  RatePoint continuous;
  std::vector<RatePoint> rates;      ///< the list, ascending
  std::vector<RatePoint> bisection;  ///< the rates the search added, in the order tried
  /// The lowest rate found at which every spec holds (within `tolerance` of
  /// the highest failing one); empty when there is none, `reason` says why.
  std::optional<double> min_sample_rate_hz;
  std::string reason;  ///< why min_sample_rate_hz is what it is
  /// The lowest rate whose certified bound meets the specs (the list's
  /// rates and a bisection on the certificate alone); empty when none.
  std::optional<double> min_certified_rate_hz;
  std::string certified_reason;    ///< why min_certified_rate_hz is what it is
  std::vector<SFit> s_fit;         ///< per joint, over the list and the bisection
  std::vector<std::string> notes;  ///< e.g. a passing rate below a failing one
  bool interrupted = false;
};

/// 100 Hz to 10 kHz, five rates per decade (100, 158, 251, ...), rounded to
/// the hertz.
std::vector<double> DefaultRates();

/// The two implementations a sweep compares, from a spec: `continuous`, the
/// spec's simulation with the continuous law (no controller effects);
/// `sampled`, the implementation whose rate the sweep changes: the tuning
/// deployment when the spec has one, else the spec's own simulation when
/// sampled, else the continuous one sampled with an ideal controller.
struct RateSweepBase {
  SimulationOptions continuous, sampled;
};
RateSweepBase MakeRateSweepBase(const ProblemSpec& spec,
                                const std::optional<SimulationOptions>& deployment);

/// `base.sampled` at `rate_hz`: the sample rate replaced, the step kept
/// (each period integrated in ⌈T/dt⌉ substeps).
SimulationOptions AtRate(const SimulationOptions& sampled, double rate_hz);

/// Runs the sweep of `gains` on `problem`'s scenarios. Throws
/// InvalidArgument for a rate that is not finite and positive.
RateSweep SweepRates(const TuningProblem& problem, const Gains& gains, const RateSweepBase& base,
                     const RateSweepOptions& options);

/// The min_sample_rate objective of the Pareto search (tune/pareto_tuner.h):
/// the answer of a sweep of `gains` over 100 Hz and 10 kHz alone, with the
/// bisection between them; kNoSampleRateHz when there is none.
double LowestSampleRate(const TuningProblem& problem, const Gains& gains,
                        const RateSweepBase& base);

}  // namespace tsm
