#include "tsm/identify/compressed_least_squares.h"

#include <Eigen/QR>

namespace tsm {
namespace {

// Rows gathered before a fold: enough that QR's cost per row dominates.
constexpr long kBlockRows = 4096;

}  // namespace

CompressedLeastSquares::CompressedLeastSquares(int columns)
    : columns_(columns),
      pending_(kBlockRows + columns, columns + 1),
      r_(Eigen::MatrixXd::Zero(columns, columns)),
      z_(Eigen::VectorXd::Zero(columns)) {}

void CompressedLeastSquares::AddRow(
    const Eigen::Ref<const Eigen::RowVectorXd, 0, Eigen::InnerStride<>>& w, double y) {
  if (pending_rows_ == kBlockRows) Flush();
  pending_.row(columns_ + pending_rows_).head(columns_) = w;
  pending_(columns_ + pending_rows_, columns_) = y;
  ++pending_rows_;
  ++rows_;
}

void CompressedLeastSquares::Flush() const {
  if (pending_rows_ == 0) return;
  // [R z; W_b y_b] = Q [R' z'; 0 e]: the new factor, and ‖e‖² joins the residual.
  pending_.topLeftCorner(columns_, columns_) = r_;
  pending_.topRightCorner(columns_, 1) = z_;
  const long m = columns_ + pending_rows_;
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(pending_.topRows(m));
  const Eigen::MatrixXd rz =
      qr.matrixQR().topRows(std::min<long>(m, columns_ + 1)).triangularView<Eigen::Upper>();
  r_ = rz.topLeftCorner(columns_, columns_);
  z_ = rz.topRightCorner(columns_, 1);
  if (rz.rows() > columns_) rss_ += rz(columns_, columns_) * rz(columns_, columns_);
  pending_rows_ = 0;
}

const Eigen::MatrixXd& CompressedLeastSquares::r() const {
  Flush();
  return r_;
}

const Eigen::VectorXd& CompressedLeastSquares::z() const {
  Flush();
  return z_;
}

double CompressedLeastSquares::rss() const {
  Flush();
  return rss_;
}

double CompressedLeastSquares::SquaredResidual(const Eigen::VectorXd& phi) const {
  return (r() * phi - z()).squaredNorm() + rss();
}

}  // namespace tsm
