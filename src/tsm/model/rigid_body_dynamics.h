#pragma once
// Rigid-body dynamics of a serial revolute chain (tsm/model/rigid_body_chain.h),
// after R. Featherstone, "Rigid Body Dynamics Algorithms" (RBDA), Springer 2008:
//   Rnea — inverse dynamics τ = M(q) q̈ + C(q, q̇) q̇ + G(q), RNEA, Table 5.1;
//   Crba — the joint-space inertia matrix M(q), CRBA, Table 6.2;
//   Aba  — forward dynamics q̈ = M(q)⁻¹ (τ − C q̇ − G), ABA, Table 7.1.
// Each includes the rotor inertia J_i: τ_i gains J_i q̈_i, M_ii gains J_i.
//
// Templates on the scalar S: double, or ceres::Jet for automatic derivatives.
// This header does not include Ceres; sin and cos are found by argument-
// dependent lookup, and the model's doubles are converted to S explicitly, so
// no mixed-scalar Eigen expression is needed.
//
// Spatial vectors (RBDA chapter 2) are kept as pairs of 3-vectors in body
// coordinates: motion (ω, v) — angular velocity and the linear velocity of
// the body point at the frame origin — and force (n, f) — moment about the
// origin and resultant. The Plücker transform ^iX_λ(i) from the parent's
// coordinates to body i's is held as (E, r) of RBDA Table 2.2, plx(E, r) =
// [E 0; −E r× E], never as a 6 x 6 matrix: E rotates parent into body
// coordinates (the transpose of the child's orientation) and r locates body
// i's origin in the parent. The motion subspace of revolute joint i is
// S_i = (axis_i, 0) in body coordinates, so S_iᵀ f is axis_i · n and I S_i
// needs only the first three columns of I. A rigid-body inertia is used in
// the compact form (m, c, I_c) or (m, h = m c, Ī) (Ī about the frame origin),
// an articulated-body inertia as its three 3 x 3 blocks.
//
// Every call works in the caller's RigidBodyWorkspace (fixed-size members),
// so nothing allocates; a workspace serves any chain, but not two threads.
#include <Eigen/Core>
#include <array>
#include <cassert>
#include <cmath>

#include "tsm/common/types.h"
#include "tsm/model/rigid_body_chain.h"

namespace tsm {

/// Joint-space vector and matrix of scalar S (n <= kMaxDof entries, on the stack).
template <class S>
using VecS = Eigen::Matrix<S, Eigen::Dynamic, 1, 0, kMaxDof, 1>;
template <class S>
using MatS = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDof, kMaxDof>;

/// Per-run scratch of Rnea, Crba and Aba: one entry per body.
template <class S>
struct RigidBodyWorkspace {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  std::array<Mat3, kMaxDof> E;    ///< rotation of ^iX_λ(i) (parent → body coordinates)
  std::array<Vec3, kMaxDof> n;    ///< RNEA: joint force, moment; ABA: bias force pᴬ, moment
  std::array<Vec3, kMaxDof> f;    ///< RNEA: joint force, resultant; ABA: bias force pᴬ, resultant
  std::array<Vec3, kMaxDof> cw;   ///< ABA: velocity-product acceleration c_i, angular
  std::array<Vec3, kMaxDof> cv;   ///< ABA: c_i, linear
  std::array<Mat3, kMaxDof> A;    ///< CRBA: composite Ī; ABA: articulated inertia, upper-left block
  std::array<Mat3, kMaxDof> B;    ///< ABA: articulated inertia, upper-right block
  std::array<Mat3, kMaxDof> C;    ///< ABA: articulated inertia, lower-right block
  std::array<Vec3, kMaxDof> h;    ///< CRBA: composite first moment m c
  std::array<S, kMaxDof> m;       ///< CRBA: composite mass
  std::array<Vec3, kMaxDof> Uw;   ///< ABA: U_i = Iᴬ_i S_i, angular
  std::array<Vec3, kMaxDof> Uv;   ///< ABA: U_i, linear
  std::array<S, kMaxDof> D;       ///< ABA: D_i = S_iᵀ U_i + J_i
  std::array<S, kMaxDof> u;       ///< ABA: u_i = τ_i − S_iᵀ pᴬ_i
};

namespace rbd_internal {

template <class S>
using Vec3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Mat3 = Eigen::Matrix<S, 3, 3>;

// a × b, written out (Eigen's cross needs <Eigen/Geometry>, and this inlines).
template <class S, class A, class B>
inline Vec3<S> Cross(const A& a, const B& b) {
  return Vec3<S>(a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2),
                 a(0) * b(1) - a(1) * b(0));
}

// r× M: each column of M crossed with r from the left.
template <class S>
inline Mat3<S> CrossCols(const Vec3<S>& r, const Mat3<S>& m) {
  Mat3<S> out;
  for (int j = 0; j < 3; ++j) out.col(j) = Cross<S>(r, m.col(j));
  return out;
}

// M r×: row k of the product is (row_k(M) × r)ᵀ.
template <class S>
inline Mat3<S> CrossRows(const Mat3<S>& m, const Vec3<S>& r) {
  Mat3<S> out;
  for (int k = 0; k < 3; ++k) out.row(k) = Cross<S>(m.row(k), r).transpose();
  return out;
}

template <class S>
inline Vec3<S> ToS(const Eigen::Vector3d& x) {
  return x.template cast<S>();
}
template <class S>
inline Mat3<S> ToS(const Eigen::Matrix3d& x) {
  return x.template cast<S>();
}

// E of ^iX_λ(i) = X_J X_T = rot(Rot(a, q)ᵀ) plx(rotationᵀ, translation) (RBDA chapter 4, the
// transforms of Table 2.2): E = Rot(a, q)ᵀ rotationᵀ, with Rodrigues' formula
// Rot(a, q)ᵀ = c 1 − s a× + (1 − c) a aᵀ.
template <class S>
inline void JointRotation(const RigidBodyChain& model, int i, const S& qi, Mat3<S>& e) {
  using std::cos;
  using std::sin;
  const S c = cos(qi), s = sin(qi);
  const Vec3<S> a = ToS<S>(model.axis[i]);
  const S one_c = S(1.0) - c;
  Mat3<S> rot_t;  // Rot(a, q)ᵀ
  rot_t(0, 0) = c + one_c * a(0) * a(0);
  rot_t(1, 1) = c + one_c * a(1) * a(1);
  rot_t(2, 2) = c + one_c * a(2) * a(2);
  const S xy = one_c * a(0) * a(1), xz = one_c * a(0) * a(2), yz = one_c * a(1) * a(2);
  const S sx = s * a(0), sy = s * a(1), sz = s * a(2);
  rot_t(0, 1) = xy + sz;
  rot_t(1, 0) = xy - sz;
  rot_t(0, 2) = xz - sy;
  rot_t(2, 0) = xz + sy;
  rot_t(1, 2) = yz + sx;
  rot_t(2, 1) = yz - sx;
  e.noalias() = rot_t * ToS<S>(model.rotation[i]).transpose();
}

// (n, f) = I (x_w, x_v) for the rigid body i with mass m, centre of mass c and I_c about it:
// f = m (x_v − c × x_w) and n = I_c x_w + c × f: the spatial inertia
// [I_c − m c× c×, m c×; −m c×, m 1] (RBDA chapter 2) applied without forming its blocks.
template <class S>
inline void ApplyInertia(const RigidBodyChain& model, int i, const Vec3<S>& xw, const Vec3<S>& xv,
                         Vec3<S>& n, Vec3<S>& f) {
  const Vec3<S> c = ToS<S>(model.com[i]);
  f = S(model.mass[i]) * (xv - Cross<S>(c, xw));
  n = ToS<S>(model.inertia_com[i]) * xw + Cross<S>(c, f);
}

// Ī = I_c − m c× c× = I_c + m (|c|² 1 − c cᵀ): rotational inertia about body i's origin.
template <class S>
inline Mat3<S> InertiaAtOrigin(const RigidBodyChain& model, int i) {
  const Vec3<S> c = ToS<S>(model.com[i]);
  const S m = S(model.mass[i]);
  Mat3<S> out = ToS<S>(model.inertia_com[i]) - m * c * c.transpose();
  const S mc2 = m * c.squaredNorm();
  for (int k = 0; k < 3; ++k) out(k, k) += mc2;
  return out;
}

// Body i's force (n, f) in its parent's coordinates: ^λX*_i f = plx(E, r)ᵀ f, i.e.
// (Eᵀ n + r × Eᵀ f, Eᵀ f).
template <class S>
inline void ForceToParent(const Mat3<S>& e, const Vec3<S>& r, const Vec3<S>& n,
                          const Vec3<S>& f, Vec3<S>& n_parent, Vec3<S>& f_parent) {
  f_parent.noalias() = e.transpose() * f;
  n_parent.noalias() = e.transpose() * n;
  n_parent += Cross<S>(r, f_parent);
}

}  // namespace rbd_internal

/// Inverse dynamics by the recursive Newton–Euler algorithm (RNEA, Table 5.1):
/// τ = M(q) q̈ + C(q, q̇) q̇ + G(q), rotor inertia included. With q̈ = 0 it is C q̇ + G, with
/// q̇ = q̈ = 0 it is G: gravity enters as the fictitious base acceleration a_0 = −a_g.
template <class S>
void Rnea(const RigidBodyChain& model, const VecS<S>& q, const VecS<S>& qd, const VecS<S>& qdd,
          RigidBodyWorkspace<S>& ws, VecS<S>& tau) {
  using rbd_internal::Cross;
  using rbd_internal::ToS;
  using V3 = rbd_internal::Vec3<S>;
  const int n = model.n;
  assert(q.size() == n && qd.size() == n && qdd.size() == n);
  // Outward pass: v_i = X_i v_λ + S_i q̇_i, a_i = X_i a_λ + S_i q̈_i + v_i × S_i q̇_i (c_J = 0
  // for a revolute joint), f_i = I_i a_i + v_i ×* I_i v_i.
  V3 w = V3::Zero(), v = V3::Zero(), dw = V3::Zero();
  V3 dv = -ToS<S>(model.gravity);
  for (int i = 0; i < n; ++i) {
    rbd_internal::JointRotation(model, i, q(i), ws.E[i]);
    const auto& e = ws.E[i];
    const V3 r = ToS<S>(model.translation[i]);
    const V3 axis = ToS<S>(model.axis[i]);
    const V3 vj = axis * qd(i);  // S_i q̇_i, angular part (its linear part is 0)
    // X_i m = (E m_w, E (m_v − r × m_w)), RBDA Table 2.2.
    const V3 dv_parent = dv - Cross<S>(r, dw);
    const V3 v_parent = v - Cross<S>(r, w);
    w = e * w + vj;
    v = e * v_parent;
    dw = e * dw + axis * qdd(i) + Cross<S>(w, vj);
    dv = e * dv_parent + Cross<S>(v, vj);
    // f = I a + v ×* (I v), with v ×* (h_n, h_f) = (ω × h_n + v × h_f, ω × h_f).
    V3 hn, hf;
    rbd_internal::ApplyInertia(model, i, w, v, hn, hf);
    rbd_internal::ApplyInertia(model, i, dw, dv, ws.n[i], ws.f[i]);
    ws.n[i] += Cross<S>(w, hn) + Cross<S>(v, hf);
    ws.f[i] += Cross<S>(w, hf);
  }
  // Inward pass: τ_i = S_iᵀ f_i (+ J_i q̈_i), f_λ += ^λX*_i f_i.
  tau.resize(n);
  for (int i = n - 1; i >= 0; --i) {
    tau(i) = ToS<S>(model.axis[i]).dot(ws.n[i]) + S(model.rotor_inertia[i]) * qdd(i);
    if (i > 0) {
      V3 np, fp;
      rbd_internal::ForceToParent<S>(ws.E[i], ToS<S>(model.translation[i]), ws.n[i], ws.f[i], np,
                                     fp);
      ws.n[i - 1] += np;
      ws.f[i - 1] += fp;
    }
  }
}

/// The joint-space inertia matrix M(q), rotor inertia on its diagonal, by the composite-
/// rigid-body algorithm (CRBA, Table 6.2). M is symmetric exactly (each off-diagonal entry is
/// computed once).
template <class S>
void Crba(const RigidBodyChain& model, const VecS<S>& q, RigidBodyWorkspace<S>& ws,
          MatS<S>& M) {
  using rbd_internal::Cross;
  using rbd_internal::ToS;
  using V3 = rbd_internal::Vec3<S>;
  using M3 = rbd_internal::Mat3<S>;
  const int n = model.n;
  assert(q.size() == n);
  for (int i = 0; i < n; ++i) {
    rbd_internal::JointRotation(model, i, q(i), ws.E[i]);
    ws.m[i] = S(model.mass[i]);
    ws.h[i] = ws.m[i] * ToS<S>(model.com[i]);
    ws.A[i] = rbd_internal::InertiaAtOrigin<S>(model, i);
  }
  // Composite inertias, tip to base: I^c_λ += ^λX*_i I^c_i ^iX_λ. In compact form, with
  // y = Eᵀ h (RBDA's transform of a rigid-body inertia): m_λ += m, h_λ += y + m r,
  // Ī_λ += Eᵀ Ī E − r× y× − (y + m r)× r×
  //      = Eᵀ Ī E + 2 (r·y) 1 − y rᵀ − r yᵀ + m (|r|² 1 − r rᵀ).
  for (int i = n - 1; i > 0; --i) {
    const M3& e = ws.E[i];
    const V3 r = ToS<S>(model.translation[i]);
    const S m = ws.m[i];
    const V3 y = e.transpose() * ws.h[i];
    const V3 mr = m * r;
    M3 ib = e.transpose() * ws.A[i] * e;
    ib -= y * r.transpose() + r * y.transpose() + mr * r.transpose();
    const S diag = S(2.0) * r.dot(y) + mr.dot(r);
    for (int k = 0; k < 3; ++k) ib(k, k) += diag;
    ws.m[i - 1] += m;
    ws.h[i - 1] += y + mr;
    ws.A[i - 1] += ib;
  }
  // F = I^c_i S_i = (Ī a, a × h); H_ii = S_iᵀ F (+ J_i); then F = ^λX*_j F up the chain,
  // H_ij = H_ji = S_jᵀ F.
  M.resize(n, n);
  for (int i = 0; i < n; ++i) {
    const V3 a = ToS<S>(model.axis[i]);
    V3 fn = ws.A[i] * a;
    V3 ff = Cross<S>(a, ws.h[i]);
    M(i, i) = a.dot(fn) + S(model.rotor_inertia[i]);
    for (int j = i; j > 0; --j) {
      V3 np, fp;
      rbd_internal::ForceToParent<S>(ws.E[j], ToS<S>(model.translation[j]), fn, ff, np, fp);
      fn = np;
      ff = fp;
      M(i, j - 1) = ToS<S>(model.axis[j - 1]).dot(fn);
      M(j - 1, i) = M(i, j - 1);
    }
  }
}

/// Forward dynamics by the articulated-body algorithm (ABA, Table 7.1):
/// q̈ = (M + diag J)⁻¹ (τ − C q̇ − G) in O(n), with the rotor inertia added to D_i.
template <class S>
void Aba(const RigidBodyChain& model, const VecS<S>& q, const VecS<S>& qd, const VecS<S>& tau,
         RigidBodyWorkspace<S>& ws, VecS<S>& qdd) {
  using rbd_internal::Cross;
  using rbd_internal::CrossCols;
  using rbd_internal::CrossRows;
  using rbd_internal::ToS;
  using V3 = rbd_internal::Vec3<S>;
  using M3 = rbd_internal::Mat3<S>;
  const int n = model.n;
  assert(q.size() == n && qd.size() == n && tau.size() == n);
  // Pass 1, outward: v_i = X_i v_λ + S_i q̇_i, c_i = v_i × S_i q̇_i, Iᴬ_i = I_i,
  // pᴬ_i = v_i ×* I_i v_i. Iᴬ = [A B; Bᵀ C] maps (ω, v) to (A ω + B v, Bᵀ ω + C v); a rigid
  // body's is A = Ī, B = h×, C = m 1.
  V3 w = V3::Zero(), v = V3::Zero();
  for (int i = 0; i < n; ++i) {
    rbd_internal::JointRotation(model, i, q(i), ws.E[i]);
    const M3& e = ws.E[i];
    const V3 r = ToS<S>(model.translation[i]);
    const V3 vj = ToS<S>(model.axis[i]) * qd(i);
    const V3 v_parent = v - Cross<S>(r, w);
    w = e * w + vj;
    v = e * v_parent;
    ws.cw[i] = Cross<S>(w, vj);
    ws.cv[i] = Cross<S>(v, vj);
    V3 hn, hf;
    rbd_internal::ApplyInertia(model, i, w, v, hn, hf);
    ws.n[i] = Cross<S>(w, hn) + Cross<S>(v, hf);
    ws.f[i] = Cross<S>(w, hf);
    const S m = S(model.mass[i]);
    const V3 h = m * ToS<S>(model.com[i]);
    ws.A[i] = rbd_internal::InertiaAtOrigin<S>(model, i);
    ws.B[i] << S(0.0), -h(2), h(1), h(2), S(0.0), -h(0), -h(1), h(0), S(0.0);
    ws.C[i].setZero();
    ws.C[i].diagonal().setConstant(m);
  }
  // Pass 2, inward: U_i = Iᴬ_i S_i, D_i = S_iᵀ U_i + J_i, u_i = τ_i − S_iᵀ pᴬ_i; then
  // Iᵃ = Iᴬ_i − U_i U_iᵀ / D_i, pᵃ = pᴬ_i + Iᵃ c_i + U_i u_i / D_i, and
  // Iᴬ_λ += ^λX*_i Iᵃ ^iX_λ, pᴬ_λ += ^λX*_i pᵃ.
  for (int i = n - 1; i >= 0; --i) {
    const V3 a = ToS<S>(model.axis[i]);
    ws.Uw[i].noalias() = ws.A[i] * a;
    ws.Uv[i].noalias() = ws.B[i].transpose() * a;
    ws.D[i] = a.dot(ws.Uw[i]) + S(model.rotor_inertia[i]);
    ws.u[i] = tau(i) - a.dot(ws.n[i]);
    if (i == 0) break;
    const S inv_d = S(1.0) / ws.D[i];
    const V3 uw_d = ws.Uw[i] * inv_d, uv_d = ws.Uv[i] * inv_d;
    const M3 ia = ws.A[i] - uw_d * ws.Uw[i].transpose();
    const M3 ib = ws.B[i] - uw_d * ws.Uv[i].transpose();
    const M3 ic = ws.C[i] - uv_d * ws.Uv[i].transpose();
    const V3& cw = ws.cw[i];
    const V3& cv = ws.cv[i];
    const V3 pn = ws.n[i] + ia * cw + ib * cv + uw_d * ws.u[i];
    const V3 pf = ws.f[i] + ib.transpose() * cw + ic * cv + uv_d * ws.u[i];
    // plx(E, r)ᵀ [A B; Bᵀ C] plx(E, r): with A' = Eᵀ A E (B', C' alike),
    // C_λ += C', B_λ += B' + r× C', A_λ += A' + r× B'ᵀ − (B' + r× C') r×.
    const M3& e = ws.E[i];
    const V3 r = ToS<S>(model.translation[i]);
    const M3 a2 = e.transpose() * ia * e;
    const M3 b2 = e.transpose() * ib * e;
    const M3 c2 = e.transpose() * ic * e;
    const M3 b_parent = b2 + CrossCols<S>(r, c2);
    ws.C[i - 1] += c2;
    ws.B[i - 1] += b_parent;
    ws.A[i - 1] += a2 + CrossCols<S>(r, M3(b2.transpose())) - CrossRows<S>(b_parent, r);
    V3 np, fp;
    rbd_internal::ForceToParent<S>(e, r, pn, pf, np, fp);
    ws.n[i - 1] += np;
    ws.f[i - 1] += fp;
  }
  // Pass 3, outward: a' = X_i a_λ + c_i, q̈_i = (u_i − U_iᵀ a') / D_i, a_i = a' + S_i q̈_i,
  // from a_0 = −a_g.
  qdd.resize(n);
  V3 dw = V3::Zero();
  V3 dv = -ToS<S>(model.gravity);
  for (int i = 0; i < n; ++i) {
    const M3& e = ws.E[i];
    const V3 dv_parent = dv - Cross<S>(ToS<S>(model.translation[i]), dw);
    dw = e * dw + ws.cw[i];
    dv = e * dv_parent + ws.cv[i];
    qdd(i) = (ws.u[i] - ws.Uw[i].dot(dw) - ws.Uv[i].dot(dv)) / ws.D[i];
    dw += ToS<S>(model.axis[i]) * qdd(i);
  }
}

}  // namespace tsm
