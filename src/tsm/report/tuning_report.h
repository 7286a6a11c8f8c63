#pragma once
// The gains file `tsm-tune SPEC.json` writes (reading one back is
// spec/gains_spec.h). The file is a pure function of the spec and
// the seed: it holds no timings, so the same inputs give a byte-identical
// file whatever the thread count.
#include <nlohmann/json.hpp>
#include <string>

#include "tsm/spec/gains_spec.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/spec/tuning_spec.h"
#include "tsm/study/gains_file.h"

namespace tsm {

/// One scenario of a verification at `step` [s], as the gains file's
/// "verification" entries hold it.
nlohmann::json ScenarioJson(const ScenarioOutcome& s, double step);

/// The gains file as JSON (fields: README.md, "The gains file").
nlohmann::json ToJson(const GainsFile& file);

/// ToJson(MakeGainsFile(...)) (study/gains_file.h): the file of a successful
/// tuning (status kOk).
nlohmann::json GainsFileJson(const ProblemSpec& spec, const TuningSetup& setup,
                             const TuningResult& result, const std::optional<Evaluation>& baseline,
                             const GainsRates& rates = {},
                             const std::vector<FalsifyRound>& falsify_rounds = {});

/// Human summary: stages (with timings), the tuned gains next to the spec's
/// own, objective and per-scenario verification, margins left.
std::string TuningSummary(const ProblemSpec& spec, const TuningSetup& setup,
                          const TuningResult& result, const std::optional<Evaluation>& baseline,
                          const GainsRates& rates = {});

}  // namespace tsm
