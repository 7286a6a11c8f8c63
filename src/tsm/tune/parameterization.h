#pragma once
// The tuned parameters: the reaching law's own (from its descriptor,
// control/law_descriptor.h) followed by the surface's β, γ (eq. 13), per
// joint, and their mapping to the optimiser's vector x in [0, 1]^m (log
// scale where the descriptor says so), shared across joints or one set per
// joint. For continuous_tsm: k1, k2, ρ, β, γ with k1, k2 on a log scale.
#include <map>
#include <string>
#include <vector>

#include "tsm/common/types.h"
#include "tsm/control/law_descriptor.h"
#include "tsm/tune/bound_coordinates.h"

namespace tsm {

/// One candidate: a law, its parameters and the surface (eq. 13).
struct Gains {
  std::string law;  ///< registered law name
  LawGains law_gains;
  Vec beta, gamma;
  /// The law parameter or "beta" / "gamma" called `name`; throws
  /// InvalidArgument when there is none.
  const Vec& Get(const std::string& name) const;
  /// Sets the law parameter or "beta" / "gamma" called `name`.
  void Set(const std::string& name, Vec value);
};

/// Search interval per parameter name (the law's parameters, beta, gamma).
using SearchBox = std::map<std::string, Interval>;

class Parameterization {
 public:
  /// Throws InvalidArgument naming the parameter ("tuning.box.rho[1]") when
  /// the box lacks one, an interval is empty, or an end is outside the
  /// parameter's declared range or infinite.
  Parameterization(const LawDescriptor& law, SearchBox box, int dof, bool shared);
  /// With bound coordinates (tune/bound_coordinates.h; one entry per joint,
  /// for a law with k1, k2, ρ whose paper bounds apply): x's ρ and γ are
  /// fractions of the ranges meeting eqs. (42) and (41) where those ranges
  /// are not empty, and plain box coordinates where they are.
  Parameterization(const LawDescriptor& law, SearchBox box, int dof, bool shared,
                   std::vector<JointBoundData> bounds);

  /// Length of x.
  int size() const { return (shared_ ? 1 : dof_) * per_joint(); }
  /// Parameters per joint: the law's, then β and γ.
  int per_joint() const { return static_cast<int>(params_.size()); }
  int dof() const { return dof_; }
  bool shared() const { return shared_; }
  const SearchBox& box() const { return box_; }
  const std::string& law() const { return law_; }
  bool bound_coordinates() const { return !bounds_.empty(); }

  Gains ToGains(const std::vector<double>& x) const;
  /// Inverse of ToGains (gains clamped into the box; shared: joint 0's values).
  std::vector<double> FromGains(const Gains& g) const;
  /// Name of x[i], e.g. "k2[1]".
  std::string Name(int i) const;
  /// The value of `g` that x[i] stands for.
  double Value(const Gains& g, int i) const;

 private:
  std::string law_;
  std::vector<LawParameter> params_;
  SearchBox box_;
  int dof_;
  bool shared_;
  std::vector<JointBoundData> bounds_;  ///< empty: plain box coordinates

  /// ρ and γ ranges meeting eqs. (42), (41) at joint j's k1, k2, β and, for
  /// γ, at `rho` (intersected over the joints when shared).
  std::optional<Interval> RhoRange(const Gains& g, int j) const;
  std::optional<Interval> GammaRange(const Gains& g, int j) const;
  int Index(const std::string& name) const;
};

}  // namespace tsm
