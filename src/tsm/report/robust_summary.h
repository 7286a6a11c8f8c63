#pragma once
// summary.json of a robustness study, built from its configuration and its
// records alone (so a resumed run, merged shards and one run agree), and the
// short text printed at the end of `tsm-tune robust`.
//
// Per variant: success rate against the specs (AccuracySpecs::JointMeets on
// a completed run) per joint and overall with a 95 % Wilson interval;
// percentiles (p5, p50, p95, p99, max; a settle time not held counts as +∞
// and shows as null) of settle times, peak torque, chattering index, final
// |q̃|, |q̃̇|, |s| and the realized lumped disturbance; the analytic check;
// the worst samples.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tsm/io/robust_checkpoint.h"

namespace tsm {

/// Relative slack when comparing a simulated value with an analytic bound.
inline constexpr double kBoundTolerance = 1e-9;

nlohmann::json RobustSummaryJson(const nlohmann::json& config,
                                 const std::vector<SampleRecord>& records, const Shard& shard);

/// A few lines per variant: success rate and interval, p95 of the main
/// metrics, analytic-check findings.
std::string FormatRobustSummary(const nlohmann::json& summary);

}  // namespace tsm
