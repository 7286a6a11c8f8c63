#include "tsm/report/robust_summary_report.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tsm/common/error.h"
#include "tsm/common/format.h"

namespace tsm {
namespace {

nlohmann::json Number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json ToJson(const Percentiles& p) {
  if (p.empty) return nlohmann::json::object();
  return {{"p5", Number(p.p5)},
          {"p50", Number(p.p50)},
          {"p95", Number(p.p95)},
          {"p99", Number(p.p99)},
          {"max", Number(p.max)}};
}

nlohmann::json ToJson(const SuccessRate& s) {
  return {{"successes", s.successes},
          {"samples", s.samples},
          {"rate", s.rate},
          {"wilson95", {s.low, s.high}}};
}

nlohmann::json ToJson(const AnalyticCheck& a) {
  nlohmann::json violations = nlohmann::json::array(), tightness = nlohmann::json::array();
  for (const BoundViolation& v : a.violations) {
    violations.push_back({{"index", v.index},
                          {"joint", v.joint},
                          {"final_abs_s", v.final_abs_s},
                          {"delta", v.delta},
                          {"final_abs_q_error", v.final_abs_q_error},
                          {"q_error_bound", v.q_error_bound},
                          {"max_lumped_disturbance", v.max_lumped_disturbance}});
  }
  for (const BoundTightness& t : a.tightness) {
    tightness.push_back({{"final_abs_s_over_delta", ToJson(t.s_over_delta)},
                         {"final_abs_q_error_over_bound", ToJson(t.q_error_over_bound)}});
  }
  return {{"d_bar", a.d_bar},
          {"settling_estimate", a.settling_estimate},
          {"final_window_start", a.final_window_start},
          {"q_bound_checked", a.q_bound_checked},
          {"within_bound", a.within_bound},
          {"violation_count", a.violation_count},
          {"violations", violations},
          {"tightness", tightness}};
}

// A sampled variant's "certified_check" (null for a continuous one):
// sample_rate_hz; certified, and reason when not (then nothing is checked and
// the rest is empty or 0); per joint d_bar [rad/s^2], q_error_bound [rad],
// qdot_error_bound [rad/s] (the certificate's) and bound_checked; within_bound
// (samples within d_bar) and violation_count (of them, samples with a
// violation); violations: index, joint (0-based), final_abs_q_error,
// q_error_bound, final_abs_qdot_error, qdot_error_bound; tightness per joint:
// percentiles of final_abs_q_error_over_bound, final_abs_qdot_error_over_bound.
nlohmann::json ToJson(const CertifiedCheck& c) {
  nlohmann::json violations = nlohmann::json::array(), tightness = nlohmann::json::array();
  for (const CertifiedViolation& v : c.violations) {
    violations.push_back({{"index", v.index},
                          {"joint", v.joint},
                          {"final_abs_q_error", v.final_abs_q_error},
                          {"q_error_bound", v.q_error_bound},
                          {"final_abs_qdot_error", v.final_abs_qdot_error},
                          {"qdot_error_bound", v.qdot_error_bound}});
  }
  for (size_t j = 0; j < c.q_error_over_bound.size(); ++j) {
    tightness.push_back({{"final_abs_q_error_over_bound", ToJson(c.q_error_over_bound[j])},
                         {"final_abs_qdot_error_over_bound", ToJson(c.qdot_error_over_bound[j])}});
  }
  return {{"sample_rate_hz", c.sample_rate_hz},
          {"certified", c.certified},
          {"reason", c.reason},
          {"d_bar", c.d_bar},
          {"q_error_bound", c.q_error_bound},
          {"qdot_error_bound", c.qdot_error_bound},
          {"bound_checked", c.bound_checked},
          {"within_bound", c.within_bound},
          {"violation_count", c.violation_count},
          {"violations", violations},
          {"tightness", tightness}};
}

nlohmann::json ToJson(const VariantSummary& v) {
  nlohmann::json joints = nlohmann::json::array(), worst = nlohmann::json::array();
  for (const SuccessRate& s : v.joint_success) joints.push_back(ToJson(s));
  nlohmann::json percentiles = nlohmann::json::object();
  for (const MetricPercentiles& m : v.percentiles) {
    for (const Percentiles& p : m.joints) percentiles[m.metric].push_back(ToJson(p));
  }
  for (const WorstSample& w : v.worst) {
    worst.push_back({{"index", w.index},
                     {"spec_ratio", Number(w.spec_ratio)},
                     {"status", w.status},
                     {"sample", w.sample}});
  }
  return {{"label", v.label},
          {"controller", v.controller},
          {"law", v.law},
          {"implementation", v.implementation},
          {"statuses", v.statuses},
          {"success", {{"overall", ToJson(v.success)}, {"joints", joints}}},
          {"percentiles", percentiles},
          {"analytic_check", v.analytic_check ? ToJson(*v.analytic_check) : nullptr},
          {"certified_check", v.certified_check ? ToJson(*v.certified_check) : nullptr},
          {"worst", worst}};
}

constexpr int kDigits = 4;  // significant digits of the printed summary

std::string Percent(double x) { return FormatDigits(100.0 * x, kDigits) + " %"; }

std::string Show(double x) { return std::isfinite(x) ? FormatDigits(x, kDigits) : "inf"; }

}  // namespace

nlohmann::json ToJson(const RobustSummary& summary) {
  nlohmann::json variants = nlohmann::json::array();
  for (const VariantSummary& v : summary.variants) variants.push_back(ToJson(v));
  nlohmann::json out = {{"spec", summary.config.spec},      {"version", summary.config.version},
                        {"seed", summary.config.seed},      {"samples", summary.samples},
                        {"config", ToJson(summary.config)}, {"variants", variants}};
  if (summary.shard.n > 1) out["shard"] = summary.shard.ToString();
  return out;
}

std::string CertifiedCheckSentence(const CertifiedCheck& c) {
  const std::string head =
      "certified bound (sampled law at " + FormatValue(c.sample_rate_hz) + " Hz): ";
  if (!c.certified) return head + "none: " + c.reason;
  std::string out = head + std::to_string(c.violation_count) + " of " +
                    std::to_string(c.within_bound) + " samples within d_bar violate it";
  double worst = -1.0;  // none when no joint was checked on any sample
  for (const Percentiles& p : c.q_error_over_bound) {
    if (!p.empty) worst = std::max(worst, p.max);
  }
  if (worst >= 0.0) out += "; worst final |q~|/bound " + Show(worst);
  return out;
}

const MetricPercentiles& PercentilesOf(const VariantSummary& v, const std::string& metric) {
  for (const MetricPercentiles& m : v.percentiles) {
    if (m.metric == metric) return m;
  }
  throw std::logic_error("no percentiles of " + metric + " in the summary");
}

std::string FormatRobustSummary(const RobustSummary& summary) {
  std::string out = "robustness of " + summary.config.spec + ": " +
                    std::to_string(summary.samples) + " samples, seed " +
                    std::to_string(summary.config.seed) + "\n";
  for (const VariantSummary& v : summary.variants) {
    out += "  " + v.label + ": meets the specs in " + Percent(v.success.rate) + " (95 % Wilson " +
           Percent(v.success.low) + " .. " + Percent(v.success.high) + ")\n";
    const MetricPercentiles &settle = PercentilesOf(v, "settle_time_q"),
                            &peak = PercentilesOf(v, "peak_torque"),
                            &chatter = PercentilesOf(v, "chattering_index");
    for (size_t j = 0; j < peak.joints.size(); ++j) {
      out += "    joint " + std::to_string(j + 1) + ": p95 settle |q err| " +
             Show(settle.joints[j].p95) + " s, p95 peak |tau| " + Show(peak.joints[j].p95) +
             " N m, p95 chattering " + Show(chatter.joints[j].p95) + " N m/s\n";
    }
    if (const auto& a = v.analytic_check) {
      out += "    analytic bound checked on " + std::to_string(a->within_bound) +
             " samples within d_bar: " + std::to_string(a->violation_count) +
             " sample(s) violate it\n";
    }
    if (v.certified_check) out += "    " + CertifiedCheckSentence(*v.certified_check) + "\n";
  }
  return out;
}

}  // namespace tsm
