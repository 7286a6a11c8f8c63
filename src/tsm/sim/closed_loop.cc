#include "tsm/sim/closed_loop.h"

#include <string>

#include "tsm/common/error.h"

namespace tsm {
namespace {

void RequireSize(const std::string& field, long got, int n) {
  if (got != n) {
    throw InvalidArgument(field, "expected " + std::to_string(n) + " values (one per joint), got " +
                                     std::to_string(got));
  }
}

}  // namespace

void ClosedLoop::Validate() const {
  if (!plant || !reference || !controller) {
    throw InvalidArgument("closed_loop", "plant, reference and controller are all required");
  }
  const int n = dof();
  RequireSize("reference", reference->dof(), n);
  RequireSize("controller", controller->dof(), n);
  RequireSize("torque_limit", torque_limit.limit().size(), n);
  RequireSize("initial_state.q", q0.size(), n);
  RequireSize("initial_state.qdot", qdot0.size(), n);
  for (const auto& signal : disturbance.signals)
    RequireSize("disturbance.signals", signal->dof(), n);
  if (engine && engine->dof() != n) {
    throw InvalidArgument("engine", "the " + engine->name() + " engine has " +
                                        std::to_string(engine->dof()) + " joints, the plant " +
                                        std::to_string(n));
  }
}

Vec ClosedLoop::PlantAcceleration(double t, const Vec& q, const Vec& qdot, const Vec& tau) const {
  Vec qddot(dof());
  PlantAccelerationInto(MapOf(q), MapOf(qdot), tau, disturbance.Evaluate(t, dof()),
                        *plant->CreateData(), MapOf(qddot));
  return qddot;
}

}  // namespace tsm
