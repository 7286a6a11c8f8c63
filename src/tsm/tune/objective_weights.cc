#include "tsm/tune/objective_weights.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace tsm {

ObjectiveWeights ObjectiveWeights::Only(Metric m) {
  ObjectiveWeights w;
  w.Set(m, 1.0);
  return w;
}

void ObjectiveWeights::Set(Metric m, double weight) {
  const MetricInfo& info = Info(m);
  if (info.objective.empty() || info.source == MetricSource::kCandidate)
    throw std::invalid_argument(std::string(info.name) + " is not a simulated objective");
  if (!(weight >= 0.0)) throw std::invalid_argument("objective weights are >= 0");
  terms_.erase(
      std::remove_if(terms_.begin(), terms_.end(), [m](const auto& t) { return t.first == m; }),
      terms_.end());
  if (weight == 0.0) return;
  terms_.emplace_back(m, weight);
  std::sort(terms_.begin(), terms_.end());
}

double ObjectiveWeights::Of(Metric m) const {
  for (const auto& [metric, weight] : terms_) {
    if (metric == m) return weight;
  }
  return 0.0;
}

std::string ObjectiveWeights::Name() const {
  std::string name;
  for (const auto& [metric, weight] : terms_) {
    if (!name.empty()) name += " + ";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g*", weight);
    name += (weight == 1.0 ? std::string() : std::string(buf)) + ObjectiveName(metric);
  }
  return name;
}

double WeightedObjective(const ObjectiveWeights& w, const std::vector<JointMetrics>& joints,
                         double horizon) {
  double sum = 0.0;
  for (const auto& [metric, weight] : w.terms()) {
    double worst = 0.0;
    for (const JointMetrics& m : joints)
      worst = std::max(worst, weight * ValueOr(metric, m, horizon));
    sum += worst;
  }
  return sum;
}

std::vector<double> ObjectiveParts(const ObjectiveWeights& w,
                                   const std::vector<JointMetrics>& joints, double horizon) {
  if (w.terms().size() != 1) return {};
  const auto [metric, weight] = w.terms().front();
  std::vector<double> parts;
  for (const JointMetrics& m : joints) parts.push_back(weight * ValueOr(metric, m, horizon));
  return parts;
}

}  // namespace tsm
