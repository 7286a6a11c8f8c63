#pragma once
// The configuration of a robustness study: everything that determines its
// results, so that a checkpoint can be resumed, shards merged and the report
// rebuilt from it alone. A struct inside; JSON (the checkpoint header's
// "config") at the edge.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tsm/common/types.h"
#include "tsm/sim/accuracy_specs.h"

namespace tsm {

/// Eqs. (33), (41), (42) per joint for a variant of the continuous law (45),
/// with the bound d̄ they assume and the settling estimate (eqs. 10 + 8,
/// worst corner of the initial-state box) [s].
struct VariantBounds {
  std::vector<double> d_bar, delta, q_error_bound, qdot_error_bound, settling_estimate;
};

/// The certified ultimate bound of a variant's sampled law (study/spec_certificate.h), per
/// joint, at the noisiest measurement the study draws.
struct VariantCertificate {
  double sample_rate_hz = 0.0;
  std::string reason;  ///< empty when certified; else why there is no certificate
  std::vector<double> d_bar, q_error, qdot_error;  ///< empty when not certified

  bool certified() const { return reason.empty(); }
};

struct VariantConfig {
  std::string label;  ///< "controller / implementation"
  std::string controller, law, implementation;
  nlohmann::json gains;  ///< the resolved controller section (without a gains file's path)
  Vec s_band;            ///< the |s| band of the reach times, per joint
  /// Empty for other laws than (45) or when the margins do not admit the bounds.
  std::optional<VariantBounds> analytic;
  std::optional<VariantCertificate> certificate;  ///< sampled implementations only
};

struct StudyConfig {
  std::string format = "tsm-robust/1";
  std::string version;     ///< of the tool that ran it
  std::string spec;        ///< the spec's name
  nlohmann::json problem;  ///< the resolved spec (without a gains file's path)
  int dof = 0;
  double horizon = 0.0, final_window = 0.0;  ///< [s]
  nlohmann::json robustness;                 ///< the resolved robustness section
  std::uint64_t samples = 0, seed = 0;
  int trace_bins = 0;  ///< time bins of the envelopes
  int worst = 0;       ///< worst samples listed per variant
  AccuracySpecs specs;
  std::string disturbance_level;  ///< "torque" | "acceleration"
  Vec declared_bound;             ///< per joint, at that level
  std::vector<VariantConfig> variants;

  /// Start of the final window [s].
  double final_window_start() const { return horizon - final_window; }
};

nlohmann::json ToJson(const StudyConfig& config);
/// The configuration `j` (a checkpoint header's "config"). Throws SpecError
/// naming `file` and the JSON path below `path` when a field is missing,
/// mistyped, out of range or for another joint count than "dof".
StudyConfig StudyConfigFromJson(const nlohmann::json& j, const std::string& file = "config",
                                const std::string& path = "");

}  // namespace tsm
