#pragma once
// Solve A x = b for the 1 x 1 or 2 x 2 inertia matrix of a small hand-coded
// model by Cholesky factorisation A = L Lᵀ, as Eigen's LLT does: the
// two-joint models' shortcut (Manipulator's generic forward dynamics uses
// Eigen's LLT, whose dynamic-size overhead dwarfs the arithmetic of a
// 2 x 2 matrix).
//
// The factorisation and the two triangular solves are written out. The closed forms perform Eigen's
// operations in Eigen's order (llt_inplace::unblocked, then triangular_solve_vector for L and Lᵀ,
// which skip the division of a zero entry), so the result is bit-identical
// to A.llt().solve(b); tests/model/small_spd_solve_test.cc checks that. Like
// Eigen, only the lower triangle of A is read. When the factorisation breaks
// down (A not positive definite, or NaN) the general LLT is used, so even
// that case matches.
#include <cmath>

#include "tsm/common/types.h"

namespace tsm {
namespace small_spd {

// Eigen's triangular solves leave a zero entry as it is instead of dividing it.
inline void DivideUnlessZero(double& x, double d) {
  if (x != 0.0) x /= d;
}

// x −= l y, skipped when it cannot change x: l = 0 with y finite and x ≠ 0
// (x − (±0) = x). The skip is a branch, not a data dependency, so with a
// diagonal A (l10 = 0) the two joints' divisions run side by side.
inline void SubtractProduct(double& x, double l, double y) {
  if (l == 0.0 && x != 0.0 && std::isfinite(y)) return;
  x -= l * y;
}

/// The Cholesky factor of a 1 x 1 or 2 x 2 matrix: L = [l00 0; l10 l11].
struct SmallFactor {
  double l00 = 0.0, l10 = 0.0, l11 = 0.0;
};

/// n = 1: l00 = √a. False when a is not positive.
inline bool Factor1(const Mat& a, SmallFactor& f) {
  if (!(a(0, 0) > 0.0)) return false;
  f.l00 = std::sqrt(a(0, 0));
  return true;
}

/// n = 2. False when A is not positive definite.
inline bool Factor2(const Mat& a, SmallFactor& f) {
  if (!(a(0, 0) > 0.0)) return false;
  f.l00 = std::sqrt(a(0, 0));
  f.l10 = a(1, 0) / f.l00;
  const double d = a(1, 1) - f.l10 * f.l10;  // Schur complement
  if (!(d > 0.0)) return false;
  f.l11 = std::sqrt(d);
  return true;
}

/// n = 1: x = (b / l) / l.
inline void Substitute1(const SmallFactor& f, double b, Vec& x) {
  DivideUnlessZero(b, f.l00);  // L y = b
  DivideUnlessZero(b, f.l00);  // Lᵀ x = y
  x.resize(1);
  x(0) = b;
}

/// n = 2: L y = b, then Lᵀ x = y.
inline void Substitute2(const SmallFactor& f, double y0, double y1, Vec& x) {
  // L y = b, column by column (y starts as b).
  if (y0 != 0.0) {
    y0 /= f.l00;
    SubtractProduct(y1, f.l10, y0);
  }
  DivideUnlessZero(y1, f.l11);
  // Lᵀ x = y, row by row from the bottom.
  DivideUnlessZero(y1, f.l11);
  SubtractProduct(y0, f.l10, y1);
  DivideUnlessZero(y0, f.l00);
  x.resize(2);
  x(0) = y0;
  x(1) = y1;
}

/// n = 1 or 2 with a known factor.
template <typename Rhs>
void Substitute(int n, const SmallFactor& f, const Eigen::MatrixBase<Rhs>& b, Vec& x) {
  if (n == 1) {
    Substitute1(f, b(0), x);
  } else {
    Substitute2(f, b(0), b(1), x);
  }
}

/// Factor1 or Factor2 for n = 1, 2; false for other n.
inline bool FactorSmall(const Mat& a, SmallFactor& f) {
  return (a.rows() == 1 && Factor1(a, f)) || (a.rows() == 2 && Factor2(a, f));
}

}  // namespace small_spd

/// x = A⁻¹ b for a symmetric positive definite A, equal bit for bit to
/// A.llt().solve(b). b may be an expression (e.g. τ − C q̇ − G): the closed
/// forms read its entries one at a time instead of materialising it, which
/// also spares a vector load of entries just stored one by one.
template <typename Rhs>
Vec SolveSmallSpd(const Mat& a, const Eigen::MatrixBase<Rhs>& b) {
  Vec x;
  small_spd::SmallFactor f;
  if (small_spd::FactorSmall(a, f)) {
    small_spd::Substitute(static_cast<int>(a.rows()), f, b, x);
  } else {
    x = a.llt().solve(b);
  }
  return x;
}

}  // namespace tsm
