#pragma once
// Solve A x = b for a symmetric positive definite A (an inertia matrix) by
// Cholesky factorisation A = L Lᵀ, as Eigen's LLT does.
//
// For n = 1 and n = 2 the factorisation and the two triangular solves are
// written out: Eigen's dynamic-size LLT costs far more than the arithmetic
// for a 2 x 2 matrix. The closed forms perform Eigen's operations in Eigen's
// order (llt_inplace::unblocked, then triangular_solve_vector for L and Lᵀ,
// which skip the division of a zero entry), so the result is bit-identical
// to A.llt().solve(b); tests/common/spd_solve_test.cc checks that. Like
// Eigen, only the lower triangle of A is read. When the factorisation breaks
// down (A not positive definite, or NaN) the general LLT is used, so even
// that case matches.
#include <cmath>

#include "tsm/common/types.h"

namespace tsm {
namespace spd_detail {

// Eigen's triangular solves leave a zero entry as it is instead of dividing it.
inline void DivideUnlessZero(double& x, double d) {
  if (x != 0.0) x /= d;
}

/// n = 1: l = √a, x = (b / l) / l. False when a is not positive.
inline bool Solve1(const Mat& a, double b, Vec& x) {
  if (!(a(0, 0) > 0.0)) return false;
  const double l = std::sqrt(a(0, 0));
  DivideUnlessZero(b, l);  // L y = b
  DivideUnlessZero(b, l);  // Lᵀ x = y
  x.resize(1);
  x(0) = b;
  return true;
}

/// n = 2: L = [l00 0; l10 l11]. False when A is not positive definite.
inline bool Solve2(const Mat& a, double y0, double y1, Vec& x) {
  if (!(a(0, 0) > 0.0)) return false;
  const double l00 = std::sqrt(a(0, 0));
  const double l10 = a(1, 0) / l00;
  const double d = a(1, 1) - l10 * l10;  // Schur complement
  if (!(d > 0.0)) return false;
  const double l11 = std::sqrt(d);
  // L y = b, column by column (y starts as b).
  if (y0 != 0.0) {
    y0 /= l00;
    y1 -= y0 * l10;
  }
  DivideUnlessZero(y1, l11);
  // Lᵀ x = y, row by row from the bottom.
  DivideUnlessZero(y1, l11);
  y0 -= l10 * y1;
  DivideUnlessZero(y0, l00);
  x.resize(2);
  x(0) = y0;
  x(1) = y1;
  return true;
}

}  // namespace spd_detail

/// x = A⁻¹ b for a symmetric positive definite A, equal bit for bit to
/// A.llt().solve(b). b may be an expression (e.g. τ − C q̇ − G): the closed
/// forms read its entries one at a time instead of materialising it, which
/// also spares a vector load of entries just stored one by one.
template <typename Rhs>
Vec SolveSpd(const Mat& a, const Eigen::MatrixBase<Rhs>& b) {
  Vec x;
  const bool solved = (a.rows() == 1 && spd_detail::Solve1(a, b(0), x)) ||
                      (a.rows() == 2 && spd_detail::Solve2(a, b(0), b(1), x));
  if (!solved) x = a.llt().solve(b);
  return x;
}

}  // namespace tsm
