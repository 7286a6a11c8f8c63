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
// dependent lookup, and the model's doubles are converted to S where loaded.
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
// The 3-vectors and 3 x 3 matrices are rbd::Vec3 and rbd::Mat3, whose
// arithmetic is written out: Eigen vectorises a 3-vector as two lanes plus
// one, and the mix of packet and scalar stores and loads between the steps of
// a recursion stalls store-to-load forwarding; the written-out forms run the
// three recursions about 1.4–1.5 times faster (tests/benchmarks/dynamics_bench.cc).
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

namespace rbd {

/// A 3-vector of S.
template <class S>
struct Vec3 {
  S x, y, z;
};

/// A 3 x 3 matrix of S, row-major: m[row][column].
template <class S>
struct Mat3 {
  S m[3][3];
  S& operator()(int i, int j) { return m[i][j]; }
  const S& operator()(int i, int j) const { return m[i][j]; }
};

template <class S>
inline Vec3<S> Zero3() {
  return {S(0.0), S(0.0), S(0.0)};
}
template <class S>
inline Vec3<S> operator+(const Vec3<S>& a, const Vec3<S>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class S>
inline Vec3<S> operator-(const Vec3<S>& a, const Vec3<S>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class S>
inline Vec3<S> operator-(const Vec3<S>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class S>
inline Vec3<S> operator*(const S& s, const Vec3<S>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class S>
inline Vec3<S>& operator+=(Vec3<S>& a, const Vec3<S>& b) {
  a.x += b.x;
  a.y += b.y;
  a.z += b.z;
  return a;
}
template <class S>
inline S Dot(const Vec3<S>& a, const Vec3<S>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class S>
inline Vec3<S> Cross(const Vec3<S>& a, const Vec3<S>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// M v and Mᵀ v.
template <class S>
inline Vec3<S> operator*(const Mat3<S>& a, const Vec3<S>& v) {
  return {a(0, 0) * v.x + a(0, 1) * v.y + a(0, 2) * v.z,
          a(1, 0) * v.x + a(1, 1) * v.y + a(1, 2) * v.z,
          a(2, 0) * v.x + a(2, 1) * v.y + a(2, 2) * v.z};
}
template <class S>
inline Vec3<S> MulT(const Mat3<S>& a, const Vec3<S>& v) {
  return {a(0, 0) * v.x + a(1, 0) * v.y + a(2, 0) * v.z,
          a(0, 1) * v.x + a(1, 1) * v.y + a(2, 1) * v.z,
          a(0, 2) * v.x + a(1, 2) * v.y + a(2, 2) * v.z};
}
template <class S>
inline Mat3<S> operator*(const Mat3<S>& a, const Mat3<S>& b) {
  Mat3<S> c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
  return c;
}
// Aᵀ B.
template <class S>
inline Mat3<S> MulT(const Mat3<S>& a, const Mat3<S>& b) {
  Mat3<S> c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c(i, j) = a(0, i) * b(0, j) + a(1, i) * b(1, j) + a(2, i) * b(2, j);
  return c;
}
template <class S>
inline Mat3<S> Transpose(const Mat3<S>& a) {
  Mat3<S> c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c(i, j) = a(j, i);
  return c;
}
template <class S>
inline Mat3<S>& operator+=(Mat3<S>& a, const Mat3<S>& b) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a(i, j) += b(i, j);
  return a;
}
template <class S>
inline Mat3<S> operator+(Mat3<S> a, const Mat3<S>& b) {
  return a += b;
}
template <class S>
inline Mat3<S> operator-(const Mat3<S>& a, const Mat3<S>& b) {
  Mat3<S> c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c(i, j) = a(i, j) - b(i, j);
  return c;
}
// A − u wᵀ, a rank-one update.
template <class S>
inline Mat3<S> MinusOuter(const Mat3<S>& a, const Vec3<S>& u, const Vec3<S>& w) {
  const S uu[3] = {u.x, u.y, u.z};
  Mat3<S> c;
  for (int i = 0; i < 3; ++i) {
    c(i, 0) = a(i, 0) - uu[i] * w.x;
    c(i, 1) = a(i, 1) - uu[i] * w.y;
    c(i, 2) = a(i, 2) - uu[i] * w.z;
  }
  return c;
}
// Eᵀ A E for a symmetric A: the upper triangle, mirrored.
template <class S>
inline Mat3<S> CongruenceT(const Mat3<S>& e, const Mat3<S>& a) {
  const Mat3<S> ae = a * e;
  Mat3<S> c;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      c(i, j) = e(0, i) * ae(0, j) + e(1, i) * ae(1, j) + e(2, i) * ae(2, j);
      c(j, i) = c(i, j);
    }
  return c;
}
// r× A: every column of A crossed with r from the left.
template <class S>
inline Mat3<S> CrossCols(const Vec3<S>& r, const Mat3<S>& a) {
  Mat3<S> c;
  for (int j = 0; j < 3; ++j) {
    c(0, j) = r.y * a(2, j) - r.z * a(1, j);
    c(1, j) = r.z * a(0, j) - r.x * a(2, j);
    c(2, j) = r.x * a(1, j) - r.y * a(0, j);
  }
  return c;
}
// A r×: row i of the product is (row_i(A) × r)ᵀ.
template <class S>
inline Mat3<S> CrossRows(const Mat3<S>& a, const Vec3<S>& r) {
  Mat3<S> c;
  for (int i = 0; i < 3; ++i) {
    c(i, 0) = a(i, 1) * r.z - a(i, 2) * r.y;
    c(i, 1) = a(i, 2) * r.x - a(i, 0) * r.z;
    c(i, 2) = a(i, 0) * r.y - a(i, 1) * r.x;
  }
  return c;
}

template <class S>
inline Vec3<S> Load(const Eigen::Vector3d& v) {
  return {S(v.x()), S(v.y()), S(v.z())};
}
template <class S>
inline Mat3<S> Load(const Eigen::Matrix3d& a) {
  Mat3<S> c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c(i, j) = S(a(i, j));
  return c;
}

}  // namespace rbd

/// Per-run scratch of Rnea, Crba and Aba: one entry per body.
template <class S>
struct RigidBodyWorkspace {
  using Vec3 = rbd::Vec3<S>;
  using Mat3 = rbd::Mat3<S>;
  std::array<Mat3, kMaxDof> E;   ///< rotation of ^iX_λ(i) (parent → body coordinates)
  std::array<Vec3, kMaxDof> n;   ///< RNEA: body force I a + v ×* I v, moment; ABA: pᴬ, moment
  std::array<Vec3, kMaxDof> f;   ///< RNEA: the body force, resultant; ABA: pᴬ, resultant
  std::array<Vec3, kMaxDof> cw;  ///< ABA: velocity-product acceleration c_i, angular
  std::array<Vec3, kMaxDof> cv;  ///< ABA: c_i, linear
  std::array<Mat3, kMaxDof> A;   ///< CRBA: composite Ī; ABA: articulated inertia, upper left
  std::array<Mat3, kMaxDof> B;   ///< ABA: articulated inertia, upper right
  std::array<Mat3, kMaxDof> C;   ///< ABA: articulated inertia, lower right
  std::array<Vec3, kMaxDof> h;   ///< CRBA: composite first moment m c
  std::array<S, kMaxDof> m;      ///< CRBA: composite mass
  std::array<Vec3, kMaxDof> Uw;  ///< ABA: U_i = Iᴬ_i S_i, angular
  std::array<Vec3, kMaxDof> Uv;  ///< ABA: U_i, linear
  std::array<S, kMaxDof> D;      ///< ABA: D_i = S_iᵀ U_i + J_i
  std::array<S, kMaxDof> u;      ///< ABA: u_i = τ_i − S_iᵀ pᴬ_i
};

namespace rbd {

// E of ^iX_λ(i) = X_J X_T = rot(Rot(a, q)ᵀ) plx(rotationᵀ, translation) (RBDA chapter 4, the
// transforms of Table 2.2): E = Rot(a, q)ᵀ rotationᵀ, with Rodrigues' formula
// Rot(a, q)ᵀ = c 1 − s a× + (1 − c) a aᵀ.
template <class S>
inline Mat3<S> JointRotation(const RigidBodyChain& model, int i, const S& qi) {
  using std::cos;
  using std::sin;
  const S c = cos(qi), s = sin(qi);  // one sincos call for a double (GCC pairs them)
  const Vec3<S> a = Load<S>(model.axis[i]);
  const S one_c = S(1.0) - c;
  const S xy = one_c * a.x * a.y, xz = one_c * a.x * a.z, yz = one_c * a.y * a.z;
  const S sx = s * a.x, sy = s * a.y, sz = s * a.z;
  Mat3<S> rot_t;  // Rot(a, q)ᵀ
  rot_t(0, 0) = c + one_c * a.x * a.x;
  rot_t(1, 1) = c + one_c * a.y * a.y;
  rot_t(2, 2) = c + one_c * a.z * a.z;
  rot_t(0, 1) = xy + sz;
  rot_t(1, 0) = xy - sz;
  rot_t(0, 2) = xz - sy;
  rot_t(2, 0) = xz + sy;
  rot_t(1, 2) = yz + sx;
  rot_t(2, 1) = yz - sx;
  Mat3<S> e;  // rot_t rotationᵀ
  const Eigen::Matrix3d& r = model.rotation[i];
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      e(k, j) = rot_t(k, 0) * S(r(j, 0)) + rot_t(k, 1) * S(r(j, 1)) + rot_t(k, 2) * S(r(j, 2));
  return e;
}

// (n, f) = I x for body i's spatial inertia I = [I_c − m c× c×, m c×; −m c×, m 1] (RBDA
// chapter 2) and motion x = (x_w, x_v): f = m (x_v − c × x_w), n = I_c x_w + c × f, without
// forming the blocks.
template <class S>
inline void ApplyInertia(const RigidBodyChain& model, int i, const Vec3<S>& xw, const Vec3<S>& xv,
                         Vec3<S>& n, Vec3<S>& f) {
  const Vec3<S> c = Load<S>(model.com[i]);
  f = S(model.mass[i]) * (xv - Cross(c, xw));
  n = Load<S>(model.inertia_com[i]) * xw + Cross(c, f);
}

// Ī = I_c − m c× c× = I_c + m (|c|² 1 − c cᵀ): rotational inertia about body i's origin.
template <class S>
inline Mat3<S> InertiaAtOrigin(const RigidBodyChain& model, int i) {
  const Vec3<S> c = Load<S>(model.com[i]);
  const S m = S(model.mass[i]);
  const Vec3<S> mc = m * c;
  Mat3<S> out = MinusOuter(Load<S>(model.inertia_com[i]), mc, c);
  const S mc2 = Dot(mc, c);
  for (int k = 0; k < 3; ++k) out(k, k) += mc2;
  return out;
}

// A force (n, f) of body i in its parent's coordinates: ^λX*_i f = plx(E, r)ᵀ f, i.e.
// (Eᵀ n + r × Eᵀ f, Eᵀ f).
template <class S>
inline void ForceToParent(const Mat3<S>& e, const Vec3<S>& r, Vec3<S>& n, Vec3<S>& f) {
  f = MulT(e, f);
  n = MulT(e, n) + Cross(r, f);
}

}  // namespace rbd

/// Inverse dynamics by the recursive Newton–Euler algorithm (RNEA, Table 5.1):
/// τ = M(q) q̈ + C(q, q̇) q̇ + G(q), rotor inertia included. With q̈ = 0 it is C q̇ + G, with
/// q̇ = q̈ = 0 it is G: gravity enters as the fictitious base acceleration a_0 = −a_g.
template <class S>
void Rnea(const RigidBodyChain& model, const VecS<S>& q, const VecS<S>& qd, const VecS<S>& qdd,
          RigidBodyWorkspace<S>& ws, VecS<S>& tau) {
  using rbd::Cross;
  using V3 = rbd::Vec3<S>;
  const int n = model.n;
  assert(q.size() == n && qd.size() == n && qdd.size() == n);
  // Outward pass: v_i = X_i v_λ + S_i q̇_i, a_i = X_i a_λ + S_i q̈_i + v_i × S_i q̇_i (c_J = 0
  // for a revolute joint), f_i = I_i a_i + v_i ×* I_i v_i. X m = (E m_w, E (m_v − r × m_w)).
  V3 w = rbd::Zero3<S>(), v = rbd::Zero3<S>(), dw = rbd::Zero3<S>();
  V3 dv = -rbd::Load<S>(model.gravity);
  for (int i = 0; i < n; ++i) {
    const rbd::Mat3<S>& e = ws.E[i] = rbd::JointRotation(model, i, q(i));
    const V3 r = rbd::Load<S>(model.translation[i]);
    const V3 axis = rbd::Load<S>(model.axis[i]);
    const V3 vj = qd(i) * axis;  // S_i q̇_i, angular part (the linear part is 0)
    const V3 v_parent = v - Cross(r, w);
    const V3 dv_parent = dv - Cross(r, dw);
    w = e * w + vj;
    v = e * v_parent;
    dw = e * dw + qdd(i) * axis + Cross(w, vj);
    dv = e * dv_parent + Cross(v, vj);
    // f = I a + v ×* (I v), evaluated as Newton's and Euler's equations at the centre of mass
    // c (18 fewer operations than the spatial products): the classical acceleration of the
    // body point at the origin is dv + ω × v, so the centre of mass accelerates by
    // a_c = dv + ω × v + dω × c + ω × (ω × c); then f = m a_c and
    // n = I_c dω + ω × I_c ω + c × f.
    const V3 c = rbd::Load<S>(model.com[i]);
    const rbd::Mat3<S> ic = rbd::Load<S>(model.inertia_com[i]);
    const V3 a_c = dv + Cross(w, v) + Cross(dw, c) + Cross(w, Cross(w, c));
    ws.f[i] = S(model.mass[i]) * a_c;
    ws.n[i] = ic * dw + Cross(w, ic * w) + Cross(c, ws.f[i]);
  }
  // Inward pass: τ_i = S_iᵀ f_i (+ J_i q̈_i), f_λ += ^λX*_i f_i; the children's force is
  // carried in (fn, ff), in the current body's coordinates.
  tau.resize(n);
  V3 fn = rbd::Zero3<S>(), ff = rbd::Zero3<S>();
  for (int i = n - 1; i >= 0; --i) {
    fn += ws.n[i];
    ff += ws.f[i];
    tau(i) = rbd::Dot(rbd::Load<S>(model.axis[i]), fn) + S(model.rotor_inertia[i]) * qdd(i);
    if (i > 0) rbd::ForceToParent(ws.E[i], rbd::Load<S>(model.translation[i]), fn, ff);
  }
}

/// The joint-space inertia matrix M(q), rotor inertia on its diagonal, by the composite-
/// rigid-body algorithm (CRBA, Table 6.2). M is symmetric exactly (each off-diagonal entry is
/// computed once).
template <class S>
void Crba(const RigidBodyChain& model, const VecS<S>& q, RigidBodyWorkspace<S>& ws, MatS<S>& M) {
  using rbd::Cross;
  using rbd::Dot;
  using V3 = rbd::Vec3<S>;
  using M3 = rbd::Mat3<S>;
  const int n = model.n;
  assert(q.size() == n);
  for (int i = 0; i < n; ++i) {
    ws.E[i] = rbd::JointRotation(model, i, q(i));
    ws.m[i] = S(model.mass[i]);
    ws.h[i] = ws.m[i] * rbd::Load<S>(model.com[i]);
    ws.A[i] = rbd::InertiaAtOrigin<S>(model, i);
  }
  // Composite inertias, tip to base: I^c_λ += ^λX*_i I^c_i ^iX_λ. In compact form, with
  // y = Eᵀ h: m_λ += m, h_λ += y + m r, and
  // Ī_λ += Eᵀ Ī E − r× y× − (y + m r)× r× = Eᵀ Ī E + (2 r·y + m |r|²) 1 − y rᵀ − r yᵀ − m r rᵀ.
  for (int i = n - 1; i > 0; --i) {
    const M3& e = ws.E[i];
    const V3 r = rbd::Load<S>(model.translation[i]);
    const S m = ws.m[i];
    const V3 y = rbd::MulT(e, ws.h[i]);
    const V3 mr = m * r;
    M3 ib = rbd::CongruenceT(e, ws.A[i]);
    ib = rbd::MinusOuter(rbd::MinusOuter(rbd::MinusOuter(ib, y, r), r, y), mr, r);
    const S diag = S(2.0) * Dot(r, y) + Dot(mr, r);
    for (int k = 0; k < 3; ++k) ib(k, k) += diag;
    ws.m[i - 1] += m;
    ws.h[i - 1] += y + mr;
    ws.A[i - 1] += ib;
  }
  // F = I^c_i S_i = (Ī a, a × h); H_ii = S_iᵀ F (+ J_i); then F = ^λX*_j F up the chain and
  // H_ij = H_ji = S_jᵀ F.
  M.resize(n, n);
  for (int i = 0; i < n; ++i) {
    const V3 a = rbd::Load<S>(model.axis[i]);
    V3 fn = ws.A[i] * a;
    V3 ff = Cross(a, ws.h[i]);
    M(i, i) = Dot(a, fn) + S(model.rotor_inertia[i]);
    for (int j = i; j > 0; --j) {
      rbd::ForceToParent(ws.E[j], rbd::Load<S>(model.translation[j]), fn, ff);
      M(i, j - 1) = Dot(rbd::Load<S>(model.axis[j - 1]), fn);
      M(j - 1, i) = M(i, j - 1);
    }
  }
}

/// Forward dynamics by the articulated-body algorithm (ABA, Table 7.1):
/// q̈ = (M + diag J)⁻¹ (τ − C q̇ − G) in O(n), with the rotor inertia added to D_i.
template <class S>
void Aba(const RigidBodyChain& model, const VecS<S>& q, const VecS<S>& qd, const VecS<S>& tau,
         RigidBodyWorkspace<S>& ws, VecS<S>& qdd) {
  using rbd::Cross;
  using rbd::Dot;
  using V3 = rbd::Vec3<S>;
  using M3 = rbd::Mat3<S>;
  const int n = model.n;
  assert(q.size() == n && qd.size() == n && tau.size() == n);
  // Pass 1, outward: v_i = X_i v_λ + S_i q̇_i, c_i = v_i × S_i q̇_i, Iᴬ_i = I_i,
  // pᴬ_i = v_i ×* I_i v_i. Iᴬ = [A B; Bᵀ C] maps (ω, v) to (A ω + B v, Bᵀ ω + C v); a rigid
  // body's is A = Ī, B = h×, C = m 1.
  V3 w = rbd::Zero3<S>(), v = rbd::Zero3<S>();
  for (int i = 0; i < n; ++i) {
    const M3& e = ws.E[i] = rbd::JointRotation(model, i, q(i));
    const V3 r = rbd::Load<S>(model.translation[i]);
    const V3 vj = qd(i) * rbd::Load<S>(model.axis[i]);
    const V3 v_parent = v - Cross(r, w);
    w = e * w + vj;
    v = e * v_parent;
    ws.cw[i] = Cross(w, vj);
    ws.cv[i] = Cross(v, vj);
    V3 hn, hf;
    rbd::ApplyInertia(model, i, w, v, hn, hf);
    ws.n[i] = Cross(w, hn) + Cross(v, hf);
    ws.f[i] = Cross(w, hf);
    const S m = S(model.mass[i]);
    const V3 h = m * rbd::Load<S>(model.com[i]);
    const S zero(0.0);
    ws.A[i] = rbd::InertiaAtOrigin<S>(model, i);
    ws.B[i] = M3{{{zero, -h.z, h.y}, {h.z, zero, -h.x}, {-h.y, h.x, zero}}};
    ws.C[i] = M3{{{m, zero, zero}, {zero, m, zero}, {zero, zero, m}}};
  }
  // Pass 2, inward: U_i = Iᴬ_i S_i, D_i = S_iᵀ U_i + J_i, u_i = τ_i − S_iᵀ pᴬ_i; then
  // Iᵃ = Iᴬ_i − U_i U_iᵀ / D_i, pᵃ = pᴬ_i + Iᵃ c_i + U_i u_i / D_i, and
  // Iᴬ_λ += ^λX*_i Iᵃ ^iX_λ, pᴬ_λ += ^λX*_i pᵃ.
  for (int i = n - 1; i >= 0; --i) {
    const V3 a = rbd::Load<S>(model.axis[i]);
    ws.Uw[i] = ws.A[i] * a;
    ws.Uv[i] = rbd::MulT(ws.B[i], a);
    ws.D[i] = Dot(a, ws.Uw[i]) + S(model.rotor_inertia[i]);
    ws.u[i] = tau(i) - Dot(a, ws.n[i]);
    if (i == 0) break;
    const S inv_d = S(1.0) / ws.D[i];
    const V3 uw_d = inv_d * ws.Uw[i], uv_d = inv_d * ws.Uv[i];
    const M3 ia = rbd::MinusOuter(ws.A[i], uw_d, ws.Uw[i]);
    const M3 ib = rbd::MinusOuter(ws.B[i], uw_d, ws.Uv[i]);
    const M3 ic = rbd::MinusOuter(ws.C[i], uv_d, ws.Uv[i]);
    const V3& cw = ws.cw[i];
    const V3& cv = ws.cv[i];
    V3 pn = ws.n[i] + ia * cw + ib * cv + ws.u[i] * uw_d;
    V3 pf = ws.f[i] + rbd::MulT(ib, cw) + ic * cv + ws.u[i] * uv_d;
    // plx(E, r)ᵀ [A B; Bᵀ C] plx(E, r): with A' = Eᵀ A E (B', C' alike),
    // C_λ += C', B_λ += B' + r× C', A_λ += A' + r× B'ᵀ − (B' + r× C') r×.
    const M3& e = ws.E[i];
    const V3 r = rbd::Load<S>(model.translation[i]);
    const M3 c2 = rbd::CongruenceT(e, ic);
    const M3 b2 = rbd::MulT(e, ib * e);
    const M3 b_parent = b2 + rbd::CrossCols(r, c2);
    ws.C[i - 1] += c2;
    ws.B[i - 1] += b_parent;
    ws.A[i - 1] += rbd::CongruenceT(e, ia) + rbd::CrossCols(r, rbd::Transpose(b2)) -
                   rbd::CrossRows(b_parent, r);
    rbd::ForceToParent(e, r, pn, pf);
    ws.n[i - 1] += pn;
    ws.f[i - 1] += pf;
  }
  // Pass 3, outward: a' = X_i a_λ + c_i, q̈_i = (u_i − U_iᵀ a') / D_i, a_i = a' + S_i q̈_i,
  // from a_0 = −a_g.
  qdd.resize(n);
  V3 dw = rbd::Zero3<S>();
  V3 dv = -rbd::Load<S>(model.gravity);
  for (int i = 0; i < n; ++i) {
    const M3& e = ws.E[i];
    const V3 dv_parent = dv - Cross(rbd::Load<S>(model.translation[i]), dw);
    dw = e * dw + ws.cw[i];
    dv = e * dv_parent + ws.cv[i];
    qdd(i) = (ws.u[i] - Dot(ws.Uw[i], dw) - Dot(ws.Uv[i], dv)) / ws.D[i];
    dw += qdd(i) * rbd::Load<S>(model.axis[i]);
  }
}

// The double instantiations are compiled once, in rigid_body_dynamics.cc: a caller's own copies
// would be the ones linked, at the caller's optimisation level (a test's -O0).
extern template void Rnea<double>(const RigidBodyChain&, const VecS<double>&, const VecS<double>&,
                                  const VecS<double>&, RigidBodyWorkspace<double>&, VecS<double>&);
extern template void Crba<double>(const RigidBodyChain&, const VecS<double>&,
                                  RigidBodyWorkspace<double>&, MatS<double>&);
extern template void Aba<double>(const RigidBodyChain&, const VecS<double>&, const VecS<double>&,
                                 const VecS<double>&, RigidBodyWorkspace<double>&, VecS<double>&);
namespace rbd {
extern template void ForceToParent<double>(const Mat3<double>&, const Vec3<double>&, Vec3<double>&,
                                           Vec3<double>&);
}  // namespace rbd

}  // namespace tsm
