#include "tsm/study/robust_summary.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "tsm/robust/statistics.h"
#include "tsm/sim/metric_table.h"

namespace tsm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using JointValue = std::function<double(const VariantRecord&, int joint)>;

struct SummaryMetric {
  std::string name, unit;
  JointValue value;
};

// The metrics the table shows in robustness summaries (sim/metric_table.h).
const std::vector<SummaryMetric>& SummaryMetrics() {
  static const std::vector<SummaryMetric> metrics = [] {
    std::vector<SummaryMetric> out;
    for (Metric m : MetricsShown(kInRobustSummary)) {
      const MetricInfo& i = Info(m);
      JointValue value = [m](const VariantRecord& v, int j) {
        return ValueOr(m, v.joints[j], kInf);
      };
      if (i.source == MetricSource::kRobustRun) {
        value = [](const VariantRecord& v, int j) { return v.max_lumped_disturbance(j); };
      }
      out.push_back({std::string(i.name), PlainUnit(i.unit), value});
    }
    return out;
  }();
  return metrics;
}

bool Completed(const VariantRecord& v) { return v.status == "ok"; }

Percentiles PercentilesOf(std::vector<double> values) {
  Percentiles p;
  if (values.empty()) return p;
  const std::vector<double> q = Quantiles(values, {0.05, 0.50, 0.95, 0.99, 1.0});
  p = {false, q[0], q[1], q[2], q[3], q[4]};
  return p;
}

/// Percentiles of f over `records` (variant v, joint j); a run that did not
/// complete counts as +∞.
Percentiles MetricPercentilesOf(const std::vector<SampleRecord>& records, size_t v, int j,
                                const JointValue& f) {
  std::vector<double> values;
  values.reserve(records.size());
  for (const SampleRecord& r : records) {
    const VariantRecord& vr = r.variants[v];
    values.push_back(Completed(vr) ? f(vr, j) : kInf);
  }
  return PercentilesOf(std::move(values));
}

SuccessRate Rate(std::int64_t k, std::int64_t n) {
  const ProportionInterval p = WilsonInterval(k, n);
  return {k, n, p.estimate, p.low, p.high};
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

std::vector<WorstSample> Worst(const std::vector<SampleRecord>& records, size_t v,
                               const AccuracySpecs& specs, int count) {
  std::vector<std::pair<double, const SampleRecord*>> scored;
  for (const SampleRecord& r : records) scored.emplace_back(SpecRatio(r.variants[v], specs), &r);
  const auto n = std::min(scored.size(), static_cast<size_t>(count));
  // Largest ratio first; ties by sample index.
  std::partial_sort(scored.begin(), scored.begin() + static_cast<std::ptrdiff_t>(n), scored.end(),
                    [](const auto& a, const auto& b) {
                      return a.first > b.first ||
                             (a.first == b.first && a.second->index < b.second->index);
                    });
  std::vector<WorstSample> out;
  for (size_t k = 0; k < n; ++k) {
    const SampleRecord& r = *scored[k].second;
    out.push_back({r.index, scored[k].first, r.variants[v].status, r.sample});
  }
  return out;
}

/// Whether a bound that assumes d̄ applies to the run: it completed and its
/// realized lumped disturbance stayed within d̄ on every joint.
bool WithinDBar(const VariantRecord& vr, const std::vector<double>& d_bar) {
  if (!Completed(vr)) return false;
  for (size_t j = 0; j < d_bar.size(); ++j) {
    if (vr.max_lumped_disturbance(static_cast<int>(j)) > d_bar[j] * (1.0 + kBoundTolerance))
      return false;
  }
  return true;
}

/// The joints on which an ultimate bound (one that holds once the error has
/// slid in) is checked over the final window: those whose settling estimate
/// of eqs. (10) + (8) ends before it starts; every joint without an estimate.
std::vector<bool> SettledJoints(const StudyConfig& config,
                                const std::optional<VariantBounds>& bounds) {
  std::vector<bool> out(config.dof, true);
  if (!bounds) return out;
  for (int j = 0; j < config.dof; ++j)
    out[j] = config.final_window_start() >= bounds->settling_estimate[j];
  return out;
}

/// The analytic guarantee checked on every completed sample whose realized
/// lumped disturbance stayed within the bound d̄ used by it: |s| <= Δ
/// (eq. 33) over the final window, and |q̃| <= the eq. (42) bound on the
/// settled joints.
std::optional<AnalyticCheck> Check(const StudyConfig& config,
                                   const std::vector<SampleRecord>& records, size_t v) {
  const std::optional<VariantBounds>& bounds = config.variants[v].analytic;
  if (!bounds) return std::nullopt;
  const int dof = config.dof;
  AnalyticCheck a;
  a.d_bar = bounds->d_bar;
  a.settling_estimate = bounds->settling_estimate;
  a.final_window_start = config.final_window_start();
  a.q_bound_checked = SettledJoints(config, bounds);
  std::vector<std::vector<double>> s_ratio(dof), q_ratio(dof);
  for (const SampleRecord& r : records) {
    const VariantRecord& vr = r.variants[v];
    if (!WithinDBar(vr, a.d_bar)) continue;
    ++a.within_bound;
    const size_t before = a.violations.size();
    for (int j = 0; j < dof; ++j) {
      const JointMetrics& m = vr.joints[j];
      const double delta = bounds->delta[j], q_bound = bounds->q_error_bound[j];
      s_ratio[j].push_back(m.final_abs_s / delta);
      if (a.q_bound_checked[j]) q_ratio[j].push_back(m.final_abs_q_error / q_bound);
      const bool q_violated = a.q_bound_checked[j] && q_ratio[j].back() > 1.0 + kBoundTolerance;
      if (s_ratio[j].back() > 1.0 + kBoundTolerance || q_violated) {
        a.violations.push_back({r.index, j, m.final_abs_s, delta, m.final_abs_q_error, q_bound,
                                vr.max_lumped_disturbance(j)});
      }
    }
    a.violation_count += a.violations.size() > before;
  }
  for (int j = 0; j < dof; ++j) {
    a.tightness.push_back(
        {PercentilesOf(std::move(s_ratio[j])), PercentilesOf(std::move(q_ratio[j]))});
  }
  return a;
}

/// The certified bound of the sampled law checked as the analytic one, on
/// every completed sample within d̄ (eq. 28, the analytic check's too). Its
/// |q̃| and |q̃̇| bounds hold once the state is in the set, which the
/// certificate gives no time for: the settling estimate stands in for it.
std::optional<CertifiedCheck> CheckCertified(const StudyConfig& config,
                                             const std::vector<SampleRecord>& records, size_t v) {
  const std::optional<VariantCertificate>& cert = config.variants[v].certificate;
  if (!cert) return std::nullopt;
  CertifiedCheck c;
  c.sample_rate_hz = cert->sample_rate_hz;
  c.certified = cert->certified();
  c.reason = cert->reason;
  if (!c.certified) return c;
  const int dof = config.dof;
  c.d_bar = cert->d_bar;
  c.q_error_bound = cert->q_error;
  c.qdot_error_bound = cert->qdot_error;
  c.bound_checked = SettledJoints(config, config.variants[v].analytic);
  std::vector<std::vector<double>> q_ratio(dof), qdot_ratio(dof);
  for (const SampleRecord& r : records) {
    const VariantRecord& vr = r.variants[v];
    if (!WithinDBar(vr, c.d_bar)) continue;
    ++c.within_bound;
    const size_t before = c.violations.size();
    for (int j = 0; j < dof; ++j) {
      if (!c.bound_checked[j]) continue;
      const JointMetrics& m = vr.joints[j];
      q_ratio[j].push_back(m.final_abs_q_error / c.q_error_bound[j]);
      qdot_ratio[j].push_back(m.final_abs_qdot_error / c.qdot_error_bound[j]);
      if (std::max(q_ratio[j].back(), qdot_ratio[j].back()) > 1.0 + kBoundTolerance) {
        c.violations.push_back({r.index, j, m.final_abs_q_error, c.q_error_bound[j],
                                m.final_abs_qdot_error, c.qdot_error_bound[j]});
      }
    }
    c.violation_count += c.violations.size() > before;
  }
  for (int j = 0; j < dof; ++j) {
    c.q_error_over_bound.push_back(PercentilesOf(std::move(q_ratio[j])));
    c.qdot_error_over_bound.push_back(PercentilesOf(std::move(qdot_ratio[j])));
  }
  return c;
}

VariantSummary Summarize(const StudyConfig& config, const std::vector<SampleRecord>& records,
                         size_t v) {
  const int dof = config.dof;
  const VariantConfig& info = config.variants[v];
  VariantSummary s;
  s.label = info.label;
  s.controller = info.controller;
  s.law = info.law;
  s.implementation = info.implementation;
  std::vector<std::int64_t> joint_ok(dof, 0);
  std::int64_t all_ok = 0;
  for (const SampleRecord& r : records) {
    const VariantRecord& vr = r.variants[v];
    ++s.statuses[vr.status];
    bool all = Completed(vr);
    for (int j = 0; j < dof; ++j) {
      const bool ok = Completed(vr) && config.specs.JointMeets(vr.joints[j], j);
      joint_ok[j] += ok;
      all = all && ok;
    }
    all_ok += all;
  }
  const auto n = static_cast<std::int64_t>(records.size());
  s.success = Rate(all_ok, n);
  for (int j = 0; j < dof; ++j) s.joint_success.push_back(Rate(joint_ok[j], n));
  for (const SummaryMetric& m : SummaryMetrics()) {
    MetricPercentiles p{m.name, m.unit, {}};
    for (int j = 0; j < dof; ++j) p.joints.push_back(MetricPercentilesOf(records, v, j, m.value));
    s.percentiles.push_back(std::move(p));
  }
  s.analytic_check = Check(config, records, v);
  s.certified_check = CheckCertified(config, records, v);
  s.worst = Worst(records, v, config.specs, config.worst);
  return s;
}

}  // namespace

RobustSummary SummarizeStudy(const StudyConfig& config, const std::vector<SampleRecord>& records,
                             const Shard& shard) {
  RobustSummary out;
  out.config = config;
  out.samples = records.size();
  out.shard = shard;
  if (!records.empty()) {
    for (size_t v = 0; v < config.variants.size(); ++v) {
      out.variants.push_back(Summarize(config, records, v));
    }
  }
  return out;
}

RobustSummary SummarizeCheckpoint(const CheckpointContent& content, const Shard& shard) {
  return SummarizeStudy(StudyConfigFromJson(content.header.at("config")), content.records, shard);
}

}  // namespace tsm
