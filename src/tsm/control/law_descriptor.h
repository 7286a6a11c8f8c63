#pragma once
// A reaching law declares itself: its parameters (ranges, units, scale, the
// default tuning box), the paper's equations it implements, whether the
// paper's analytic bounds (eqs. 33–42) hold for it, and a factory. The spec
// parser, the tuner, the gains file and the robustness study iterate over
// these (law_registry.h) instead of switching on law names.
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tsm/common/types.h"
#include "tsm/control/reaching_law.h"

namespace tsm {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// [lo, hi] for one parameter (a tuning search interval).
struct Interval {
  double lo = 0.0, hi = 0.0;
};

/// Per-joint values of reaching-law parameters by name ("k1" → one value per joint).
using LawGains = std::map<std::string, Vec>;

/// One per-joint parameter of a reaching law.
struct LawParameter {
  std::string name;  ///< spec key and paper symbol: "k1", "rho"
  std::string unit;  ///< e.g. "1/s²"
  /// Allowed values: the interval from lo to hi, open at each end unless
  /// lo_closed / hi_closed; values must be finite.
  double lo = 0.0;
  double hi = std::numeric_limits<double>::infinity();
  bool lo_closed = false, hi_closed = false;
  bool log_scale = false;  ///< the tuner searches log(value)
  Interval box;            ///< default tuning box
  /// The margin η the paper's bounds need this gain to exceed ("eta1" for
  /// k1, eq. 29); empty when none.
  std::string margin;

  bool Allows(double value) const;
  /// "(0, 1)", "(0, inf)", "[0, 1)".
  std::string RangeText() const;
  /// Throws InvalidArgument naming `field` ("k2[1]") and the value unless it
  /// is allowed; message shapes as in common/error.h.
  void Check(const std::string& field, double value) const;
  /// Check() on every joint's value, fields "name[i]".
  void CheckAll(const Vec& values) const;
};

/// A gain in (0, inf), tuned on a log scale in `box`.
LawParameter PositiveGain(std::string name, std::string unit, Interval box,
                          std::string margin = "");
/// A value in the open interval (lo, hi) (hi may be kInfinity), tuned on a
/// linear scale in `box`.
LawParameter OpenRange(std::string name, std::string unit, double lo, double hi, Interval box);

/// A reaching law r(s) of eq. (24) as the rest of the tool sees it.
struct LawDescriptor {
  std::string name;     ///< as in specs: "continuous_tsm"
  std::string formula;  ///< r(s), e.g. "k1 s + k2 sig(s)^rho"
  /// r_i(s) as a dependency-free C++ expression of `s`, the parameters
  /// indexed by joint `i` and sig(x, a), sign(x), sat(x) (as in
  /// common/signed_power.h), with r()'s exact order of operations:
  /// "k1[i] * s + k2[i] * sig(s, rho[i])". `tsm-tune export --format cpp`
  /// writes it into a header; empty: the law has none and cannot be exported.
  std::string cpp_expression;
  std::string equations;  ///< the paper's equations it implements: "(17)/(24)/(45)"
  std::vector<LawParameter> parameters;
  bool paper_bounds_apply = false;  ///< the analytic bounds of eqs. (33)–(42) hold
  /// Builds the law from gains holding (at least) its parameters; throws
  /// InvalidArgument naming a parameter that is out of range.
  std::function<std::shared_ptr<const ReachingLaw>(const LawGains&)> factory;

  /// The parameter called `name`, or null.
  const LawParameter* Find(const std::string& name) const;
  std::vector<std::string> ParameterNames() const;
  /// "k1, k2, rho".
  std::string ParameterList() const;
};

/// gains.at(name), or InvalidArgument(name, "missing") (for factories).
const Vec& GainOf(const LawGains& gains, const std::string& name);

}  // namespace tsm
