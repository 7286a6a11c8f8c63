#include "tsm/design/tube_memory.h"

#include <cmath>

namespace tsm {

TubeMemoryRule TubeMemoryRule::Of(const SampledMeasurement& m, double period) {
  TubeMemoryRule r;
  r.delay = static_cast<int>(std::lround(m.age / period));
  r.switches = m.command_switches;
  r.estimated = m.velocity_lag > 0.0;
  r.alpha = 1.0 - m.velocity_memory;
  r.e_error = m.e_error;
  r.edot_error = m.edot_error;
  r.period = period;
  return r;
}

BoxMemory BoxMemory::Start(const TubeMemoryRule& rule) {
  BoxMemory m;
  m.estimate_error = Symmetric(rule.edot_error);
  return m;
}

void BoxMemory::HullWith(const BoxMemory& other) {
  for (size_t j = 0; j < queued.size(); ++j) queued[j] = hull(queued[j], other.queued[j]);
  estimate_error = hull(estimate_error, other.estimate_error);
}

Box2 InputOf(const TubeMemoryRule& rule, const Box2& x, const BoxMemory& memory) {
  return {Widen(x.e, rule.e_error), x.edot + memory.estimate_error};
}

Enclosure Applied(const TubeMemoryRule& rule, const BoxMemory& memory, const Enclosure& computed,
                  const Enclosure& unactuated, int k) {
  if (rule.delay == 0) return computed;
  // c_j for j in [max(0, k − D), k]: the queue, then the one computed now
  const int first = std::max(0, k - rule.delay);
  auto command = [&](int j) {
    if (j < 0) return unactuated;
    const size_t at = static_cast<size_t>(j - first);
    return at < memory.queued.size() ? memory.queued[at] : computed;
  };
  const Enclosure older = command(k - rule.delay);
  return rule.switches ? hull(older, command(k - rule.delay + 1)) : older;
}

BoxMemory NextMemory(const TubeMemoryRule& rule, const BoxMemory& memory, const Enclosure& computed,
                     const Enclosure& applied, const Enclosure& qddot_ref, double w_bar, int k) {
  BoxMemory next;
  if (rule.delay > 0) {
    next.queued = memory.queued;
    next.queued.push_back(computed);
    if (k >= rule.delay) next.queued.erase(next.queued.begin());
  }
  if (!rule.estimated) {
    next.estimate_error = Symmetric(rule.edot_error);
    return next;
  }
  const double t = rule.period, a = rule.alpha;
  const Enclosure qddot = qddot_ref + applied + Symmetric(w_bar);
  const Enclosure error = (1.0 - a) * memory.estimate_error - ((1.0 - 0.5 * a) * t) * qddot +
                          Symmetric(a * 2.0 * rule.e_error / t);
  next.estimate_error = Widen(error, Slack(norm(error), 16));  // the rounding of its few operations
  return next;
}

}  // namespace tsm
