#include "tsm/io/joint_metrics_json.h"

#include <cmath>
#include <limits>

#include "tsm/json/json_vec.h"
#include "tsm/sim/metric_table.h"

namespace tsm {
namespace {

std::optional<double> OptionalTime(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<double>();
}

constexpr double kInf = std::numeric_limits<double>::infinity();

/// JSON has no inf or NaN (nlohmann writes null): null reads back as +inf.
double Number(const nlohmann::json& j) { return j.is_null() ? kInf : j.get<double>(); }

}  // namespace

nlohmann::json MetricJson(Metric metric, const JointMetrics& m) {
  const std::optional<double> v = ValueOf(metric, m);
  return IsTime(Info(metric)) ? ToJson(v) : nlohmann::json(*v);
}

nlohmann::json ToJson(const JointMetrics& m) {
  nlohmann::json out = nlohmann::json::object();
  for (const MetricInfo& i : MetricTable()) {
    if (IsStored(i)) out[std::string(i.name)] = MetricJson(i.id, m);
  }
  return out;
}

JointMetrics JointMetricsFromJson(const nlohmann::json& j) {
  JointMetrics m;
  for (const MetricInfo& i : MetricTable()) {
    if (!IsStored(i)) continue;
    const nlohmann::json& v = j.at(std::string(i.name));
    SetValue(i.id, m, IsTime(i) ? OptionalTime(v) : std::optional(Number(v)));
  }
  return m;
}

JointMetrics AsStored(const JointMetrics& m) {
  JointMetrics s = m;
  for (const MetricInfo& i : MetricTable()) {
    if (!IsStored(i)) continue;
    const std::optional<double> v = ValueOf(i.id, m);
    if (IsTime(i)) {
      SetValue(i.id, s, v && std::isfinite(*v) ? v : std::nullopt);
    } else {
      SetValue(i.id, s, std::isfinite(*v) ? *v : kInf);
    }
  }
  return s;
}

}  // namespace tsm
