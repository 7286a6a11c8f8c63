#pragma once
// A reference with its samples at known instants computed once: a tuning
// simulates hundreds of candidates on the same time grid, and q_d(t) is the
// same pure function of t in every run. At one of the tabulated instants
// (equal bit for bit) Evaluate returns the stored sample, which is the
// inner reference's own result; anywhere else it asks the inner reference.
// Immutable: shared read-only by concurrent simulations.
#include <memory>
#include <vector>

#include "tsm/reference/reference.h"

namespace tsm {

class TabulatedReference final : public Reference {
 public:
  /// Tabulates `inner` at `instants`, which lie on a grid of spacing
  /// `spacing` > 0 (each within rounding of a multiple of it, at most two
  /// per grid point; others are left to `inner`).
  TabulatedReference(std::shared_ptr<const Reference> inner, const std::vector<double>& instants,
                     double spacing);

  int dof() const override { return n_; }

 protected:
  void DoEvaluate(double t, ReferenceSample& out) const override;

 private:
  static constexpr int kPerSlot = 2;  ///< instants stored per grid point
  // The entry holding instant t, or -1.
  long Find(double t) const;

  std::shared_ptr<const Reference> inner_;
  int n_;
  double inv_spacing_;
  std::vector<double> t_;       ///< [slot * kPerSlot + j]; NaN marks a free entry
  std::vector<double> values_;  ///< [entry * 3n ...]: q_d, q̇_d, q̈_d
};

}  // namespace tsm
