#include "tsm/identify/newey_west.h"

#include <algorithm>

namespace tsm {
namespace {

// Scores gathered before their outer products are summed.
constexpr long kBlock = 256;

}  // namespace

NeweyWestCovariance::NeweyWestCovariance(int size, int lag)
    : lag_(std::max(lag, 0)),
      past_(size, std::max(lag, 1)),
      scores_(size, kBlock),
      paired_(size, kBlock),
      sum_(Eigen::MatrixXd::Zero(size, size)) {}

void NeweyWestCovariance::Add(const Eigen::Ref<const Eigen::VectorXd>& u) {
  if (pending_ == kBlock) Flush();
  // paired = u_t + 2 m_t, m_t = Σ_l k_l u_{t−l} over the scores since the last Restart.
  auto paired = paired_.col(pending_);
  paired = u;
  const long reach = std::min<long>(lag_, history_);
  for (long l = 1; l <= reach; ++l) {
    const double k = 1.0 - static_cast<double>(l) / (lag_ + 1);
    paired += 2.0 * k * past_.col((count_ - l) % lag_);
  }
  scores_.col(pending_) = u;
  ++pending_;
  if (lag_ > 0) {
    past_.col(count_ % lag_) = u;
    history_ = std::min<long>(history_ + 1, lag_);
  }
  ++count_;
}

void NeweyWestCovariance::Flush() const {
  if (pending_ == 0) return;
  sum_.noalias() += scores_.leftCols(pending_) * paired_.leftCols(pending_).transpose();
  pending_ = 0;
}

Eigen::MatrixXd NeweyWestCovariance::Covariance() const {
  Flush();
  return 0.5 * (sum_ + sum_.transpose());
}

}  // namespace tsm
