#include "tsm/study/rate_sweep.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tsm/common/error.h"
#include "tsm/common/format.h"
#include "tsm/tune/candidate_certificate.h"

namespace tsm {
namespace {

constexpr int kRatesPerDecade = 5;
constexpr double kFirstDefaultHz = 100.0, kLastDefaultHz = 10000.0;
// A run that did not finish has no final |s|.
constexpr double kNotFinished = std::numeric_limits<double>::infinity();
// The fit of the excess |s| uses the rates where it is at least this
// fraction of the continuous |s| (below, it is the integrator's noise).
constexpr double kFitExcess = 0.1;
// A reason names at most this many violated constraints.
constexpr size_t kReasonConstraints = 3;

// The inputs every point of a sweep shares.
struct SweepInputs {
  const TuningProblem& problem;
  const Gains& gains;
  bool certify = true;
};

RatePoint Run(const SweepInputs& in, const SimulationOptions& options,
              std::optional<double> rate_hz) {
  const TuningProblem& problem = in.problem;
  const Gains& gains = in.gains;
  RatePoint p;
  p.rate_hz = rate_hz;
  if (in.certify) p.certificate = CertifyCandidate(problem, gains, options);
  p.evaluation = problem.Evaluate(gains, &options);
  const Evaluation& e = p.evaluation;
  for (size_t i = 0; i < e.constraints.size(); ++i) {
    if (!(e.constraints[i] <= 0.0)) p.violated.push_back(e.constraint_names[i]);
  }
  return p;
}

std::string Hz(double rate) { return FormatShort(rate) + " Hz"; }

// The first failing constraints of a point, for a reason.
std::string Violations(const RatePoint& p) {
  std::string out;
  for (size_t i = 0; i < p.violated.size() && i < kReasonConstraints; ++i) {
    out += (i ? ", " : "") + p.violated[i];
  }
  if (p.violated.size() > kReasonConstraints) out += ", ...";
  return out.empty() ? "a run did not complete" : out;
}

// Bisection on the log of the rate between a failing and a passing rate.
class Bisection {
 public:
  Bisection(const SweepInputs& in, const RateSweepBase& base, const RateSweepOptions& options,
            RateSweep& out)
      : in_(in), base_(base), options_(options), out_(out) {}

  bool Stopped() const { return options_.Stopped(); }

  const RatePoint& Try(double rate) {
    out_.bisection.push_back(Run(in_, AtRate(base_.sampled, rate), rate));
    if (options_.progress) options_.progress(++done_, planned_);
    return out_.bisection.back();
  }

  // Narrows (fail, pass) until pass/fail − 1 <= tolerance.
  void Narrow(double& fail, double& pass) {
    while (pass / fail - 1.0 > options_.tolerance && !Stopped()) {
      const double mid = std::sqrt(fail * pass);
      (Try(mid).meets_specs() ? pass : fail) = mid;
    }
  }

  int done_ = 0, planned_ = 0;

 private:
  const SweepInputs& in_;
  const RateSweepBase& base_;
  const RateSweepOptions& options_;
  RateSweep& out_;
};

// Steps of a bisection from a bracket of ratio `ratio` down to `tolerance`.
int BisectionSteps(double ratio, double tolerance) {
  return std::max(0,
                  static_cast<int>(std::ceil(std::log2(std::log(ratio) / std::log1p(tolerance)))));
}

void FindMinimum(Bisection& search, const RateSweepOptions& o, RateSweep& out) {
  const std::vector<RatePoint>& rs = out.rates;
  if (!out.continuous.meets_specs()) {
    out.reason = "the design fails even in continuous time (" + Violations(out.continuous) +
                 "): no sample rate can meet the specs";
    return;
  }
  const auto first_pass =
      std::find_if(rs.begin(), rs.end(), [](const RatePoint& p) { return p.meets_specs(); });
  if (first_pass == rs.end()) {
    out.reason = "the specs fail at every rate swept, up to " + Hz(*rs.back().rate_hz) + " (" +
                 Violations(rs.back()) +
                 "), and hold in continuous time: a faster controller "
                 "may meet them (try --rates with higher rates)";
    return;
  }
  for (auto p = first_pass; p != rs.end(); ++p) {
    if (p->meets_specs()) continue;
    out.notes.push_back("the specs fail again at the higher " + Hz(*p->rate_hz) + " (" +
                        Violations(*p) + "): they do not hold at every rate above the minimum");
    break;
  }
  double fail = 0.0, pass = *first_pass->rate_hz;
  if (first_pass != rs.begin()) {
    fail = *std::prev(first_pass)->rate_hz;
  } else {  // the lowest rate passes: look lower until one fails
    for (double r = pass / 2.0; r >= o.lowest_hz && fail == 0.0 && !search.Stopped(); r /= 2.0) {
      (search.Try(r).meets_specs() ? pass : fail) = r;
    }
    if (fail == 0.0 && !search.Stopped()) {
      out.min_sample_rate_hz = pass;
      out.reason = "the specs hold at every rate tried down to " + Hz(pass);
      return;
    }
  }
  search.planned_ =
      std::max(search.planned_, search.done_ + BisectionSteps(pass / fail, o.tolerance));
  search.Narrow(fail, pass);
  out.min_sample_rate_hz = pass;
  out.reason = "the specs hold at " + Hz(pass) + " and fail at " + Hz(fail) + " (bisection to " +
               FormatValue(100.0 * o.tolerance) + " %)";
}

bool Certified(const TuningProblem& problem, const std::optional<ArmCertificate>& c) {
  return c && MeetsSpecs(*c, problem.specs);
}

// The lowest rate whose certificate meets the specs: the first of the list,
// then a bisection on the certificate alone down from it.
void FindMinimumCertified(const SweepInputs& in, const RateSweepBase& base,
                          const RateSweepOptions& o, RateSweep& out) {
  const std::vector<RatePoint>& rs = out.rates;
  const auto first = std::find_if(rs.begin(), rs.end(), [&](const RatePoint& p) {
    return Certified(in.problem, p.certificate);
  });
  if (first == rs.end()) {
    const std::optional<ArmCertificate>& last = rs.back().certificate;
    out.certified_reason = "the certified bound meets the specs at no rate swept, up to " +
                           Hz(*rs.back().rate_hz) +
                           (last ? " (" + Shortfall(*last, in.problem.specs) + ")" : "");
    return;
  }
  double pass = *first->rate_hz;
  if (first == rs.begin()) {
    out.min_certified_rate_hz = pass;
    out.certified_reason = "the certified bound meets the specs at every rate from " + Hz(pass);
    return;
  }
  double fail = *std::prev(first)->rate_hz;
  while (pass / fail - 1.0 > o.tolerance && !o.Stopped()) {
    const double mid = std::sqrt(fail * pass);
    const bool ok =
        Certified(in.problem, CertifyCandidate(in.problem, in.gains, AtRate(base.sampled, mid)));
    (ok ? pass : fail) = mid;
  }
  out.min_certified_rate_hz = pass;
  out.certified_reason = "the certified bound meets the specs at " + Hz(pass) + " and not at " +
                         Hz(fail) + " (bisection to " + FormatValue(100.0 * o.tolerance) + " %)";
}

// Worst final |s| of joint j over the scenarios of a point.
double FinalS(const RatePoint& p, int j) {
  double worst = 0.0;
  for (const ScenarioOutcome& s : p.evaluation.scenarios) {
    worst = std::max(worst, s.ok ? s.joints[j].final_abs_s : kNotFinished);
  }
  return worst;
}

// Least squares of log(excess) on log(T) over the points with a finite
// excess of at least kFitExcess of the continuous |s|.
SFit FitExcess(const RateSweep& out, int j) {
  const double sc = FinalS(out.continuous, j);
  std::vector<std::pair<double, double>> xy;
  for (const std::vector<RatePoint>* list : {&out.rates, &out.bisection}) {
    for (const RatePoint& p : *list) {
      const double excess = FinalS(p, j) - sc;
      if (std::isfinite(excess) && excess >= kFitExcess * sc && excess > 0.0) {
        xy.push_back({std::log(1.0 / *p.rate_hz), std::log(excess)});
      }
    }
  }
  SFit fit;
  if (xy.size() < 2) return fit;
  double mx = 0.0, my = 0.0;
  for (const auto& [x, y] : xy) {
    mx += x / xy.size();
    my += y / xy.size();
  }
  double sxx = 0.0, sxy = 0.0;
  for (const auto& [x, y] : xy) {
    sxx += (x - mx) * (x - mx);
    sxy += (x - mx) * (y - my);
  }
  if (!(sxx > 0.0)) return fit;
  fit.p = sxy / sxx;
  fit.c = std::exp(my - fit.p * mx);
  fit.rates_used = static_cast<int>(xy.size());
  return fit;
}

}  // namespace

std::vector<double> DefaultRates() {
  std::vector<double> rates;
  const int n =
      static_cast<int>(std::lround(kRatesPerDecade * std::log10(kLastDefaultHz / kFirstDefaultHz)));
  for (int k = 0; k <= n; ++k) {
    rates.push_back(std::round(kFirstDefaultHz * std::pow(10.0, double(k) / kRatesPerDecade)));
  }
  return rates;
}

RateSweepBase MakeRateSweepBase(const ProblemSpec& spec,
                                const std::optional<SimulationOptions>& deployment) {
  RateSweepBase b;
  b.continuous = spec.simulation;
  b.continuous.implementation = Implementation::kContinuous;
  b.continuous.hardware = ControllerHardwareOptions();
  b.continuous.noise_sigma_q.resize(0);
  b.continuous.noise_sigma_qdot.resize(0);
  b.sampled = deployment ? *deployment : spec.simulation;
  b.sampled.implementation = Implementation::kSampled;
  b.sampled.method = IntegratorMethod::kRk4;
  return b;
}

SimulationOptions AtRate(const SimulationOptions& sampled, double rate_hz) {
  SimulationOptions o = sampled;
  o.sample_rate_hz = rate_hz;
  return o;
}

RateSweep SweepRates(const TuningProblem& problem, const Gains& gains, const RateSweepBase& base,
                     const RateSweepOptions& options) {
  std::vector<double> rates = options.rates_hz.empty() ? DefaultRates() : options.rates_hz;
  for (double r : rates) RequireGreater("--rates", r, 0.0);
  std::sort(rates.begin(), rates.end());
  rates.erase(std::unique(rates.begin(), rates.end()), rates.end());

  RateSweep out;
  SweepInputs in{problem, gains, options.certify};
  Bisection search(in, base, options, out);
  double widest = 2.0;  // the bracket the bisection will likely narrow
  for (size_t k = 1; k < rates.size(); ++k) widest = std::max(widest, rates[k] / rates[k - 1]);
  search.planned_ = static_cast<int>(rates.size()) + 1 + BisectionSteps(widest, options.tolerance);
  out.continuous = Run(in, base.continuous, std::nullopt);
  if (options.progress) options.progress(++search.done_, search.planned_);
  for (double r : rates) {
    if (search.Stopped()) break;
    out.rates.push_back(Run(in, AtRate(base.sampled, r), r));
    if (options.progress) options.progress(++search.done_, search.planned_);
  }
  if (out.rates.size() == rates.size()) {
    FindMinimum(search, options, out);
    if (options.certify) FindMinimumCertified(in, base, options, out);
  }
  out.interrupted = search.Stopped();
  for (int j = 0; j < problem.dof() && !out.interrupted; ++j)
    out.s_fit.push_back(FitExcess(out, j));
  if (options.progress && search.done_ != search.planned_) {
    options.progress(search.done_, search.done_);  // ended before the plan
  }
  if (out.interrupted) {
    out.min_sample_rate_hz.reset();
    out.reason = "interrupted";
    out.min_certified_rate_hz.reset();
    out.certified_reason = "interrupted";
  }
  return out;
}

double LowestSampleRate(const TuningProblem& problem, const Gains& gains,
                        const RateSweepBase& base) {
  RateSweepOptions o;
  o.rates_hz = {kFirstDefaultHz, kLastDefaultHz};
  o.certify = false;
  return SweepRates(problem, gains, base, o).min_sample_rate_hz.value_or(kNoSampleRateHz);
}

}  // namespace tsm
