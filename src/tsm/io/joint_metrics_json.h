#pragma once
// JointMetrics as JSON (the per-joint objects of `simulate --json` and of
// robustness checkpoints), and back. Settle times that were not held are
// null; a non-finite metric is written as null (JSON has no inf or NaN) and
// read back as +inf.
#include <nlohmann/json.hpp>

#include "tsm/sim/metric_table.h"
#include "tsm/sim/metrics.h"

namespace tsm {

nlohmann::json ToJson(const JointMetrics& m);
/// One stored or derived metric of `m`: a number, null for a time not held
/// (and for a non-finite number).
nlohmann::json MetricJson(Metric metric, const JointMetrics& m);
/// Throws nlohmann::json::exception when a field is missing or mistyped.
JointMetrics JointMetricsFromJson(const nlohmann::json& j);
/// What JointMetricsFromJson(ToJson(m)) gives, without the JSON: non-finite
/// metrics become +inf, non-finite times empty.
JointMetrics AsStored(const JointMetrics& m);

}  // namespace tsm
