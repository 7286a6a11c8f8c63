#include "tsm/tune/feasibility.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tsm/common/format.h"
#include "tsm/design/inverse_design.h"
#include "tsm/design/robustness_bounds.h"
#include "tsm/sim/simulation_resolution.h"

namespace tsm {
namespace {

std::string Fmt(double v) { return FormatShort(v); }

// ρ in the box that gives the smallest Δ2 = (d̄/(k2 − η2))^(1/ρ).
double BestRho(double ratio, const Interval& rho) { return ratio < 1.0 ? rho.lo : rho.hi; }

}  // namespace

FeasibilityReport CheckAnalyticFeasibility(const TuningProblem& p, const SearchBox& in) {
  FeasibilityReport r;
  r.box = in;
  SearchBox& box = r.box;
  for (int j = 0; j < p.dof(); ++j) {
    const std::string joint = "joint " + std::to_string(j + 1);
    const double ratio = p.d_bar(j) / (box.at("k2").hi - p.eta2(j));
    JointDesign best{
        p.d_bar(j),        box.at("k1").hi,    box.at("k2").hi, BestRho(ratio, box.at("rho")),
        box.at("beta").hi, box.at("gamma").lo, p.eta1(j),       p.eta2(j),
        p.eta3(j)};
    const RobustnessBounds b = ComputeRobustnessBounds(best);
    const std::string corner = " at the most favourable corner of the box (k1 = " + Fmt(best.k1) +
                               ", k2 = " + Fmt(best.k2) + ", rho = " + Fmt(best.rho) +
                               ", beta = " + Fmt(best.beta) + ", gamma = " + Fmt(best.gamma) + ")";
    if (b.q_error_bound > p.specs.q_error(j)) {
      r.failures.push_back(joint + ": the |q~| bound of eq. (42) is " + Fmt(b.q_error_bound) +
                           " rad > the spec " + Fmt(p.specs.q_error(j)) + " rad (" +
                           Fmt(100.0 * (b.q_error_bound / p.specs.q_error(j) - 1.0)) + " % over)" +
                           corner);
    }
    if (b.qdot_error_bound > p.specs.qdot_error(j)) {
      r.failures.push_back(joint + ": the |q~dot| bound of eq. (41) is " + Fmt(b.qdot_error_bound) +
                           " rad/s > the spec " + Fmt(p.specs.qdot_error(j)) + " rad/s (" +
                           Fmt(100.0 * (b.qdot_error_bound / p.specs.qdot_error(j) - 1.0)) +
                           " % over)" + corner);
    }
    if (!r.failures.empty()) continue;

    // γ above the eq. (41) limit at the smallest Δ of the box fails everywhere.
    const double a = b.delta / (box.at("beta").hi - p.eta3(j));
    if (a < 1.0 && p.specs.qdot_error(j) < 1.0) {
      const double gamma_max = std::log(a) / std::log(p.specs.qdot_error(j));
      if (gamma_max < box.at("gamma").hi) {
        r.shrunk.push_back("gamma <= " + Fmt(gamma_max) +
                           " (eq. 41 at the smallest Delta of the box, " + joint + ")");
        box.at("gamma").hi = std::max(box.at("gamma").lo, gamma_max);
      }
    }
    // If Δ1 cannot reach the required Δ anywhere, Δ2 must (eq. 35): k2 bounded below.
    const InverseDesign inv =
        ComputeInverseDesign(best, {p.specs.q_error(j), p.specs.qdot_error(j)}, j);
    if (b.delta1 > std::min(inv.delta_required, inv.delta_required_qdot)) {
      JointDesign at_lo = best;
      at_lo.rho = box.at("rho").lo;
      const double k2_min =
          ComputeInverseDesign(at_lo, {p.specs.q_error(j), p.specs.qdot_error(j)}, j).k2_min;
      if (k2_min > box.at("k2").lo && k2_min <= box.at("k2").hi) {
        r.shrunk.push_back("k2 >= " + Fmt(k2_min) + " (eq. 35 with Delta1 out of reach, " + joint +
                           ")");
        box.at("k2").lo = k2_min;
      }
      if (inv.rho_max && *inv.rho_max < box.at("rho").hi && *inv.rho_max >= box.at("rho").lo) {
        r.shrunk.push_back("rho <= " + Fmt(*inv.rho_max) + " (eq. 35 at the largest k2, " + joint +
                           ")");
        box.at("rho").hi = *inv.rho_max;
      }
    }
  }
  r.feasible = r.failures.empty();
  return r;
}

std::vector<std::string> UnresolvableSpecs(const TuningProblem& p,
                                           const SimulationOptions& options) {
  std::vector<std::string> out;
  if (p.scenarios.empty()) return out;
  SimulationResolution res;
  for (size_t i = 0; i < p.scenarios.size(); ++i) {
    const Scenario& s = p.scenarios[i];
    const SimulationResolution r = ResolutionOf(*p.reference, s.q0, s.qdot0, options);
    res = i == 0 ? r : Coarser(res, r);
  }
  auto check = [&](const char* name, const Vec& spec, const SignalResolution& r, const char* unit) {
    for (int j = 0; j < p.dof(); ++j) {
      if (spec(j) >= r.At(j)) continue;
      out.push_back("joint " + std::to_string(j + 1) + ": specs." + name + "[" + std::to_string(j) +
                    "] = " + Fmt(spec(j)) + " " + unit +
                    " is below what the simulation can resolve, " + r.Explain(j, unit));
    }
  };
  check("q_error", p.specs.q_error, res.q, "rad");
  check("qdot_error", p.specs.qdot_error, res.qdot, "rad/s");
  return out;
}

FeasibilityReport FeasibleBox(const TuningProblem& problem, const SearchBox& box,
                              const SimulationOptions& verify) {
  FeasibilityReport r;
  r.box = box;
  r.failures = UnresolvableSpecs(problem, verify);
  if (!r.failures.empty()) {
    r.reason = "the accuracy specs are tighter than the simulation can resolve";
    return r;
  }
  if (problem.UsesContinuousBounds()) {
    r = CheckAnalyticFeasibility(problem, box);
    if (!r.feasible)
      r.reason = "no point of the search box can meet the accuracy specs analytically";
    return r;
  }
  r.feasible = true;
  return r;
}

}  // namespace tsm
