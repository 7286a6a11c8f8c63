#pragma once
// A linear least-squares problem min ‖W φ − y‖² kept as its R factor:
// rows arrive in blocks and are folded into [R z] by Householder QR
// (tall-skinny QR), so ‖W φ − y‖² = ‖R φ − z‖² + rss for every φ without
// keeping W (20,000 samples of a 7-joint arm would be 140,000 rows).
#include <Eigen/Core>

namespace tsm {

class CompressedLeastSquares {
 public:
  explicit CompressedLeastSquares(int columns);

  /// Adds the row (w, y).
  void AddRow(const Eigen::Ref<const Eigen::RowVectorXd, 0, Eigen::InnerStride<>>& w, double y);

  int columns() const { return columns_; }
  long rows() const { return rows_; }
  /// R (columns × columns, upper triangular) and z with ‖W φ − y‖² = ‖R φ − z‖² + rss().
  const Eigen::MatrixXd& r() const;
  const Eigen::VectorXd& z() const;
  double rss() const;
  /// ‖W φ − y‖² for any φ.
  double SquaredResidual(const Eigen::VectorXd& phi) const;

 private:
  void Flush() const;

  int columns_;
  long rows_ = 0;
  mutable Eigen::MatrixXd pending_;  ///< [W y] rows not yet folded in
  mutable long pending_rows_ = 0;
  mutable Eigen::MatrixXd r_;
  mutable Eigen::VectorXd z_;
  mutable double rss_ = 0.0;
};

}  // namespace tsm
