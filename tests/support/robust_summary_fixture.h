#pragma once
// A robustness summary built by hand (one joint, one variant, 3 samples, an
// unheld +inf maximum and a p95 of 2.876764501497308), for the tests of what
// report/ makes of it.
#include <limits>

#include "tsm/study/robust_summary.h"

namespace tsm::test {

inline RobustSummary HandMadeSummary() {
  RobustSummary s;
  s.config.spec = "t";
  s.config.version = "0";
  s.config.seed = 7;
  s.config.dof = 1;
  s.config.specs.q_error = s.config.specs.qdot_error = Vec::Constant(1, 0.01);
  s.config.declared_bound = s.config.specs.q_error;
  s.samples = 3;
  VariantSummary v;
  v.label = "spec / continuous";
  v.statuses = {{"ok", 2}, {"diverged", 1}};
  v.success = {2, 3, 2.0 / 3.0, 0.2077, 0.9385};
  v.joint_success = {v.success};
  for (const char* metric :
       {"settle_time_q", "peak_torque", "chattering_index", "final_abs_q_error"}) {
    Percentiles p{false, 1.0, 2.0, 2.876764501497308, 3.0, std::numeric_limits<double>::infinity()};
    v.percentiles.push_back({metric, "s", {p}});
  }
  AnalyticCheck a;
  a.within_bound = 2;
  a.violation_count = 1;
  v.analytic_check = a;
  s.variants = {v};
  return s;
}

}  // namespace tsm::test
