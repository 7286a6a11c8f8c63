#include "tsm/report/robust_summary.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>

#include "tsm/common/format.h"
#include "tsm/robust/statistics.h"
#include "tsm/study/robust_study.h"

namespace tsm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPercentiles[] = {0.05, 0.50, 0.95, 0.99, 1.0};
constexpr const char* kPercentileNames[] = {"p5", "p50", "p95", "p99", "max"};

using JointValue = std::function<double(const VariantRecord&, int joint)>;

double TimeOrInf(const std::optional<double>& t) { return t ? *t : kInf; }

nlohmann::json Number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

const std::vector<std::pair<std::string, JointValue>>& SummaryMetrics() {
  static const std::vector<std::pair<std::string, JointValue>> metrics = {
      {"settle_time_q", [](auto& v, int j) { return TimeOrInf(v.joints[j].settle_time_q); }},
      {"settle_time_qdot", [](auto& v, int j) { return TimeOrInf(v.joints[j].settle_time_qdot); }},
      {"peak_torque", [](auto& v, int j) { return v.joints[j].peak_torque; }},
      {"chattering_index", [](auto& v, int j) { return v.joints[j].chattering_index; }},
      {"final_abs_q_error", [](auto& v, int j) { return v.joints[j].final_abs_q_error; }},
      {"final_abs_qdot_error", [](auto& v, int j) { return v.joints[j].final_abs_qdot_error; }},
      {"final_abs_s", [](auto& v, int j) { return v.joints[j].final_abs_s; }},
      {"max_lumped_disturbance", [](auto& v, int j) { return v.max_lumped_disturbance(j); }},
  };
  return metrics;
}

bool Completed(const VariantRecord& v) { return v.status == "ok"; }

/// {"p5", ..., "max"} of `values`; {} when empty.
nlohmann::json PercentileJson(std::vector<double> values) {
  nlohmann::json out = nlohmann::json::object();
  if (values.empty()) return out;
  const std::vector<double> q =
      Quantiles(values, {std::begin(kPercentiles), std::end(kPercentiles)});
  for (size_t k = 0; k < q.size(); ++k) out[kPercentileNames[k]] = Number(q[k]);
  return out;
}

/// Percentiles of f over `records` (variant v, joint j); a run that did not
/// complete counts as +∞.
nlohmann::json Percentiles(const std::vector<SampleRecord>& records, size_t v, int j,
                           const JointValue& f) {
  std::vector<double> values;
  values.reserve(records.size());
  for (const SampleRecord& r : records) {
    const VariantRecord& vr = r.variants[v];
    values.push_back(Completed(vr) ? f(vr, j) : kInf);
  }
  return PercentileJson(std::move(values));
}

nlohmann::json Interval(std::int64_t k, std::int64_t n) {
  const ProportionInterval p = WilsonInterval(k, n);
  return {{"successes", k}, {"samples", n}, {"rate", p.estimate}, {"wilson95", {p.low, p.high}}};
}

nlohmann::json Success(const std::vector<SampleRecord>& records, size_t v,
                       const AccuracySpecs& specs, int dof) {
  std::vector<std::int64_t> joint_ok(dof, 0);
  std::int64_t all_ok = 0;
  for (const SampleRecord& r : records) {
    const VariantRecord& vr = r.variants[v];
    bool all = Completed(vr);
    for (int j = 0; j < dof; ++j) {
      const bool ok = Completed(vr) && specs.JointMeets(vr.joints[j], j);
      joint_ok[j] += ok;
      all = all && ok;
    }
    all_ok += all;
  }
  const auto n = static_cast<std::int64_t>(records.size());
  nlohmann::json joints = nlohmann::json::array();
  for (int j = 0; j < dof; ++j) joints.push_back(Interval(joint_ok[j], n));
  return {{"overall", Interval(all_ok, n)}, {"joints", joints}};
}

/// How far a sample is from the specs: max over joints of the final-window
/// |q̃|/spec and |q̃̇|/spec; +∞ when the run did not complete.
double SpecRatio(const VariantRecord& v, const AccuracySpecs& specs) {
  if (!Completed(v)) return kInf;
  double worst = 0.0;
  for (size_t j = 0; j < v.joints.size(); ++j) {
    const int i = static_cast<int>(j);
    worst = std::max({worst, v.joints[j].final_abs_q_error / specs.q_error(i),
                      v.joints[j].final_abs_qdot_error / specs.qdot_error(i)});
  }
  return worst;
}

nlohmann::json Worst(const std::vector<SampleRecord>& records, size_t v, const AccuracySpecs& specs,
                     int count) {
  std::vector<std::pair<double, const SampleRecord*>> scored;
  for (const SampleRecord& r : records) scored.emplace_back(SpecRatio(r.variants[v], specs), &r);
  const auto n = std::min(scored.size(), static_cast<size_t>(count));
  // Largest ratio first; ties by sample index.
  std::partial_sort(scored.begin(), scored.begin() + static_cast<std::ptrdiff_t>(n), scored.end(),
                    [](const auto& a, const auto& b) {
                      return a.first > b.first ||
                             (a.first == b.first && a.second->index < b.second->index);
                    });
  nlohmann::json out = nlohmann::json::array();
  for (size_t k = 0; k < n; ++k) {
    const SampleRecord& r = *scored[k].second;
    out.push_back({{"index", r.index},
                   {"spec_ratio", Number(scored[k].first)},
                   {"status", r.variants[v].status},
                   {"sample", r.sample}});
  }
  return out;
}

std::vector<double> Doubles(const nlohmann::json& j) { return j.get<std::vector<double>>(); }

/// The analytic guarantee checked on every completed sample whose realized
/// lumped disturbance stayed within the bound d̄ used by it: |s| <= Δ
/// (eq. 33) over the final window, and |q̃| <= the eq. (42) bound when the
/// final window starts after the settling estimate of eqs. (10) + (8) (the
/// q̃ bound is ultimate: it holds once the error has slid in).
nlohmann::json AnalyticCheck(const nlohmann::json& config, const std::vector<SampleRecord>& records,
                             size_t v, int dof) {
  const nlohmann::json& analytic = config.at("variants")[v].at("analytic");
  if (analytic.is_null()) return nullptr;
  const std::vector<double> d_bar = Doubles(analytic.at("d_bar")),
                            delta = Doubles(analytic.at("delta")),
                            q_bound = Doubles(analytic.at("q_error_bound")),
                            settling = Doubles(analytic.at("settling_estimate"));
  const double window_start =
      config.at("horizon").get<double>() - config.at("final_window").get<double>();
  std::vector<bool> check_q(dof);
  for (int j = 0; j < dof; ++j) check_q[j] = window_start >= settling[j];
  std::int64_t within = 0, violating = 0;
  nlohmann::json violations = nlohmann::json::array();
  std::vector<std::vector<double>> s_ratio(dof), q_ratio(dof);
  for (const SampleRecord& r : records) {
    const VariantRecord& vr = r.variants[v];
    bool inside = Completed(vr);
    for (int j = 0; j < dof && inside; ++j) {
      inside = vr.max_lumped_disturbance(j) <= d_bar[j] * (1.0 + kBoundTolerance);
    }
    if (!inside) continue;
    ++within;
    const size_t before = violations.size();
    for (int j = 0; j < dof; ++j) {
      const JointMetrics& m = vr.joints[j];
      s_ratio[j].push_back(m.final_abs_s / delta[j]);
      if (check_q[j]) q_ratio[j].push_back(m.final_abs_q_error / q_bound[j]);
      const bool q_violated = check_q[j] && q_ratio[j].back() > 1.0 + kBoundTolerance;
      if (s_ratio[j].back() > 1.0 + kBoundTolerance || q_violated) {
        violations.push_back({{"index", r.index},
                              {"joint", j},
                              {"final_abs_s", m.final_abs_s},
                              {"delta", delta[j]},
                              {"final_abs_q_error", m.final_abs_q_error},
                              {"q_error_bound", q_bound[j]},
                              {"max_lumped_disturbance", vr.max_lumped_disturbance(j)}});
      }
    }
    violating += violations.size() > before;
  }
  nlohmann::json tightness = nlohmann::json::array();
  for (int j = 0; j < dof; ++j) {
    tightness.push_back({{"final_abs_s_over_delta", PercentileJson(std::move(s_ratio[j]))},
                         {"final_abs_q_error_over_bound", PercentileJson(std::move(q_ratio[j]))}});
  }
  nlohmann::json q_checked = nlohmann::json::array();
  for (int j = 0; j < dof; ++j) q_checked.push_back(static_cast<bool>(check_q[j]));
  return {{"d_bar", analytic.at("d_bar")},
          {"settling_estimate", analytic.at("settling_estimate")},
          {"final_window_start", window_start},
          {"q_bound_checked", q_checked},
          {"within_bound", within},
          {"violation_count", violating},
          {"violations", violations},
          {"tightness", tightness}};
}

nlohmann::json VariantSummary(const nlohmann::json& config,
                              const std::vector<SampleRecord>& records, size_t v) {
  const int dof = config.at("dof").get<int>();
  const AccuracySpecs specs = StudySpecs(config);
  const nlohmann::json& info = config.at("variants")[v];
  std::map<std::string, std::int64_t> statuses;
  for (const SampleRecord& r : records) ++statuses[r.variants[v].status];
  nlohmann::json percentiles = nlohmann::json::object();
  for (const auto& [name, f] : SummaryMetrics()) {
    for (int j = 0; j < dof; ++j) percentiles[name].push_back(Percentiles(records, v, j, f));
  }
  return {{"label", info.at("label")},
          {"controller", info.at("controller")},
          {"law", info.at("law")},
          {"implementation", info.at("implementation")},
          {"statuses", statuses},
          {"success", Success(records, v, specs, dof)},
          {"percentiles", percentiles},
          {"analytic_check", AnalyticCheck(config, records, v, dof)},
          {"worst", Worst(records, v, specs, config.at("robustness").at("worst").get<int>())}};
}

std::string Percent(double x) { return FormatShort(100.0 * x) + " %"; }

std::string Show(const nlohmann::json& j) {
  return j.is_null() ? "inf" : FormatShort(j.get<double>());
}

}  // namespace

nlohmann::json RobustSummaryJson(const nlohmann::json& config,
                                 const std::vector<SampleRecord>& records, const Shard& shard) {
  nlohmann::json variants = nlohmann::json::array();
  if (!records.empty()) {
    for (size_t v = 0; v < config.at("variants").size(); ++v) {
      variants.push_back(VariantSummary(config, records, v));
    }
  }
  nlohmann::json out = {{"spec", config.at("spec")},
                        {"version", config.at("version")},
                        {"seed", config.at("robustness").at("seed")},
                        {"samples", records.size()},
                        {"config", config},
                        {"variants", variants}};
  if (shard.n > 1) out["shard"] = shard.ToString();
  return out;
}

std::string FormatRobustSummary(const nlohmann::json& summary) {
  std::string out = "robustness of " + summary.at("spec").get<std::string>() + ": " +
                    std::to_string(summary.at("samples").get<std::uint64_t>()) + " samples, seed " +
                    std::to_string(summary.at("seed").get<std::uint64_t>()) + "\n";
  for (const nlohmann::json& v : summary.at("variants")) {
    const nlohmann::json& s = v.at("success").at("overall");
    out += "  " + v.at("label").get<std::string>() + ": meets the specs in " +
           Percent(s.at("rate").get<double>()) + " (95 % Wilson " +
           Percent(s.at("wilson95")[0].get<double>()) + " .. " +
           Percent(s.at("wilson95")[1].get<double>()) + ")\n";
    const nlohmann::json& p = v.at("percentiles");
    for (size_t j = 0; j < p.at("peak_torque").size(); ++j) {
      out += "    joint " + std::to_string(j + 1) + ": p95 settle |q err| " +
             Show(p.at("settle_time_q")[j].at("p95")) + " s, p95 peak |tau| " +
             Show(p.at("peak_torque")[j].at("p95")) + " N m, p95 chattering " +
             Show(p.at("chattering_index")[j].at("p95")) + " N m/s\n";
    }
    const nlohmann::json& a = v.at("analytic_check");
    if (!a.is_null()) {
      out += "    analytic bound checked on " +
             std::to_string(a.at("within_bound").get<std::int64_t>()) + " samples within d_bar: " +
             std::to_string(a.at("violation_count").get<std::int64_t>()) +
             " sample(s) violate it\n";
    }
  }
  return out;
}

}  // namespace tsm
