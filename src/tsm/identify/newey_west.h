#pragma once
// The long-run covariance of a serially correlated sequence of score vectors
// u_t, as the sandwich covariance of a least-squares estimate needs it when
// neighbouring residuals are correlated (a low-pass filter's doing):
//   Ω = Σ_t u_t u_tᵀ + Σ_{l=1..L} k_l Σ_t (u_t u_{t−l}ᵀ + u_{t−l} u_tᵀ),
// with Bartlett weights k_l = 1 − l/(L+1), which keep Ω positive
// semi-definite (Newey & West, "A simple, positive semi-definite,
// heteroskedasticity and autocorrelation consistent covariance matrix",
// Econometrica 55(3), 1987). The scores arrive one at a time and are not kept:
// memory is O(L q), whatever the number of samples.
#include <Eigen/Core>

namespace tsm {

class NeweyWestCovariance {
 public:
  /// Scores of `size` entries, lags up to `lag` (0: uncorrelated, White's estimate).
  NeweyWestCovariance(int size, int lag);

  /// Adds the next score u_t.
  void Add(const Eigen::Ref<const Eigen::VectorXd>& u);
  /// The next score starts a new sequence (another log): no lagged product reaches back past it.
  void Restart() { history_ = 0; }

  /// Ω of the scores added so far (size × size, symmetric).
  Eigen::MatrixXd Covariance() const;
  long count() const { return count_; }

 private:
  void Flush() const;

  int lag_;
  long count_ = 0;
  Eigen::MatrixXd past_;  ///< the last `lag_` scores, a ring: column t mod lag_
  long history_ = 0;      ///< scores in `past_` since the last Restart (at most lag_ count)
  // Ω = sym Σ_t u_t (u_t + 2 m_t)ᵀ with m_t = Σ_l k_l u_{t−l}, gathered in blocks
  // so that the outer products are one matrix product per block.
  mutable Eigen::MatrixXd scores_, paired_;
  mutable long pending_ = 0;
  mutable Eigen::MatrixXd sum_;
};

}  // namespace tsm
