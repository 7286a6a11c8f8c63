#pragma once
// The analytic design of a problem spec as `analyze` reports it: the bounds
// of eqs. (29)–(42) with the warnings a control engineer needs next to them,
// the model error on the reference (eq. 22 at q = q_d) and, for a sampled
// implementation, the certified bound of the sampled law.
#include <optional>
#include <string>
#include <vector>

#include "tsm/design/analysis.h"
#include "tsm/sim/simulation_resolution.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/study/spec_certificate.h"

namespace tsm {

struct SpecAnalysis {
  Analysis analysis;             ///< with the law and model-error warnings added
  Vec model_error_on_reference;  ///< |F| per joint [N·m]
  /// At the spec's sample rate; none for a continuous implementation.
  std::optional<SpecCertificate> certificate;
  /// What a simulation of the spec can resolve (sim/simulation_resolution.h).
  SimulationResolution resolution;
  /// One line per bound of eqs. (33), (41), (42) below that resolution: "not
  /// verifiable by simulation".
  std::vector<std::string> unverifiable;
};

/// Throws SpecError (bad input) as Analyze does. With `entry` (as `analyze`
/// has it unless --no-entry), a sampled spec's certificate also follows the
/// runs from its initial state into an invariant set (design/arm_entry.h;
/// most of the time it takes).
SpecAnalysis AnalyzeSpec(const ProblemSpec& spec, bool entry = false);

}  // namespace tsm
