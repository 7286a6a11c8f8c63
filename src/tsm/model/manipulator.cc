#include "tsm/model/manipulator.h"

namespace tsm {

std::unique_ptr<ManipulatorData> Manipulator::CreateData() const {
  return std::make_unique<ManipulatorData>(dof());
}

std::vector<JointInfo> Manipulator::joints() const {
  std::vector<JointInfo> joints(static_cast<size_t>(dof()));
  for (size_t i = 0; i < joints.size(); ++i) joints[i].name = "joint" + std::to_string(i + 1);
  return joints;
}

std::optional<Mat> Manipulator::CoriolisMatrix(const Vec& /*q*/, const Vec& /*qdot*/) const {
  return std::nullopt;
}

std::optional<double> Manipulator::PotentialEnergy(const Vec& /*q*/) const { return std::nullopt; }

void Manipulator::DoForwardDynamics(const double* q_in, const double* qdot_in, const Vec& tau,
                                    ManipulatorData& data, double* qddot) const {
  const int n = static_cast<int>(tau.size());
  const Vec q = ConstVecMap(q_in, n), qdot = ConstVecMap(qdot_in, n);  // as the other hooks take
  data.m = DoM(q, data);
  data.llt.compute(data.m);
  VecMap(qddot, n) = data.llt.solve(tau - DoCoriolisTorque(q, qdot, data) - DoG(q, data));
}

Vec Manipulator::DoInverseDynamics(const Vec& q, const Vec& qdot, const Vec& qddot,
                                   ManipulatorData& data) const {
  return DoM(q, data) * qddot + DoCoriolisTorque(q, qdot, data) + DoG(q, data);
}

Mat Manipulator::M(const Vec& q) const { return M(q, *CreateData()); }

Vec Manipulator::G(const Vec& q) const { return G(q, *CreateData()); }

Vec Manipulator::CoriolisTorque(const Vec& q, const Vec& qdot) const {
  return CoriolisTorque(q, qdot, *CreateData());
}

Vec Manipulator::ForwardDynamics(const Vec& q, const Vec& qdot, const Vec& tau) const {
  return ForwardDynamics(q, qdot, tau, *CreateData());
}

Vec Manipulator::InverseDynamics(const Vec& q, const Vec& qdot, const Vec& qddot) const {
  return InverseDynamics(q, qdot, qddot, *CreateData());
}

double Manipulator::KineticEnergy(const Vec& q, const Vec& qdot) const {
  return 0.5 * qdot.dot(M(q) * qdot);
}

}  // namespace tsm
