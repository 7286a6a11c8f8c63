#pragma once
// The falsifier's coordinates: every uncertainty a spec's robustness section
// declares as one box [0, 1]^m, and the scenario each point stands for.
// Link factors in [1 − p, 1 + p], initial-state offsets in ±half-width,
// noise σ in [min, max] (sampled implementations, where min < max), and the
// disturbance of the chosen family at up to the declared bound:
// - piecewise_constant: per joint K equal segments of the horizon, each value in ±a·bound;
// - bang_bang: per joint ±a·bound, its sign switching at K − 1 times anywhere in the
//   horizon (the strongest signal the bound allows, at the worst instants);
// - sinusoid: per joint one a'·bound·sin(2π f t + φ), a' in [a_min, a], f in the
//   section's frequency range.
// (a = the section's amplitude_fraction max.)
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tsm/robust/realisation.h"
#include "tsm/robust/sampling.h"
#include "tsm/sim/simulation_options.h"

namespace tsm {

enum class FalsifyFamily { kPiecewiseConstant, kBangBang, kSinusoid };

std::string ToString(FalsifyFamily family);
std::optional<FalsifyFamily> ParseFalsifyFamily(const std::string& name);
std::vector<std::string> FalsifyFamilyNames();

class FalsifySpace {
 public:
  /// `bound` the declared disturbance bound per joint; `segments` K >= 1;
  /// `noise_seed` the one noise stream every scenario uses.
  FalsifySpace(const SamplingConfig& config, const Vec& bound, const SimulationOptions& options,
               FalsifyFamily family, int segments, std::uint64_t noise_seed);

  int dimension() const { return static_cast<int>(names_.size()); }
  /// What coordinate k varies, e.g. "link_factor[2]", "d[1].segment[3]".
  const std::vector<std::string>& names() const { return names_; }
  FalsifyFamily family() const { return family_; }
  int segments() const { return segments_; }

  /// The scenario at x (coordinates outside [0, 1] are clamped).
  Realisation Decode(const std::vector<double>& x) const;

 private:
  // One uncertain vector: per joint in [lo, hi]; a coordinate where lo < hi.
  struct Range {
    Vec lo, hi;
    std::vector<int> varying;
  };
  void AddRange(const Vec& lo, const Vec& hi, const std::string& name);
  Vec DecodeRange(const Range& r, const std::vector<double>& x, int& k) const;
  void DecodeDisturbance(const std::vector<double>& x, int k, Realisation& s) const;

  SamplingConfig config_;
  Vec bound_;
  double horizon_;
  bool sampled_;
  FalsifyFamily family_;
  int segments_;
  std::uint64_t noise_seed_;
  std::vector<std::string> names_;
  std::vector<Range> ranges_;  // link factors, q0, q̇0 offsets, noise σ q, q̇
};

}  // namespace tsm
