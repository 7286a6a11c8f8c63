#pragma once
// The tuned parameters: per-joint k1, k2, ρ, β, γ, and their mapping to the
// optimiser's vector x in [0, 1]^m (k1, k2 on a log scale), shared across
// joints or one set per joint.
#include <string>
#include <vector>

#include "tsm/common/types.h"

namespace tsm {

struct Gains {
  Vec k1, k2, rho, beta, gamma;
};

/// [lo, hi] for one parameter.
struct Interval {
  double lo = 0.0, hi = 0.0;
};

/// Search box (the same for every joint).
struct SearchBox {
  Interval k1, k2, rho, beta, gamma;
};

class Parameterization {
 public:
  /// Throws InvalidArgument naming the parameter when an interval is empty,
  /// or k1, k2 <= 0, ρ outside (0, 1), β <= 0, γ outside (1, 2).
  Parameterization(SearchBox box, int dof, bool shared);

  /// Length of x.
  int size() const { return (shared_ ? 1 : dof_) * 5; }
  int dof() const { return dof_; }
  bool shared() const { return shared_; }
  const SearchBox& box() const { return box_; }

  Gains ToGains(const std::vector<double>& x) const;
  /// Inverse of ToGains (gains clamped into the box; shared: joint 0's values).
  std::vector<double> FromGains(const Gains& g) const;
  /// Name of x[i], e.g. "k2[1]".
  std::string Name(int i) const;

 private:
  SearchBox box_;
  int dof_;
  bool shared_;
};

}  // namespace tsm
