#include "tsm/identify/regressor.h"

#include <array>
#include <cmath>

#include "tsm/identify/inertial_parameters.h"
#include "tsm/model/rigid_body_dynamics.h"

namespace tsm {
namespace {

using V3 = rbd::Vec3<double>;
using M3 = rbd::Mat3<double>;

// The wrench columns (n, f) of one body: column k is ∂(n, f)/∂π_k.
struct BodyColumns {
  std::array<V3, kBodyParameters> n, f;
};

// Ī ω = L(ω) (Ixx, Ixy, Ixz, Iyy, Iyz, Izz): column k of L(ω) for Ī's parameter k.
V3 InertiaColumn(const V3& w, int k) {
  switch (k) {
    case 0:
      return {w.x, 0.0, 0.0};  // Ixx
    case 1:
      return {w.y, w.x, 0.0};  // Ixy
    case 2:
      return {w.z, 0.0, w.x};  // Ixz
    case 3:
      return {0.0, w.y, 0.0};  // Iyy
    case 4:
      return {0.0, w.z, w.y};  // Iyz
    default:
      return {0.0, 0.0, w.z};  // Izz
  }
}

V3 Unit(int axis) { return {axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0}; }

// Body wrench columns from its velocity (w, v) and acceleration (dw, dv) (the
// latter includes the fictitious base acceleration −a_g).
BodyColumns Columns(const V3& w, const V3& v, const V3& dw, const V3& dv) {
  using rbd::Cross;
  BodyColumns c;
  const V3 a = dv + Cross(w, v);  // the classical acceleration of the origin
  c.n[0] = rbd::Zero3<double>();
  c.f[0] = a;                    // ∂/∂m
  for (int k = 0; k < 3; ++k) {  // ∂/∂h_k
    const V3 e = Unit(k);
    c.f[1 + k] = Cross(dw, e) + Cross(w, Cross(w, e));
    c.n[1 + k] = Cross(e, a);  // h × a
  }
  for (int k = 0; k < 6; ++k) {  // ∂/∂Ī_k
    c.n[4 + k] = InertiaColumn(dw, k) + Cross(w, InertiaColumn(w, k));
    c.f[4 + k] = rbd::Zero3<double>();
  }
  return c;
}

double SmoothSign(double x, double v) { return v > 0.0 ? std::tanh(x / v) : (x > 0.0) - (x < 0.0); }

}  // namespace

int RegressorLayout::FrictionPerJoint() const {
  switch (friction) {
    case FrictionColumns::kNone:
      return 0;
    case FrictionColumns::kViscousCoulomb:
      return 2;
    case FrictionColumns::kViscousCoulombOffset:
      return 3;
  }
  return 0;
}

int RegressorLayout::Columns() const {
  return n * kBodyParameters + (rotor_inertia ? n : 0) + n * FrictionPerJoint();
}

int RegressorLayout::RotorColumn(int joint) const {
  return rotor_inertia ? n * kBodyParameters + joint : -1;
}

int RegressorLayout::FrictionColumn(int joint, int which) const {
  return n * kBodyParameters + (rotor_inertia ? n : 0) + joint * FrictionPerJoint() + which;
}

std::string RegressorLayout::ColumnName(int column) const {
  if (column < n * kBodyParameters) {
    return "body " + std::to_string(column / kBodyParameters + 1) + " " +
           BodyParameterName(column % kBodyParameters);
  }
  int rest = column - n * kBodyParameters;
  if (rotor_inertia) {
    if (rest < n) return "joint " + std::to_string(rest + 1) + " rotor_inertia";
    rest -= n;
  }
  static const char* kFriction[] = {"viscous", "coulomb", "offset"};
  return "joint " + std::to_string(rest / FrictionPerJoint() + 1) + " " +
         kFriction[rest % FrictionPerJoint()];
}

std::string RegressorLayout::ColumnUnit(int column) const {
  if (column < n * kBodyParameters) return BodyParameterUnit(column % kBodyParameters);
  int rest = column - n * kBodyParameters;
  if (rotor_inertia) {
    if (rest < n) return "kg·m²";
    rest -= n;
  }
  static const char* kUnits[] = {"N·m·s/rad", "N·m", "N·m"};
  return kUnits[rest % FrictionPerJoint()];
}

void InverseDynamicsRegressor(const RigidBodyChain& chain, const RegressorLayout& layout,
                              const Vec& q, const Vec& qdot, const Vec& qddot,
                              Eigen::Ref<Eigen::MatrixXd> rows) {
  using rbd::Cross;
  const int n = chain.n;
  rows.setZero();
  // Outward pass, as Rnea's.
  std::array<M3, kMaxDof> e;
  std::array<BodyColumns, kMaxDof> body;
  V3 w = rbd::Zero3<double>(), v = rbd::Zero3<double>(), dw = rbd::Zero3<double>();
  V3 dv = -rbd::Load<double>(chain.gravity);
  for (int i = 0; i < n; ++i) {
    e[i] = rbd::JointRotation(chain, i, q(i));
    const V3 r = rbd::Load<double>(chain.translation[i]);
    const V3 axis = rbd::Load<double>(chain.axis[i]);
    const V3 vj = qdot(i) * axis;
    const V3 v_parent = v - Cross(r, w), dv_parent = dv - Cross(r, dw);
    w = e[i] * w + vj;
    v = e[i] * v_parent;
    dw = e[i] * dw + qddot(i) * axis + Cross(w, vj);
    dv = e[i] * dv_parent + Cross(v, vj);
    body[i] = Columns(w, v, dw, dv);
  }
  // Inward: body i's columns reach joints i, i − 1, …, 0 through the force transforms.
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < kBodyParameters; ++k) {
      V3 fn = body[i].n[k], ff = body[i].f[k];
      for (int j = i; j >= 0; --j) {
        rows(j, i * kBodyParameters + k) = rbd::Dot(rbd::Load<double>(chain.axis[j]), fn);
        if (j > 0) rbd::ForceToParent(e[j], rbd::Load<double>(chain.translation[j]), fn, ff);
      }
    }
  }
  for (int j = 0; j < n; ++j) {
    if (layout.rotor_inertia) rows(j, layout.RotorColumn(j)) = qddot(j);
    if (layout.FrictionPerJoint() == 0) continue;
    const double v_smooth = layout.coulomb_velocity.size() ? layout.coulomb_velocity(j) : 0.0;
    rows(j, layout.FrictionColumn(j, 0)) = qdot(j);
    rows(j, layout.FrictionColumn(j, 1)) = SmoothSign(qdot(j), v_smooth);
    if (layout.FrictionPerJoint() == 3) rows(j, layout.FrictionColumn(j, 2)) = 1.0;
  }
}

Eigen::VectorXd ParametersOf(const RigidBodyChain& chain, const RegressorLayout& layout,
                             const Vec& viscous, const Vec& coulomb, const Vec& offset) {
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(layout.Columns());
  for (int i = 0; i < chain.n; ++i) {
    phi.segment<kBodyParameters>(i * kBodyParameters) = BodyParametersOf(chain, i);
    if (layout.rotor_inertia) phi(layout.RotorColumn(i)) = chain.rotor_inertia[i];
    if (layout.FrictionPerJoint() == 0) continue;
    phi(layout.FrictionColumn(i, 0)) = viscous.size() ? viscous(i) : 0.0;
    phi(layout.FrictionColumn(i, 1)) = coulomb.size() ? coulomb(i) : 0.0;
    if (layout.FrictionPerJoint() == 3)
      phi(layout.FrictionColumn(i, 2)) = offset.size() ? offset(i) : 0.0;
  }
  return phi;
}

}  // namespace tsm
