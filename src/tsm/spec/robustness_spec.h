#pragma once
// The "robustness" section of a problem spec (`tsm-tune robust`), resolved
// with every default filled in. Fields, units and defaults: README.md,
// "The robustness section".
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tsm/robust/sampling.h"
#include "tsm/spec/problem_spec.h"

namespace tsm {

/// One implementation every sample is simulated under.
struct ImplementationChoice {
  std::string label;  ///< "continuous" or "1000 Hz"
  SimulationOptions options;
};

struct RobustnessSetup {
  SamplingConfig sampling;
  std::uint64_t samples = 1000;
  std::uint64_t seed = 1;
  std::vector<ImplementationChoice> implementations;
  /// Other laws run with the spec's own gains on the same samples.
  std::vector<std::string> laws;
  /// Plant engines every variant runs on (spec/engine_spec.h); default the
  /// spec's own.
  std::vector<std::string> engines;
  int trace_bins = 60;  ///< time bins of the envelope figures
  int worst = 10;       ///< worst samples listed in the report
  nlohmann::json resolved;
};

/// Throws SpecError naming the JSON path on bad input. Without a section,
/// every default.
RobustnessSetup MakeRobustnessSetup(const ProblemSpec& spec);

/// What a caller may override of the robustness section (`robust --samples
/// --seed --engine`); empty fields keep the spec's (within kMaxSamples and
/// kMaxSeed, robust/sampling.h).
struct RobustnessOverrides {
  std::optional<std::uint64_t> samples, seed;
  std::vector<std::string> engines;
};
/// Applies `o` to the setup and its resolved section. Throws InvalidArgument
/// for a sample count of 0 or an unknown engine.
void ApplyOverrides(const RobustnessOverrides& o, RobustnessSetup& setup);

}  // namespace tsm
