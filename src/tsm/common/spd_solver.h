#pragma once
// SolveSpd (tsm/common/spd_solve.h) that keeps the Cholesky factor of the
// last matrix it was given, for a run that solves with the same inertia
// matrix again and again (a plant whose M does not depend on q, such as the
// paper's two-link plant of Section 5). A matrix equal bit for bit to the
// last one reuses its factor, so the result is the very SolveSpd result:
// the same operations on the same numbers. Mutable: one per run or thread.
#include <cstdint>

#include "tsm/common/bit_equal.h"
#include "tsm/common/spd_solve.h"

namespace tsm {

class SpdSolver {
 public:
  /// x = A⁻¹ b, bit for bit SolveSpd(a, b).
  template <typename Rhs>
  Vec Solve(const Mat& a, const Eigen::MatrixBase<Rhs>& b) {
    const int n = static_cast<int>(a.rows());
    if (n > 2) return SolveSpd(a, b);
    if (!SameAsLast(a)) Refactor(a);
    if (!factored_) return SolveSpd(a, b);  // not positive definite: Eigen's LLT
    Vec x;
    spd_detail::Substitute(n, factor_, b, x);
    return x;
  }

 private:
  // The lower triangle of a (all that the factorisation reads) is the last one's.
  bool SameAsLast(const Mat& a) const {
    if (a.rows() != n_ || Bits(a(0, 0)) != key_[0]) return false;
    return n_ == 1 || (Bits(a(1, 0)) == key_[1] && Bits(a(1, 1)) == key_[2]);
  }

  void Refactor(const Mat& a) {
    n_ = static_cast<int>(a.rows());
    key_[0] = Bits(a(0, 0));
    if (n_ == 2) {
      key_[1] = Bits(a(1, 0));
      key_[2] = Bits(a(1, 1));
    }
    factored_ = spd_detail::FactorSmall(a, factor_);
  }

  int n_ = 0;  ///< size of the last matrix (0: none yet)
  std::uint64_t key_[3] = {0, 0, 0};
  bool factored_ = false;
  spd_detail::SmallFactor factor_;
};

}  // namespace tsm
