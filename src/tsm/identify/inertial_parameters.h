#pragma once
// The ten standard inertial parameters of a rigid body, in which the inverse
// dynamics are linear (Atkeson, An & Hollerbach, "Estimation of inertial
// parameters of manipulator loads and links", IJRR 5(3), 1986):
//   π = (m, m c_x, m c_y, m c_z, Ī_xx, Ī_xy, Ī_xz, Ī_yy, Ī_yz, Ī_zz),
// with c the centre of mass and Ī the rotational inertia about the body
// frame's origin, both in the body frame: Ī = I_c + m (cᵀc 1 − c cᵀ).
//
// Physical consistency (Wensing, Kim & Slotine, "Linear matrix inequalities
// for physically consistent inertial parameter identification", IEEE RA-L
// 3(1), 2018): π belongs to a rigid body iff the pseudo-inertia
//   J = [Σ h; hᵀ m],  Σ = ½ tr(Ī) 1 − Ī,  h = m c,
// is positive definite. The log-Cholesky parameterisation (Rucker & Wensing,
// "Smooth parameterization of rigid-body inertia", IEEE RA-L 7(2), 2022)
// maps any θ ∈ R¹⁰ to such a J: J = U Uᵀ with U upper triangular,
//   U = e^α [e^d1 s12 s13 t1; 0 e^d2 s23 t2; 0 0 e^d3 t3; 0 0 0 1].
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <string>

#include "tsm/model/rigid_body_chain.h"

namespace tsm {

constexpr int kBodyParameters = 10;
using BodyParameters = Eigen::Matrix<double, kBodyParameters, 1>;

/// The name of parameter k (0..9) of a body: "m", "mcx", "mcy", "mcz", "Ixx", "Ixy", "Ixz",
/// "Iyy", "Iyz", "Izz" (Ī about the body frame's origin).
const std::string& BodyParameterName(int k);
/// The unit of parameter k: "kg", "kg·m" or "kg·m²".
const std::string& BodyParameterUnit(int k);

/// π of body i of the chain.
BodyParameters BodyParametersOf(const RigidBodyChain& chain, int i);
/// Whether SetBodyParameters takes π: m > 0, or m = 0 with h = 0 (a rotational
/// inertia without mass, as URDFs hold, e.g. the PUMA 560's link1).
bool SettableBodyParameters(const BodyParameters& pi);
/// Sets body i from π: m, c = h / m, I_c = Ī − m (cᵀc 1 − c cᵀ); a massless
/// inertia keeps c and takes I_c = Ī. Requires SettableBodyParameters(π).
void SetBodyParameters(RigidBodyChain& chain, int i, const BodyParameters& pi);

/// The smallest eigenvalue of the pseudo-inertia J(π) [kg·m²]: > 0 iff π is a rigid body's.
double PseudoInertiaMinEigenvalue(const BodyParameters& pi);

/// The nearest rigid body's π with a margin: the pseudo-inertia's eigenvalues raised to at
/// least 10⁻⁶ of the largest (a URDF may carry a massless body, a linear estimate an
/// inconsistent one), so that its Cholesky factor exists; `pi` itself when it has the margin.
BodyParameters NearestConsistent(const BodyParameters& pi);

/// θ of the log-Cholesky parameterisation whose π is `pi` (requires a consistent π).
BodyParameters LogCholeskyOf(const BodyParameters& pi);

/// π(θ): the pseudo-inertia U Uᵀ read back as (m, h, Ī). Templated for ceres::Jet.
template <class T>
std::array<T, kBodyParameters> BodyParametersFromLogCholesky(const T* theta) {
  using std::exp;
  const T a = exp(theta[0]);
  // U's entries (row-major, upper triangle), scaled by e^α.
  const T u00 = a * exp(theta[1]), u01 = a * theta[4], u02 = a * theta[6], u03 = a * theta[7];
  const T u11 = a * exp(theta[2]), u12 = a * theta[5], u13 = a * theta[8];
  const T u22 = a * exp(theta[3]), u23 = a * theta[9];
  const T u33 = a;
  // J = U Uᵀ: J_ij = Σ_k U_ik U_jk over k ≥ max(i, j).
  const T j00 = u00 * u00 + u01 * u01 + u02 * u02 + u03 * u03;
  const T j01 = u01 * u11 + u02 * u12 + u03 * u13, j02 = u02 * u22 + u03 * u23;
  const T j11 = u11 * u11 + u12 * u12 + u13 * u13, j12 = u12 * u22 + u13 * u23;
  const T j22 = u22 * u22 + u23 * u23;
  const T j03 = u03 * u33, j13 = u13 * u33, j23 = u23 * u33, j33 = u33 * u33;
  // Σ = J's upper-left block; Ī = tr(Σ) 1 − Σ.
  const T trace = j00 + j11 + j22;
  return {j33, j03, j13, j23, trace - j00, -j01, -j02, trace - j11, -j12, trace - j22};
}

}  // namespace tsm
